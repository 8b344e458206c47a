#!/bin/sh
# gazelab-cli vfoa on two people's head-pose tracks (tests/app/vfoa: 4 s at 30 Hz, each looking at
# the robot, a target on their side and each other; two rows of Ann's are gaps): labels for every
# row, the FRR and confusion printed; then a track with a letter in a number is refused with its
# line and column, and the labels file written before is kept as it was.
# usage: vfoa_cli.sh GAZELAB_CLI DATA_DIR OUT_DIR
set -eu
cli=$1
data=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
for model in baseline g1 g2 g3; do
  "$cli" vfoa --tracks "$data/tracks.csv" --targets "$data/targets.csv" --model "$model" | grep "overall"
done
"$cli" vfoa --tracks "$data/tracks.csv" --targets "$data/targets.csv" --online --lag 5 --out "$out/labels.csv"
test "$(wc -l < "$out/labels.csv")" -eq "$(wc -l < "$data/tracks.csv")"
head -1 "$out/labels.csv" | grep -qx 't_s,person,focus'
# The gaps are unfocused.
grep -q '^1.666700,ann,unfocused$' "$out/labels.csv"
cp "$out/labels.csv" "$out/before.csv"
if "$cli" vfoa --tracks "$data/bad_tracks.csv" --targets "$data/targets.csv" --out "$out/labels.csv" 2> "$out/error.txt"; then
  echo "FAIL: a bad track was read"
  exit 1
fi
cat "$out/error.txt"
cmp "$out/labels.csv" "$out/before.csv"
echo "vfoa cli ok"
