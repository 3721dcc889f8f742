#!/usr/bin/env bash
# A demfe-fem run that meets bad input while it runs must stop: exit code 1,
# a message matching every given pattern, and no NaN or inf in what it wrote.
#   check_stopped_run.sh <demfe-fem> <prm file> <pattern>...
set -u
exe=$1 prm=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$exe" "$prm" >stdout 2>stderr
rc=$?
echo "exit code $rc; stderr:"
cat stderr
fail=0
[[ $rc -eq 1 ]] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
for pattern in "$@"; do
  grep -Eq -- "$pattern" stderr || { echo "FAIL: stderr does not match /$pattern/"; fail=1; }
done
if grep -rEiq 'nan|inf' output 2>/dev/null; then
  echo "FAIL: the output holds NaN or inf"; fail=1
fi
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
