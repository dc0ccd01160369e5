#!/bin/bash
# Tutorials run wherever they are copied, as OpenFOAM users run them: a
# DEM-only (dryHopper) and a coupled one (settlingSphere) copied to a folder
# outside the tree run their -test there and pass their validation, with a
# python3 without numpy first in PATH (validate uses Debian's, which has it).
# Without the environment a copied Allrun says what to source. The
# environment file works under set -e -u and from an empty environment.
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/etc/wetDEMFoam.env" || exit 1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# a python3 that cannot import numpy, first in PATH
mkdir -p "$work/fakebin"
printf '#!/bin/sh\necho "this python3 has no numpy" >&2\nexit 1\n' > "$work/fakebin/python3"
chmod +x "$work/fakebin/python3"

for t in dryHopper settlingSphere; do
    c="$work/run/$t"
    mkdir -p "$work/run"
    cp -r "$top/tutorials/$t" "$c"
    ( cd "$c" && PATH="$work/fakebin:$PATH" ./Allrun -test > "$work/$t.log" 2>&1 )
    st=$?
    n=$(grep -c 'PASS' "$work/$t.log")
    if [ $st = 0 ] && [ "$n" -gt 0 ] && ! grep -q FAIL "$work/$t.log"; then
        pass "$t copied to $c: ./Allrun -test passes there ($n validation checks)"
    else
        fail "$t copied to $c (exit $st)"; tail -8 "$work/$t.log" | sed 's/^/    | /'
    fi
    ( cd "$c" && ./Allclean > /dev/null 2>&1 )
done

# a copy without the environment: the message names what to source
c="$work/run/noEnv"
cp -r "$top/tutorials/pipeFlow" "$c"
env -i HOME="$HOME" PATH=/usr/bin:/bin bash -c "cd '$c' && ./Allrun -test" > "$work/noEnv.log" 2>&1
st=$?
if [ $st != 0 ] && grep -q "source etc/wetDEMFoam.env of your wetDEMFoam first" "$work/noEnv.log"; then
    pass "a copy run without the environment stops (exit $st): $(head -1 "$work/noEnv.log" | cut -c1-140)"
else
    fail "a copy run without the environment (exit $st)"; head -5 "$work/noEnv.log"
fi

# the environment file under set -e -u, from an empty environment
if env -i HOME="$HOME" PATH=/usr/bin:/bin bash -c "set -eu; . '$top/etc/wetDEMFoam.env'; command -v wetDEMFoam && test -n \"\$WETDEMFOAM_PYTHON\"" > "$work/env.log" 2>&1; then
    pass "etc/wetDEMFoam.env sourced under set -eu from an empty environment: wetDEMFoam at $(head -1 "$work/env.log")"
else
    fail "sourcing etc/wetDEMFoam.env under set -eu"; cat "$work/env.log"
fi
echo "tutorialsCopied: $fails failed"
[ $fails = 0 ]
