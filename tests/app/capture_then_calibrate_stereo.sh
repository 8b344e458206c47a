#!/bin/sh
# The head's pair captured on the simulated lab and calibrated from the folder, with the vergence
# joints the capture prints: the file keeps them (the reference of Eq. 3-5).
# usage: capture_then_calibrate_stereo.sh GAZELAB_CLI OUT_DIR
set -eu
cli=$1
out=$2
rm -rf "$out"
capture=$("$cli" sim capture stereo --views 12 --seed 3 --out "$out")
echo "$capture"
vergence=$(echo "$capture" | sed -n 's/^vergence *\([^ ]*\) .*/\1/p')
test -n "$vergence" || { echo "sim capture stereo printed no vergence"; exit 1; }
"$cli" calibrate stereo --images "$out" --board 9x6 --square 0.04 --vergence-deg "$vergence" --out "$out/stereo.yaml"
grep -q '^T:' "$out/stereo.yaml"
grep -A4 '^vergence_reference_rad:' "$out/stereo.yaml" | grep -q 'data: \[ -1\.2'
echo "the stereo file keeps its vergence reference"
