#!/bin/bash
# Coarse graining in cases (libDEM's unit tests check each law's similarity):
# - a settling parcel of l = 2 standing for 1 mm spheres settles at the 1 mm
#   sphere's Schiller-Naumann terminal velocity within 2 % (its drag is l^3
#   times the particle's at the particle's Reynolds number), and a packed bed
#   of such parcels has the pressure gradient of Ergun for 1 mm within 10 %;
# - coarseGraining { ratio 1; } is the fine model bitwise;
# - an injection of parcels places count/l^3 of l x the diameter, and the
#   outlet fewer than 8 parcels across is warned about;
# - a restart refuses a changed ratio, the reader a ratio below 1.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
. "$top/tests/settlingSphereCase.lib"
fails=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
P=constant/demProperties

# a parcel settling in water
c="$work/sphere"
settlingSphereCase "$c" || fail "preparing the settling parcel's case"
sed -i 's/        count       1;/        count       1;\n        coarseGraining { ratio 2; }/' "$c/$P"
( cd "$c" && wetDEMFoam > log.wetDEMFoam 2>&1 ) \
    || { fail "the settling parcel's run"; tail "$c/log.wetDEMFoam"; }
"$top/tutorials/settlingSphere/validate" "$c" > "$work/sphere.validate" 2>&1
err=$(grep -m1 'terminal velocity \[m/s\]' "$work/sphere.validate" | grep -oE 'error [0-9.]+ %' | grep -oE '[0-9.]+')
if grep -q "parcels of l = 2 for 1 particles of d 0.001" "$c/log.wetDEMFoam" \
   && awk -v e="${err:-100}" 'BEGIN { exit !(e < 2) }'; then
    pass "a 2 mm parcel of 1 mm spheres settles at their terminal velocity: $(grep -m1 'terminal velocity \[m/s\]' "$work/sphere.validate" | sed 's/^.*PASS //' | cut -c1-120) (2 % asked)"
else
    fail "the settling parcel (error ${err:-?} %)"; cat "$work/sphere.validate"
fi

# a packed bed of parcels (l = 2 of 1 mm): the pressure gradient in its core
# against Ergun of the particles' diameter (packedBed's validate, 10 %)
c="$work/packedBed"
cp -r "$top/tutorials/packedBed" "$c"
( cd "$c" && ./Allclean > /dev/null 2>&1 )
sed -i 's/        count       5000;/        count       5000;\n        coarseGraining { ratio 2; }/' "$c/$P"
( cd "$c" && ./Allrun > "$work/packedBed.log" 2>&1 )
st=$?
if [ $st = 0 ] && [ "$(grep -c 'PASS core' "$work/packedBed.log")" = 3 ]; then
    pass "a packed bed of 625 parcels of 2 mm for 5000 particles of 1 mm against Ergun of 1 mm: $(grep 'PASS core' "$work/packedBed.log" | grep -oE 'error [0-9.]+ %' | tr '\n' ' ')(10 % asked)"
else
    fail "the packed bed of parcels (exit $st)"; grep -E 'PASS|FAIL' "$work/packedBed.log"
fi

# ratio 1: the fine model bitwise
a="$work/fine" b="$work/ratio1"
dryHopperCase "$a" 200 0.3 0.1 && sed -i 's/openAt 0.5;/openAt 0.1;/' "$a/$P" || { fail "preparing"; exit 1; }
cp -r "$a" "$b"
sed -i 's/        count       200;/        count       200;\n        coarseGraining { ratio 1; }/' "$b/$P"
( cd "$a" && wetDEMFoam > log 2>&1 ) && ( cd "$b" && wetDEMFoam > log 2>&1 ) || fail "the ratio 1 runs"
same=1
for f in "$a"/VTK/particles/particles_*.vtp; do cmp -s "$f" "$b/VTK/particles/$(basename "$f")" || same=0; done
cmp -s "$a/postProcessing/dem/0/discharged.dat" "$b/postProcessing/dem/0/discharged.dat" || same=0
[ $same = 1 ] && pass "coarseGraining { ratio 1; }: every particle file and the discharge bitwise the fine run's" \
              || fail "ratio 1 differs from the fine run"

# parcels of l = 2 in the hopper
c="$work/parcels"
dryHopperCase "$c" 800 0.2 0.1 && sed -i 's/openAt 0.5;/openAt 0.1;/; s/        count       800;/        count       800;\n        coarseGraining { ratio 2; }/' "$c/$P" \
    || { fail "preparing"; exit 1; }
( cd "$c" && wetDEMFoam > log 2>&1 ) || { fail "the parcels' run"; tail "$c/log"; }
inserted=$(grep -v '^#' "$c/postProcessing/dem/0/demStatistics.dat" | tail -1 | awk '{print $3}')
if [ "$inserted" = 100 ] && grep -q "material      steel_l2: .*coarse graining: parcels of l = 2 (each 8 particles)" "$c/log" \
   && grep -q "Outlet outlet is 0.025 m across, 6.25 parcel diameters of injection bed (l = 2, parcels of 0.004 m)" "$c/log" \
   && grep -q "injection     bed: 100 particles, d 0.004-0.004 m, pack from t = 0 - parcels of l = 2 for 800 particles of d 0.002-0.002 m" "$c/log"; then
    pass "800 particles of 2 mm as 100 parcels of 4 mm (material steel_l2), the 25 mm outlet warned about (6.25 parcels across)"
else
    fail "the parcels' set-up: $inserted inserted"; grep -E "injection     bed|steel_l2|parcel diameters" "$c/log"
fi
sed -i 's/coarseGraining { ratio 2; }/coarseGraining { ratio 3; }/; s/^endTime .*/endTime 0.3;/' "$c/$P" "$c/system/controlDict"
( cd "$c" && wetDEMFoam > log.restart 2>&1 )
if [ $? != 0 ] && grep -q "injections/bed/coarseGraining/ratio: 3 in the case, 2 in the checkpoint" "$c/log.restart"; then
    pass "a restart refuses the changed ratio: $(grep -m1 'coarseGraining/ratio' "$c/log.restart" | sed 's/^ *//')"
else
    fail "the restart with another ratio"; tail -8 "$c/log.restart"
fi
sed -i 's/coarseGraining { ratio 3; }/coarseGraining { ratio 0.5; }/' "$c/$P"
rm -rf "$c"/0.[0-9]*
( cd "$c" && wetDEMFoam > log.bad 2>&1 )
if [ $? != 0 ] && grep -q "Keyword ratio = 0.5 in .*coarseGraining\" is out of range: allowed is \[1, 100\]" "$c/log.bad"; then
    pass "ratio 0.5 refused, naming the keyword"
else
    fail "ratio 0.5"; tail -5 "$c/log.bad"
fi
echo "coarseGraining: $fails failed"
[ $fails = 0 ]
