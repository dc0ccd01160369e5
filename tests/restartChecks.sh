#!/bin/bash
# Restarts that check what they restart (dryHopper, 200 particles, written
# every 0.1 s to 0.3 s, then restarted with endTime 0.4):
# - a time without its DEM state (a kill between the fluid and the DEM write,
#   a failed write, reconstructPar's output) is refused, naming the latest
#   complete time, and nothing written is changed;
# - a case changed in what the particles' state depends on (rho, d, the
#   materials' order) is refused naming the keyword; a change that a restart
#   applies (friction) is applied with a line in the log;
# - a checkpoint with a NaN in it is refused naming the particle.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
base="$work/base"
dryHopperCase "$base" 200 0.3 0.1 && (
    cd "$base" || exit 1
    sed -i 's/openAt 0.5;/openAt 0.15;/' constant/demProperties
    wetDEMFoam > log.first 2>&1 || exit 1
    sed -i 's/^endTime .*/endTime 0.4;/' system/controlDict
) || { echo "FAIL preparing the base run"; tail "$base"/log.*; exit 1; }
P=constant/demProperties
fails=0

# restart name edit expect(refused|applied) regex...: run a copy of the base
# with the edit; refused: non-zero exit before any step, the regexes in the
# log, and every file the base run wrote unchanged
restart() {
    local name="$1" edit="$2" expect="$3"; shift 3
    local c="$work/$name"
    cp -r "$base" "$c"
    ( cd "$c" && eval "$edit" )
    ( cd "$c" && find . -path ./log.restart -prune -o -type f -print0 | sort -z | xargs -0 md5sum ) > "$work/$name.before"
    ( cd "$c" && timeout 120 wetDEMFoam > log.restart 2>&1 )
    local st=$? ok=1
    for re in "$@"; do
        grep -Eq "$re" "$c/log.restart" || { ok=0; echo "    missing in the log: $re"; }
    done
    if [ "$expect" = refused ]; then
        [ $st = 0 ] && ok=0
        grep -q '^DEM: t = ' "$c/log.restart" && ok=0
        ( cd "$c" && find . -path ./log.restart -prune -o -type f -print0 | sort -z | xargs -0 md5sum ) \
            | diff -q - "$work/$name.before" > /dev/null || { ok=0; echo "    files changed by the refused restart"; }
    else
        [ $st = 0 ] || ok=0
        grep -q "restarted: t = 0.3" "$c/log.restart" || ok=0
    fi
    if [ $ok = 1 ]; then
        echo "PASS $name ($expect, exit $st): $(grep -E -m1 "${@: -1}" "$c/log.restart" | sed 's/^ *//' | cut -c1-170)"
    else
        echo "FAIL $name (exit $st)"; sed 's/^/    | /' "$c/log.restart" | tail -15; fails=$((fails + 1))
    fi
}

restart killedBeforeTheDEMState "rm 0.3/dem/state.bin" refused \
    'Cannot restart from time 0.3' 'latest complete time is 0.2' 'delete the incomplete time folder'
restart reconstructedTimeWithoutDEM "rm -r 0.2/dem 0.3/dem" refused \
    'Cannot restart from time 0.3' 'latest complete time is 0.1' 'folder\(s\) 0.2 0.3 '
restart densityChanged "sed -i 's/rho 7400;/rho 7800;/' $P" refused \
    'materials/steel/rho: 7800 in the case, 7400 in the checkpoint' 'Restore the values'
restart diameterChanged "sed -i 's/d 2e-3;/d 3e-3;/' $P" refused \
    'injections/bed/diameter/d: 0.003 in the case, 0.002 in the checkpoint'
restart materialsReordered "sed -i '/^    tank    {/d; s/^    steel   { E 2.7e6; nu 0.3; rho 7400; }/    tank    { E 2.7e6; nu 0.3; rho 7800; }\n&/' $P" refused \
    'materials \(their order\)'
restart frictionChanged "sed -i 's/(steel steel); friction 0.3;/(steel steel); friction 0.4;/' $P" applied \
    'restart: pairs/particleParticle/friction changed from 0.3 to 0.4 since the checkpoint; applied from t = 0.3'

# a NaN written into the velocity of the first particle of 0.3/dem/state.bin
nan="python3 $work/nan.py 0.3/dem/state.bin"
cat > "$work/nan.py" <<'PY'
import struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
pos = 12                                              # magic, version
for _ in range(2):                                    # the note, the law's name
    n, = struct.unpack_from("<Q", b, pos); pos += 8 + n
nmat, H = struct.unpack_from("<ii", b, pos); pos += 8
for _ in range(nmat):                                 # name, E, nu, rho, rigid, l
    n, = struct.unpack_from("<Q", b, pos); pos += 8 + n + 24 + 1 + 8
pos += 8 + 8 + 8 + 8 + 8 + 8 + 1                      # time .. needRebuild
n, = struct.unpack_from("<Q", b, pos); pos += 8 + 24 * n   # positions
n, = struct.unpack_from("<Q", b, pos); pos += 8             # velocities
struct.pack_into("<d", b, pos + 8, float("nan"))      # v[0].y
open(sys.argv[1], "wb").write(b)
PY
restart nanInTheState "$nan" refused 'is damaged: particle id [0-9]+ \(of [0-9]+\) has the velocity' 'restart from an earlier time'

echo "restartChecks: $fails failed"
[ $fails = 0 ]
