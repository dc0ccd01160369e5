#!/bin/bash
# Parallel runs until particles are decomposed with the mesh: a case with
# particles refuses `mpirun -np 2 wetDEMFoam -parallel` with a message that
# says why (it ran to the end with exit 0 and a wrong answer: each processor
# built the whole scene from its part of the mesh), both DEM-only (dryHopper)
# and coupled (settlingSphere); a fluid-only case (pipeFlow) still runs in
# parallel and gives the serial velocity to 1e-8 relative (the linear
# solvers' tolerance).
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi="mpirun --oversubscribe -np 2"
. "$top/tests/dryHopperCase.lib"
. "$top/tests/settlingSphereCase.lib"
fails=0
decomposeDict() {  # case direction
    cat > "$1/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n ($2); }
DICT
}
refuses() {  # name case
    local c="$2"
    ( cd "$c" && decomposePar > log.decomposePar 2>&1 ) || { echo "FAIL $1: decomposePar"; sed 's/^/    | /' "$c/log.decomposePar" | tail; fails=$((fails + 1)); return; }
    ( cd "$c" && timeout 120 $mpi wetDEMFoam -parallel > log.parallel 2>&1 )
    local st=$?
    if [ $st != 0 ] && grep -q "cannot run particles in parallel yet" "$c/log.parallel" \
       && ! grep -q "^Time = " "$c/log.parallel"; then
        echo "PASS $1: refused before the first step (exit $st): $(grep -m1 'cannot run particles' "$c/log.parallel" | cut -c1-140)"
    else
        echo "FAIL $1: exit $st"; sed 's/^/    | /' "$c/log.parallel" | tail -15; fails=$((fails + 1))
    fi
}

# DEM-only: dryHopper with 50 particles, split in x and in z
for dir in "2 1 1" "1 1 2"; do
    c="$work/dryHopper-${dir// /}"
    dryHopperCase "$c" 50 0.6 || { echo "FAIL preparing $c"; exit 1; }
    decomposeDict "$c" "$dir"
    refuses "dryHopper split ($dir)" "$c"
done

# coupled: settlingSphere (1 mm), split in x
c="$work/settlingSphere"
settlingSphereCase "$c" || { echo "FAIL preparing settlingSphere"; exit 1; }
decomposeDict "$c" "2 1 1"
refuses "settlingSphere split (2 1 1)" "$c"

# fluid-only: pipeFlow in parallel equals serial
c="$work/pipeFlow"
cp -r "$top/tutorials/pipeFlow" "$c"
(
    cd "$c" || exit 1
    rm -rf 0 [1-9]* processor*
    cp -r 0.orig 0
    sed -i 's/^endTime .*/endTime 5;/' system/controlDict
    # every pressure solve to the tolerance (relTol 0): a parallel solver sums
    # in another order, so serial and parallel agree to the solvers'
    # tolerance (1e-10 on the normalised residual), not to round-off
    foamDictionary system/fvSolution -entry solvers/p/relTol -set 0 > /dev/null || exit 1
    blockMesh > log.blockMesh 2>&1 || exit 1
    wetDEMFoam > log.serial 2>&1 || exit 1
    mv 5 serial5
    cat > system/decomposeParDict <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
DICT
    decomposePar > log.decomposePar 2>&1 || exit 1
    timeout 300 $mpi wetDEMFoam -parallel > log.parallel 2>&1 || exit 1
    reconstructPar -latestTime > log.reconstructPar 2>&1 || exit 1
) || { echo "FAIL pipeFlow: a run failed"; tail -5 "$c"/log.* ; exit 1; }
PYTHONPATH="$top/bin" /usr/bin/python3 - "$c" <<'PY' || fails=$((fails + 1))
import sys
import numpy as np
from foamFields import read_internal_field
c = sys.argv[1]
s = read_internal_field(c + "/serial5/U")
p = read_internal_field(c + "/5/U")
err = np.abs(s - p).max() / np.abs(s).max()
ok = err <= 1e-8
print("%s pipeFlow fluid-only in parallel: max |U_parallel - U_serial| / max |U| = %.2e at t = 5 s (tolerance 1e-8)"
      % ("PASS" if ok else "FAIL", err))
sys.exit(0 if ok else 1)
PY
echo "parallelRefusal: $fails failed"
[ $fails = 0 ]
