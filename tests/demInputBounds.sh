#!/bin/bash
# Every range of the demProperties reader agrees with what libDEM accepts:
# each keyword at its lower and upper bound runs (or is refused for a reason
# that names it, where another limit binds first), and just outside either
# bound it is refused before the first step, naming the keyword and the
# allowed range. Before, the reader let nu -0.1 through to an unhandled
# libDEM error that named neither file nor keyword.
# A copy of tutorials/dryHopper with 50 particles, two fluid steps.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
dry="$work/dry"
dryHopperCase "$dry" 50 0.002 0.002 && sed -i 's/openAt 0.5;/openAt 0.001;/' "$dry/constant/demProperties" \
    || { echo "FAIL preparing the dry case"; exit 1; }
wet="$work/wet"
cp -r "$dry" "$wet"
sed -i 's/adhesion    none;             \/\/ dry/adhesion    liquidBridge;/' "$wet/constant/demProperties"
printf 'liquid { waterContent 0.001; basis volume; surfaceTension 0.06; viscosity 0.002; }\n' >> "$wet/constant/demProperties"
P=constant/demProperties
fails=0
runs=0

# one base path value expect [regex]: expect run (exit 0, End) or refuse
# (exit != 0 before any step, the regex in the log; default: the keyword
# named with its allowed range)
one() {
    local base="$1" path="$2" value="$3" expect="$4" re="${5:-}"
    local key="${path##*/}" c="$work/case"
    rm -rf "$c"
    cp -r "$base" "$c"
    local op=-add   # -set replaces an entry, -add only adds a missing one
    ( cd "$c" && foamDictionary $P -entry "$path" -value > /dev/null 2>&1 ) && op=-set
    ( cd "$c" && foamDictionary $P -entry "$path" $op "$value" > /dev/null 2>&1 \
        && awk -v a="$(foamDictionary $P -entry "$path" -value 2>/dev/null)" -v b="$value" \
               'BEGIN { exit !(a + 0 == b + 0) }' ) \
        || { echo "FAIL $path = $value: foamDictionary could not set it"; fails=$((fails + 1)); return; }
    ( cd "$c" && timeout 120 wetDEMFoam > log 2>&1 )
    local st=$? ok=1
    runs=$((runs + 1))
    if [ "$expect" = run ]; then
        [ $st = 0 ] && grep -q '^End' "$c/log" || ok=0
    else
        [ -n "$re" ] || re="Keyword $key = .* (is out of range: allowed is|must be a whole number)"
        [ $st != 0 ] || ok=0
        grep -q '^DEM: t = ' "$c/log" && ok=0
        grep -Eq "$re" "$c/log" || ok=0
        grep -q 'demProperties' "$c/log" || ok=0
    fi
    if [ $ok = 0 ]; then
        echo "FAIL $path = $value: expected to $expect (exit $st)"; sed 's/^/    | /' "$c/log" | grep -v '^    | *$' | tail -8
        fails=$((fails + 1))
    fi
}
# bounds base path lo hi below above [regex for a refusal at a bound]:
# lo and hi run, below and above are refused ('-': not tested)
bounds() {
    local base="$1" path="$2" lo="$3" hi="$4" below="$5" above="$6"
    [ "$lo" != - ] && one "$base" "$path" "$lo" run
    [ "$hi" != - ] && one "$base" "$path" "$hi" run
    [ "$below" != - ] && one "$base" "$path" "$below" refuse
    [ "$above" != - ] && one "$base" "$path" "$above" refuse
}

M=materials/steel
bounds "$dry" $M/E            1       1e13    0.5      2e13
bounds "$dry" $M/nu           0       0.4999  -0.1     0.5
bounds "$dry" $M/rho          1e-3    1e5     5e-4     2e5
bounds "$dry" $M/contactAngle 0       89      -1       90
Q=pairs/particleParticle
bounds "$dry" $Q/friction        0     10    -0.1  11
bounds "$dry" $Q/restitution     1e-6  1     0     1.01
bounds "$dry" $Q/rollingFriction 0     10    -0.1  11
bounds "$dry" $Q/rollingDamping  0     10    -0.1  11
bounds "$dry" timeStep/dt               0     -     -1     2
one    "$dry" timeStep/dt 1 refuse 'exceeds the hard limit'   # the Rayleigh time binds first
bounds "$dry" timeStep/rayleighFraction 1e-4  0.5   5e-5   2
bounds "$dry" timeStep/hardLimit        0.2   10    0.1    11
bounds "$dry" skin            0     1      -1e-3  2
bounds "$dry" maxOverlapRatio 1e-3  1      5e-4   2
bounds "$dry" threads         0     1024   -1     1025
one    "$dry" threads 1.5 refuse
I=injections/bed
bounds "$dry" $I/count        1     -      0      2e9
one    "$dry" $I/count 50.7 refuse
bounds "$dry" $I/maxAttempts  1     1e7    0      2e7
bounds "$dry" $I/start        0     1e3    -1     -
bounds "$dry" $I/diameter/d   1e-6  -      5e-7   2
one    "$dry" $I/diameter/d 1 refuse 'fill .* % of the region'   # one 1 m sphere does not fit the tank
G=gates/hole
bounds "$dry" $G/radius       1e-3  0.05   -      -
bounds "$dry" $G/openAt       0     0.002  -1     -
one    "$dry" $G/openAt 0.5 refuse 'after endTime'
O=output
bounds "$dry" $O/massFlowWindow     1e-6  1e3    0     -
bounds "$dry" $O/particleWriteEvery 1     1e9    0     2e9
bounds "$dry" $O/stallWindow        0     1e3    -1    -
bounds "$dry" $O/tracerLayers       0     20     -1    21
L=liquid
bounds "$wet" $L/waterContent       0     0.1    -0.1  -
one    "$wet" $L/waterContent 10 refuse 'pendular'   # the pendular limit binds first
bounds "$wet" $L/liquidDensity      1     1e5    0.5   2e5
bounds "$wet" $L/surfaceTension     0     1      -0.1  2
bounds "$wet" $L/viscosity          0     10     -0.1  2e4
bounds "$wet" $L/contactAngle       0     89     -1    90
bounds "$wet" $L/minGap             1e-12 1e-2   0     0.1
bounds "$wet" $L/minFilmThickness   0     1e-2   -1e-3 0.1
bounds "$wet" $L/minFilmVolume      0     1      -1e-9 2
bounds "$wet" $L/transferFraction   1e-6  0.5    0     0.6
bounds "$wet" $L/muWet              0     10     -0.1  11
bounds "$wet" $L/pendularPorosity   0.2   0.7    0.1   0.8
bounds "$wet" $L/pendularSaturation 0.01  1      0     1.1

# accepted as meant: a pour is checked by its batch, not its count (2000 at
# 200/s into a box that holds about 30 at a time was refused as a 209 % fill);
# particleWriteEvery counts write times under writeControl timeStep too (it
# wrote every time)
c="$work/pour"
cp -r "$dry" "$c"
sed -i 's/count       50;/count       2000; rate 200;/; s/mode        pack;/mode        pour;/' "$c/$P"
sed -i 's/region      { type cylinder; base (0 0 0.0285); axis (0 0 1); radius 0.0385; length 0.138; }/region { type box; min (-0.003 -0.003 0.13); max (0.003 0.003 0.136); }/' "$c/$P"
sed -i 's/^endTime .*/endTime 0.1;/; s/^writeInterval .*/writeInterval 0.1;/' "$c/system/controlDict"
( cd "$c" && wetDEMFoam > log 2>&1 )
st=$?
n=$(grep -v '^#' "$c/postProcessing/dem/0/demStatistics.dat" 2>/dev/null | tail -1 | awk '{print $3}')
if [ $st = 0 ] && [ "${n:-0}" -ge 19 ] && [ "${n:-0}" -le 21 ]; then
    echo "PASS pour of 2000 at 200/s into a box for about 30: runs, $n inserted by t = 0.1 s (expected 20 +- 1)"
else
    echo "FAIL pour into a small box (exit $st, inserted ${n:-none})"; tail -8 "$c/log"; fails=$((fails + 1))
fi
# the progress line at the end of the run: time, share of endTime, particles
if grep -Eq "^progress: t = 0.1 s \(100 % of endTime 0.1 s\); particles $n in, 0 left, discharge stalled: no; DEM [0-9]+ steps/s; wall [0-9]+ s$" "$c/log"; then
    echo "PASS progress line: $(grep '^progress:' "$c/log" | tail -1)"
else
    echo "FAIL progress line:"; grep '^progress' "$c/log" | tail -2; fails=$((fails + 1))
fi
c="$work/writeEveryTimeStep"
cp -r "$dry" "$c"
sed -i 's/^endTime .*/endTime 0.1;/; s/^writeControl .*/writeControl timeStep;/; s/^writeInterval .*/writeInterval 10;/' "$c/system/controlDict"
( cd "$c" && foamDictionary $P -entry output/particleWriteEvery -add 2 > /dev/null )
( cd "$c" && wetDEMFoam > log 2>&1 )
st=$?
nt=$(ls -d "$c"/0.[0-9]* 2>/dev/null | wc -l)
nv=$(ls "$c"/VTK/particles/particles_*.vtp 2>/dev/null | wc -l)
if [ $st = 0 ] && [ "$nt" = 10 ] && [ "$nv" = 5 ]; then
    echo "PASS writeControl timeStep, particleWriteEvery 2: $nv particle files for $nt write times"
else
    echo "FAIL writeControl timeStep (exit $st): $nv particle files for $nt write times, expected 5 for 10"; tail -5 "$c/log"; fails=$((fails + 1))
fi

echo "demInputBounds: $runs runs, $fails failed"
[ $fails = 0 ]
