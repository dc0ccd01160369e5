#!/bin/bash
# Particles cannot leave the mesh unnoticed, and outlets are planes:
# - an injection region inside the mesh's bounds but partly outside the tank
#   is refused with the count placed outside (13 of 20 fell outside, exit 0);
# - with the walls turned into plain patches the particles that fall through
#   stop the run, naming them (40 of 50 were counted "in the domain");
# - coupled (settlingSphere): a sphere that leaves through a plain patch
#   stops the run (it fell on with no drag and no message);
# - an outlet on a curved patch is refused (its box removed every particle),
#   and so is a tilted one (its axis-aligned box would reach into the tank).
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
. "$top/tests/settlingSphereCase.lib"
base="$work/base"
dryHopperCase "$base" 50 0.6 && sed -i 's/openAt 0.5;/openAt 0.1;/' "$base/constant/demProperties" \
    || { echo "FAIL preparing the base case"; exit 1; }
P=constant/demProperties
fails=0

# stops name case edit firstStepOk regex...: the run exits non-zero with
# every regex in its log (firstStepOk: whether time steps may come first)
stops() {
    local name="$1" c="$2" edit="$3" stepsOk="$4"; shift 4
    ( cd "$c" && eval "$edit" )
    ( cd "$c" && timeout 300 wetDEMFoam > log 2>&1 )
    local st=$? ok=1
    [ $st = 0 ] && ok=0
    grep -q '^End' "$c/log" && ok=0
    [ "$stepsOk" = no ] && grep -q '^DEM: t = ' "$c/log" && ok=0
    for re in "$@"; do
        grep -Eq "$re" "$c/log" || { ok=0; echo "    missing in the log: $re"; }
    done
    if [ $ok = 1 ]; then
        echo "PASS $name (exit $st): $(grep -E -m1 "${@: -1}" "$c/log" | sed 's/^ *//' | cut -c1-170)"
    else
        echo "FAIL $name (exit $st)"; sed 's/^/    | /' "$c/log" | tail -15; fails=$((fails + 1))
    fi
}

cp -r "$base" "$work/regionBeyondTheTank"
stops regionBeyondTheTank "$work/regionBeyondTheTank" \
    "sed -i 's/count       50;/count       20;/; s/base (0 0 0.0285); axis (0 0 1); radius 0.0385; length 0.138;/base (0 0 0.002); axis (0 0 1); radius 0.0385; length 0.06;/' $P" no \
    'demProperties' 'Injection bed .* placed [0-9]+ of 20 particles outside the mesh'

cp -r "$base" "$work/wallsAsPatches"
stops wallsAsPatches "$work/wallsAsPatches" \
    "sed -i 's/type            wall;/type            patch;/' constant/polyMesh/boundary && sed -i 's/\".\\*Wall|lid\"/\"none\"/' $P" yes \
    'patch coneWall \(type patch\) is neither a wall nor an outlet' \
    'particle id [0-9]+ at .* the nearest boundary patch is (cone|hole|cylinder)Wall \(type patch' \
    '[0-9]+ of 50 particles have left the mesh other than through an outlet'

c="$work/coupledSphere"
settlingSphereCase "$c" || { echo "FAIL preparing settlingSphere"; exit 1; }
stops coupledSphereThroughAPatch "$c" \
    "sed -i 's/type wall;/type patch;/' system/blockMeshDict && blockMesh > log.blockMesh 2>&1 && sed -i 's/min (0.022 0.022 0.378); max (0.026 0.026 0.382);/min (0.022 0.022 0.002); max (0.026 0.026 0.006);/' $P && sed -i 's/^endTime .*/endTime 0.1;/' system/controlDict" yes \
    'particle id 0 at .* the nearest boundary patch is walls \(type patch' \
    '1 of 1 particles have left the mesh other than through an outlet'

cp -r "$base" "$work/curvedOutlet"
stops curvedOutlet "$work/curvedOutlet" \
    "sed -i 's/outlets         (outlet);/outlets         (outlet cylinderWall);/' $P" no \
    'demProperties' 'Outlet patch cylinderWall .* is not planar'

# a planar outlet tilted by 30 deg (the whole tank rotated): its axis-aligned
# removal box would reach into the tank
cp -r "$base" "$work/tiltedOutlet"
stops tiltedOutlet "$work/tiltedOutlet" \
    "transformPoints -rollPitchYaw '(0 30 0)' > log.transformPoints 2>&1 && sed -i 's/count       50;/count       5;/; s/region      { type cylinder; base (0 0 0.0285); axis (0 0 1); radius 0.0385; length 0.138; }/region { type box; min (-0.005 -0.005 0.05); max (0.005 0.005 0.06); }/' $P" no \
    'demProperties' 'Outlet patch outlet .* is planar but tilted'

echo "particlesOutsideMesh: $fails failed"
[ $fails = 0 ]
