#!/usr/bin/env bash
# A stop request (run_requests.h): SIGTERM to a running demfe-dem ends the
# run after the current step with a checkpoint: exit code 1, a message
# naming the signal and the checkpoint, summary.json with status
# "interrupted", and checkpoint.bin; SIGUSR1 before it writes a checkpoint
# and the run goes on. A second stop signal ends the run at once.
#   check_stop_request.sh <demfe-dem> <prm file of a scene>
set -u
exe=$1 scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/long.prm" <<PRM
include $scene
subsection Time
  set End time = 1000
end
subsection Output
  set Directory         = $work/out
  set Progress interval = 0
end
PRM
"$exe" "$work/long.prm" >"$work/stdout" 2>"$work/stderr" &
pid=$!
sleep 2
kill -USR1 "$pid"
sleep 1
[[ -f "$work/out/checkpoint.bin" ]] && after_usr1=yes || after_usr1=no
kill -TERM "$pid"
wait "$pid"
rc=$?
echo "exit code $rc; stderr:"
cat "$work/stderr"
fail=0
[[ $after_usr1 == yes ]] || { echo "FAIL: no checkpoint after SIGUSR1"; fail=1; }
[[ $rc -eq 1 ]] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
grep -q "stopped by SIGTERM at t = .*checkpoint.bin: continue with 'Restart/File'" "$work/stderr" ||
  { echo "FAIL: stderr does not name the signal and the checkpoint"; fail=1; }
grep -q '"status": "interrupted"' "$work/out/summary.json" ||
  { echo "FAIL: summary.json does not say interrupted"; fail=1; }
grep -q '"checkpoints_on_request": 1' "$work/out/summary.json" ||
  { echo "FAIL: summary.json does not count the SIGUSR1 checkpoint"; fail=1; }
[[ -s "$work/out/checkpoint.bin" ]] || { echo "FAIL: no checkpoint.bin"; fail=1; }
# A second stop signal while the first is honoured ends the run at once:
# SIGINT and SIGTERM sent to the stopped process arrive together, SIGINT
# first (the lower number) with SIGTERM blocked; SIGTERM then finds its
# default action.
"$exe" "$work/long.prm" >"$work/stdout2" 2>"$work/stderr2" &
pid=$!
sleep 2
kill -STOP "$pid"
kill -INT "$pid"
kill -TERM "$pid"
kill -CONT "$pid"
wait "$pid"
rc=$?
echo "second stop signal: exit code $rc"
[[ $rc -eq 143 ]] ||
  { echo "FAIL: exit code $rc, expected 143 (killed by the second signal)"; fail=1; }
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
