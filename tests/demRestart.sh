#!/bin/bash
# A DEM case restarted from a written time (startFrom latestTime) continues
# the same run: the state at the end is bitwise the uninterrupted run's,
# the statistics and the .pvd series hold each time once, and the particle
# count is checked on restart.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c="$work/case"
. "$top/tests/dryHopperCase.lib"
dryHopperCase "$c" 800 0.3 0.1 || { echo "FAIL preparing the case (blockMesh)"; exit 1; }
cd "$c" || exit 1
sed -i 's/openAt 0.5;/openAt 0.15;/' constant/demProperties
fails=0
wetDEMFoam > log.full 2>&1 || { echo "FAIL uninterrupted run"; tail log.full; exit 1; }
cp 0.3/dem/state.bin "$work/state.full"
cp postProcessing/dem/0/demStatistics.dat "$work/stats.full"
cp VTK/particles.pvd "$work/pvd.full"
rm -rf 0.2 0.3 VTK/particles/particles_0.2.vtp VTK/particles/particles_0.3.vtp
wetDEMFoam > log.restart 2>&1 || { echo "FAIL restarted run"; tail log.restart; exit 1; }
if grep -q "restarted: t = 0.1" log.restart; then
    echo "PASS restart read the state at 0.1: $(grep -m1 'restarted:' log.restart | sed 's/^ *//')"
else
    echo "FAIL the restart did not read 0.1/dem/state.bin"; fails=$((fails + 1))
fi
if cmp -s 0.3/dem/state.bin "$work/state.full"; then
    echo "PASS state at 0.3 after the restart is bitwise the uninterrupted run's"
else
    echo "FAIL state at 0.3 differs from the uninterrupted run"; fails=$((fails + 1))
fi
if diff -q postProcessing/dem/0/demStatistics.dat "$work/stats.full" > /dev/null; then
    echo "PASS statistics identical to the uninterrupted run ($(grep -vc '^#' "$work/stats.full") rows)"
else
    echo "FAIL statistics differ:"; diff postProcessing/dem/0/demStatistics.dat "$work/stats.full" | head; fails=$((fails + 1))
fi
if diff -q VTK/particles.pvd "$work/pvd.full" > /dev/null; then
    echo "PASS particles.pvd series identical ($(grep -c DataSet "$work/pvd.full") entries)"
else
    echo "FAIL particles.pvd differs:"; diff VTK/particles.pvd "$work/pvd.full"; fails=$((fails + 1))
fi
echo "demRestart: $fails failed"
[ $fails = 0 ]
