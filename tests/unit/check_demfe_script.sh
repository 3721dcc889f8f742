#!/usr/bin/env bash
# The entry script's argument handling, on the paths that stop before any
# build or install: an unknown command, a missing or foreign prm file, an
# unknown benchmark exit 1 with a message naming what was given; no
# argument prints the usage with exit 0.
#   check_demfe_script.sh <repository root>
set -u
demfe="$1/demfe"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'set Application = foo\n' >"$work/foo.prm"
printf 'include %s\n' "$work/foo.prm" >"$work/includes_foo.prm"
fail=0
expect() { # expect <exit code> <stderr pattern> <arguments...>
  local code=$1 pattern=$2 rc
  shift 2
  "$demfe" "$@" >"$work/out" 2>"$work/err"
  rc=$?
  if [[ $rc -ne $code ]] || ! grep -Eq -- "$pattern" "$work/err"; then
    echo "FAIL: ./demfe $*: exit code $rc (expected $code), stderr:"
    cat "$work/err"
    fail=1
  else
    echo "PASS: ./demfe $*: exit code $rc, $(tail -n 1 "$work/err")"
  fi
}
expect 1 "unknown command 'nonsense'" nonsense
expect 1 "parameter file '/nonexistent.prm' does not exist" run /nonexistent.prm
expect 1 "names 'Application' = 'foo'; allowed: dem, fem, coupled" run "$work/foo.prm"
expect 1 "names 'Application' = 'foo'" run "$work/includes_foo.prm"
expect 1 "run takes one parameter file" run a.prm b.prm
expect 1 "unknown benchmark 'unknown'" bench unknown
"$demfe" >"$work/out" 2>&1 && grep -q "./demfe run" "$work/out" ||
  { echo "FAIL: ./demfe without argument: no usage with exit code 0"; fail=1; }
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
