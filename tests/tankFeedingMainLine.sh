#!/bin/bash
# tankFeeding in the full form (geometry mainLine: the mixer, the main line
# with its 9.5 mm orifice and the pressure-balance pipe on the mesh), short:
# particles and fluid volume conserved, a steady discharge stage, and the
# pressure difference across the tank that the fluid solution gives within
# validate's tolerance of the orifice equation that the quick form imposes
# (validate's checks; README.md of the tutorial, "The full form").
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c="$work/tankFeeding"
. "$top/tests/tankFeedingCase.lib"
tankFeedingCase "$c"
cd "$c" || exit 1
export WETDEMFOAM_DIR="$top"
./Allrun -test geometry=mainLine > Allrun.out 2>&1
st=$?
grep -E "PASS|FAIL|mainLine" Allrun.out
[ $st = 0 ] || { tail -20 Allrun.out; exit 1; }
# the pressure-difference check ran (validate prints it only for mainLine)
grep -q "PASS pressure difference across the still bed" Allrun.out || { echo "FAIL no pressure-difference check"; exit 1; }
