#!/usr/bin/env bash
# The gaze error after LMedS with the calibrated lab against the nominal one (issue 26 §3), for
# simulated participants, on the default lab with its Kinect 1 cm and 1 deg off its drawing
# (pose_spread 0.01 1.0: the "off" lab): for each seed, the Kinect calibrated from the simulated
# captures (RGB-D from `sim capture rgbd`, its pose in the robot's base from `sim capture
# robot-marker`), a lab file naming those files in [calibrations], and the same participant
# recorded on the off lab (nominal) and on that lab (calibrated; the head follows the face on
# the calibrated Kinect, and tracking reads the session's calibration/ copies), each evaluated
# against its truth; and on the default lab, whose Kinect stands exactly at its nominal pose
# ("exact"), evaluated on the nominal values and with the RGB-D file (`evaluate --rgbd`, as
# issue 4 measured it: "exact+rgbd").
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
  sed 's/^pose_spread = .*/pose_spread = 0.01 1.0/' "$here/resources/labs/default.lab" > "$d/off.lab"
  "$cli" sim capture rgbd --lab "$d/off.lab" --seed "$s" --out "$d/rgbd-capture" > /dev/null
  "$cli" calibrate rgbd --images "$d/rgbd-capture" --board 9x6 --square 0.04 --out "$d/rgbd.yaml" > /dev/null
  "$cli" sim capture robot-marker --lab "$d/off.lab" --views 16 --seed "$s" --out "$d/marker-capture" > /dev/null
  "$cli" calibrate robot-marker --images "$d/marker-capture" --camera "$d/rgbd.yaml" --out "$d/robot_marker.yaml" > /dev/null
  { cat "$d/off.lab"; printf '\n[calibrations]\nrgbd = rgbd.yaml\nrobot_marker = robot_marker.yaml\n'; } > "$d/calibrated.lab"
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --out "$d/exact" > /dev/null
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --lab "$d/off.lab" --out "$d/nominal" > /dev/null
  "$cli" sim --seconds 40 --seed "$s" --bias-deg 5,10 --lab "$d/calibrated.lab" --out "$d/calibrated" > /dev/null
  local row="p$s"
  "$cli" evaluate "$d/exact" --rgbd "$d/rgbd.yaml" > "$d/exact-rgbd.txt" 2> /dev/null
  for kind in exact exact-rgbd nominal calibrated; do
    [ "$kind" = exact-rgbd ] || "$cli" evaluate "$d/$kind" > "$d/$kind.txt" 2> /dev/null
    row="$row $kind $(awk '$1 == "none" { n = $8 } $1 == "lmeds" { l = $8 } END { print n, l }' "$d/$kind.txt")"
  done
  echo "$row"
}
export -f one
export cli out here
printf '%s\n' "${seeds[@]}" | xargs -P 2 -I{} bash -c 'one {} 2> /dev/null' | sort -V | tee "$out/summary.txt"
awk '/^p/ { en += $3; el += $4; rn += $6; rl += $7; nn += $9; nl += $10; cn += $12; cl += $13; k++ }
     END { printf "mean of %d (deg, none then LMedS): exact %.2f %.2f; exact+rgbd %.2f %.2f; nominal %.2f %.2f; calibrated %.2f %.2f\n",
                  k, en / k, el / k, rn / k, rl / k, nn / k, nl / k, cn / k, cl / k }' \
  "$out/summary.txt" | tee -a "$out/summary.txt"
