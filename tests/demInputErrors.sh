#!/bin/bash
# Bad constant/demProperties input stops wetDEMFoam before the first time
# step with a message naming the file, the keyword and what is allowed.
# Each check runs a copy of tutorials/dryHopper (a few particles) with one defect.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
base="$work/base"
dryHopperCase "$base" 50 0.6 || { echo "FAIL preparing the base case"; exit 1; }

firstStep='^DEM: t = '
. "$top/tests/inputCheck.lib"
P=constant/demProperties

check unknownTangential "sed -i 's/tangential  hertzMindlin;/tangential  hertzMindlinn;/' $P" \
    'demProperties' 'hertzMindlinn' 'mindlinDeresiewicz'
check unknownNormal     "sed -i 's/normal      hertz;/normal      hooke;/' $P" 'demProperties' 'hooke' 'linear'
check negativeDiameter  "sed -i 's/distribution constant; d 2e-3;/distribution constant; d -2e-3;/' $P" \
    'demProperties' 'Keyword d = -0.002' 'allowed is'
check negativeFriction  "sed -i 's/(steel steel); friction 0.3;/(steel steel); friction -0.1;/' $P" \
    'demProperties' 'friction = -0.1' 'allowed is \[0, 10\]'
check restitutionAbove1 "sed -i 's/(steel tank);  friction 0.3; restitution 0.5;/(steel tank); friction 0.3; restitution 1.5;/' $P" \
    'demProperties' 'restitution = 1.5' 'allowed is'
check regionOutsideMesh "sed -i 's/length 0.138; }/length 0.3; }/' $P" 'demProperties' 'injection bed' 'outside the mesh'
check tooManyParticles  "sed -i 's/count       50;/count       200000;/' $P" 'demProperties' '200000 particles' 'at most about 55 %'
check dtAboveBound      "sed -i 's/dt                  0;/dt                  1e-3;/' $P" 'demProperties.*timeStep' 'exceeds the hard limit 0.5 x Rayleigh time'
check missingPair       "sed -i '/particleWall/d' $P" 'demProperties' 'pair \(steel tank\)' 'missing in .pairs.'
check unknownOutlet     "sed -i 's/outlets         (outlet);/outlets         (outlett);/' $P" 'demProperties' 'outlett' 'does not exist'
check gateAfterEnd      "sed -i 's/openAt 0.5;/openAt 5;/' $P" 'demProperties' 'openAt = 5' 'endTime'
check unknownKeyword    "echo 'skinn 1e-3;' >> $P" 'demProperties' 'skinn' 'Valid keywords'
check unknownRegion     "sed -i 's/type cylinder;/type sphere;/' $P" 'demProperties' 'sphere' 'box cylinder cone'
check undefinedMaterial "sed -i 's/material    steel;/material    iron;/' $P" 'demProperties' 'iron' 'Defined are'
check wallWithoutMaterial "sed -i 's/\".\\*Wall|lid\"/\"lid\"/' $P" 'demProperties' 'holeWall|coneWall|cylinderWall' 'has no material'
STL="sed -i '/^    patches\$/i\\    stl { extra { file \"constant/triSurface/extra.stl\"; material tank; } }' $P"
check stlMissing "$STL" 'demProperties' 'walls/stl/extra/file' 'does not exist'
check stlBadFormat "$STL && mkdir -p constant/triSurface && printf 'solid x\\n facet normal 0 0 1\\n  outer loop\\n   vertex 0 0\\n' > constant/triSurface/extra.stl" \
    'demProperties' 'walls/stl/extra/file' 'not a valid STL' 'line 4'

WET="sed -i 's/adhesion    none;             \/\/ dry/adhesion    liquidBridge;/' $P && printf 'liquid { waterContent %s; basis volume; surfaceTension 0.06; viscosity 0.002; }\\n'"
check waterContentAbovePendular "$WET 0.5 >> $P" 'demProperties' 'waterContent = 0.5' 'pendular'
check waterContentNegative "$WET -0.1 >> $P" 'demProperties' 'waterContent = -0.1' 'allowed is'
check liquidWithoutBridges "printf 'liquid { waterContent 0.1; basis volume; }\\n' >> $P" 'demProperties' 'has no effect' 'liquidBridge'
check bridgesWithoutLiquid "sed -i 's/adhesion    none;             \/\/ dry/adhesion    liquidBridge;/' $P" 'demProperties' "needs the sub-dictionary 'liquid'"
check unknownBasis "$WET 0.1 >> $P && sed -i 's/basis volume;/basis weight;/' $P" 'demProperties' 'basis = weight' 'volume mass'

# ranges of libDEM and integers: refused by the reader, naming the keyword
check nuNegative "sed -i 's/steel   { E 2.7e6; nu 0.3;/steel   { E 2.7e6; nu -0.1;/' $P" \
    'demProperties' 'Keyword nu = -0.1' 'allowed is \[0, 0.4999\]'
check countNotWhole "sed -i 's/count       50;/count       50.7;/' $P" 'demProperties' 'count = 50.7' 'must be a whole number'
check gravityHuge "sed -i 's/^value .*/value           (0 0 -1e250);/' constant/g" 'constant/g' 'allowed are components \|g_i\| <= 1e4'
check memoryBeyondTheMachine "sed -i 's/count       50;/count       100000000;/; s/distribution constant; d 2e-3;/distribution constant; d 1e-4;/' $P" \
    'demProperties' '100000000 particles, which need at least 50 GB' 'GB available'
check rigidParticles "sed -i 's/tank    { E 2.7e6; nu 0.3; rho 7800; }/tank    { E 2.7e6; nu 0.3; rho 7800; rigid yes; }/; s/material    steel;/material    tank;/' $P" \
    'demProperties' 'material tank is rigid'
check discInnerRadius "sed -i '/^    patches\$/i\\    analytic { ring { type disc; centre (0 0 0.1); normal (0 0 1); radius 0.01; rInner 0.01; material tank; } }' $P" \
    'demProperties' 'rInner = 0.01' 'allowed is \[0, radius = 0.01\)'
check logNormalMedianOutside "sed -i 's/distribution constant; d 2e-3;/distribution logNormal; mu 0; sigma 0.1; dmin 1e-3; dmax 3e-3;/' $P" \
    'demProperties' 'Keyword mu = 0' 'allowed is'
check fractionsNegative "sed -i 's/distribution constant; d 2e-3;/distribution discrete; values (1e-3 2e-3); fractions (-1 2);/' $P" \
    'demProperties' 'fractions' 'must be >= 0 with a positive sum'
check stlInMillimetres "$STL && mkdir -p constant/triSurface && printf 'solid mm\\n facet normal 0 0 1\\n  outer loop\\n   vertex 0 0 50\\n   vertex 40 0 50\\n   vertex 0 40 50\\n  endloop\\n endfacet\\nendsolid mm\\n' > constant/triSurface/extra.stl" \
    'demProperties' 'walls/stl/extra/file' 'lies wholly outside the mesh' 'scale 0.001'

echo "demInputErrors: $fails failed"
[ $fails = 0 ]
