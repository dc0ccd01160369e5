#!/bin/bash
# Stability at the extremes (issue 8), the coupled and case-level part; the
# DEM-only extremes are libDEM's ctest (tests/test_extremes.cpp). Each case is
# a small copy of tutorials/settlingSphere (one 1 mm steel sphere in water,
# 6 x 6 x 50 cells of 8 mm) or tutorials/wetHopper (wet 1 mm steel in air)
# with one extreme, and it either
#   - runs to its end, and the figures below stay inside the stated bounds, or
#   - stops (before the first step, or at the first bad step with the last
#     good state written) with a message naming the file/keyword or the
#     particle and the likely cause.
# README.md, "Stability at the extremes", has the table. Serial, 1 thread.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
P=constant/demProperties
C=system/controlDict
PY=/usr/bin/python3

# --- the bases -------------------------------------------------------------
. "$top/tests/settlingSphereCase.lib"
sphere="$work/sphere"
settlingSphereCase "$sphere" 0.05 0.01 || { echo "FAIL preparing the settlingSphere base"; exit 1; }
hopper="$work/hopper"
cp -r "$top/tutorials/wetHopper" "$hopper"
rm -rf "$hopper/run" "$hopper"/log.*
(
    cd "$hopper" || exit 1
    "$top/bin/tankMesh.py" system/blockMeshDict 0.02 0.07 45 0.00625 0.005 0.0025 > /dev/null
    blockMesh > log.blockMesh 2>&1 || exit 1
    sed -i 's/count       8000;/count       400;/; s/openAt 0.3;/openAt 0.05;/; s/stallWindow     0.15;/stallWindow     0.5;/' $P
    sed -i 's/^endTime .*/endTime 0.1;/' $C
) || { echo "FAIL preparing the wetHopper base"; exit 1; }

# --- refusals: stop before the first time step, the message names the cause
firstStep='^DEM: t = '
# a 12 mm sphere in the 8 mm cells
BIG="sed -i 's/d 1e-3;/d 12e-3;/; s/min (0.022 0.022 0.378); max (0.026 0.026 0.382)/min (0.017 0.017 0.37); max (0.031 0.031 0.385)/' $P"
base="$sphere"
. "$top/tests/inputCheck.lib"

# real steel (E 2e11) with the soft particles' step 1e-5 s: 17 x the hard bound
check steelTooLargeDt "sed -i 's/E 2.7e6;/E 2e11;/g; s/timeStep        { dt 0;/timeStep        { dt 1e-5;/' $P" \
    'demProperties.*timeStep' 'exceeds the hard limit 1 x Rayleigh time' 'lower dt'
# a fluid step 4.9 x the particle's drag relaxation time (fluid 100 x water)
check dragUnstable "sed -i 's/^nu .*/nu 2e-4;/' constant/transportProperties && sed -i 's/^deltaT .*/deltaT 0.01;/' $C" \
    'explicit drag is unstable' 'particle id 0' 'deltaT = 0.01 s .system/controlDict' 'Lower deltaT to <= 0.002056'
# no particles and dt 0 (a fraction of the Rayleigh time of no particle)
check noParticlesDt0 "sed -i '/^injections/,\$d' $P" 'demProperties' 'no particles or inserters' 'give dt'
# a 12 mm sphere in 8 mm cells with the centre kernel
check largerThanCellsCentre "$BIG" 'larger than its cell' 'voidFraction in constant/couplingProperties' 'divided or smoothed'
base="$hopper"
# 40 % water (by volume) is beyond the default pendular limit (30 % of the pores)
check water40Pendular "sed -i 's/waterContent        0.05;/waterContent        0.4;/; /pendularSaturation/d' $P" \
    'demProperties' 'waterContent = 0.4' 'pendular'
# bridges of a liquid 100 x water with the step of water: beyond the viscous time
check viscousBridgeDt "sed -i 's/viscosity           0.002;/viscosity           0.2;/; s/{ dt 0;/{ dt 2e-5;/' $P" \
    'demProperties' 'exceeds the viscous time of the liquid bridges' 'viscosity 0.2 Pa s' 'lower dt to <= 2.056e-06'

# --- runs to the end, with bounds -------------------------------------------
run() {  # run name base edit: a copy of base with the edit, wetDEMFoam to its end
    local name="$1" from="$2" edit="$3"
    rm -rf "$work/$name"
    cp -r "$from" "$work/$name"
    ( cd "$work/$name" && eval "$edit" && timeout 300 wetDEMFoam > log 2>&1 )
}
verdict() {  # verdict name status: status 0 and "End" in the log
    local c="$work/$1"
    if [ "$2" = 0 ] && grep -q '^End' "$c/log" && ! grep -qwiE 'nan|FATAL' "$c/log"; then
        return 0
    fi
    echo "FAIL $1 (exit $2)"; tail -15 "$c/log" | sed 's/^/    | /'; fails=$((fails + 1)); return 1
}
stats() {  # the DEM statistics table as python
    echo "import numpy as np; s = np.atleast_2d(np.loadtxt('$work/$1/postProcessing/dem/0/demStatistics.dat'))"
}
pycheck() {  # pycheck name python-code: the code prints PASS/FAIL lines, exits 1 on a failure
    $PY -c "$2" || fails=$((fails + 1))
}
m1=$($PY -c "import math; print(7400*math.pi/6*1e-9)")   # mass of the 1 mm sphere

# 100 x water viscosity (nu 2e-4), deltaT 1e-3 = 0.49 x the relaxation time:
# terminal velocity against Schiller-Naumann's (1.0 .. 1.2: the unresolved
# centre kernel lets the particle drag its own 8 mm cell along, +13 % here)
run viscousFluid "$sphere" "sed -i 's/^nu .*/nu 2e-4;/' constant/transportProperties && sed -i 's/^endTime .*/endTime 0.1;/' $C"
verdict viscousFluid $? && pycheck viscousFluid "$(stats viscousFluid)
import math
mu, d, m, V = 0.2, 1e-3, $m1, math.pi/6*1e-9
w = (m - 1000*V)*9.81/(3*math.pi*mu*d)
for _ in range(50): w = (m - 1000*V)*9.81/(3*math.pi*mu*d*(1 + 0.15*(1000*w*d/mu)**0.687))
v = math.sqrt(2*s[-1, 5]/m)
ok = np.all(np.isfinite(s)) and 1.0 <= v/w <= 1.2
print(('PASS' if ok else 'FAIL') + ' viscousFluid: terminal velocity %.5f m/s = %.3f x Schiller-Naumann %.5f (bound 1.0..1.2)' % (v, v/w, w))
raise SystemExit(0 if ok else 1)"

# zero gravity, the sphere at rest in water at rest, DiFelice drag (Re = 0 exactly):
# nothing may move (|v| < 1e-12 m/s, |U| < 1e-12 m/s)
run zeroGravity "$sphere" "sed -i 's/(0 0 -9.81)/(0 0 0)/' constant/g && sed -i 's/drag            SchillerNaumann;/drag DiFelice;/' constant/couplingProperties"
verdict zeroGravity $? && pycheck zeroGravity "$(stats zeroGravity)
import sys; sys.path.insert(0, '$top/bin'); from foamFields import read_internal_field
U = np.atleast_2d(read_internal_field('$work/zeroGravity/0.05/U'))
v = np.sqrt(2*np.abs(s[:, 5]).max()/$m1)
ok = np.all(np.isfinite(s)) and v < 1e-12 and np.abs(U).max() < 1e-12 and s[-1, 1] == 1
print(('PASS' if ok else 'FAIL') + ' zeroGravity: particle speed %.1e m/s, max |U| %.1e m/s at t = 0.05 s (bounds 1e-12)' % (v, np.abs(U).max()))
raise SystemExit(0 if ok else 1)"

# no particles (no injection, dt given): the fluid alone, eps = 1, K = 0, at rest
run noParticles "$sphere" "sed -i '/^injections/,\$d' $P && sed -i 's/{ dt 0;/{ dt 1e-5;/' $P"
verdict noParticles $? && pycheck noParticles "
import sys, numpy as np; sys.path.insert(0, '$top/bin'); from foamFields import read_internal_field
U = np.atleast_2d(read_internal_field('$work/noParticles/0.05/U'))
e = np.atleast_1d(read_internal_field('$work/noParticles/0.05/eps'))
ok = np.abs(U).max() < 1e-6 and np.all(e == 1)
print(('PASS' if ok else 'FAIL') + ' noParticles: max |U| %.1e m/s, eps in [%g, %g] (bounds: 1e-6, the tolerance of the pressure solver; eps = 1)' % (np.abs(U).max(), e.min(), e.max()))
raise SystemExit(0 if ok else 1)"

# a 12 mm sphere in 8 mm cells (its volume is 1.8 cells): with the centre
# kernel refused (below); with the divided kernel it runs (eps floored and
# counted where it must be), and falls no faster than buoyant free fall
# (1 - rho/rho_p) g t (bound), inside the box
run largerThanCells "$sphere" "$BIG && sed -i 's/voidFraction    centre;/voidFraction divided;/' constant/couplingProperties"
verdict largerThanCells $? && pycheck largerThanCells "$(stats largerThanCells)
import re
log = open('$work/largerThanCells/log').read()
n = len(re.findall(r'cells with a fluid fraction below epsMin', log))
steps = len(re.findall(r'^DEM: t = ', log, re.M))
m = 7400*np.pi/6*12e-3**3
v = np.sqrt(2*s[:, 5]/m)
bound = (1 - 1000/7400)*9.81*s[:, 0]
ok = np.all(np.isfinite(s)) and np.all(v <= bound*1.001) and v[-1] > 0.5*bound[-1] and s[-1, 1] == 1
print(('PASS' if ok else 'FAIL') + ' largerThanCells: floored cells reported in %d of %d steps; speed %.3f m/s at %.2f s (buoyant free fall %.3f)' % (n, steps, v[-1], s[-1, 0], bound[-1]))
raise SystemExit(0 if ok else 1)"

# a packed bed (2 mm spheres, solid fraction 0.23 per cell when placed, over
# the bottom 2 cell layers) under epsMin 0.85: the bed cells are below the
# floor, counted and reported with the fluid volume the floor adds; the bed
# settles; in this closed box that added volume is what the fluid's
# continuity cannot conserve: the cumulative continuity error stays below
# the largest added volume (+1e-6)
run belowFloor "$sphere" "sed -i 's/^epsMin .*/epsMin 0.85;/' constant/couplingProperties && sed -i 's/d 1e-3;/d 2e-3;/; s/count       1;/count       2000;/; s/min (0.022 0.022 0.378); max (0.026 0.026 0.382)/min (0 0 0); max (0.048 0.048 0.016)/' $P && sed -i 's/drag            SchillerNaumann;/drag DiFelice;/' constant/couplingProperties"
verdict belowFloor $? && pycheck belowFloor "$(stats belowFloor)
import re
log = open('$work/belowFloor/log').read()
fl = [int(x) for x in re.findall(r'(\\d+) cells with a fluid fraction below epsMin', log)]
add = [float(x) for x in re.findall(r'adds (\\S+) of the domain volume', log)]
ce = [abs(float(x)) for x in re.findall(r'cumulative continuity error (\\S+)', log)]
ok = np.all(np.isfinite(s)) and len(fl) > 0 and min(fl) >= 30 and max(ce) < max(add) + 1e-6 and s[-1, 8] < 0.1 and s[-1, 1] == 2000
print(('PASS' if ok else 'FAIL') + ' belowFloor: %d..%d floored cells reported in %d steps, adding up to %.2e of the domain volume; continuity error up to %.2e (bound: that + 1e-6); max overlap ratio %.3f (bound 0.1)' % (min(fl or [0]), max(fl or [0]), len(fl), max(add or [0]), max(ce or [1]), s[-1, 8]))
raise SystemExit(0 if ok else 1)"

# bridges of a liquid 100 x water (0.2 Pa s), dt 0: the step is lowered to
# half the viscous time and the discharge runs, liquid conserved (checked by
# the solver at every write), overlaps bounded
run viscousBridges "$hopper" "sed -i 's/viscosity           0.002;/viscosity           0.2;/' $P"
verdict viscousBridges $? && pycheck viscousBridges "$(stats viscousBridges)
log = open('$work/viscousBridges/log').read()
ok = np.all(np.isfinite(s)) and 'time step lowered to 0.5 x the viscous time' in log and s[:, 8].max() < 0.1
print(('PASS' if ok else 'FAIL') + ' viscousBridges: step lowered, %d of 400 left, max overlap ratio %.3f (bound 0.1)' % (400 - s[-1, 1], s[:, 8].max()))
raise SystemExit(0 if ok else 1)"

# 40 % water with 0.8 mm particles (pendularSaturation raised to 0.7, knowingly):
# runs, liquid conserved, overlaps bounded, agglomerates reported
run water40 "$hopper" "sed -i 's/waterContent        0.05;/waterContent        0.4;/; s/pendularSaturation  0.5;/pendularSaturation  0.7;/; s/d 1e-3;/d 0.8e-3;/' $P"
verdict water40 $? && pycheck water40 "$(stats water40)
ok = np.all(np.isfinite(s)) and s[:, 8].max() < 0.2 and s[-1, 15] >= 2
print(('PASS' if ok else 'FAIL') + ' water40: largest agglomerate %d particles, %d bridges, %d of 400 left, max overlap ratio %.3f (bound 0.2)' % (s[-1, 15], s[-1, 10], 400 - s[-1, 1], s[:, 8].max()))
raise SystemExit(0 if ok else 1)"

# --- stops during the run: at the first bad step, the last good state kept --
stops() {  # stops name regex...: the run took steps, failed, and its log matches every regex
    local name="$1" c="$work/$1"; shift
    local ok=1
    grep -q '^DEM: t = ' "$c/log" || { ok=0; echo "    it took no step"; }
    grep -q '^End' "$c/log" && { ok=0; echo "    it ran to its end"; }
    for re in "$@"; do
        grep -Eq "$re" "$c/log" || { ok=0; echo "    missing in message: $re"; }
    done
    if [ $ok = 1 ]; then
        echo "PASS $name: $(grep -E -m1 "${@: -1}" "$c/log" | cut -c1-200)"
    else
        echo "FAIL $name"; tail -15 "$c/log" | sed 's/^/    | /'; fails=$((fails + 1)); return 1
    fi
}
# dt = 0.91 x the hard bound 1 x Rayleigh time (wetHopper, the bed packed in the
# cylinder falls into the cone): a Hertz contact of ~2.5 steps overshoots; libDEM's
# guard stops at the first step beyond maxOverlapRatio naming particle and wall; the
# failing state goes to VTK/particles/guardStop.vtp, the message names the last write
# as the last good state, and a restart from it with dt 0.2 x Rayleigh time runs to the end
run guardStop "$hopper" "sed -i 's/timeStep        { dt 0; rayleighFraction 0.2; hardLimit 0.5; }/timeStep        { dt 1.3e-4; rayleighFraction 0.2; hardLimit 1; }/' $P"
stops guardStop 'DEM stopped' 'overlap beyond the bound' 'id [0-9]+' \
    'time step too large' 'guardStop.vtp' 'the last good state is time 0.075 .*/0.075/dem/state.bin'
[ -f "$work/guardStop/VTK/particles/guardStop.vtp" ] || { echo "FAIL guardStop: no guardStop.vtp"; fails=$((fails + 1)); }
(
    cd "$work/guardStop" && sed -i 's/dt 1.3e-4;/dt 2.8e-5;/' $P && sed -i 's/^startFrom .*/startFrom latestTime;/' $C \
        && timeout 300 wetDEMFoam > log.restart 2>&1 && grep -q 'restarting the DEM from .*0.075/dem/state.bin' log.restart \
        && grep -q '^End' log.restart
) && echo "PASS guardStopRestart: restarted from 0.075 with dt 2.8e-5 s, ran to 0.1" \
  || { echo "FAIL guardStopRestart"; tail -15 "$work/guardStop/log.restart" | sed 's/^/    | /'; fails=$((fails + 1)); }

# the drag turns unstable during the run: a 40 um sphere (tau 0.31 ms) poured at
# t = 0.025 s into the water with deltaT 1 ms: the run stops at the first step
# with it, naming it, and writes that time (its fluid and DEM state still good)
cat > "$work/fines" << 'END'
    fines
    {
        material    steel;
        diameter    { distribution constant; d 4e-5; }
        count       1;
        mode        pour;
        rate        1000;
        start       0.025;
        region      { type box; min (0.022 0.022 0.2); max (0.026 0.026 0.21); }
    }
}
END
run dragUnstableMidRun "$sphere" "sed -i '\$d' $P && cat $work/fines >> $P"
stops dragUnstableMidRun 'explicit drag is unstable at t = 0.026 s: particle id 1' 'deltaT = 0.001 s .system/controlDict' \
    'The last good state is written at time 0.026'
[ -f "$work/dragUnstableMidRun/0.026/dem/state.bin" ] && [ -f "$work/dragUnstableMidRun/0.026/U" ] \
    || { echo "FAIL dragUnstableMidRun: 0.026 not written"; fails=$((fails + 1)); }

echo "extremes: $fails failed"
[ $fails = 0 ]
