#!/bin/bash
# libDEM's sources that branch on AVX-512 (the lane form of pass 1, the streamed gather entries)
# also compile without it: this machine builds the AVX-512 form, so the scalar form is checked
# here (a build for x86-64-v3, syntax and types only). It failed once, unnoticed by the tests.
top=$(cd "$(dirname "$0")/.." && pwd)
cxx=$(grep -E '^CMAKE_CXX_COMPILER:' "$top/build/libDEM/CMakeCache.txt" 2>/dev/null | cut -d= -f2)
cxx=${cxx:-c++}
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
st=0
for f in "$top"/libDEM/src/*.cpp; do
    grep -qE '__AVX512|DEM_ROW_LANES|state\.hpp' "$f" || continue
    if "$cxx" -std=c++17 -fopenmp -march=x86-64-v3 -fsyntax-only $eigen -I"$top/libDEM/include" \
        -I"$top/libDEM/src" "$f" > /tmp/libdemWithoutAvx512.$$.log 2>&1; then
        echo "PASS $(basename "$f") without AVX-512"
    else
        echo "FAIL $(basename "$f") without AVX-512:"; grep -m5 error /tmp/libdemWithoutAvx512.$$.log
        st=1
    fi
done
rm -f /tmp/libdemWithoutAvx512.$$.log
exit $st
