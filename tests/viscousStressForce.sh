#!/bin/bash
# The viscous stress force (momentumExchange viscousStress on): plane
# Poiseuille flow between walls at y = 0 and H = 10 mm (water, mu 0.002),
# driven by a pressure gradient G = 0.8 Pa/m along x (U_max = G H^2/(8 mu)
# = 5 mm/s; the fields start at the analytic solution, which is steady:
# fixed pressures at both ends, zero-gradient velocity), g = 0. One 0.4 mm
# steel sphere sits in the cell centred at y = 0.275 H (within 0.05 mm of
# the centre, inside the cell) and moves with that cell's fluid velocity (the
# centre kernel: the particle sees the cell value), so its drag is zero at
# the first step. There,
# in fully developed flow, div(tau) = mu d2U/dy2 = dp/dx: the viscous stress
# force V div(tau) cancels the pressure gradient force -V grad(p) = V G.
# Checks on the particle's force at the first step (VTK "force", contact-
# and gravity-free), both within 1 % of V G = 2.68e-11 N:
#   viscousStress off: F_x = V G (the pressure gradient force alone);
#   viscousStress on:  F_x(off) - F_x(on) = V div(tau)_x against V G, and
#                      |F_x(on)| below 1 % of V G.
# Also: viscousStress on with Model B is refused.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/inputCheck.lib"    # check(); sets fails=0
H=0.01 L=0.02 W=0.004 G=0.8 MU=0.002 RHO=1000 NX=4 NY=20

base="$work/base"
. "$top/tests/boxCase.lib"
boxCase "$base" 0.002 0.001 12 6 || { echo "FAIL preparing the base case"; exit 1; }
boxBlockMesh "$base" $L $H $W $NX $NY 1 "boundary
(
    inlet  { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    walls  { type wall;  faces ((0 1 5 4) (3 7 6 2)); }
    sides  { type symmetry; faces ((0 3 2 1) (4 5 6 7)); }
);"
boxCoupling "$base" "    type particles; drag SchillerNaumann; voidFraction centre;
    pressureGradient on;
    viscousStress off;"
# the sphere at the centre of cell (x 1, y 5) of 4 x 20: x = 7.5 mm, y = 2.75 mm
/usr/bin/python3 - "$base" $H $L $G $MU $RHO $NX $NY <<'EOF'
import sys
case, H, L, G, MU, RHO = sys.argv[1], *map(float, sys.argv[2:7])
NX, NY = map(int, sys.argv[7:9])
dy, dx = H / NY, L / NX
yp = 5.5 * dy
xp = 1.5 * dx
r = 2e-4 + 5e-5          # the box holds the sphere: its centre within 5e-5 m of the cell centre
def u(y):
    return G / (2 * MU) * y * (H - y)
U, P = [], []
for j in range(NY):
    for i in range(NX):
        y, x = (j + 0.5) * dy, (i + 0.5) * dx
        U.append("(%.15g 0 0)" % u(y))
        P.append("%.15g" % (G * (L - x) / RHO))
head = "FoamFile { version 2.0; format ascii; class %s; object %s; }\ndimensions %s;\n"
open(case + "/0/U", "w").write(head % ("volVectorField", "U", "[0 1 -1 0 0 0 0]")
    + "internalField nonuniform List<vector> %d (%s);\n" % (len(U), " ".join(U))
    + "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; }"
      " walls { type noSlip; } sides { type symmetry; } }\n")
open(case + "/0/p", "w").write(head % ("volScalarField", "p", "[0 2 -2 0 0 0 0]")
    + "internalField nonuniform List<scalar> %d (%s);\n" % (len(P), " ".join(P))
    + "boundaryField { inlet { type fixedValue; value uniform %.15g; } outlet { type fixedValue; value uniform 0; }"
      " walls { type zeroGradient; } sides { type symmetry; } }\n" % (G * L / RHO))
for name, cls, dim in (("eps", "volScalarField", "[0 0 0 0 0 0 0]"), ("K", "volScalarField", "[1 -3 -1 0 0 0 0]")):
    open(case + "/0/" + name, "w").write(head % (cls, name, dim) + "internalField uniform %s;\n" % ("1" if name == "eps" else "0")
        + "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; }"
          " walls { type zeroGradient; } sides { type symmetry; } }\n")
open(case + "/constant/demProperties", "w").write("""FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
materials { steel { E 2.7e6; nu 0.3; rho 7400; } wall { E 2.7e6; nu 0.3; rho 7800; } }
pairs
{
    particleParticle { materials (steel steel); friction 0.3; restitution 0.5; }
    particleWall     { materials (steel wall);  friction 0.3; restitution 0.5; }
}
contactModel { normal hertz; tangential hertzMindlin; rolling none; adhesion none; }
timeStep { dt 0; rayleighFraction 0.2; }
walls { patches { walls { material wall; } } }
injections
{
    sphere
    {
        material steel; diameter { distribution constant; d 4e-4; }
        count 1; mode pack; maxAttempts 1000000; velocity (%.15g 0 0);
        region { type box; min (%.15g %.15g %.15g); max (%.15g %.15g %.15g); }
    }
}
output { particleWriteEvery 1; }
""" % (u(yp), xp - r, yp - r, 0.002 - r, xp + r, yp + r, 0.002 + r))
EOF
( cd "$base" && blockMesh > log.blockMesh 2>&1 ) || { echo "FAIL blockMesh"; cat "$base/log.blockMesh"; exit 1; }

for vs in off on; do
    c="$work/vs$vs"
    cp -r "$base" "$c"
    sed -i "s/viscousStress off;/viscousStress $vs;/" "$c/constant/couplingProperties"
    ( cd "$c" && wetDEMFoam > log 2>&1 ) || { echo "FAIL viscousStress $vs: the run failed"; tail -15 "$c/log"; fails=$((fails + 1)); }
done
/usr/bin/python3 - "$work" "$top/bin" $G <<'EOF' || fails=$((fails + 1))
import math, sys
sys.path.insert(0, sys.argv[2])
from foamFields import read_pvd, read_vtp_array
work, G = sys.argv[1], float(sys.argv[3])
def first(case):
    f = read_pvd(case + "/VTK/particles.pvd")
    f = [x for x in f if x[0] > 0][0]
    return read_vtp_array(f[1], "force")[0], read_vtp_array(f[1], "Points")[0]
VG = math.pi / 6 * 4e-4**3 * G
off, x0 = first(work + "/vsoff")
on, x1 = first(work + "/vson")
print("viscousStressForce: V G = %.4e N; first-step force x: off %.4e, on %.4e N (y %.5f m)" % (VG, off[0], on[0], x0[1]))
ok = True
for name, got, ref, tol in (("viscousStress off: F_x against V G", off[0], VG, 0.01),
                            ("viscous stress force V div(tau)_x = F_x(off) - F_x(on) against V G", off[0] - on[0], VG, 0.01)):
    good = abs(got / ref - 1) <= tol
    ok &= good
    print("%s %s: %.4e (reference %.4e, tolerance %g)" % ("PASS" if good else "FAIL", name, got, ref, tol))
good = abs(on[0]) <= 0.01 * VG
ok &= good
print("%s viscousStress on: |F_x| = %.3e below 1 %% of V G (pressure gradient balanced)" % ("PASS" if good else "FAIL", abs(on[0])))
sys.exit(0 if ok else 1)
EOF

# --- input check
firstStep='^Time = '
check viscousModelB "sed -i 's/model A;/model B;/; s/viscousStress off;/viscousStress on;/' constant/couplingProperties" 'viscousStress = on' 'model A'

echo "viscousStressForce: $fails failed"
[ $fails = 0 ]
