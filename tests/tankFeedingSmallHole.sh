#!/bin/bash
# tankFeeding with 4 mm grains and an 18 mm hole (4.5 d) at the default tank
# cells (cell 0.008: the hole's cells 1.8 mm across, 0.45 d, smaller than a
# grain): a grain that leaves a hole cell in one fluid step takes that
# cell's eps from the floor 0.3 to 1. With the continuity residual of the
# momentum equation implicit everywhere the diagonal then went negative in
# an outlet cell at 0.524 s and GAMG stopped with a floating-point exception
# in the p solve (solver/wetDEMFoam/UEqn.H; tutorials/tankFeeding/README.md,
# "Larger particles and smaller holes"). Checks: the run reaches its end
# (0.7 s), particles and the fluid volume are conserved (validate), and the
# discharge 0.4-0.7 s (the gate opens at 0.3 s, 0.1 s of acceleration) is
# within 40 % of Beverloo's scaling of the 25 mm hole's rate to 18 mm,
# 0.400 kg/s ((18 - 1.5 x 4)/(25 - 1.5 x 4))^2.5 = 0.127 kg/s (measured
# 0.134 kg/s here, 0.112-0.118 with cell 0.016). Allrun warns about these
# hole cells (bin/tankHoleCells.py: 0.52-1.13 particle volumes, below
# 1/(1 - epsMin) = 1.43), naming caseParameters and the keywords; the same
# check stays quiet for cell 0.016 (2.8-4.1) and the default case (2 mm
# grains, 25 mm hole: 8-17). About 25 s CPU.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
[ -n "$KEEP" ] || trap 'rm -rf "$work"' EXIT
c="$work/tankFeeding"
. "$top/tests/tankFeedingCase.lib"
tankFeedingCase "$c"
cd "$c" || exit 1
export WETDEMFOAM_DIR="$top"
# validate's steady-stage check needs 10 % discharged: not reached by 0.7 s
# at this rate, so Allrun's status is not the test's; the checks below are
./Allrun -test particleDiameter=0.004 holeDiameter=0.018 particles=3000 variant=submergedDry \
    cell=0.008 endTime=0.7 > Allrun.out 2>&1
fails=0
if grep -q "^End" log.wetDEMFoam 2>/dev/null; then
    echo "PASS wetDEMFoam ran to the end time 0.7 s"
else
    echo "FAIL wetDEMFoam stopped at $(grep '^Time = ' log.wetDEMFoam | tail -1)"
    tail -15 log.wetDEMFoam
    exit 1
fi
for check in "particles conserved" "fluid volume conserved"; do
    line=$(grep "PASS $check" Allrun.out)
    if [ -n "$line" ]; then
        echo "PASS $check (validate: ${line#*PASS $check })"
    else
        echo "FAIL $check: $(grep "$check" Allrun.out)"; fails=$((fails + 1))
    fi
done
/usr/bin/python3 - <<'PY' || fails=$((fails + 1))
import sys
import numpy as np
d = np.loadtxt("postProcessing/dem/0/demStatistics.dat", comments="#")
t, m = d[:, 0], d[:, 3]          # time, discharged mass [kg]
rate = (np.interp(0.7, t, m) - np.interp(0.4, t, m)) / 0.3
expect = 0.400 * ((0.018 - 1.5 * 0.004) / (0.025 - 1.5 * 0.004)) ** 2.5
ok = abs(rate / expect - 1) <= 0.4
print("%s discharge rate 0.4-0.7 s %.4f kg/s, Beverloo's scaling %.4f kg/s (tolerance 40 %%)"
      % ("PASS" if ok else "FAIL", rate, expect))
sys.exit(0 if ok else 1)
PY
# the warning of this run, with the keywords that change it
warn=$(grep "tankHoleCells.py: warning" Allrun.out)
ok=1
for re in "smallest cells hold 0\.5[0-9] particle volumes" "1/\(1 - epsMin\) = 1\.43" "epsMin 0\.3 in constant/couplingProperties" \
          " cell " "holeDiameter" "particleDiameter" "caseParameters" "at least 1\.43 particle volumes"; do
    echo "$warn" | grep -Eq "$re" || { ok=0; echo "    missing in the warning: $re"; }
done
if [ $ok = 1 ]; then
    echo "PASS Allrun warns about the hole's cells: ${warn:0:150}..."
else
    echo "FAIL Allrun's warning about the hole's cells: '$warn'"; fails=$((fails + 1))
fi
# no warning for the coarser mesh and for the default case (the tank's radius
# and cylinder as Allrun computes them, to the last bit: tankMesh.py rounds
# R/cell to its cell counts, and 0.7 R/cell = 3.5 is a tie)
for m in "0.016 0.009 0.004 2.80" "0.008 0.0125 0.002 7.98"; do
    read -r cell rh d lo <<< "$m"
    read -r R H < <(/usr/bin/python3 -c "import math; R, H = 0.5 * 0.2 * 0.4, 0.4 * 0.4
print(R, H - (R - $rh) / math.tan(math.radians(45)))")
    "$top"/bin/tankMesh.py system/blockMeshDict "$R" "$H" 45 "$rh" 0.02 "$cell" patch > /dev/null \
        && blockMesh > log.blockMesh.$cell 2>&1 && out=$("$top"/bin/tankHoleCells.py "$d" "$rh" 0.02 2>&1)
    if [ $? = 0 ] && ! echo "$out" | grep -q warning && echo "$out" | grep -q " $lo-"; then
        echo "PASS no warning for cell $cell, hole radius $rh m, particles of $d m: ${out#tankHoleCells.py: }"
    else
        echo "FAIL cell $cell, hole radius $rh m, particles of $d m: expected no warning, smallest $lo particle volumes: $out"
        fails=$((fails + 1))
    fi
done
[ $fails = 0 ]
