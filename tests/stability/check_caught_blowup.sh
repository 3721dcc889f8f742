#!/usr/bin/env bash
# An unstable run must stop by itself: exit code 1, a message naming the
# contact and the time, summary.json with status "failed", and no NaN or inf
# in history.csv.
#   check_caught_blowup.sh <application> <prm file> [message pattern]
set -u
exe=$1 prm=$2
pattern=${3:-"at t = .* the contact of particle 0 with particle 1 overlaps by"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$exe" "$prm" >stdout 2>stderr
rc=$?
cat stdout stderr
out="output/$(basename "$prm" .prm)"
fail=0
[[ $rc -eq 1 ]] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
grep -Eq -- "$pattern" stderr ||
  { echo "FAIL: stderr does not match /$pattern/"; fail=1; }
grep -q '"status": "failed"' "$out/summary.json" || { echo "FAIL: summary.json not marked failed"; fail=1; }
grep -Eiq 'nan|inf' "$out/history.csv" && { echo "FAIL: history.csv holds NaN or inf"; fail=1; }
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
