#!/bin/sh
# The showcase of `./demfe run` (no argument) is accepted by every pre-run
# check and runs: its first 0.08 s (the first particles hit the beam at
# about 0.05 s, the run ends with the FE step that reaches 0.08 s) must end
# with status "completed" and a force balance below 1e-12.
# Usage: check_showcase.sh <demfe-coupled> <parameter_files dir> <work dir>
set -eu
exe=$1; prm=$2/coupled; work=$3
rm -rf "$work"; mkdir -p "$work"
cp "$prm"/showcase_bed*.prm "$work"/
sed -i 's/^subsection Coupling$/subsection Coupling\n  set End time = 0.08/' "$work/showcase_bed.prm"
cd "$work"
"$exe" showcase_bed.prm > log.txt 2>&1 || { cat log.txt; echo "FAIL: the showcase was refused or failed"; exit 1; }
summary=output/showcase_bed/summary.json
[ -f "$summary" ] || { echo "FAIL: no $summary"; exit 1; }
/usr/bin/python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
import math
# The run ends with the first whole FE step at or after 0.08 s.
dt = s["fe_time_step"]
ok = s["dem_status"] == "completed" and s["max_force_balance_error"] <= 1e-12 \
    and abs(s["end_time"] - math.ceil(0.08 / dt - 1e-9) * dt) <= 1e-12
print(("PASS" if ok else "FAIL") + ": showcase to t = %g s: DEM status %s, force balance %.3g (<= 1e-12)"
      % (s["end_time"], s["dem_status"], s["max_force_balance_error"]))
sys.exit(0 if ok else 1)
PY
