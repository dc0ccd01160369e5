#!/bin/bash
# libDEM on CPUs without AVX-512 (many Intel chips, AMD before Zen 4): a second build of
# libDEM and its unit tests for x86-64-v3 (AVX2, FMA), and its whole ctest suite run with it
# (an AVX-512 machine runs AVX2 code too). The scalar form of pass 1 and the other branches on
# __AVX512* are what this build compiles and the tests exercise; once it did not even compile,
# unnoticed by the tests of the native build.
top=$(cd "$(dirname "$0")/.." && pwd)
b="$top/build/libDEM-x86-64-v3"
mkdir -p "$b"
if ! cmake -S "$top/libDEM" -B "$b" -DCMAKE_BUILD_TYPE=Release -DLIBDEM_MARCH=x86-64-v3 \
        -DLIBDEM_BENCH=OFF > "$b/cmake.log" 2>&1 \
   || ! cmake --build "$b" -j "$(nproc)" > "$b/build.log" 2>&1; then
    echo "FAIL libDEM does not build for x86-64-v3:"; grep -m10 -E 'error|Error' "$b/build.log" "$b/cmake.log"
    exit 1
fi
st=0
# the flag took effect: no AVX-512 register in the library's code
zmm=$(objdump -d "$b/libdem.a" | grep -c '%zmm')
if [ "$zmm" = 0 ]; then
    echo "PASS libdem.a built for x86-64-v3 holds no AVX-512 instruction (no zmm register)"
else
    echo "FAIL libdem.a built for x86-64-v3 uses zmm registers $zmm times"; st=1
fi
ctest --test-dir "$b" -j 2 --output-on-failure > "$b/ctest.log" 2>&1
n_total=$(grep -Eo 'tests failed out of [0-9]+' "$b/ctest.log" | grep -Eo '[0-9]+$')
n_fail=$(grep -Eo '[0-9]+ tests failed' "$b/ctest.log" | grep -Eo '^[0-9]+')
if [ -n "$n_total" ] && [ "$n_total" -gt 0 ] && [ "$n_fail" = 0 ]; then
    echo "PASS libDEM's unit tests with the x86-64-v3 build: $n_total of $n_total"
else
    echo "FAIL libDEM's unit tests with the x86-64-v3 build: ${n_fail:-?} of ${n_total:-?} failed"
    grep -E '^ *[0-9]+/[0-9]+ Test .*(Failed|Exception|Timeout)' "$b/ctest.log" | head -20
    st=1
fi
exit $st
