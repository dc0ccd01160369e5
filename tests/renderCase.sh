#!/bin/bash
# A picture tested in a real viewer: bin/renderCase.py renders a written time
# of dryHopper (3000 particles settled in the cone) through VTK's OpenFOAM
# reader under xvfb-run, and the picture shows the bed: at the pixels of the
# particles in the section's slab (from their positions) the image has the
# colour map's saturated colours, and above the bed, inside the tank, it has
# none. Needs Debian's xvfb and python3-vtk9 (bin/setup installs them).
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
command -v xvfb-run > /dev/null || { echo "FAIL xvfb-run missing (Debian's xvfb: bin/setup installs it)"; exit 1; }
/usr/bin/python3 -c 'import vtk' 2> /dev/null || { echo "FAIL /usr/bin/python3 has no vtk (Debian's python3-vtk9)"; exit 1; }
c="$work/case"
dryHopperCase "$c" 3000 0.3 0.3 && sed -i 's/openAt 0.5;/openAt 0.3;/' "$c/constant/demProperties" \
    && ( cd "$c" && wetDEMFoam > log 2>&1 ) || { echo "FAIL the run"; tail "$c/log"; exit 1; }
xvfb-run -a "$top/bin/renderCase.py" "$c" --out "$work/render.png" > "$work/render.log" 2>&1 \
    || { echo "FAIL renderCase.py"; cat "$work/render.log"; exit 1; }
/usr/bin/python3 - "$work/render.png" "$c/VTK/particles/particles_0.3.vtp" "$work/render.log" <<'PY'
import sys
import vtk
png, vtp, log = sys.argv[1:4]
view = [l.split()[1:] for l in open(log) if l.startswith("view ")][0]
x0, x1, z0, z1 = map(float, view[:4])
W, H = map(int, view[4:])
img = vtk.vtkPNGReader(); img.SetFileName(png); img.Update()
im = img.GetOutput()
sc = im.GetPointData().GetScalars()
nx, ny, _ = im.GetDimensions()
assert (nx, ny) == (W, H), (nx, ny, W, H)

def rgb(col, row):
    return sc.GetTuple(row * nx + col)[:3]

def coloured(c):
    return max(c) - min(c) > 60     # the colour map's hues; the section and background are grey

def pixel(x, z):
    return int((x - x0) / (x1 - x0) * W), int((z - z0) / (z1 - z0) * H)

r = vtk.vtkXMLPolyDataReader(); r.SetFileName(vtp); r.Update()
p = r.GetOutput()
pts = p.GetPoints()
d = p.GetPointData().GetArray("diameter").GetValue(0)
inside = [pts.GetPoint(k) for k in range(p.GetNumberOfPoints()) if abs(pts.GetPoint(k)[1]) < 0.5 * d]
hits = sum(coloured(rgb(*pixel(x[0], x[2]))) for x in inside)
top = max(x[2] for x in inside)
above = [rgb(*pixel(x, z)) for x in (-0.02, 0.0, 0.02) for z in (top + 0.02, top + 0.05, top + 0.08)]
ncol = sum(coloured(sc.GetTuple(k)[:3]) for k in range(nx * ny))
ok_bed = hits >= 0.95 * len(inside) and len(inside) > 100
ok_above = not any(coloured(c) for c in above)
print("%s the bed in the picture: %d of %d particle centres of the slab on particle-coloured pixels (at least 95 %%); %d coloured pixels of %d"
      % ("PASS" if ok_bed else "FAIL", hits, len(inside), ncol, nx * ny))
print("%s above the bed (z = top + 20-80 mm, 9 points inside the tank): no particle colour" % ("PASS" if ok_above else "FAIL"))
sys.exit(0 if ok_bed and ok_above else 1)
PY
st=$?
echo "renderCase: $(head -1 "$work/render.log")"
exit $st
