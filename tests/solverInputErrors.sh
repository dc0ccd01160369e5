#!/bin/bash
# Bad input to wetDEMFoam stops before the first time step with a message
# naming the file and the keyword (and the valid choices where there are).
# Each check runs the solver on a copy of tutorials/pipeFlow with one defect.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base="$work/base"
cp -r "$top/tutorials/pipeFlow" "$base"
( cd "$base" && rm -rf 0 && cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 ) || { echo "FAIL blockMesh"; exit 1; }

firstStep='^Time = '
. "$top/tests/inputCheck.lib"

check missingEps       'rm 0/eps' '0/eps' 'fluid fraction'
check epsOutOfRange    'sed -i "s/^internalField .*/internalField   uniform 1.5;/" 0/eps' 'eps' 'allowed is \[epsMin, 1\]'
check unknownModel     'sed -i "s/^model .*/model C;/" constant/couplingProperties' 'Keyword model = C' 'couplingProperties' 'Valid choices for model are 2\(A B\)'
check unknownExchange  'sed -i "s/type        fixedCoefficient;/type Darcyy;/" constant/couplingProperties' 'Darcyy' 'Valid types' 'Ergun' 'fixedCoefficient'
check unknownKeyword   'echo "epsMinn 0.1;" >> constant/couplingProperties' 'epsMinn' 'Valid keywords'
check negativeNu       'sed -i "s/^nu .*/nu -2e-06;/" constant/transportProperties' 'transportProperties' 'nu = -2e-06'
check zeroRho          'sed -i "s/^rho .*/rho 0;/" constant/transportProperties' 'transportProperties' 'rho'
check epsMinRange      'sed -i "s/^epsMin .*/epsMin 1.2;/" constant/couplingProperties' 'couplingProperties' 'epsMin'
check ErgunNegativeD   'sed -i "s/type        fixedCoefficient;.*/type Ergun; d -1e-3;/" constant/couplingProperties' 'couplingProperties' 'd = -0.001'
check missingK         'rm 0/K' '0/K' 'fixedCoefficient'
check missingFluidKey  'sed -i "/^fluid/d" constant/couplingProperties' 'couplingProperties' 'fluid'
check unknownFluid     'sed -i "s/^fluid .*/fluid air;/" constant/couplingProperties' 'Keyword fluid = air' 'none volumeAveraged'
check unknownFaceMom   'sed -i "/^PIMPLE/,/^{/ s/^{/{ faceMomentum maybe;/" system/fvSolution' 'faceMomentum = maybe' 'fvSolution' 'yes no'
check unknownCellVel   'sed -i "/^PIMPLE/,/^{/ s/^{/{ cellVelocity faceFluxx;/" system/fvSolution' 'cellVelocity = faceFluxx' 'fvSolution' 'cellGradient faceFlux'

# the quick tankFeeding's outlet (solver/coupling/boundaryConditions)
check orificeCd        'sed -i "s/^ *outlet .*/    outlet { type orificeSharePressure; tankInlet inlet; mainLineFlow 1e-5; orificeDiameter 0.01; Cd 1.5; p0 uniform 0; value uniform 0; }/" 0/p' '0/p' 'orificeSharePressure: Cd 1.5' 'in \(0, 1\]'
check orificeTankInlet 'sed -i "s/^ *outlet .*/    outlet { type orificeSharePressure; tankInlet lidd; mainLineFlow 1e-5; orificeDiameter 0.01; Cd 0.61; p0 uniform 0; value uniform 0; }/" 0/p' '0/p' 'tankInlet lidd is not a patch' 'inlet'
check orificeSelf      'sed -i "s/^ *outlet .*/    outlet { type orificeSharePressure; tankInlet outlet; mainLineFlow 1e-5; orificeDiameter 0.01; Cd 0.61; p0 uniform 0; value uniform 0; }/" 0/p' '0/p' 'tankInlet outlet is this patch itself'

echo "solverInputErrors: $fails failed"
[ $fails = 0 ]
