#!/usr/bin/python3
"""Write a blockMeshDict for the feeding tank with its main line (Li et al.
2021, Fig. 1): the tank on the z axis (cylinder, cone, feeding hole, the
O-grid of bin/tankMesh.py), the mixer below the hole, the main line entering
the mixer from -x through the orifice, and the pressure-balance pipe from the
main line (upstream of the orifice) into the centre of the tank's lid.

    main-line inlet -> tee (balance pipe up, over and down into the lid)
      -> orifice (diameter d_o, a thin plate) -> mixer below the hole
      -> outlet: the mixer's floor (the line goes on downwards)

The hole opens into the mixer on the orifice's low-pressure side: the
orifice's drop between the tee and the mixer is the pressure difference
across the tank that drives the feed (the order the paper's Fig. 1 and the
quick form's boundary condition imply; a hole upstream of the orifice would
see no drop at all).

Three block groups: the tank column (5 blocks per level: a centre square
and four outer blocks; the mixer's levels are squares of half-width
a = r_hole, its top a transition to the hole's circle), the main line (a
square duct 2a x 2a on a 3 x 3 block lattice whose centre block is the
orifice's aperture: its edges are circular arcs of radius d_o/2 at the
plate's faces, the eight outer blocks are left out over the plate's
thickness) and the balance pipe (the same square section, sharing the
duct's faces at the tee). The duct meets the mixer's -x face and the balance
pipe meets the lid's centre square face to face but with different cells:
blockMesh's mergePatchPairs joins them (polyhedral cells on the interfaces).

Patches: inlet (the duct's end), outlet (the mixer's floor), walls
holeWall coneWall cylinderWall lidWall mixerWall ductWall orificeWall
balancePipeWall (type wall: the DEM takes them as its walls), and the merge
pairs mixerSideMerge/ductEndMerge, lidCentreMerge/balanceEndMerge (empty
after the merge).

usage: tankMainLineMesh.py out key=value ...
  keys (lengths in metres): R H alpha rHole lHole cell dOrifice orificeCells
  Prints the geometry as 'key value' lines (read by the tutorial's Allrun)."""
import math
import sys

KEYS = ("R", "H", "alpha", "rHole", "lHole", "cell", "dOrifice", "orificeCells")


def fail(msg):
    sys.exit("tankMainLineMesh.py: " + msg)


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    out = sys.argv[1]
    p = {}
    for a in sys.argv[2:]:
        k, _, v = a.partition("=")
        if k not in KEYS:
            fail("unknown key '%s' (valid: %s)" % (k, " ".join(KEYS)))
        p[k] = float(v)
    missing = [k for k in KEYS if k not in p]
    if missing:
        fail("missing keys: %s" % " ".join(missing))
    R, H, alpha, rh, Lh, cell = (p[k] for k in ("R", "H", "alpha", "rHole", "lHole", "cell"))
    do, n_or = p["dOrifice"], int(p["orificeCells"])
    if not (R > rh > 0 and H > 0 and 0 < alpha < 90 and Lh > 0 and cell > 0):
        fail("need R > rHole > 0, H > 0, 0 < alpha < 90, lHole > 0, cell > 0 (the tutorial's caseParameters: "
             "tankDiameter, tankHeight, coneHalfAngle, holeDiameter, holeLength, cell)")
    a = rh                       # the mixer's and the duct's half-width
    ro = 0.5 * do
    b = ro / math.sqrt(2)        # the lattice's inner lines: the aperture's corners
    if not (0 < ro < 0.8 * a):
        fail("need 0 < dOrifice < 0.8 x the hole's diameter (caseParameters orificeDiameter %g m, holeDiameter "
             "%g m: the orifice sits in a duct as wide as the hole)" % (do, 2 * rh))
    if n_or < 4:
        fail("orificeCells (caseParameters) must be at least 4 (cells across the orifice), not %g" % p["orificeCells"])

    verts, vid = [], {}

    def V(key, xyz):
        if key not in vid:
            vid[key] = len(verts)
            verts.append(xyz)
        return vid[key]

    blocks = []   # (group, tag, [8 vertex ids], (n1 n2 n3), grading)
    arcs = {}     # (i, j) -> midpoint

    def arc(i, j, mid):
        arcs[(i, j)] = mid

    # ---------------- the tank column: levels bottom to top ----------------
    hc = (R - rh) / math.tan(math.radians(alpha))
    h_tr = 0.5 * a               # the mixer's top: square -> the hole's circle
    z_f = -Lh - h_tr - 2 * a     # the mixer's floor (the outlet)
    z_d = z_f + 2 * a            # the duct's top
    z_lid = hc + H
    # (z, shape, size, centre half-width, bow the centre square, wall patch of the layer below)
    levels = [(z_f, "square", a, 0.4 * a, False, None),
              (z_d, "square", a, 0.4 * a, False, "mixerWall"),
              (-Lh, "circle", rh, 0.35 * rh, True, "mixerWall"),
              (0.0, "circle", rh, 0.35 * rh, True, "holeWall"),
              (hc, "circle", R, 0.35 * R, True, "coneWall"),
              (z_lid, "circle", R, a, False, "cylinderWall")]
    if a >= 0.7 * R:
        fail("the balance pipe (%g m square, as wide as the hole) does not fit the lid of radius %g m "
             "(caseParameters tankDiameter x scale, holeDiameter)" % (2 * a, R))
    n = max(2, int(round(0.7 * R / cell)))
    nr = max(2, int(round(0.5 * R / cell)))
    for L, (z, shape, size, s, bow, _) in enumerate(levels):
        c = size / math.sqrt(2) if shape == "circle" else size
        for k, (x, y) in enumerate([(-s, -s), (s, -s), (s, s), (-s, s), (-c, -c), (c, -c), (c, c), (-c, c)]):
            V(("t", L, k), (x, y, z))
        if shape == "circle":
            for i, j, q in ((4, 5, (0, -size)), (5, 6, (size, 0)), (6, 7, (0, size)), (7, 4, (-size, 0))):
                arc(vid[("t", L, i)], vid[("t", L, j)], (q[0], q[1], z))
        if bow:
            qq = 1.0857 * s      # the centre square's edges bow outwards a little (0.38 r for s = 0.35 r)
            for i, j, q in ((0, 1, (0, -qq)), (1, 2, (qq, 0)), (2, 3, (0, qq)), (3, 0, (-qq, 0))):
                arc(vid[("t", L, i)], vid[("t", L, j)], (q[0], q[1], z))
    layer_nz = []
    for L in range(len(levels) - 1):
        z0, z1 = levels[L][0], levels[L + 1][0]
        if L == 0:
            nz = max(4, int(math.ceil(2 * a / (0.8 * a / n))))   # cells about as tall as the mixer's are wide
        elif L == 1:
            nz = max(2, int(math.ceil(h_tr / (0.8 * a / n))))
        else:
            nz = max(1, int(math.ceil((z1 - z0) / cell)))
        layer_nz.append(nz)
        t = lambda k: vid[("t", L, k)]
        u = lambda k: vid[("t", L + 1, k)]
        blocks.append(("tank", (L, "centre"), [t(0), t(1), t(2), t(3), u(0), u(1), u(2), u(3)], (n, n, nz), None))
        for side, (o1, o2, i2, i1) in zip(("-y", "+x", "+y", "-x"),
                                          ((4, 5, 1, 0), (5, 6, 2, 1), (6, 7, 3, 2), (7, 4, 0, 3))):
            blocks.append(("tank", (L, side), [t(o1), t(o2), t(i2), t(i1), u(o1), u(o2), u(i2), u(i1)],
                           (n, nr, nz), None))

    # ---------------- the main line: x stations from the inlet to the mixer ----------------
    gap = 0.25 * a
    t_o = max(0.1 * do, 5e-4)            # the orifice plate's thickness
    x_mix = -a
    x_od = x_mix - 0.5 * a               # the plate's downstream face
    x_ou = x_od - t_o                    # its upstream face
    x_t1 = -R - gap                      # the tee (the balance pipe's riser) ...
    x_t0 = x_t1 - 2 * a
    x_in = x_t0 - 2 * a                  # ... and the inlet
    if x_t1 > x_ou - 2 * do:
        fail("no room for the orifice between the tank (radius %g m) and the mixer: a larger tankDiameter x scale "
             "or a smaller orificeDiameter (caseParameters)" % R)
    X = [x_in, x_t0, x_t1, x_ou, x_od, x_mix]
    zc = z_f + a
    ylines = [-a, -b, b, a]
    zlines = [zc - a, zc - b, zc + b, zc + a]
    m2 = max(2, int(round(n_or / math.sqrt(2))))     # cells across the aperture's inner square
    m1 = max(2, int(round(m2 * (a - b) / (2 * b) * 0.6)))
    cy = [m1, m2, m1]
    gy = [1 / 3.0, 1, 3.0]                           # finer towards the aperture
    dx_or = 2 * b / m2
    nx = [max(2, int(round(2 * a / cell * 2))), max(2, int(round(2 * a / cell * 2))),
          max(4, int(math.ceil((x_ou - x_t1) / (2.5 * dx_or)))), max(1, int(round(t_o / dx_or))),
          max(3, int(math.ceil((x_mix - x_od) / (1.5 * dx_or))))]
    gx = [1, 1, 0.25, 1, 3.0]
    for ix, x in enumerate(X):
        for iy, y in enumerate(ylines):
            for iz, z in enumerate(zlines):
                V(("d", ix, iy, iz), (x, y, z))
        if ix in (3, 4):                              # the aperture: a circle of radius ro
            d = lambda iy, iz: vid[("d", ix, iy, iz)]
            arc(d(1, 1), d(2, 1), (x, 0, zc - ro))
            arc(d(2, 1), d(2, 2), (x, ro, zc))
            arc(d(2, 2), d(1, 2), (x, 0, zc + ro))
            arc(d(1, 2), d(1, 1), (x, -ro, zc))
    for k in range(5):
        for iy in range(3):
            for iz in range(3):
                if k == 3 and (iy, iz) != (1, 1):
                    continue                          # the plate
                d = lambda i, j, l: vid[("d", k + i, iy + j, iz + l)]
                blocks.append(("duct", (k, iy, iz),
                               [d(0, 0, 0), d(1, 0, 0), d(1, 1, 0), d(0, 1, 0),
                                d(0, 0, 1), d(1, 0, 1), d(1, 1, 1), d(0, 1, 1)],
                               (nx[k], cy[iy], cy[iz]), (gx[k], gy[iy], gy[iz])))

    # ---------------- the balance pipe: riser, over the lid, down into it ----------------
    z_h0 = z_lid + a
    z_h1 = z_h0 + 2 * a
    XB = [x_t0, x_t1, -a, a]
    for jx, x in enumerate(XB):
        for iy, y in enumerate(ylines):
            for jz, z in enumerate((z_lid, z_h0, z_h1)):
                if jx >= 2 or jz >= 1:
                    V(("b", jx, iy, jz), (x, y, z))
    n_bz = max(3, int(round(2 * a / cell * 2)))
    n_rise = max(4, int(math.ceil((z_h0 - z_d) / cell)))
    n_h = max(2, int(math.ceil((-a - x_t1) / cell)))
    n_c2 = max(2, int(round(2 * a / cell * 2)))
    n_dl = max(2, int(math.ceil(a / (0.5 * cell))))
    for iy in range(3):
        b_ = lambda jx, j, jz: vid[("b", jx, iy + j, jz)]
        d_ = lambda ix, j: vid[("d", ix, iy + j, 3)]
        # riser: on the duct's top over the tee
        blocks.append(("balance", ("riser", iy), [d_(1, 0), d_(2, 0), d_(2, 1), d_(1, 1),
                                                 b_(0, 0, 1), b_(1, 0, 1), b_(1, 1, 1), b_(0, 1, 1)],
                       (nx[1], cy[iy], n_rise), (1, gy[iy], 1)))
        for j0, cnt, tag in ((0, nx[1], "corner1"), (1, n_h, "horizontal"), (2, n_c2, "corner2")):
            blocks.append(("balance", (tag, iy), [b_(j0, 0, 1), b_(j0 + 1, 0, 1), b_(j0 + 1, 1, 1), b_(j0, 1, 1),
                                                  b_(j0, 0, 2), b_(j0 + 1, 0, 2), b_(j0 + 1, 1, 2), b_(j0, 1, 2)],
                           (cnt, cy[iy], n_bz), (1, gy[iy], 1)))
        blocks.append(("balance", ("downleg", iy), [b_(2, 0, 0), b_(3, 0, 0), b_(3, 1, 0), b_(2, 1, 0),
                                                   b_(2, 0, 1), b_(3, 0, 1), b_(3, 1, 1), b_(2, 1, 1)],
                       (n_c2, cy[iy], n_dl), (1, gy[iy], 1)))

    # ---------------- boundary faces: block faces used once ----------------
    hexFaces = ((0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7))
    count = {}
    for bl in blocks:
        for f in hexFaces:
            key = frozenset(bl[2][i] for i in f)
            count[key] = count.get(key, 0) + 1
    patches = {k: [] for k in ("inlet", "outlet", "holeWall", "coneWall", "cylinderWall", "lidWall", "mixerWall",
                               "ductWall", "orificeWall", "balancePipeWall", "mixerSideMerge", "ductEndMerge",
                               "lidCentreMerge", "balanceEndMerge")}
    eps = 1e-9 + 1e-6 * a

    def near(u, v):
        return abs(u - v) < eps

    for group, tag, vs, _, _ in blocks:
        for fi, f in enumerate(hexFaces):
            fv = [vs[i] for i in f]
            if count[frozenset(fv)] != 1:
                continue
            cx = sum(verts[i][0] for i in fv) / 4
            cz = sum(verts[i][2] for i in fv) / 4
            if group == "tank":
                L, part = tag
                if fi == 4 and L == 0:
                    name = "outlet"
                elif fi == 5:
                    name = "lidCentreMerge" if part == "centre" else "lidWall"
                else:
                    name = "mixerSideMerge" if (L == 0 and part == "-x") else levels[L + 1][5]
            elif group == "duct":
                if near(cx, x_in):
                    name = "inlet"
                elif near(cx, x_mix):
                    name = "ductEndMerge"
                elif tag[0] == 3 or near(cx, x_ou) or near(cx, x_od):
                    name = "orificeWall"
                else:
                    name = "ductWall"
            else:
                name = "balanceEndMerge" if (tag[0] == "downleg" and near(cz, z_lid)) else "balancePipeWall"
            patches[name].append(fv)
    expect = {"mixerSideMerge": 1, "ductEndMerge": 9, "lidCentreMerge": 1, "balanceEndMerge": 3, "inlet": 9,
              "outlet": 5}
    for k, v in expect.items():
        if len(patches[k]) != v:
            fail("internal: patch %s has %d block faces, expected %d" % (k, len(patches[k]), v))

    with open(out, "w") as f:
        f.write("/* generated by bin/tankMainLineMesh.py %s */\n" % " ".join(sys.argv[2:]))
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n\n")
        f.write("scale 1;\n\nvertices\n(\n")
        for v in verts:
            f.write("    (%.9g %.9g %.9g)\n" % v)
        f.write(");\n\nblocks\n(\n")
        for group, tag, vs, cells, grading in blocks:
            g = grading or (1, 1, 1)
            f.write("    hex (%s) %s (%d %d %d) simpleGrading (%.6g %.6g %.6g)\n"
                    % (" ".join(map(str, vs)), group, *cells, *g))
        f.write(");\n\nedges\n(\n")
        for (i, j), m in arcs.items():
            f.write("    arc %d %d (%.9g %.9g %.9g)\n" % (i, j, *m))
        f.write(");\n\nboundary\n(\n")
        for name, fl in patches.items():
            kind = "wall" if name.endswith("Wall") else "patch"
            f.write("    %s\n    {\n        type %s;\n        faces\n        (\n" % (name, kind))
            for q in fl:
                f.write("            (%d %d %d %d)\n" % tuple(q))
            f.write("        );\n    }\n")
        f.write(");\n\nmergePatchPairs\n(\n    (mixerSideMerge ductEndMerge)\n"
                "    (lidCentreMerge balanceEndMerge)\n);\n")
    # heights of rows of cell centres (the layers are flat and uniform):
    # pressure cuts there see cells whose centres lie on the cut
    dz = [(levels[L + 1][0] - levels[L][0]) / layer_nz[L] for L in range(len(layer_nz))]
    cuts = dict(cutTankTopZ=z_lid - 0.5 * dz[4], cutHoleZ=-Lh + 0.5 * dz[2],
                cutMixerZ=z_f + (layer_nz[0] // 2 + 0.5) * dz[0])
    geo = dict(coneTop=hc, lid=z_lid, mixerFloor=z_f, ductTop=z_d, mixerHalfWidth=a, orificeCentreZ=zc,
               orificeUpstreamX=x_ou, orificeDownstreamX=x_od, teeX0=x_t0, teeX1=x_t1, inletX=x_in,
               balanceZ0=z_h0, balanceZ1=z_h1, orificeCellSize=dx_or, holeCellSize=0.7 * rh / n,
               mixerCellSize=0.8 * a / n, tankCellSize=0.7 * R / n, blocks=len(blocks), **cuts)
    for k, v in geo.items():
        print("%s %.6g" % (k, v))


if __name__ == "__main__":
    main()
