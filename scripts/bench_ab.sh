#!/usr/bin/env bash
# A/B of two demfe-dem binaries on the same prm files, alternated so that
# the host's slow minutes hit both alike. Prints one line per run:
#   <base|new> <prm> <particle-steps/s> <threads> <pair contacts> <wall contacts>
#
#   scripts/bench_ab.sh BASE_BINARY NEW_BINARY REPETITIONS PRM...
set -euo pipefail
[[ $# -ge 4 ]] || { sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
base=$1 new=$2 reps=$3
shift 3
for _ in $(seq "$reps"); do
  for prm in "$@"; do
    for tag in base new; do
      bin=$base
      [[ $tag == new ]] && bin=$new
      dir=$(sed -n 's/^ *set Directory *= *//p' "$prm" | tail -n 1)
      [[ -n $dir ]] || { echo "bench_ab: '$prm' sets no Output/Directory" >&2; exit 1; }
      "$bin" "$prm" >/dev/null
      /usr/bin/python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
c = d["final_contacts"]
print(sys.argv[2], sys.argv[3], "%.4g" % d["particle_steps_per_second"], d["threads"],
      c["particle_particle"], c["particle_wall"])' "$dir/summary.json" "$tag" "$(basename "$prm")"
    done
  done
done
