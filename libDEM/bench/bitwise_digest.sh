#!/bin/sh
# The bitwise guard of a refactoring: runs bitwise_digest (bitwise_digest.cpp) for the dry Hertz,
# the wet (liquid bridges) and the linear-spring hopper with 1 and 2 threads and prints the md5sum
# of each final checkpoint. Run it on the build before the change and on the one after (the same
# compiler and flags): every line must be the same. The sums depend on compiler and flags, so no
# sum is stored anywhere.
#
#   libDEM/bench/bitwise_digest.sh BUILD_DIR [OUT_DIR]     (e.g. build/libDEM)
set -eu
build=${1:?usage: bitwise_digest.sh BUILD_DIR [OUT_DIR]}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
for scene in dry wet linear; do
    for threads in 1 2; do
        f="$out/$scene-$threads.ck"
        OMP_WAIT_POLICY=PASSIVE "$build/bitwise_digest" -scene $scene -threads $threads -out "$f" >"$out/$scene-$threads.log"
        printf '%s  %s  (%s)\n' "$(md5sum <"$f" | cut -d' ' -f1)" "$scene-$threads" "$(cat "$out/$scene-$threads.log")"
    done
done
