#!/usr/bin/python3
"""The LIGGGHTS hopper benchmark's scene for N particles, in one place.

The benchmark (/work/shared/peers/liggghts: in.hopper, run.sh) inserts N
spheres of 2 mm at a loose solid fraction of 0.28 into the hopper (cone +
cylinder, shrunk by 0.3 mm), settles them on a plug at the orifice for
TSET = sqrt(2 ZTOP/g) + 0.4 s, runs 2000 more steps closed (the static
stretch), removes the plug and discharges for TDIS (2.5 s up to 40k
particles). The numbers here follow run.sh's formulas.

    scene.py N              print the scene (key=value)
    scene.py N --apply      also write it into constant/demProperties and
                            system/controlDict (counts, column height, gate
                            time, endTime)
    scene.py N --tdis T     discharge for T s instead (the -test form)
"""
import math
import os
import re
import sys

D, RHO, E, NU = 0.002, 7400.0, 2.7e6, 0.3
R_O, R_CYL, ALPHA = 0.008, 0.040, math.radians(30.0)
H_CONE = (R_CYL - R_O) / math.tan(ALPHA)          # 0.05542562584 m
R1, R2, Z0 = R_O - 0.0003, R_CYL - 0.0003, 0.0005  # insertion region: the walls shrunk by 0.3 mm
NBENCH = 2000                                      # steps of the static stretch


def rayleigh(radius=0.5 * D):
    """Rayleigh time, pi R sqrt(rho/G)/(0.1631 nu + 0.8766) (in.hopper's and libDEM's formula)."""
    G = E / (2 * (1 + NU))
    return math.pi * radius * math.sqrt(RHO / G) / (0.1631 * NU + 0.8766)


def scene(n, tdis=None):
    vp = math.pi / 6 * D**3
    v_cone = math.pi / 3 * (H_CONE - Z0) * (R1 * R1 + R1 * R2 + R2 * R2)
    area = math.pi * R2 * R2
    ztop = float("%.4f" % (H_CONE + (n * vp / 0.28 - v_cone) / area))   # run.sh prints 4 digits
    if ztop <= H_CONE + 2 * D:
        sys.exit("scene.py: %d particles do not fill the cone at a solid fraction of 0.28 (at least %d needed)"
                 % (n, math.ceil((v_cone + 2 * D * area) * 0.28 / vp)))
    tset = float("%.3f" % (math.sqrt(2 * ztop / 9.81) + 0.4))
    if tdis is None:
        tdis = 2.5 if n <= 40000 else 1.5
    dt = 0.2 * rayleigh()
    nset = math.ceil(tset / dt)
    t_open = (1 + nset + NBENCH) * dt        # run 1 (insert) + settle + static stretch
    v_cyl = area * (ztop - H_CONE)
    n_cone = round(n * v_cone / (v_cone + v_cyl))   # the union filled uniformly
    return dict(N=n, ZTOP=ztop, TSET=tset, TDIS=tdis, DT=dt, NSET=nset, NBENCH=NBENCH, tOpen=t_open,
                nCone=n_cone, nColumn=n - n_cone, columnLength=ztop - H_CONE, endTime=t_open + tdis)


def apply(s, case):
    def edit(path, subs):
        text = open(path).read()
        for pattern, value in subs:
            text, k = re.subn(pattern, lambda m: m.group(1) + value + m.group(2), text)
            if k != 1:
                sys.exit("scene.py: %s: pattern %s matched %d times (expected once)" % (path, pattern, k))
        open(path, "w").write(text)

    edit(os.path.join(case, "constant", "demProperties"), [
        (r"(count\s+)\d+(;\s*// cone)", "%d" % s["nCone"]),
        (r"(count\s+)\d+(;\s*// column)", "%d" % s["nColumn"]),
        (r"(radius 0.0397; length )[0-9.eE+-]+(;)", "%.6f" % s["columnLength"]),
        (r"(openAt )[0-9.eE+-]+(;)", "%.9f" % s["tOpen"]),
    ])
    end = math.ceil(s["endTime"] / 0.02 - 1e-9) * 0.02       # on the write grid
    edit(os.path.join(case, "system", "controlDict"), [(r"(\nendTime\s+)[0-9.eE+-]+(;)", "%.2f" % end)])


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    args = sys.argv[2:]
    s = scene(int(sys.argv[1]), float(args[args.index("--tdis") + 1]) if "--tdis" in args else None)
    print(" ".join("%s=%s" % (k, ("%.10g" % v) if isinstance(v, float) else v) for k, v in s.items()))
    if "--apply" in args:
        apply(s, os.path.dirname(os.path.abspath(__file__)))
