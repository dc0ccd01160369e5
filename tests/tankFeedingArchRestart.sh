#!/bin/bash
# The arch-event output (tankFeeding's contact network above the hole) on
# restart: a short hopper discharge with frequent events (archFactor 3), DEM
# only as in demRestart.sh so that a restart continues bit for bit, run
# through, then restarted from a write time in the middle of the discharge
# (startFrom latestTime). The restarted run continues the same run:
# archEvents.dat, networkStatistics.dat, the .pvd series and every
# event_<k>.vtp are the uninterrupted run's, with events before and after
# the restart time; an event file that the first run wrote after it and the
# continued one does not is removed. (The coupled tankFeeding case does not
# restart bit for bit: its fluid's restart differs in the 4th digit.)
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
[ -n "$KEEP" ] || trap 'rm -rf "$work"' EXIT
c="$work/case"
. "$top/tests/dryHopperCase.lib"
dryHopperCase "$c" 1500 0.25 0.05 || { echo "FAIL preparing the case (blockMesh)"; exit 1; }
cd "$c" || exit 1
sed -i 's/openAt 0.5;/openAt 0.1;/' constant/demProperties
# the region and the disc as tankFeeding's Allrun writes them (d = 2 mm)
cat >> constant/demProperties <<EOF
contactNetwork
{
    region      { type cone; base (0 0 -0.002); axis (0 0 1); r0 0.0135; r1 0.0225; length 0.01; }
    flowDisc    { centre (0 0 0); normal (0 0 1); radius 0.0125; }
    archFactor  3;
    maxEvents   200;
}
EOF
tr=0.2    # the restart time
wetDEMFoam > log.full 2>&1 || { echo "FAIL uninterrupted run"; tail log.full; exit 1; }
net=postProcessing/contactNetwork/0
mkdir "$work/full"
cp $net/archEvents.dat $net/networkStatistics.dat VTK/contactNetwork.pvd "$work/full"/
cp -r VTK/contactNetwork "$work/full/events"
fails=0
before=$(awk -v t=$tr '!/^#/ && $2 <= t' $net/archEvents.dat | wc -l)
after=$(awk -v t=$tr '!/^#/ && $2 > t' $net/archEvents.dat | wc -l)
if [ "$before" -gt 0 ] && [ "$after" -gt 0 ]; then
    echo "PASS arch events on both sides of the restart time $tr s: $before before, $after after"
else
    echo "FAIL the test needs events before and after $tr s: $before, $after"; exit 1
fi
# restart from $tr; a stale event file beyond the continued run's must go
for d in [0-9]*; do
    /usr/bin/python3 -c "import sys; sys.exit(0 if float('$d') > $tr + 1e-9 else 1)" && rm -rf "$d"
done
touch VTK/contactNetwork/event_99999.vtp
echo "    <DataSet timestep=\"0.29\" group=\"\" part=\"0\" file=\"contactNetwork/event_99999.vtp\"/>" \
    > "$work/stale"
sed -i "/<\/Collection>/e cat $work/stale" VTK/contactNetwork.pvd
wetDEMFoam > log.restart 2>&1 || { echo "FAIL restarted run"; tail -20 log.restart; exit 1; }
if grep -q "contact network restarted: $before arch events" log.restart; then
    echo "PASS restart read the monitor's state: $(grep -m1 'contact network restarted' log.restart)"
else
    echo "FAIL the restart did not read the monitor's state at $tr s ($before events)"
    grep -m1 -A3 "contact network restarted\|No arch monitor state" log.restart; fails=$((fails + 1))
fi
for f in archEvents.dat networkStatistics.dat; do
    if diff -q $net/$f "$work/full/$f" > /dev/null; then
        echo "PASS $f identical to the uninterrupted run's ($(grep -vc '^#' "$work/full/$f") rows)"
    else
        echo "FAIL $f differs from the uninterrupted run's:"; diff $net/$f "$work/full/$f" | head -6
        fails=$((fails + 1))
    fi
done
if diff -q VTK/contactNetwork.pvd "$work/full/contactNetwork.pvd" > /dev/null; then
    echo "PASS contactNetwork.pvd identical ($(grep -c DataSet "$work/full/contactNetwork.pvd") entries)"
else
    echo "FAIL contactNetwork.pvd differs:"; diff VTK/contactNetwork.pvd "$work/full/contactNetwork.pvd" | head -6
    fails=$((fails + 1))
fi
if diff -qr VTK/contactNetwork "$work/full/events" > /dev/null; then
    echo "PASS the event files are the uninterrupted run's ($(ls "$work/full/events" | wc -l) files; the stale one removed)"
else
    echo "FAIL the event files differ:"; diff -qr VTK/contactNetwork "$work/full/events" | head -6
    fails=$((fails + 1))
fi
echo "tankFeedingArchRestart: $fails failed"
[ $fails = 0 ]
