#!/usr/bin/env bash
# A stop request to a coupled run (doc/coupling.md, "Output"): SIGUSR1 gets a
# notice (a coupled run writes no checkpoint) and the run goes on; SIGTERM
# to one rank ends every rank after the same FE step: exit code 1, a message
# naming the signal, summary.json with status "interrupted" and the end
# time in coupled.pvd, no checkpoint. The MPI case signals the second rank
# only, as a batch system may reach the ranks at different steps; ranks
# that did not agree would hang in the next FE solve (the timeout).
# The scene is parameter_files/coupled/impact_bar.prm run to t = 1000 s.
#   check_coupled_stop.sh <demfe-coupled> <parameter_files/coupled> [<mpiexec> [args...]]
set -u
exe=$1 scenes=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
run_case () { # <name> <ranks>
  local name=$1 ranks=$2 launcher rc
  cat >"$work/$name.prm" <<PRM
include $scenes/impact_bar.prm
subsection Coupling
  set DEM parameter file       = $scenes/impact_bar_dem.prm
  set Mechanics parameter file = $scenes/impact_bar_fem.prm
  set End time                 = 1000
  subsection Output
    set Directory         = $work/$name
    set Snapshot interval = 1000
  end
end
PRM
  if [[ $ranks -eq 1 ]]; then
    timeout 120 "$exe" "$work/$name.prm" >"$work/$name.out" 2>"$work/$name.err" &
  else
    timeout 120 "${launcher_cmd[@]}" -np "$ranks" "$exe" "$work/$name.prm" \
      >"$work/$name.out" 2>"$work/$name.err" &
  fi
  launcher=$!
  # Signal once the run has written its history: every rank has its
  # handlers by then. A fixed 4 s was too short on a loaded machine.
  local tries=0
  until [[ -s "$work/$name/history.csv" ]] || ((tries >= 600)); do
    sleep 0.1
    tries=$((tries + 1))
  done
  sleep 1
  # The application's processes (not timeout's or mpirun's): every one gets
  # SIGUSR1, as mpirun forwards it; one gets SIGTERM.
  local targets
  targets=$(pgrep -f "^$exe $work/$name.prm" | sort -n)
  echo "$name: processes" $targets
  kill -USR1 $targets
  sleep 1
  kill -TERM $(echo $targets | awk '{print $NF}')
  wait "$launcher"
  rc=$?
  echo "$name: exit code $rc; stderr:"
  cat "$work/$name.err"
  [[ $rc -eq 1 ]] || { echo "FAIL ($name): exit code $rc, expected 1 (124: the ranks hang)"; fail=1; }
  grep -q "stopped by SIGTERM at t = .* s (FE step [0-9]*) before the end time; a coupled run cannot be restarted" "$work/$name.err" ||
    { echo "FAIL ($name): stderr does not name the signal"; fail=1; }
  [[ $(grep -c "a checkpoint was asked for (SIGUSR1)" "$work/$name.err") -eq 1 ]] ||
    { echo "FAIL ($name): not exactly one notice of the checkpoint request"; fail=1; }
  /usr/bin/python3 - "$work/$name" "$ranks" <<'PY' || fail=1
import json, re, sys
d, ranks = sys.argv[1], int(sys.argv[2])
s = json.load(open(d + "/summary.json"))
ok = True
def check(what, good):
    global ok
    print(("ok   " if good else "FAIL ") + what)
    ok &= good
check("status interrupted, stopped by SIGTERM",
      s.get("status") == "interrupted" and s.get("stopped_by") == "SIGTERM")
check("ranks = %d" % ranks, s.get("ranks") == ranks)
check("0 < end time %g < 1000" % s["end_time"], 0 < s["end_time"] < 1000)
times = [float(t) for t in re.findall(r'timestep="([^"]+)"', open(d + "/coupled.pvd").read())]
check("coupled.pvd ends at the end time", abs(times[-1] - s["end_time"]) <= 1e-12 * s["end_time"])
import pathlib
check("no checkpoint written", not list(pathlib.Path(d).rglob("checkpoint*")))
sys.exit(0 if ok else 1)
PY
}
run_case serial 1
if [[ $# -gt 0 ]]; then
  launcher_cmd=("$@")
  run_case mpi 2
fi
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
