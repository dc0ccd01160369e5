#!/bin/bash
# What the compiled-in wet slot costs a dry scene (issue 4: "a dry scene's results and speed
# unchanged when the wet slot is compiled in but switched off").
# Builds bench_hopper twice from this source tree - as shipped (adhesion none and liquidBridge
# compiled in) and with -DLIBDEM_WITHOUT_WET_SLOT (adhesion none only) - settles one dry bed
# (E 2.7e6, reused from DIR like cost_vs_n.sh), then runs the static bed and the discharge from it
# with the two binaries side by side (see below), ROUNDS times. Prints every run, the medians, the ratio
# (without / with: above 1 means the wet slot costs the dry scene), and whether the final
# checkpoints of the two builds are identical byte for byte (they must be: same results).
#   libDEM/bench/wet_slot_cost.sh [ROUNDS] [N] [BUILDDIR] [BEDDIR]
#   e.g. libDEM/bench/wet_slot_cost.sh 6 20000 /tmp/wetslot /tmp/dem_beds
set -e
ROUNDS=${1:-6}
N=${2:-20000}
BUILD=${3:-/tmp/wet_slot_cost}
DIR=${4:-/tmp/dem_beds}
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || { echo "wet_slot_cost.sh: ROUNDS must be a positive integer, got '$ROUNDS'" >&2; exit 2; }
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { echo "wet_slot_cost.sh: N must be a positive integer, got '$N'" >&2; exit 2; }
SRC=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$BUILD" "$DIR"
for v in with without; do
  flags=""
  [ "$v" = without ] && flags="-DLIBDEM_WITHOUT_WET_SLOT"
  echo "building bench_hopper $v the wet slot in $BUILD/$v"
  cmake -S "$SRC" -B "$BUILD/$v" -DCMAKE_BUILD_TYPE=Release -DLIBDEM_TESTS=OFF \
        -DCMAKE_CXX_FLAGS="$flags" > "$BUILD/$v.cmake.log" 2>&1 ||
    { echo "wet_slot_cost.sh: cmake failed; see $BUILD/$v.cmake.log" >&2; exit 1; }
  cmake --build "$BUILD/$v" --target bench_hopper -j 2 > "$BUILD/$v.build.log" 2>&1 ||
    { echo "wet_slot_cost.sh: the build failed; see $BUILD/$v.build.log" >&2; exit 1; }
done
# 1. the machine code: every function the dry Hertz-Mindlin hopper runs (its force kernel, pair
# loop and lanes, the step, the list build and its validity test, the mesh wall queries),
# disassembled from both builds and compared instruction by instruction (addresses and alignment
# padding masked).
# Deterministic, unlike the timing below.
if command -v objdump > /dev/null; then
  for v in with without; do objdump -d --no-show-raw-insn -C "$BUILD/$v/bench_hopper" > "$BUILD/$v.dis"; done
  python3 - "$BUILD/with.dis" "$BUILD/without.dis" <<'PY'
import re, sys
def functions(path):
    out, name, body = {}, None, []
    for line in open(path):
        m = re.match(r'^[0-9a-f]+ <(.*)>:$', line)
        if m:
            if name: out[name] = body
            name, body = m.group(1), []
        elif name and '\t' in line:
            ins = line.split('\t', 1)[1].strip()
            ins = re.sub(r'#.*', '', ins)
            ins = re.sub(r'-?0x[0-9a-f]+\(%rip\)', 'RIP', ins)
            ins = re.sub(r'\b[0-9a-f]{4,}\b', 'ADDR', ins)
            ins = re.sub(r'<[^>]*\+0x[0-9a-f]+>', '<L>', ins)
            if re.match(r'^((data16|cs)\s+)*nop|^xchg\s+%ax,%ax$', ins):
                continue  # alignment padding (it follows the addresses)
            body.append(ins)
    if name: out[name] = body
    return out
a, b = functions(sys.argv[1]), functions(sys.argv[2])
dry = re.compile(r'NormalHertz, dem::TangentialHertzMindlin, dem::RollingNone, dem::AdhesionNone>, 3>|'
                 r'dem::System::step|buildNeighbourListImpl|dem::listStillValid|dem::MeshWall::(query|resolve|nearTriangle|trianglesNear|forEachGridTriangle)|'
                 r'dem::WallSet::query|dem::WallSet::gatherNear|dryContactLanesUniform<|buildContactCandidates')
names = [k for k in a if dry.search(k) and '.cold' not in k]
missing = [k for k in names if k not in b]
differ = [k for k in names if k in b and a[k] != b[k]]
for k in differ: print("differs: " + k[:150])
for k in missing: print("only in the build with the wet slot: " + k[:150])
print("RESULT wet_slot_code: the dry hopper's functions: %d of %d identical instruction by instruction (%d instructions)"
      % (len(names) - len(differ) - len(missing), len(names), sum(len(a[k]) for k in names)))
PY
fi
# 2. the timing
. "$SRC/bench/settled_bed.sh"
chk=$(settledBed "$BUILD/with/bench_hopper" "$N" "$DIR" wet_slot_cost.sh) || exit 1
out=$(mktemp)
same=yes
# The two builds run at the same time, one on each core (taskset), swapping cores every round: the
# host's speed swings by tens of percent within a minute, and runs at the same time see the same
# swing (they share the L3 and the memory bus, both alike). Without taskset or on one core, they
# alternate (the ratios are then much noisier).
concurrent=no
command -v taskset > /dev/null && [ "$(nproc)" -ge 2 ] && concurrent=yes
runOne() {  # build core
  local run="$BUILD/run_$1.log"
  local pin=""
  [ "$concurrent" = yes ] && pin="taskset -c $2"
  $pin "$BUILD/$1/bench_hopper" -n "$N" -load "$chk" -static 1500 -discharge 0.2 -final "$BUILD/final_$1.chk" > "$run" 2>&1
}
for r in $(seq "$ROUNDS"); do
  if [ "$concurrent" = yes ]; then
    c=$((r % 2))
    runOne with $c & pa=$!
    runOne without $((1 - c)) & pb=$!
    wait $pa || { echo "wet_slot_cost.sh: the run with the wet slot failed; see $BUILD/run_with.log" >&2; exit 1; }
    wait $pb || { echo "wet_slot_cost.sh: the run without the wet slot failed; see $BUILD/run_without.log" >&2; exit 1; }
    order="with without"
  else
    order="with without"
    [ $((r % 2)) -eq 0 ] && order="without with"
    for v in $order; do
      runOne $v 0 || { echo "wet_slot_cost.sh: the run $v the wet slot failed; see $BUILD/run_$v.log" >&2; exit 1; }
    done
  fi
  for v in $order; do
    line=$(grep '^RESULT' "$BUILD/run_$v.log") || { echo "wet_slot_cost.sh: no RESULT line; see $BUILD/run_$v.log" >&2; exit 1; }
    st=$(resultRate "$line" static_cpu)
    di=$(resultRate "$line" discharge_cpu)
    printf "round %d %-7s the wet slot: static %.4g discharge %.4g particle-steps per CPU s\n" "$r" "$v" "$st" "$di"
    echo "$v $st $di" >> "$out"
  done
  cmp -s "$BUILD/final_with.chk" "$BUILD/final_without.chk" || same=no
done
echo "runs at the same time on both cores: $concurrent"
python3 - "$out" "$same" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = {}
for v in ("with", "without"):
    st = [float(r[1]) for r in rows if r[0] == v]
    di = [float(r[2]) for r in rows if r[0] == v]
    med[v] = (statistics.median(st), statistics.median(di))
    print("median %-7s the wet slot: static %.4g discharge %.4g (%d runs)" % (v, med[v][0], med[v][1], len(st)))
# per round ratios too: the host's speed swings between rounds
w = [r for r in rows if r[0] == "with"]
wo = [r for r in rows if r[0] == "without"]
rs = [float(b[1]) / float(a[1]) for a, b in zip(w, wo)]
rd = [float(b[2]) / float(a[2]) for a, b in zip(w, wo)]
print("per round without/with: static " + " ".join("%.3f" % x for x in rs) + "; discharge " + " ".join("%.3f" % x for x in rd))
print("RESULT wet_slot_cost: without/with static x %.3f, discharge x %.3f (median of per-round ratios %.3f, %.3f); final states identical: %s"
      % (med["without"][0] / med["with"][0], med["without"][1] / med["with"][1],
         statistics.median(rs), statistics.median(rd), sys.argv[2]))
PY
rm -f "$out"
