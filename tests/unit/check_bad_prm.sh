#!/usr/bin/env bash
# A bad parameter file must stop the application before it runs: exit code 1
# (not a crash), a message on stderr matching every given pattern (the key,
# its value, the allowed range) and nothing else of a library's, and no
# output directory.
# With --while-running first, the input is found bad while the run goes: an
# output directory may exist, but nothing in it may hold NaN or inf. With
# --launch "<launcher>" (e.g. "mpirun -np 2") the application runs under it:
# every rank must stop, none may hang.
#   check_bad_prm.sh [--while-running] [--launch <launcher>] <application>
#                    <prm file> <pattern>...
set -u
running=no launch=()
[[ $1 == --while-running ]] && { running=yes; shift; }
[[ $1 == --launch ]] && { read -ra launch <<<"$2"; shift 2; }
exe=$1 prm=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"${launch[@]}" "$exe" "$prm" >stdout 2>stderr
rc=$?
echo "exit code $rc; stderr:"
cat stderr
fail=0
[[ $rc -eq 1 ]] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
for pattern in "$@"; do
  grep -Eq -- "$pattern" stderr || { echo "FAIL: stderr does not match /$pattern/"; fail=1; }
done
# deal.II's FunctionParser prints muParser's diagnostics before it throws;
# the application's own message must be the only one.
grep -q '^Formula:  <' stderr && { echo "FAIL: stderr holds muParser's diagnostics"; fail=1; }
if [[ $running == no ]]; then
  [[ ! -e output ]] || { echo "FAIL: an output directory was written"; fail=1; }
elif grep -rEiq 'nan|inf' output 2>/dev/null; then
  echo "FAIL: the output holds NaN or inf"; fail=1
fi
[[ $fail -eq 0 ]] && echo "PASS"
exit $fail
