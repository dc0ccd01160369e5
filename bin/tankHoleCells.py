#!/usr/bin/python3
"""The tank of bin/tankMesh.py: are the feeding hole's cells large enough for the particles?

The fluid fraction eps of a cell is floored at epsMin (constant/couplingProperties).
A cell of volume V_c that holds one whole particle of volume V_p has
eps = 1 - V_p/V_c, below epsMin when V_c < V_p/(1 - epsMin) (1.43 V_p at
epsMin 0.3): one particle can then floor the cell, the floor adds fluid
volume that the particles take, and the discharge depends on the mesh
(tutorials/tankFeeding/README.md, "Hole cells smaller than a grain": 4 mm
grains in the 18 mm hole, cells of 0.52-1.13 particle volumes at cell 0.008,
eps floored in 1766 of 2000 steps and 0.140 kg/s; 2.8-4.1 at cell 0.016,
never floored, 0.110 kg/s).
This script warns; the run goes on.

usage: tankHoleCells.py particleDiameter holeRadius holeLength
  in the case, after blockMesh (tankFeeding's Allrun); lengths in metres; reads
  constant/couplingProperties (epsMin) and the mesh's cell volumes and centres
  (the hole: r < holeRadius, -holeLength < z < 0). Prints one line, and a
  warning (to stderr as well) when the smallest hole cell is below the bound.
  Exit status 0 unless an input is missing or unreadable.
"""
import math
import os
import re
import subprocess
import sys


def fail(msg):
    sys.exit("tankHoleCells.py: error: " + msg)


def eps_min():
    try:
        s = open("constant/couplingProperties").read()
    except OSError as e:
        fail("cannot read constant/couplingProperties (%s)" % e)
    s = re.sub(r"//.*", "", s)
    m = re.search(r"^\s*epsMin\s+([^;\s]+)\s*;", s, re.M)
    return float(m.group(1)) if m else 0.05    # the solver's default (couplingProperties.C)


def internal_field(path, vector=False):
    try:
        s = open(path).read()
    except OSError as e:
        fail("cannot read %s (%s)" % (path, e))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", s)
    if not m:
        fail("%s: no nonuniform internalField" % path)
    n = int(m.group(1))
    body = s[m.end():]
    if vector:
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    return [float(x) for x in body.split(None, n)[:n]]


if len(sys.argv) != 4:
    fail("usage: tankHoleCells.py particleDiameter holeRadius holeLength (see the file's head)")
try:
    d, rh, lh = (float(x) for x in sys.argv[1:4])
except ValueError:
    fail("particleDiameter holeRadius holeLength must be numbers, not %s" % " ".join(sys.argv[1:4]))
if not (d > 0 and rh > 0 and lh > 0):
    fail("particleDiameter, holeRadius and holeLength must be > 0 (got %s)" % " ".join(sys.argv[1:4]))
emin = eps_min()
vp = math.pi / 6 * d**3
bound = 1 / (1 - emin)

# the cell volumes and centres of the mesh, written into 0/ and removed again
for fo in ("writeCellVolumes", "writeCellCentres"):
    r = subprocess.run(["postProcess", "-func", fo, "-time", "0"], capture_output=True, text=True)
    if r.returncode != 0:
        fail("postProcess -func %s failed:\n%s" % (fo, (r.stdout + r.stderr)[-2000:]))
try:
    vol = internal_field("0/V")
    cen = internal_field("0/C", vector=True)
finally:
    for f in ("V", "C", "Cx", "Cy", "Cz"):
        if os.path.exists("0/" + f):
            os.remove("0/" + f)
if len(vol) != len(cen):
    fail("0/V and 0/C differ in length")
hole = [v for v, c in zip(vol, cen) if -lh < c[2] < 0 and math.hypot(c[0], c[1]) < rh]
if not hole:
    fail("no cell centre in the hole (r < %g m, %g m < z < 0)" % (rh, -lh))
lo, hi = min(hole) / vp, max(hole) / vp
print("tankHoleCells.py: %d cells in the hole, %.3g-%.3g m3 = %.2f-%.2f particle volumes "
      "(particleDiameter %g m); one particle floors a cell below 1/(1 - epsMin) = %.2f (epsMin %g)"
      % (len(hole), min(hole), max(hole), lo, hi, d, bound, emin))
if lo < bound:
    msg = ("tankHoleCells.py: warning: the feeding hole's smallest cells hold %.2f particle "
           "volumes, below 1/(1 - epsMin) = %.2f (epsMin %g in constant/couplingProperties): one "
           "particle can take such a cell's fluid fraction below epsMin, where it is floored, and "
           "the discharge depends on the mesh (tutorials/tankFeeding/README.md, \"Hole cells "
           "smaller than a grain\"). The hole's cells grow with cell and holeDiameter, the "
           "particle volume with particleDiameter (caseParameters or key=value); allowed without "
           "this warning: hole cells of at least %.2f particle volumes" % (lo, bound, emin, bound))
    print(msg)
    print(msg, file=sys.stderr)
