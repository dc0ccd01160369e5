#!/bin/bash
# The virtual mass force (momentumExchange virtualMass on, Cvm 0.5): one 1 mm
# steel sphere released from rest in still water (tutorials/settlingSphere,
# fluid step 1e-4 s, particles written every step, 1 ms). From rest its
# acceleration is
#   (rho_p - rho) g/(rho_p + Cvm rho) = 7.947 m/s2 with the virtual mass,
#   (rho_p - rho) g/rho_p             = 8.484 m/s2 without (6.3 % apart),
# less the drag, which grows to 0.6 % of the buoyant weight by 1 ms (the
# reference includes it: Schiller-Naumann at the particle's velocity). The
# fluid starts without its hydrostatic pressure (first step: no buoyancy),
# and the explicit virtual mass starts one step behind, its error
# multiplied by -Cvm rho/rho_p = -0.068 each step, so from the 4th step on
# the acceleration must be within 0.3 % of the analytic one. Also: Cvm out of [0, 1] and
# Cvm with virtualMass off are refused, naming the file and keyword.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/inputCheck.lib"    # check(); sets fails=0
. "$top/tests/settlingSphereCase.lib"
CP=constant/couplingProperties

run() {  # run name couplingEdit
    local c="$work/$1"
    settlingSphereCase "$c" 0.001 0.0001 || return 1
    ( cd "$c" && sed -i 's/^deltaT .*/deltaT 0.0001;/' system/controlDict \
      && sed -i 's/^output .*//' constant/demProperties && echo 'output { particleWriteEvery 1; }' >> constant/demProperties \
      && eval "$2" && wetDEMFoam > log 2>&1 )
}

for vm in on off; do
    if ! run vm$vm "sed -i 's/^\( *\)pressureGradient on;.*/&\n\1virtualMass $vm;/' $CP"; then
        echo "FAIL virtualMass $vm: the run failed"; tail -15 "$work/vm$vm/log"; fails=$((fails + 1)); continue
    fi
    grep -q "virtual mass $vm" "$work/vm$vm/log" || { echo "FAIL virtualMass $vm: not reported in the log"; fails=$((fails + 1)); }
    /usr/bin/python3 - "$work/vm$vm" "$vm" "$top/bin" <<'EOF' || fails=$((fails + 1))
import sys
sys.path.insert(0, sys.argv[3])
from foamFields import read_pvd, read_vtp_array
case, vm = sys.argv[1], sys.argv[2]
import math
RHO, RHO_P, G, CVM, MU, D = 1000.0, 7400.0, 9.81, 0.5, 2e-3, 1e-3
V = math.pi / 6 * D**3
frames = read_pvd(case + "/VTK/particles.pvd")
t = [f[0] for f in frames]
w = [-read_vtp_array(f[1], "velocity")[0, 2] for f in frames]
# the acceleration between frames (DEM times) against the analytic one at
# the mean velocity: buoyant weight less the Schiller-Naumann drag, over the
# particle's mass plus (virtualMass on) the added mass Cvm rho V
def analytic(u):
    Re = RHO * u * D / MU
    drag = 3 * math.pi * MU * D * u * (1 + 0.15 * Re**0.687)
    return ((RHO_P - RHO) * V * G - drag) / ((RHO_P + (CVM * RHO if vm == "on" else 0)) * V)
a = [(w[k + 1] - w[k]) / (t[k + 1] - t[k]) for k in range(len(t) - 1)]
ref = [analytic(0.5 * (w[k + 1] + w[k])) for k in range(len(t) - 1)]
print("virtualMass %s: accelerations of the first steps [m/s2]: %s" % (vm, " ".join("%.4f" % x for x in a)))
print("virtualMass %s: analytic at the same velocities    [m/s2]: %s" % (vm, " ".join("%.4f" % x for x in ref)))
err = max(abs(x / y - 1) for x, y in zip(a[3:], ref[3:]))
ok = len(a) >= 8 and err <= 3e-3
print("%s virtualMass %s: steps 4-%d within %.2e of ((rho_p - rho) V g - drag)/((rho_p%s) V), at rest %.4f m/s2 (tolerance 3e-3)"
      % ("PASS" if ok else "FAIL", vm, len(a), err, " + Cvm rho" if vm == "on" else "", analytic(0)))
sys.exit(0 if ok else 1)
EOF
done

# --- input checks
firstStep='^Time = '
base="$work/base"
settlingSphereCase "$base"
check vmCoeffRange  "sed -i 's/^\( *\)pressureGradient on;.*/&\n\1virtualMass on; Cvm 1.5;/' $CP" 'Keyword Cvm = 1.5' 'couplingProperties'
check vmCoeffUnused "sed -i 's/^\( *\)pressureGradient on;.*/&\n\1Cvm 0.5;/' $CP" 'couplingProperties' 'Cvm' 'virtualMass on'
check vmKeyword  "sed -i 's/^\( *\)pressureGradient on;.*/&\n\1virtualMass yes;/' $CP" 'virtualMass = yes' 'Valid choices are \(on off\)'

echo "virtualMassForce: $fails failed"
[ $fails = 0 ]
