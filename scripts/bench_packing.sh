#!/usr/bin/env bash
# The packing benchmark (../shared/bench/packing, README there): demfe and
# LIGGGHTS 3.8.0 on the same settled beds, one after the other, in one
# invocation. Prints particle-steps per second of the stepping loop, peak
# resident memory (all of it, and the anonymous part alone) and contacts
# per particle for both, and one line `speedup_vs_liggghts N=<N> <ratio>`
# per N; demfe also runs on
# DEMFE_BENCH_THREADS threads (default 2), reported as `thread_speedup`.
# DEMFE_BENCH_ROUNDS (default 1) repeats the three runs of each N, a round
# running every N in turn, and reports each code's median rate (a noisy
# host moves one run by 15-30 %), printing every round's rates too; then
# `cost_growth` compares the cost of a particle-step at each N with the
# first N's, and `cost_growth_paired` the same from DEMFE_BENCH_PAIRS
# (default 5; 0: none) short runs of each N between two of the first N;
# `thread_speedup_paired` is the thread speed-up from as many short runs of
# each N on DEMFE_BENCH_THREADS threads, each between two on one thread,
# and `speedup_vs_liggghts_paired` the speed-up from as many short LIGGGHTS
# runs of each N, each between two short demfe runs.
# N = 4 M for a shipped bed of M (40000, 200000) is a bed settled here
# from a lattice as M's was (settle_bed below, ~5 min at 200k). First it
# prints `library_floor peak_rss_MB=<MB>`: the peak of <library floor>, a
# program that links libdeal.ii and reads one parameter, and nothing else.
# Before the first run and after the last it prints what <memory probe>
# measures of this machine's caches and memory (`start` and `end` lines:
# load latency against working-set size, stream bandwidth), since a guest's
# share of the host's caches moves the rates of the beds that fit them, and
# what <core probe> measures of its two vCPUs (a compute loop's speed-up on
# two threads: near 2 on two cores of the host, near 1 on the two hardware
# threads of one; and the time to hand a cache line from one to the
# other, longer when they share no cache); the probe also runs before each
# threaded short run.
#
#   scripts/bench_packing.sh <demfe-dem> <library floor> <memory probe> <core probe> <bench dir> <output dir> [N ...]
set -euo pipefail

DEMFE="$1"
FLOOR="$2"
PROBE="$3"
CORES="$4"
BENCH="$5"
OUT="$6"
shift 6
SIZES=("$@")
[[ ${#SIZES[@]} -gt 0 ]] || SIZES=(10000 50000)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

die() { printf 'bench: error: %s\n' "$*" >&2; exit 1; }
command -v liggghts >/dev/null || die "liggghts is not installed"
ROUNDS=${DEMFE_BENCH_ROUNDS:-1}
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] ||
  die "DEMFE_BENCH_ROUNDS = '$ROUNDS'; allowed: a whole number >= 1"
THREADS=${DEMFE_BENCH_THREADS:-2}
PAIRS=${DEMFE_BENCH_PAIRS:-5}
[[ "$PAIRS" =~ ^[0-9]+$ ]] ||
  die "DEMFE_BENCH_PAIRS = '$PAIRS'; allowed: a whole number >= 0"

# Peak RSS [MB] from the output of /usr/bin/time -v.
peak_mb() { awk -F': ' '/Maximum resident set size/ {printf "%.1f", $2 / 1024}' "$1"; }
# Peak anonymous RSS [MB] (heap and stacks, without the pages of shared
# libraries) from scripts/peak_anonymous_memory.py, sampled every 20 ms.
anon_mb() { awk '{printf "%.1f", $1 / 1024}' "$1"; }
larger() { awk -v a="$1" -v b="$2" 'BEGIN {print (b > a ? b : a)}'; }
# The median of the arguments (the mean of the middle two for an even count).
median() {
  printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1}
    END {printf "%.6g", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'
}

# A bed of N = 4 M particles that the scene does not ship, made as the
# shipped bed of M was (genB.py in the scene): a jittered simple-cubic lattice
# (spacing 1.1 d, +-0.05 d in x and y, seed 12345) of twice M's columns in x
# and y and M's layers, settled by demfe ($THREADS threads) for as many steps
# as M's bed was (README: 30,000 for 10k, 20,000 for 50k), written with zero
# velocities to $OUT/beds for both codes. A settled bed, not four copies of
# M's: the copies' seams, walls before, slump at up to 0.1 m/s and the bulk
# creeps five times faster than in a shipped bed (doc/benchmarks_log.md). Kept
# for the next invocation while its recipe (the stamp file) is the same.
settle_bed() {
  local n="$1" grid settle_steps
  case "$n" in
    40000) grid="40 40 25" settle_steps=30000 ;;
    200000) grid="100 100 20" settle_steps=20000 ;;
    *) die "no bed for N = $n in $BENCH/data; allowed: 10000, 50000 (shipped), 40000, 200000 (settled here)" ;;
  esac
  local dir="$OUT/beds" recipe
  recipe="lattice ${grid// /x} seed 12345, $settle_steps steps of parameter_files/bench_packing.prm"
  if [[ -f "$dir/bed_$n.xyz" && -f "$dir/bed_$n.data" && "$(cat "$dir/bed_$n.recipe" 2>/dev/null)" == "$recipe" ]]; then
    echo "bed N=$n settled before ($recipe): $dir/bed_$n.xyz"
    return
  fi
  mkdir -p "$dir/settle_$n"
  rm -f "$dir/bed_$n.recipe"
  local L
  # shellcheck disable=SC2086 # the grid is three numbers
  L=$(/usr/bin/python3 - "$dir/lattice_$n.csv" $grid <<'PY'
import random, sys
dst, nx, ny, nz = sys.argv[1], *map(int, sys.argv[2:])
D = 0.002; R = D / 2; S = 1.1 * D; J = 0.05 * D
random.seed(12345)
with open(dst, "w") as f:
    for k in range(nz):
        for jy in range(ny):
            for ix in range(nx):
                x = (ix + 0.5) * S + random.uniform(-J, J)
                y = (jy + 0.5) * S + random.uniform(-J, J)
                f.write("%.9f, %.9f, %.9f, %g\n" % (x, y, R + 0.0001 + k * S, R))
print("%.9f" % (nx * S))
PY
)
  walls_prm "$L" >"$dir/settle_$n.prm"
  cat >>"$dir/settle_$n.prm" <<PRM
subsection Time
  set End time = $(awk -v s="$settle_steps" 'BEGIN {printf "%.10g", s * 1e-5}')
end
subsection Output
  set Directory           = $dir/settle_$n
  set Final particle file = settled.csv
end
subsection Particles
  set Particle file = lattice_$n.csv
end
subsection Parallel
  set Threads = $THREADS
end
PRM
  echo "bench: settling the bed of N = $n ($recipe, $THREADS threads)"
  "$DEMFE" "$dir/settle_$n.prm" >"$dir/settle_$n.log" 2>&1 ||
    { cat "$dir/settle_$n.log" >&2; die "demfe failed to settle the bed of N = $n"; }
  local nz=${grid##* }
  /usr/bin/python3 - "$dir/settle_$n/settled.csv" "$dir/bed_$n" "$L" "$nz" \
    "$dir/settle_$n/summary.json" <<'PY'
import json, sys
src, dst, L, nz, summary = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
D = 0.002; R = D / 2; RHO = 2500.0
H = 0.01 + nz * 1.1 * D + 0.01  # genB.py's box top
rows = open(src).read().splitlines()[1:]
xyz = [tuple(map(float, r.split(",")[:3])) for r in rows if r.strip()]
with open(dst + ".xyz", "w") as f:
    f.write("# L=%.9f H=%.6f R=%g RHO=%.1f (settled by demfe)\n" % (L, H, R, RHO))
    f.writelines("%.9f %.9f %.9f\n" % p for p in xyz)
with open(dst + ".data", "w") as f:
    f.write("bed N=%d d=%g rho=%.1f (settled by demfe)\n\n%d atoms\n1 atom types\n\n"
            % (len(xyz), D, RHO, len(xyz)))
    f.write("-0.0005 %.6f xlo xhi\n-0.0005 %.6f ylo yhi\n-0.0005 %.6f zlo zhi\n\nAtoms\n\n"
            % (L + 0.0005, L + 0.0005, H))
    f.writelines("%d 1 %g %.1f %.9f %.9f %.9f\n" % ((k + 1, D, RHO) + p) for k, p in enumerate(xyz))
s = json.load(open(summary))
print("bed N=%d settled: %d steps in %.1f s, contacts per particle %.4f, zmax %.6f m"
      % (len(xyz), s["steps"], s["stepping_wall_time"],
         2.0 * s["final_contacts"]["particle_particle"] / len(xyz), s["centre_extent"]["upper"][2]))
PY
  echo "$recipe" >"$dir/bed_$n.recipe"
}

# The walls of the box of side $1 and the common scene, as prm lines.
walls_prm() {
  cat <<PRM
include $ROOT/parameter_files/bench_packing.prm
subsection Walls
  set Number of walls = 5
  subsection Wall 0
    set Point  = 0, 0, 0
    set Normal = 0, 0, 1
  end
  subsection Wall 1
    set Point  = 0, 0, 0
    set Normal = 1, 0, 0
  end
  subsection Wall 2
    set Point  = $1, 0, 0
    set Normal = -1, 0, 0
  end
  subsection Wall 3
    set Point  = 0, 0, 0
    set Normal = 0, 1, 0
  end
  subsection Wall 4
    set Point  = 0, $1, 0
    set Normal = 0, -1, 0
  end
end
PRM
}

# The part of demfe's peak that is libdeal.ii's: its pages touched while
# the dynamic linker resolves its symbols (doc/benchmarks.md, "What limits it").
mkdir -p "$OUT"
/usr/bin/time -v "$FLOOR" >"$OUT/library_floor.log" 2>"$OUT/library_floor.time" ||
  die "the library floor program failed (see $OUT/library_floor.time)"
echo "library_floor peak_rss_MB=$(peak_mb "$OUT/library_floor.time")"
# The caches, memory and cores as this invocation finds them, each line prefixed
# by the argument (start, end).
machine_probes() {
  "$PROBE" >"$OUT/memory_$1.log" || die "the memory probe failed (see $OUT/memory_$1.log)"
  "$CORES" >>"$OUT/memory_$1.log" || die "the core probe failed"
  sed "s/^/$1 /" "$OUT/memory_$1.log"
}
# The core probe's reading, as <compute speed-up>/<line transfer>ns.
core_pair() { "$CORES" | sed -n 's/^core_pair compute_speedup=\([^ ]*\) line_transfer_ns=\([^ ]*\)$/\1\/\2ns/p'; }
machine_probes start

# Each N's inputs, once: the bed (settled here when not shipped), its CSV and the
# two prm files.
declare -A STEPS_OF L_OF DATA_OF SHORT_OF
# LIGGGHTS's particle-steps per second from its log: atoms x steps / "Loop
# time" (which starts after its setup).
loop_rate() {
  local LOOP
  LOOP=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on .* for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$1" | tail -n 1)
  [[ -n "$LOOP" ]] || die "no 'Loop time' in $1"
  echo "$LOOP" | awk '{printf "%.6g", $3 * $2 / $1}'
}
prepare() {
  local N="$1" XYZ="$BENCH/data/bed_$1.xyz" DATA="$BENCH/data/bed_$1.data" STEPS L R
  local END_TIME
  if [[ ! -f "$XYZ" || ! -f "$DATA" ]]; then
    settle_bed "$N"
    XYZ="$OUT/beds/bed_$N.xyz"
    DATA="$OUT/beds/bed_$N.data"
  fi
  case "$N" in
    10000) STEPS=10000 ;;
    50000) STEPS=3000 ;;
    *) STEPS=${DEMFE_BENCH_STEPS:-3000} ;;
  esac
  # The header line: "# L=... H=... R=... RHO=...".
  L=$(head -n 1 "$XYZ" | sed -n 's/.*L=\([0-9.eE+-]*\).*/\1/p')
  R=$(head -n 1 "$XYZ" | sed -n 's/.*R=\([0-9.eE+-]*\).*/\1/p')
  [[ -n "$L" && -n "$R" ]] || die "cannot read L and R from the header of $XYZ"
  local DIR="$OUT/N_$N"
  mkdir -p "$DIR/demfe" "$DIR/liggghts"
  STEPS_OF[$N]=$STEPS L_OF[$N]=$L DATA_OF[$N]=$DATA

  # demfe input: the bed as CSV and a prm around parameter_files/bench_packing.prm.
  awk -v r="$R" 'NR > 1 && NF >= 3 {print $1 ", " $2 ", " $3 ", " r}' "$XYZ" >"$DIR/bed_$N.csv"
  END_TIME=$(awk -v s="$STEPS" 'BEGIN {printf "%.10g", s * 1e-5}')
  {
    echo "# Generated by scripts/bench_packing.sh for N = $N, L = $L m, $STEPS steps."
    walls_prm "$L"
    cat <<PRM
subsection Time
  set End time = $END_TIME
end
subsection Output
  set Directory = $DIR/demfe
end
subsection Particles
  set Particle file = bed_$N.csv
end
PRM
  } >"$DIR/bed_$N.prm"

  # The same run on THREADS threads (Parallel/Threads; default 2).
  mkdir -p "$DIR/demfe_threads"
  cat >"$DIR/bed_${N}_threads.prm" <<PRM
include $DIR/bed_$N.prm
subsection Output
  set Directory = $DIR/demfe_threads
end
subsection Parallel
  set Threads = $THREADS
end
PRM
}

# One round of the three runs of N: the rates are appended to the lists
# of N, a peak kept when larger.
declare -A D_RATES T_RATES L_RATES D_RSS D_ANON L_RSS L_ANON D_STATS L_STATS
run_round() {
  local N="$1" round="$2" STEPS=${STEPS_OF[$1]} L=${L_OF[$1]} DATA=${DATA_OF[$1]}
  local DIR="$OUT/N_$N"
  local D_RATE D_SETUP D_CONTACTS D_ZMAX D_BUILDS D_FILTERS T_RATE L_RATE L_CONTACTS L_ZMAX LOOP
  echo "bench: N = $N, $STEPS steps, round $round of $ROUNDS: demfe"
  /usr/bin/python3 "$ROOT/scripts/peak_anonymous_memory.py" "$DIR/demfe.anon" \
    /usr/bin/time -v "$DEMFE" "$DIR/bed_$N.prm" >"$DIR/demfe.log" 2>"$DIR/demfe.time" ||
    { cat "$DIR/demfe.log" "$DIR/demfe.time" >&2; die "demfe failed for N = $N"; }
  read -r D_RATE D_SETUP D_CONTACTS D_ZMAX D_BUILDS D_FILTERS < <(/usr/bin/python3 - "$DIR/demfe/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n = s["number_of_particles"]
print(s["particle_steps_per_second"], s["setup_wall_time"],
    2.0 * s["final_contacts"]["particle_particle"] / n,
    s["centre_extent"]["upper"][2], s["neighbour_list"]["builds"],
    s["neighbour_list"]["filters"])
PY
)
  D_RATES[$N]+=" $D_RATE"
  D_STATS[$N]="$D_CONTACTS $D_ZMAX $D_BUILDS $D_FILTERS $D_SETUP"
  D_RSS[$N]=$(larger "${D_RSS[$N]:-0}" "$(peak_mb "$DIR/demfe.time")")
  D_ANON[$N]=$(larger "${D_ANON[$N]:-0}" "$(anon_mb "$DIR/demfe.anon")")

  echo "bench: N = $N, $STEPS steps, round $round of $ROUNDS: demfe on $THREADS threads"
  /usr/bin/time -v "$DEMFE" "$DIR/bed_${N}_threads.prm" >"$DIR/demfe_threads.log" 2>"$DIR/demfe_threads.time" ||
    { cat "$DIR/demfe_threads.log" "$DIR/demfe_threads.time" >&2; die "demfe on $THREADS threads failed for N = $N"; }
  T_RATE=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["particle_steps_per_second"])' "$DIR/demfe_threads/summary.json")
  T_RATES[$N]+=" $T_RATE"

  echo "bench: N = $N, $STEPS steps, round $round of $ROUNDS: LIGGGHTS"
  (cd "$DIR/liggghts" && /usr/bin/python3 "$ROOT/scripts/peak_anonymous_memory.py" ../liggghts.anon \
     /usr/bin/time -v liggghts -in "$BENCH/liggghts/in.packing" \
     -log log.liggghts -var data "$DATA" -var L "$L" -var nsteps "$STEPS" \
     -var tag "bed_$N" -var dumpout 0 >stdout.txt 2>"../liggghts.time") ||
    { tail -20 "$DIR/liggghts/stdout.txt" >&2; die "LIGGGHTS failed for N = $N"; }
  L_RATE=$(loop_rate "$DIR/liggghts/log.liggghts")
  L_RATES[$N]+=" $L_RATE"
  L_CONTACTS=$(sed -n 's/.*FINAL_STEP_STATS avg_contacts_per_particle \([0-9.eE+-]*\).*/\1/p' "$DIR/liggghts/log.liggghts" | tail -n 1)
  L_ZMAX=$(sed -n 's/.*FINAL_STEP_STATS.* zmax \([0-9.eE+-]*\).*/\1/p' "$DIR/liggghts/log.liggghts" | tail -n 1)
  L_STATS[$N]="$L_CONTACTS $L_ZMAX"
  L_RSS[$N]=$(larger "${L_RSS[$N]:-0}" "$(peak_mb "$DIR/liggghts.time")")
  L_ANON[$N]=$(larger "${L_ANON[$N]:-0}" "$(anon_mb "$DIR/liggghts.anon")")
  if ((ROUNDS > 1)); then
    printf 'round %s N=%s demfe=%.4g threads=%.4g liggghts=%.4g\n' "$round" "$N" \
      "$D_RATE" "$T_RATE" "$L_RATE"
  fi
}

for N in "${SIZES[@]}"; do
  prepare "$N"
done
# A round runs every N in turn, so that the rates of all N in a round meet
# the host in the same minutes: its share of the cores and caches moves on
# that scale, and the growth of the cost with N compares the N.
for ((round = 1; round <= ROUNDS; ++round)); do
  for N in "${SIZES[@]}"; do
    run_round "$N" "$round"
  done
done

declare -A D_MEDIAN L_MEDIAN RESULT THREAD_RESULT
for N in "${SIZES[@]}"; do
  # shellcheck disable=SC2086 # the lists split into their rates
  D_RATE=$(median ${D_RATES[$N]})
  # shellcheck disable=SC2086
  T_RATE=$(median ${T_RATES[$N]})
  # shellcheck disable=SC2086
  L_RATE=$(median ${L_RATES[$N]})
  D_MEDIAN[$N]=$D_RATE L_MEDIAN[$N]=$L_RATE
  read -r D_CONTACTS D_ZMAX D_BUILDS D_FILTERS D_SETUP <<<"${D_STATS[$N]}"
  read -r L_CONTACTS L_ZMAX <<<"${L_STATS[$N]}"
  printf 'demfe    N=%s steps=%s particle_steps_per_second=%.4g peak_rss_MB=%s peak_anonymous_MB=%s contacts_per_particle=%.4f zmax=%.6f list_builds=%s list_filters=%s setup_s=%.3f\n' \
    "$N" "${STEPS_OF[$N]}" "$D_RATE" "${D_RSS[$N]}" "${D_ANON[$N]}" "$D_CONTACTS" "$D_ZMAX" "$D_BUILDS" "$D_FILTERS" "$D_SETUP"
  printf 'demfe    N=%s threads=%s particle_steps_per_second=%.4g\n' "$N" "$THREADS" "$T_RATE"
  printf 'liggghts N=%s steps=%s particle_steps_per_second=%.4g peak_rss_MB=%s peak_anonymous_MB=%s contacts_per_particle=%.4f zmax=%.6f\n' \
    "$N" "${STEPS_OF[$N]}" "$L_RATE" "${L_RSS[$N]}" "${L_ANON[$N]}" "$L_CONTACTS" "$L_ZMAX"
  THREAD_RESULT[$N]=$(awk -v a="$T_RATE" -v b="$D_RATE" 'BEGIN {printf "%.3f", a / b}')
  RESULT[$N]=$(awk -v a="$D_RATE" -v b="$L_RATE" 'BEGIN {printf "%.3f", a / b}')
done
for N in "${SIZES[@]}"; do
  echo "thread_speedup N=$N threads=$THREADS ${THREAD_RESULT[$N]}"
done
# The cost of a particle-step (the inverse rate) at each N against the
# first N, in percent.
FIRST=${SIZES[0]}
for N in "${SIZES[@]:1}"; do
  awk -v n="$N" -v f="$FIRST" -v d0="${D_MEDIAN[$FIRST]}" -v d="${D_MEDIAN[$N]}" \
    -v l0="${L_MEDIAN[$FIRST]}" -v l="${L_MEDIAN[$N]}" \
    'BEGIN {printf "cost_growth N=%s vs_N=%s demfe=%+.1f%% liggghts=%+.1f%%\n", n, f, 100 * (d0 / d - 1), 100 * (l0 / l - 1)}'
done

# The growth again from runs seconds apart: the host's share of a core
# moves the rates of every N by 30-40 % from one minute to the next
# (doc/benchmarks_log.md), more than the 20 % the growth is judged by, and a
# round's runs of two N lie minutes apart. PAIRS times a short demfe run
# (one thread, about 6e7 particle-steps) of the first N, one of N and one
# of the first N again; a pair's growth is N's cost against the mean cost
# of the two runs around it, and the median over the pairs is printed.
# The rates time the steps, as LIGGGHTS's "Loop time" does; `with_setup`
# is the same growth with each run's setup (the first contact detection
# and forces, `setup_wall_time`) counted in, which weighs 20 times more in
# the 300 steps of the 200k bed than in the 6000 of the 10k bed.
short_rate() { # N [_threads]: prints the rate and the rate with the setup counted in
  local N="$1" RUN="short${2:-}" DIR="$OUT/N_$1"
  "$DEMFE" "$DIR/bed_${N}_$RUN.prm" >"$DIR/demfe_$RUN.log" 2>&1 ||
    { cat "$DIR/demfe_$RUN.log" >&2; die "demfe failed for the $RUN run of N = $N"; }
  /usr/bin/python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
r, t = s["particle_steps_per_second"], s["stepping_wall_time"]
print(r, r * t / (t + s["setup_wall_time"]))' "$DIR/demfe_$RUN/summary.json"
}
# pair_growth BEFORE AFTER RATE: the cost at RATE against the mean cost at
# the two rates of the first N around it, in percent.
pair_growth() {
  awk -v b="$1" -v a="$2" -v r="$3" 'BEGIN {printf "%.4f", 100 * ((1 / r) / ((1 / b + 1 / a) / 2) - 1)}'
}
if ((PAIRS > 0)); then
  for N in "${SIZES[@]}"; do
    SHORT_STEPS=$(awk -v n="$N" 'BEGIN {s = int(6e7 / n + 0.5); print (s < 300 ? 300 : s)}')
    SHORT_OF[$N]=$SHORT_STEPS
    mkdir -p "$OUT/N_$N/demfe_short" "$OUT/N_$N/demfe_short_threads"
    cat >"$OUT/N_$N/bed_${N}_short.prm" <<PRM
include $OUT/N_$N/bed_$N.prm
subsection Time
  set End time = $(awk -v s="$SHORT_STEPS" 'BEGIN {printf "%.10g", s * 1e-5}')
end
subsection Output
  set Directory = $OUT/N_$N/demfe_short
end
PRM
    cat >"$OUT/N_$N/bed_${N}_short_threads.prm" <<PRM
include $OUT/N_$N/bed_${N}_short.prm
subsection Output
  set Directory = $OUT/N_$N/demfe_short_threads
end
subsection Parallel
  set Threads = $THREADS
end
PRM
  done
fi
if ((PAIRS > 0 && ${#SIZES[@]} > 1)); then
  for N in "${SIZES[@]:1}"; do
    echo "bench: $PAIRS short runs of N = $N, each between two of N = $FIRST"
    GROWTHS="" SETUP_GROWTHS=""
    read -r BEFORE BEFORE_SETUP < <(short_rate "$FIRST")
    for ((pair = 1; pair <= PAIRS; ++pair)); do
      read -r RATE RATE_SETUP < <(short_rate "$N")
      read -r AFTER AFTER_SETUP < <(short_rate "$FIRST")
      GROWTHS+=" $(pair_growth "$BEFORE" "$AFTER" "$RATE")"
      SETUP_GROWTHS+=" $(pair_growth "$BEFORE_SETUP" "$AFTER_SETUP" "$RATE_SETUP")"
      BEFORE=$AFTER BEFORE_SETUP=$AFTER_SETUP
    done
    # shellcheck disable=SC2086 # the lists split into their values
    printf 'cost_growth_paired N=%s vs_N=%s demfe=%+.1f%% pairs=%s with_setup=%+.1f%% pairs=%s\n' \
      "$N" "$FIRST" "$(median $GROWTHS)" "$(printf '%+.1f%%,' $GROWTHS | sed 's/,$//')" \
      "$(median $SETUP_GROWTHS)" "$(printf '%+.1f%%,' $SETUP_GROWTHS | sed 's/,$//')"
  done
fi
# pairs_around N MIDDLE RATIO: PAIRS times `MIDDLE N` (which sets
# MIDDLE_RATE) between two short one-thread demfe runs of N; sets
# PAIR_VALUES to each pair's RATIO, an awk expression of r (MIDDLE_RATE)
# and m, the rate of the mean cost of the two demfe runs around it.
pairs_around() {
  local N="$1" BEFORE AFTER
  PAIR_VALUES=""
  read -r BEFORE _ < <(short_rate "$N")
  for ((pair = 1; pair <= PAIRS; ++pair)); do
    "$2" "$N"
    read -r AFTER _ < <(short_rate "$N")
    PAIR_VALUES+=" $(awk -v b="$BEFORE" -v a="$AFTER" -v r="$MIDDLE_RATE" \
      "BEGIN {m = 2 / (1 / b + 1 / a); printf \"%.4f\", $3}")"
    BEFORE=$AFTER
  done
}
# The median and the list of PAIR_VALUES, as "<median> pairs=<v>,...".
pair_summary() {
  # shellcheck disable=SC2086 # the list splits into its values
  printf '%.3f pairs=%s' "$(median $PAIR_VALUES)" "$(printf '%.3f,' $PAIR_VALUES | sed 's/,$//')"
}
# The thread speed-up again from runs seconds apart, for the same reason:
# a short run of N on THREADS threads, the core probe read just before it.
threaded_short() {
  CORE_PAIRS+="$(core_pair),"
  read -r MIDDLE_RATE _ < <(short_rate "$1" _threads)
}
# The speed-up over LIGGGHTS again from runs seconds apart: a short
# LIGGGHTS run of N, of the short demfe run's steps.
liggghts_short() {
  local DIR="$OUT/N_$1/liggghts_short"
  mkdir -p "$DIR"
  (cd "$DIR" && liggghts -in "$BENCH/liggghts/in.packing" -log log.liggghts \
     -var data "${DATA_OF[$1]}" -var L "${L_OF[$1]}" -var nsteps "${SHORT_OF[$1]}" \
     -var tag "bed_$1" -var dumpout 0 >stdout.txt 2>&1) ||
    { tail -20 "$DIR/stdout.txt" >&2; die "LIGGGHTS failed for the short run of N = $1"; }
  MIDDLE_RATE=$(loop_rate "$DIR/log.liggghts")
}
if ((PAIRS > 0)); then
  for N in "${SIZES[@]}"; do
    echo "bench: $PAIRS short runs of N = $N on $THREADS threads, each between two on one"
    CORE_PAIRS=""
    pairs_around "$N" threaded_short "r / m"
    printf 'thread_speedup_paired N=%s threads=%s %s core_pair=%s\n' \
      "$N" "$THREADS" "$(pair_summary)" "${CORE_PAIRS%,}"
  done
  for N in "${SIZES[@]}"; do
    echo "bench: $PAIRS short LIGGGHTS runs of N = $N, each between two of demfe"
    pairs_around "$N" liggghts_short "m / r"
    echo "speedup_vs_liggghts_paired N=$N $(pair_summary)"
  done
fi
machine_probes end
for N in "${SIZES[@]}"; do
  echo "speedup_vs_liggghts N=$N ${RESULT[$N]}"
done
