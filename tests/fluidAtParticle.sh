#!/bin/bash
# The fluid at the particle (momentumExchange interpolation cell | cellPoint)
# in a linear velocity field, where the answer is known exactly.
# A box of 4 x 4 x 4 cells of h = 2 mm, water (mu 0.002), g = 0, the
# divergence-free linear field U = (A y + D z, B z + E x, C x + F y) in the
# cells (cell values = the field at the centres; zero-gradient boundaries,
# whose net flux is zero for this field). One 0.4 mm steel sphere, off the
# centre of an interior cell (all its cell's points interior), injected with
# velocity u0; drag DiFelice (it depends on eps), centre kernel, no pressure
# gradient force. The particles' VTK frame at the first step holds the force
# computed at start-up from these fields (the DEM's last force before the new
# flow's is applied), at the position x0 = x1 - u0 T - a T^2/2 (T the fluid
# step; a T^2 is 1e-17 m here). Checks, each to 1e-10 of the force:
#   cell:      F = beta(|U_c - u0|, eps_c) (U_c - u0), U_c and eps_c =
#              1 - V_p/V_c the values of the particle's cell;
#   cellPoint: F = beta(|U(x0) - u0|, eps(x0)) (U(x0) - u0), U(x0) the exact
#              linear field at the centre (cellPoint is linear in the tet of
#              the cell centre and three cell points; the points' values,
#              inverse-distance averages of the 8 cells around each, are
#              exact for a linear field), eps(x0) = w0 eps_c + (1 - w0)
#              (1 - phi/8): the cell's corner points average 7 cells of eps
#              1 and the particle's; w0 = 1 - max_k |x0_k - C_k|/(h/2) the
#              barycentric weight of the cell centre in the pyramid of the
#              face it points to;
#   the two forces differ by far more than the tolerance;
#   the momentum exchange stays balanced to 1e-10 with cellPoint (the
#   lagged correction, particleCoupling.H), over 5 steps.
# beta from dragLawValue (the solver's own law). Also: a bad interpolation
# keyword is refused, naming the file, the keyword and the choices.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/inputCheck.lib"    # check(); sets fails=0
H=0.002 N=4 MU=0.002 RHO=1000 DP=4e-4 DT=1e-6

base="$work/base"
. "$top/tests/boxCase.lib"
boxCase "$base" "$(/usr/bin/python3 -c "print(5*$DT)")" $DT 16 8 || { echo "FAIL preparing the base case"; exit 1; }
L=$(/usr/bin/python3 -c "print($N*$H)")
boxBlockMesh "$base" $L $L $L $N $N $N \
    "boundary ( walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } );"
boxCoupling "$base" "    type particles; drag DiFelice; voidFraction centre;
    interpolation cell;
    pressureGradient off;"
# the field's gradients [1/s], the particle's target (cell (1 2 1), off its
# centre by (0.30 -0.25 0.40) h/2) and velocity
/usr/bin/python3 - "$base" $H $N $DP <<'EOF'
import sys
case, H, N, DP = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
A, B, C, D, E, F = 2.0, -1.5, 1.0, 0.5, 0.8, -0.7
def U(x, y, z):
    return (A * y + D * z, B * z + E * x, C * x + F * y)
cells = []
for k in range(N):
    for j in range(N):
        for i in range(N):
            cells.append("(%.17g %.17g %.17g)" % U((i + .5) * H, (j + .5) * H, (k + .5) * H))
head = "FoamFile { version 2.0; format ascii; class %s; object %s; }\ndimensions %s;\n"
open(case + "/0/U", "w").write(head % ("volVectorField", "U", "[0 1 -1 0 0 0 0]")
    + "internalField nonuniform List<vector> %d (%s);\n" % (len(cells), " ".join(cells))
    + "boundaryField { walls { type zeroGradient; } }\n")
for name, dim, v in (("p", "[0 2 -2 0 0 0 0]", 0), ("eps", "[0 0 0 0 0 0 0]", 1), ("K", "[1 -3 -1 0 0 0 0]", 0)):
    open(case + "/0/" + name, "w").write(head % ("volScalarField", name, dim)
        + "internalField uniform %g;\nboundaryField { walls { type zeroGradient; } }\n" % v)
xt = [(1.5 + 0.5 * 0.30) * H, (2.5 - 0.5 * 0.25) * H, (1.5 + 0.5 * 0.40) * H]
half = 2e-4 + 5e-5    # the box holds the sphere: its centre within 5e-5 m of the target
open(case + "/constant/demProperties", "w").write("""FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
materials { steel { E 2.7e6; nu 0.3; rho 7400; } wall { E 2.7e6; nu 0.3; rho 7800; } }
pairs
{
    particleParticle { materials (steel steel); friction 0.3; restitution 0.5; }
    particleWall     { materials (steel wall);  friction 0.3; restitution 0.5; }
}
contactModel { normal hertz; tangential hertzMindlin; rolling none; adhesion none; }
timeStep { dt 1e-7; rayleighFraction 0.2; }
walls { patches { walls { material wall; } } }
injections
{
    sphere
    {
        material steel; diameter { distribution constant; d %.17g; }
        count 1; mode pack; maxAttempts 1000000; velocity (0.001 -0.002 0.0005);
        region { type box; min (%.17g %.17g %.17g); max (%.17g %.17g %.17g); }
    }
}
output { particleWriteEvery 1; }
""" % (DP, *[x - half for x in xt], *[x + half for x in xt]))
open(case + "/field", "w").write("%r %r %r %r %r %r\n" % (A, B, C, D, E, F))
EOF
( cd "$base" && blockMesh > log.blockMesh 2>&1 ) || { echo "FAIL blockMesh"; cat "$base/log.blockMesh"; exit 1; }

for interp in cell cellPoint; do
    c="$work/$interp"
    cp -r "$base" "$c"
    sed -i "s/interpolation cell;/interpolation $interp;/" "$c/constant/couplingProperties"
    ( cd "$c" && wetDEMFoam > log 2>&1 ) || { echo "FAIL interpolation $interp: the run failed"; tail -15 "$c/log"; fails=$((fails + 1)); }
    grep -q "fluid at the particle $interp" "$c/log" || { echo "FAIL interpolation $interp: not reported in the log"; fails=$((fails + 1)); }
done
/usr/bin/python3 - "$work" "$top/bin" $H $MU $RHO $DP $DT <<'EOF' || fails=$((fails + 1))
import math, re, subprocess, sys
sys.path.insert(0, sys.argv[2])
from foamFields import read_pvd, read_vtp_array
work = sys.argv[1]
H, MU, RHO, DP, DT = map(float, sys.argv[3:8])
A, B, C, D, E, F = map(float, open(work + "/base/field").read().split())
U = lambda x: (A * x[1] + D * x[2], B * x[2] + E * x[0], C * x[0] + F * x[1])
u0 = (0.001, -0.002, 0.0005)
m = 7400 * math.pi / 6 * DP**3
phi = math.pi / 6 * DP**3 / H**3
def beta(eps, ur):
    out = subprocess.run(["dragLawValue", "-law", "DiFelice", "-d", repr(DP), "-eps", repr(eps), "-ur", repr(ur),
                          "-rho", repr(RHO), "-mu", repr(MU)], capture_output=True, text=True).stdout
    return float(re.search(r"beta (\S+)", out).group(1))
ok = True
forces = {}
for interp in ("cell", "cellPoint"):
    fr = [f for f in read_pvd(work + "/" + interp + "/VTK/particles.pvd") if f[0] > 0][0]
    Fv = read_vtp_array(fr[1], "force")[0]
    x1 = read_vtp_array(fr[1], "Points")[0]
    T = fr[0]
    x0 = [x1[k] - u0[k] * T - 0.5 * Fv[k] / m * T * T for k in range(3)]
    ic = [int(x0[k] // H) for k in range(3)]
    Cc = [(ic[k] + 0.5) * H for k in range(3)]
    if interp == "cell":
        Uf, eps = U(Cc), 1 - phi
    else:
        w0 = 1 - max(abs(x0[k] - Cc[k]) for k in range(3)) / (H / 2)
        Uf, eps = U(x0), w0 * (1 - phi) + (1 - w0) * (1 - phi / 8)
    slip = [Uf[k] - u0[k] for k in range(3)]
    b = beta(eps, math.sqrt(sum(s * s for s in slip)))
    ref = [b * s for s in slip]
    err = math.sqrt(sum((Fv[k] - ref[k])**2 for k in range(3))) / math.sqrt(sum(r * r for r in ref))
    good = err <= 1e-10 and ic == [1, 2, 1]
    ok &= good
    forces[interp] = Fv
    print("%s interpolation %s: cell %s, x0 - C = (%.3f %.3f %.3f) h/2, eps %.10f, force (%.6e %.6e %.6e) N,"
          " reference (%.6e %.6e %.6e), relative error %.1e (tolerance 1e-10)"
          % ("PASS" if good else "FAIL", interp, ic, *[(x0[k] - Cc[k]) / (H / 2) for k in range(3)], eps, *Fv, *ref, err))
d = math.sqrt(sum((forces["cell"][k] - forces["cellPoint"][k])**2 for k in range(3))) \
    / math.sqrt(sum(f * f for f in forces["cellPoint"]))
good = d > 1e-3
ok &= good
print("%s cell and cellPoint forces differ by %.3f of the force (the test separates them)" % ("PASS" if good else "FAIL", d))
log = open(work + "/cellPoint/log").read()
imb = [float(x) for x in re.findall(r"momentum balance fluid/particles, relative ([0-9.eE+-]+)", log)]
good = len(imb) >= 5 and max(imb) < 1e-10
ok &= good
print("%s cellPoint momentum exchange balance: max relative imbalance %.2e over %d steps (tolerance 1e-10)"
      % ("PASS" if good else "FAIL", max(imb) if imb else float("nan"), len(imb)))
sys.exit(0 if ok else 1)
EOF

# --- input check
firstStep='^Time = '
check interpolationKeyword "sed -i 's/interpolation cell;/interpolation linear;/' constant/couplingProperties" \
    'interpolation = linear' 'couplingProperties' 'Valid choices are \(cell cellPoint\)'

echo "fluidAtParticle: $fails failed"
[ $fails = 0 ]
