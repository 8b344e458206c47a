#!/usr/bin/env bash
# The gaze error after LMedS with the calibrated lab against the nominal one (issue 26 §3), for
# simulated participants: for each seed, the Kinect calibrated from the simulated captures (RGB-D
# from `sim capture rgbd`, its pose in the robot's base from `sim capture robot-marker`), a lab file
# naming those files in [calibrations], and the same participant recorded twice, on the default
# lab (nominal) and on that lab (calibrated; the head follows the face on the calibrated Kinect,
# and tracking reads the session's calibration/ copies), each evaluated against its truth; and a
# third time with the Kinect exactly at its nominal pose (pose_spread 0 0), as the simulated lab
# was before it had a spread ("exact").
#   scripts/measure-calibrated-lab.sh OUT SEED...   (default seeds 1..16; two at a time)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${GAZELAB_CLI:-$here/build/app/gazelab-cli}"
out="$1"
shift
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=($(seq 1 16))
mkdir -p "$out"
one() {
  local s=$1 d="$out/p$1"
  rm -rf "$d" && mkdir -p "$d"
  "$cli" sim capture rgbd --seed "$s" --out "$d/rgbd-capture" > /dev/null
  "$cli" calibrate rgbd --images "$d/rgbd-capture" --board 9x6 --square 0.04 --out "$d/rgbd.yaml" > /dev/null
  "$cli" sim capture robot-marker --views 16 --seed "$s" --out "$d/marker-capture" > /dev/null
  "$cli" calibrate robot-marker --images "$d/marker-capture" --camera "$d/rgbd.yaml" --out "$d/robot_marker.yaml" > /dev/null
  { cat "$here/resources/labs/default.lab"; printf '\n[calibrations]\nrgbd = rgbd.yaml\nrobot_marker = robot_marker.yaml\n'; } > "$d/calibrated.lab"
  sed 's/^pose_spread = .*/pose_spread = 0 0/' "$here/resources/labs/default.lab" > "$d/exact.lab"
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --lab "$d/exact.lab" --out "$d/exact" > /dev/null
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --out "$d/nominal" > /dev/null
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --lab "$d/calibrated.lab" --out "$d/calibrated" > /dev/null
  local row="p$s"
  for kind in exact nominal calibrated; do
    "$cli" evaluate "$d/$kind" > "$d/$kind.txt" 2> /dev/null
    row="$row $kind $(awk '$1 == "none" { n = $8 } $1 == "lmeds" { l = $8 } END { print n, l }' "$d/$kind.txt")"
  done
  echo "$row"
}
export -f one
export cli out here
printf '%s\n' "${seeds[@]}" | xargs -P 2 -I{} bash -c 'one {} 2> /dev/null' | sort -V | tee "$out/summary.txt"
awk '/^p/ { en += $3; el += $4; nn += $6; nl += $7; cn += $9; cl += $10; k++ }
     END { printf "mean of %d (deg, none then LMedS): exact %.2f %.2f; nominal %.2f %.2f; calibrated %.2f %.2f\n", k, en / k, el / k, nn / k, nl / k, cn / k, cl / k }' \
  "$out/summary.txt" | tee -a "$out/summary.txt"
