#!/bin/bash
# tankFeeding in the paper's variant (liquid bridges: toroidal capillary
# force, eqs. 4-6, water content 20 % by volume), short: particles, liquid
# (films + bridges + left = initial to 1e-9) and fluid volume are conserved,
# bridges form, and the discharge reaches a steady stage (validate's checks).
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c="$work/tankFeeding"
. "$top/tests/tankFeedingCase.lib"
tankFeedingCase "$c"
cd "$c" || exit 1
export WETDEMFOAM_DIR="$top"
./Allrun -test variant=paper waterContent=0.2 particles=3000 endTime=0.8 > Allrun.out 2>&1
st=$?
grep -E "PASS|FAIL" Allrun.out
[ $st = 0 ] || { tail -20 Allrun.out; exit 1; }
# bridges formed (column 11 of the statistics, the bridge count, is positive at some write)
bridges=$(awk '!/^#/ && $11 > m { m = $11 } END { print m + 0 }' postProcessing/dem/0/demStatistics.dat)
if [ "$bridges" -gt 0 ]; then
    echo "PASS liquid bridges formed: at most $bridges at a write time"
else
    echo "FAIL no liquid bridge formed at w = 20 %"; exit 1
fi
