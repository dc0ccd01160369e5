#!/bin/bash
# Cost per CPU particle-step against N (issue 3's flatness target: within 20 % from 10k to 160k).
# Settles each bed once into a checkpoint (kept in DIR, reused by later calls), then runs the
# static bed and the discharge from those checkpoints with the sizes alternating, ROUNDS times,
# and prints every run and the medians: on a shared machine whose speed swings for tens of
# seconds only alternating runs compare.
#   libDEM/bench/cost_vs_n.sh BENCH [ROUNDS] [DIR] [SIZES...]
#   e.g. libDEM/bench/cost_vs_n.sh build/libDEM/bench_hopper 4 /tmp/dem_beds 10000 160000
set -e
BENCH=${1:?usage: cost_vs_n.sh BENCH [ROUNDS] [DIR] [SIZES...]}
ROUNDS=${2:-4}
DIR=${3:-/tmp/dem_beds}
shift $(( $# < 3 ? $# : 3 ))
SIZES=${*:-10000 160000}
[ -x "$BENCH" ] || { echo "cost_vs_n.sh: $BENCH is not an executable bench_hopper" >&2; exit 2; }
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || { echo "cost_vs_n.sh: ROUNDS must be a positive integer, got '$ROUNDS'" >&2; exit 2; }
mkdir -p "$DIR"
. "$(dirname "$0")/settled_bed.sh"
for n in $SIZES; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "cost_vs_n.sh: a size must be a positive integer, got '$n'" >&2; exit 2; }
  settledBed "$BENCH" "$n" "$DIR" cost_vs_n.sh > /dev/null || exit 1
done
out=$(mktemp)
for r in $(seq "$ROUNDS"); do
  for n in $SIZES; do
    run="$DIR/run_$n.log"
    "$BENCH" -n "$n" -load "$DIR/settled_E2.7e6_$n.chk" -static 1500 -discharge 0.2 > "$run" 2>&1 ||
      { echo "cost_vs_n.sh: the run of $n particles failed; see $run" >&2; exit 1; }
    line=$(grep '^RESULT' "$run") || { echo "cost_vs_n.sh: no RESULT line from $BENCH; see $run" >&2; exit 1; }
    st=$(resultRate "$line" static_cpu)
    di=$(resultRate "$line" discharge_cpu)
    awk -v r="$r" -v n="$n" -v s="$st" -v d="$di" \
      'BEGIN { printf "round %d N %7d static %6.1f ns discharge %6.1f ns per CPU particle-step\n", r, n, 1e9 / s, 1e9 / d }'
    echo "$n $st $di" >> "$out"
  done
done
python3 - "$out" $SIZES <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
sizes = [int(s) for s in sys.argv[2:]]
med = {}
for n in sizes:
    st = [1e9 / float(r[1]) for r in rows if int(r[0]) == n]
    di = [1e9 / float(r[2]) for r in rows if int(r[0]) == n]
    med[n] = (statistics.median(st), statistics.median(di))
    print("median N %7d static %6.1f ns discharge %6.1f ns (%d runs)" % (n, med[n][0], med[n][1], len(st)))
lo, hi = sizes[0], sizes[-1]
print("RESULT cost_vs_n %d -> %d: static x %.2f, discharge x %.2f (target <= 1.20)"
      % (lo, hi, med[hi][0] / med[lo][0], med[hi][1] / med[lo][1]))
PY
rm -f "$out"
