#!/usr/bin/python3
"""Conical hopper (cone frustum + cylinder about the z axis, open at the
orifice and at the top) as an ASCII STL, in metres: the wall of the
LIGGGHTS hopper benchmark (tutorials/liggghtsHopper).

    hopperStl.py out.stl [--orifice-radius 0.008] [--radius 0.040]
                 [--half-angle 30] [--cylinder-height 0.30] [--segments 48]
                 [--strip 0.01]

The cone runs from the orifice (radius r_o at z = 0) up to the cylinder
radius R at z = (R - r_o)/tan(half-angle); the cylinder continues for
cylinder-height. Each ring of `segments` vertices is split into strips no
taller than `strip`; each quad between two rings is cut into two triangles
along the diagonal from vertex i of the lower ring to vertex i+1 of the upper
one. With the defaults this is the geometry of the benchmark's STL
(/work/shared/peers/liggghts/make_hopper_stl.py, the same rings, strips and
diagonals), so that either file gives the same walls.
"""
import argparse
import math


def profile(r_o, R, alpha, h_cyl, strip):
    """(z, r) of every ring, bottom to top."""
    h_cone = (R - r_o) / math.tan(alpha)
    n_cone = max(1, math.ceil(h_cone / strip))
    n_cyl = max(1, math.ceil(h_cyl / strip))
    rings = [(h_cone * j / n_cone, r_o + (R - r_o) * j / n_cone) for j in range(n_cone + 1)]
    rings += [(h_cone + h_cyl * j / n_cyl, R) for j in range(1, n_cyl + 1)]
    return h_cone, rings


def facets(rings, segments):
    """Triangles (three (x, y, z) points each) between consecutive rings."""
    def ring(z, r):
        return [(r * math.cos(2 * math.pi * i / segments), r * math.sin(2 * math.pi * i / segments), z)
                for i in range(segments)]
    out = []
    for lo, hi in zip(rings[:-1], rings[1:]):
        a, b = ring(*lo), ring(*hi)
        for i in range(segments):
            j = (i + 1) % segments
            out.append((a[i], a[j], b[j]))
            out.append((a[i], b[j], b[i]))
    return out


def unit_normal(p, q, r):
    u = [q[k] - p[k] for k in range(3)]
    v = [r[k] - p[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(c * c for c in n))
    return [c / length for c in n] if length > 0 else [0.0, 0.0, 0.0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--orifice-radius", type=float, default=0.008)
    ap.add_argument("--radius", type=float, default=0.040)
    ap.add_argument("--half-angle", type=float, default=30.0, help="from the vertical [deg]")
    ap.add_argument("--cylinder-height", type=float, default=0.30)
    ap.add_argument("--segments", type=int, default=48)
    ap.add_argument("--strip", type=float, default=0.01)
    a = ap.parse_args()
    if not 0 < a.orifice_radius < a.radius:
        ap.error("need 0 < orifice-radius < radius")
    if not 0 < a.half_angle < 90 or a.segments < 3 or a.strip <= 0 or a.cylinder_height <= 0:
        ap.error("need 0 < half-angle < 90, segments >= 3, strip > 0, cylinder-height > 0")
    h_cone, rings = profile(a.orifice_radius, a.radius, math.radians(a.half_angle), a.cylinder_height, a.strip)
    tris = facets(rings, a.segments)
    with open(a.out + ".tmp", "w") as f:
        f.write("solid hopper\n")
        for t in tris:
            f.write("  facet normal %.6e %.6e %.6e\n    outer loop\n" % tuple(unit_normal(*t)))
            for p in t:
                f.write("      vertex %.9e %.9e %.9e\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid hopper\n")
    import os
    os.replace(a.out + ".tmp", a.out)
    print("hopperStl.py: wrote %s: %d triangles, cone height %.6f m, top z %.6f m"
          % (a.out, len(tris), h_cone, h_cone + a.cylinder_height))


if __name__ == "__main__":
    main()
