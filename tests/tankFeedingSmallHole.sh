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
# 0.134 kg/s here, 0.112-0.118 with cell 0.016). About 25 s CPU.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
[ -n "$KEEP" ] || trap 'rm -rf "$work"' EXIT
c="$work/tankFeeding"
mkdir -p "$c"
src="$top/tutorials/tankFeeding"
cp -r "$src"/Allrun "$src"/Allclean "$src"/caseParameters "$src"/validate "$src"/flowAnalysis.py \
      "$src"/0.orig "$src"/constant "$src"/system "$c"/
rm -f "$c"/constant/demProperties "$c"/constant/caseSummary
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
[ $fails = 0 ]
