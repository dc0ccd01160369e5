#!/bin/bash
# Writes that fail stop the run loudly: dryHopper pouring 800 particles
# (the files grow with every write) under a file-size limit that the third
# write time exceeds (as a full disk would). The run must stop with a message
# naming the file and the last complete time, leave no .tmp, keep every table
# well-formed; a restart then refuses the incomplete time, naming the complete
# one, and from that one the run goes on to the end. (It died of an unhandled
# C++ error, exit 134, left the .tmp, and the time had no DEM state.)
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$top/tests/dryHopperCase.lib"
base="$work/base"
dryHopperCase "$base" 800 0.3 0.05 \
    && sed -i 's/mode        pack;/mode        pour; rate 4000;/; s/openAt 0.5;/openAt 0.3;/' "$base/constant/demProperties" \
    || { echo "FAIL preparing the base case"; exit 1; }
fails=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# the unlimited run gives the files' sizes: the limit lies between the
# largest file of the second and of the third write time
cp -r "$base" "$work/free"
( cd "$work/free" && wetDEMFoam > log 2>&1 ) || { fail "the run without a limit"; tail "$work/free/log"; exit 1; }
size() {  # the largest file of a write time
    stat -c %s "$work/free/VTK/particles/particles_$1.vtp" "$work/free/$1/dem/state.bin" | sort -n | tail -1
}
s2=$(size 0.1) s3=$(size 0.15)
[ "$s3" -gt "$s2" ] || { fail "the pour's files do not grow ($s2, $s3 bytes)"; exit 1; }
limitKB=$(( (s2 + s3) / 2 / 1024 ))

c="$work/limited"
cp -r "$base" "$c"
# the limit applies to the solver only (its log goes through a pipe to cat);
# SIGXFSZ ignored, so that write() fails with EFBIG as on a full disk
( cd "$c" && ( ulimit -f "$limitKB"; trap '' XFSZ; exec wetDEMFoam ) 2>&1 | cat > log; exit "${PIPESTATUS[0]}" )
st=$?
if [ $st != 0 ] && [ $st != 134 ] && grep -q "Writing the DEM output of time 0.15 failed" "$c/log" \
   && grep -Eq "particles_0.15.vtp|0.15/dem/state.bin" "$c/log" && grep -q "The last complete time is 0.1 " "$c/log"; then
    pass "the write at 0.15 failed loudly (exit $st, limit $limitKB KB): $(grep -m1 -A1 'Writing the DEM output' "$c/log" | tail -1 | cut -c1-150)"
else
    fail "the failed write (exit $st)"; sed 's/^/    | /' "$c/log" | tail -12
fi
tmps=$(find "$c" -name '*.tmp')
[ -z "$tmps" ] && pass "no .tmp left" || fail "left: $tmps"
if python3 - "$c" <<'PY'
import sys, xml.etree.ElementTree as ET
c = sys.argv[1]
rows = [l.split() for l in open(c + "/postProcessing/dem/0/demStatistics.dat") if not l.startswith("#")]
ET.parse(c + "/VTK/particles.pvd")
assert 2 <= len(rows) <= 3 and all(len(r) == len(rows[0]) for r in rows), rows
PY
then pass "demStatistics.dat holds whole rows up to the failed time; particles.pvd parses"
else fail "the tables after the failed write"; fi

( cd "$c" && wetDEMFoam > log.restart1 2>&1 )
st=$?
if [ $st != 0 ] && grep -q "Cannot restart from time 0.15" "$c/log.restart1" && grep -q "latest complete time is 0.1:" "$c/log.restart1"; then
    pass "the restart refuses the incomplete 0.15 and names 0.1"
else
    fail "restart from the incomplete time (exit $st)"; sed 's/^/    | /' "$c/log.restart1" | tail -8
fi
rm -rf "$c/0.15"
( cd "$c" && wetDEMFoam > log.restart2 2>&1 )
st=$?
if [ $st = 0 ] && grep -q "restarted: t = 0.1" "$c/log.restart2" && cmp -s "$c/0.3/dem/state.bin" "$work/free/0.3/dem/state.bin" \
   && cmp -s "$c/postProcessing/dem/0/demStatistics.dat" "$work/free/postProcessing/dem/0/demStatistics.dat"; then
    pass "restarted from 0.1 to the end: the state at 0.3 and demStatistics.dat are bitwise the unlimited run's"
else
    fail "the restart from 0.1 (exit $st)"; sed 's/^/    | /' "$c/log.restart2" | tail -8
fi
echo "writeFailures: $fails failed"
[ $fails = 0 ]
