#!/bin/bash
# Particles in paraFoam: at each write time the particles are also an
# OpenFOAM cloud, <time>/lagrangian/particles (positions in both of
# OpenFOAM's forms, d, U, omega, force, coordination, id, tag, liquid), which
# foamToVTK converts and VTK's OpenFOAM reader (ParaView's, with python3-vtk9)
# reads together with the mesh (it reads the fields as float32: d within 1e-6
# relative of 2 mm). `output { lagrangian no; }` writes none.
# dryHopper with 300 particles, the gate open at 0.05 s, written at 0.05, 0.1.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
fails=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
c="$work/case"
dryHopperCase "$c" 300 0.1 0.05 && sed -i 's/openAt 0.5;/openAt 0.05;/' "$c/constant/demProperties" \
    || { echo "FAIL preparing the case"; exit 1; }
( cd "$c" && wetDEMFoam > log 2>&1 ) || { fail "the run"; tail "$c/log"; exit 1; }
inside=$(grep -v '^#' "$c/postProcessing/dem/0/demStatistics.dat" | tail -1 | awk '{print $2}')
cloud="$c/0.1/lagrangian/particles"
missing=""
for f in positions coordinates d U omega force coordination id tag liquid; do
    [ -f "$cloud/$f" ] || missing="$missing $f"
done
n=$(sed -n '/^[0-9][0-9]*$/{p;q}' "$cloud/positions" 2>/dev/null)
if [ -z "$missing" ] && [ "$n" = "$inside" ]; then
    pass "0.1/lagrangian/particles holds the $n particles in the domain (demStatistics: $inside) with positions, coordinates and 8 fields"
else
    fail "the cloud at 0.1: missing:${missing:- none}, $n particles against $inside in the domain"
fi

( cd "$c" && foamToVTK -latestTime > log.foamToVTK 2>&1 )
vtp=$(ls "$c"/VTK/lagrangian/particles/particles_*.vtp 2>/dev/null | tail -1)
np=$([ -n "$vtp" ] && grep -oE "NumberOfPoints=[\"'][0-9]+" "$vtp" | head -1 | grep -oE '[0-9]+$')
if [ -n "$vtp" ] && [ "$np" = "$inside" ]; then
    pass "foamToVTK converts the cloud: $(basename "$vtp") with $np points"
else
    fail "foamToVTK: ${vtp:-no lagrangian file}, ${np:-no} points against $inside"; tail -5 "$c/log.foamToVTK"
fi

if /usr/bin/python3 -c 'import vtk' 2>/dev/null; then
    touch "$c/case.foam"
    if /usr/bin/python3 - "$c/case.foam" "$inside" <<'PY'
import sys
import vtk
r = vtk.vtkOpenFOAMReader()
r.SetFileName(sys.argv[1])
r.UpdateInformation()
r.SetTimeValue(0.1)
for i in range(r.GetNumberOfPatchArrays()):
    r.SetPatchArrayStatus(r.GetPatchArrayName(i), 1)
for i in range(r.GetNumberOfLagrangianArrays()):
    r.SetLagrangianArrayStatus(r.GetLagrangianArrayName(i), 1)
r.Update()
found = {}
it = r.GetOutput().NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    found[it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())] = it.GetCurrentDataObject()
    it.GoToNextItem()
cells = found["internalMesh"].GetNumberOfCells()
p = found["particles"]
d = p.GetPointData().GetArray("d")
dmin, dmax = d.GetRange()
ok = p.GetNumberOfPoints() == int(sys.argv[2]) and cells > 0 and abs(dmin / 2e-3 - 1) < 1e-6 and abs(dmax / 2e-3 - 1) < 1e-6
print("%s VTK's OpenFOAM reader at t = 0.1: the mesh (%d cells) and the cloud (%d particles, d %.4g-%.4g m, %d arrays)"
      % ("PASS" if ok else "FAIL", cells, p.GetNumberOfPoints(), dmin, dmax, p.GetPointData().GetNumberOfArrays()))
sys.exit(0 if ok else 1)
PY
    then :; else fails=$((fails + 1)); fi
else
    echo "SKIP VTK's OpenFOAM reader: /usr/bin/python3 has no vtk (Debian's python3-vtk9, which libvtk9-dev brings)"
fi

c2="$work/off"
dryHopperCase "$c2" 300 0.1 0.05 && sed -i 's/openAt 0.5;/openAt 0.05;/; s/massFlowWindow  0.05;/massFlowWindow 0.05; lagrangian no;/' "$c2/constant/demProperties" \
    && ( cd "$c2" && wetDEMFoam > log 2>&1 )
if [ $? = 0 ] && [ ! -e "$c2/0.1/lagrangian" ] && [ -f "$c2/VTK/particles/particles_0.1.vtp" ]; then
    pass "output { lagrangian no; }: no lagrangian folder, the .vtp series as before"
else
    fail "lagrangian no"; tail -5 "$c2/log"
fi
echo "paraFoamParticles: $fails failed"
[ $fails = 0 ]
