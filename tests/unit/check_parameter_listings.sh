#!/usr/bin/env bash
# The parameter listings in doc/ are what the applications declare: a new or
# changed parameter must come with its listing (--print-parameters).
#   check_parameter_listings.sh <demfe-dem> <demfe-coupled> <demfe-fem> <doc dir>
set -u
dem=$1 coupled=$2 fem=$3 doc=$4
fail=0
for dim in 2 3; do
  diff <("$dem" --print-parameters $dim) "$doc/parameters_${dim}d.prm" >/dev/null ||
    { echo "FAIL: doc/parameters_${dim}d.prm differs from demfe-dem --print-parameters $dim"; fail=1; }
done
diff <("$coupled" --print-parameters) "$doc/coupled_parameters.prm" >/dev/null ||
  { echo "FAIL: doc/coupled_parameters.prm differs from demfe-coupled --print-parameters"; fail=1; }
diff <("$fem" --print-parameters) "$doc/fem/parameters.prm" >/dev/null ||
  { echo "FAIL: doc/fem/parameters.prm differs from demfe-fem --print-parameters"; fail=1; }
[[ $fail -eq 0 ]] && echo "PASS: the four listings match"
exit $fail
