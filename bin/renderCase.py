#!/usr/bin/python3
"""Render a written time of a wetDEMFoam case to PNG, the way the paper's Fig. 3 shows the
tank: a vertical section through the middle of the domain (normal to y; drawn at the back of
the particles' slab, so that it hides none of them), the fluid's field on that plane in greys (|U| by default; none in a DEM-only case) and the particles whose centres
lie within a slab of the plane, as spheres coloured by their speed |v| (blue slow, red fast).

It reads the case as ParaView does, with VTK's OpenFOAM reader (the mesh, the fields and the
particles' cloud <time>/lagrangian/particles), so a picture that shows the particles is also a
check that paraFoam shows them. Needs VTK's Python bindings (Debian: python3-vtk9) and an X
display for the OpenGL context: run it under xvfb-run (Debian: xvfb) on a machine without one.

usage: renderCase.py CASE [--time T] [--field U] [--slab D] [--width W] [--out FILE]
  --time    the time to show: the written time nearest to it that holds the particles
            (default: the latest)
  --field   the fluid field on the section (default U; 'none' for the mesh's outline only)
  --slab    half-thickness of the slab of particles shown [m] (default: 2 particle diameters)
  --width   image width in pixels (default 900); the height follows the domain's aspect
  --out     the PNG (default CASE/VTK/render_<time>.png)
Prints one line 'view x0 x1 z0 z1 W H': the image's pixel column c of a point x is
(x - x0)/(x1 - x0) W, its row from the bottom (z - z0)/(z1 - z0) H (parallel projection).
"""
import argparse
import os
import sys

import vtk

BACKGROUND = (1.0, 1.0, 1.0)


def read_case(case, time):
    marker = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".foam")
    if not os.path.exists(marker):
        open(marker, "w").close()       # the reader opens a case through an (empty) .foam file
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(marker)
    r.UpdateInformation()
    times = r.GetTimeValues()
    values = [times.GetValue(k) for k in range(times.GetNumberOfTuples())] if times else []
    if not values:
        sys.exit("renderCase.py: %s has no written time" % case)
    # the times that hold the particles' cloud (particleWriteEvery may thin them), if any
    clouds = []
    for name in os.listdir(case):
        try:
            v = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name, "lagrangian", "particles")):
            clouds.append(v)
    pool = [v for v in values if any(abs(v - c) <= 1e-9 * max(1.0, abs(c)) for c in clouds)] or values
    t = pool[-1] if time is None else min(pool, key=lambda v: abs(v - time))
    r.SetTimeValue(t)
    for i in range(r.GetNumberOfPatchArrays()):
        name = r.GetPatchArrayName(i)
        r.SetPatchArrayStatus(name, 1 if name == "internalMesh" or name.startswith("lagrangian/") else 0)
    for i in range(r.GetNumberOfLagrangianArrays()):
        r.SetLagrangianArrayStatus(r.GetLagrangianArrayName(i), 1)
    r.CreateCellToPointOn()
    r.Update()
    blocks = {}
    it = r.GetOutput().NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        blocks[it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())] = it.GetCurrentDataObject()
        it.GoToNextItem()
    if "internalMesh" not in blocks:
        sys.exit("renderCase.py: no mesh in %s" % case)
    return t, blocks["internalMesh"], blocks.get("particles")


def lookup(lo, hi, grey=False):
    """The particles' speed in hues, blue (slow) to red (fast); the fluid's field in greys,
    light (slow) to dark (fast), so that colour means particles."""
    lut = vtk.vtkLookupTable()
    if grey:
        lut.SetHueRange(0.0, 0.0)
        lut.SetSaturationRange(0.0, 0.0)
        lut.SetValueRange(0.9, 0.3)
    else:
        lut.SetHueRange(0.667, 0.0)
    lut.SetTableRange(lo, max(hi, lo + 1e-12))
    lut.Build()
    return lut


def section(mesh, field, y):
    plane = vtk.vtkPlane()
    plane.SetOrigin(0, y, 0)
    plane.SetNormal(0, 1, 0)
    cut = vtk.vtkCutter()
    cut.SetInputData(mesh)
    cut.SetCutFunction(plane)
    cut.Update()
    out = cut.GetOutput()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(out)
    arr = out.GetPointData().GetArray(field) if field != "none" else None
    if arr is not None:
        mag = vtk.vtkArrayCalculator()
        mag.SetInputData(out)
        mag.AddVectorArrayName(field) if arr.GetNumberOfComponents() == 3 else mag.AddScalarArrayName(field)
        mag.SetFunction("mag(%s)" % field if arr.GetNumberOfComponents() == 3 else field)
        mag.SetResultArrayName("shown")
        mag.Update()
        shown = mag.GetOutput()
        lo, hi = shown.GetPointData().GetArray("shown").GetRange()
        mapper.SetInputData(shown)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray("shown")
        mapper.SetLookupTable(lookup(lo, hi, grey=True))
        mapper.SetScalarRange(lo, max(hi, lo + 1e-12))
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    if arr is None:
        actor.GetProperty().SetColor(0.85, 0.85, 0.85)
    return actor


def particles_in_slab(cloud, y, slab):
    pts = cloud.GetPoints()
    d = cloud.GetPointData().GetArray("d")
    U = cloud.GetPointData().GetArray("U")
    keep = vtk.vtkPoints()
    speed = vtk.vtkDoubleArray()
    speed.SetName("speed")
    diam = vtk.vtkDoubleArray()
    diam.SetName("d")
    dmean = sum(d.GetValue(k) for k in range(d.GetNumberOfTuples())) / max(d.GetNumberOfTuples(), 1)
    half = slab if slab is not None else 2 * dmean
    for k in range(cloud.GetNumberOfPoints()):
        x = pts.GetPoint(k)
        if abs(x[1] - y) <= half:
            keep.InsertNextPoint(x)
            u = U.GetTuple3(k)
            speed.InsertNextValue((u[0] ** 2 + u[1] ** 2 + u[2] ** 2) ** 0.5)
            diam.InsertNextValue(d.GetValue(k))
    poly = vtk.vtkPolyData()
    poly.SetPoints(keep)
    poly.GetPointData().AddArray(speed)
    poly.GetPointData().AddArray(diam)
    poly.GetPointData().SetActiveScalars("d")
    sphere = vtk.vtkSphereSource()
    sphere.SetRadius(0.5)              # scaled by d: a sphere of diameter d
    sphere.SetThetaResolution(12)
    sphere.SetPhiResolution(8)
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(poly)
    glyph.SetSourceConnection(sphere.GetOutputPort())
    glyph.SetScaleModeToScaleByScalar()
    glyph.SetScaleFactor(1.0)
    glyph.SetColorModeToColorByScalar()
    glyph.SetInputArrayToProcess(0, 0, 0, 0, "d")       # scale
    glyph.SetInputArrayToProcess(3, 0, 0, 0, "speed")   # colour
    glyph.Update()
    lo, hi = speed.GetRange() if keep.GetNumberOfPoints() else (0.0, 1.0)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(glyph.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("speed")
    mapper.SetLookupTable(lookup(lo, hi))
    mapper.SetScalarRange(lo, max(hi, lo + 1e-12))
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    return actor, keep.GetNumberOfPoints(), (lo, hi), half


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("--time", type=float)
    ap.add_argument("--field", default="U")
    ap.add_argument("--slab", type=float)
    ap.add_argument("--width", type=int, default=900)
    ap.add_argument("--out")
    a = ap.parse_args()
    t, mesh, cloud = read_case(a.case, a.time)
    x0, x1, y0, y1, z0, z1 = mesh.GetBounds()
    pad = 0.03 * max(x1 - x0, z1 - z0)
    x0, x1, z0, z1 = x0 - pad, x1 + pad, z0 - pad, z1 + pad
    ymid = 0.5 * (y0 + y1)
    W = a.width
    H = max(1, int(round(W * (z1 - z0) / (x1 - x0))))

    ren = vtk.vtkRenderer()
    ren.SetBackground(*BACKGROUND)
    shown, srange, half = 0, (0.0, 0.0), 0.0
    if cloud is not None and cloud.GetNumberOfPoints():
        actor, shown, srange, half = particles_in_slab(cloud, ymid, a.slab)
        ren.AddActor(actor)
    # the section at the back of the slab (seen from -y), so that it hides none of its particles
    ren.AddActor(section(mesh, a.field, ymid + half))
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetFocalPoint(0.5 * (x0 + x1), ymid, 0.5 * (z0 + z1))
    cam.SetPosition(0.5 * (x0 + x1), ymid - 10 * (z1 - z0), 0.5 * (z0 + z1))
    cam.SetViewUp(0, 0, 1)
    cam.SetParallelScale(0.5 * (z1 - z0))
    ren.ResetCameraClippingRange()
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(W, H)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.Update()
    out = a.out or os.path.join(a.case, "VTK", "render_%g.png" % t)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    png = vtk.vtkPNGWriter()
    png.SetFileName(out)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
    print("renderCase.py: t = %g s, %d particles in the slab (|v| %.3g-%.3g m/s), section coloured by %s -> %s"
          % (t, shown, srange[0], srange[1], a.field, out))
    print("view %.9g %.9g %.9g %.9g %d %d" % (x0, x1, z0, z1, W, H))


if __name__ == "__main__":
    main()
