#!/bin/sh
# The libfreenect Kinect backend end to end, with no hardware: a simulated session's Kinect
# stream is written as a fakenect dump, replayed through Debian's fakenect into a lab whose
# Kinect is libfreenect's and whose robot and head are simulated, and compared with its source.
#   fakenect_replay.sh replay CLI LAB OUT   record the replay; frames bit for bit, the dump's
#                                           end a device_lost gap, track and evaluate the same
#   fakenect_replay.sh run CLI LAB OUT      E1 on that lab, over the replay made by `replay`
set -eu
mode=$1 cli=$2 lab=$3 out=$4
fail() { echo "FAIL: $*"; exit 1; }

# Every Kinect frame of the replay is its source's, file for file; the source has no fewer.
same_frames() {
  n=0
  for f in "$2"/kinect/color/*.png; do
    b=$(basename "$f" .png)
    cmp -s "$f" "$1/kinect/color/$b.png" || fail "colour frame $b differs from the source's"
    cmp -s "$2/kinect/disparity/$b.tiff" "$1/kinect/disparity/$b.tiff" || fail "disparity frame $b differs from the source's"
    n=$((n + 1))
  done
  echo "$n frames identical to the source's"
}

if [ "$mode" = replay ]; then
  rm -rf "$out" && mkdir -p "$out"
  "$cli" sim --seconds 6 --seed 5 --png --out "$out/source" --fakenect "$out/dump" > /dev/null
  # 8 s of recording over a 6-s dump: the dump ends mid-run.
  timeout 120 fakenect "$out/dump" "$cli" record --lab "$lab" --seconds 8 --png --no-head-cameras --out "$out/replay"
  [ "$(ls "$out/replay/kinect/color" | wc -l)" -eq 180 ] || fail "the replay holds $(ls "$out/replay/kinect/color" | wc -l) frames, not the dump's 180"
  same_frames "$out/source" "$out/replay"
  grep -q '"status": "complete"' "$out/replay/session.json" || fail "the replay's session is not complete"
  grep -q '"source": "devices"' "$out/replay/session.json" || fail "the replay's source is not devices"
  grep -q ',device_lost,"\?kinect: ' "$out/replay/streams/events.csv" || fail "the dump's end is no device_lost event"
  # Stamps mapped onto the session clock go forwards, 33 ms apart as the source's.
  awk -F, 'NR > 2 && $1 - p != 33000000 { print "stamp step " $1 - p " at line " NR; bad = 1 } { p = $1 } END { exit bad }' "$out/replay/streams/kinect.csv" \
    || fail "the replay's stamps do not keep the device's spacing"
  # The gaze of every frame, and the evaluation against the source's truth, are the source's.
  "$cli" track "$out/source" --kinect-only --out "$out/source-gaze.csv" > /dev/null
  "$cli" track "$out/replay" --kinect-only --out "$out/replay-gaze.csv" > /dev/null
  cut -d, -f2- "$out/source-gaze.csv" > "$out/a" && cut -d, -f2- "$out/replay-gaze.csv" > "$out/b"
  cmp -s "$out/a" "$out/b" || fail "the replay's gaze differs from the source's"
  # The accuracies at tau (the last four columns) are left out: they score the gaze against the
  # targets where the recorded robot's hands were, and the replay's simulated robot is its own.
  figures='!/^session/ { if ($1 ~ /^(none|mean|median|lmeds|affine|method)$/) NF -= 4; print }'
  "$cli" evaluate "$out/source" --kinect-only | awk "$figures" > "$out/source-evaluation.txt"
  "$cli" evaluate "$out/replay" --truth "$out/source" --kinect-only | awk "$figures" > "$out/replay-evaluation.txt"
  diff "$out/source-evaluation.txt" "$out/replay-evaluation.txt" || fail "the replay's evaluation differs from the source's"
  cat "$out/replay-evaluation.txt"
  echo "replay ok"
elif [ "$mode" = run ]; then
  rm -rf "$out/e1"
  timeout 400 fakenect "$out/dump" "$cli" run E1 --lab "$lab" --participant P01 --seed 3 --png --no-head-cameras --out "$out/e1"
  same_frames "$out/source" "$out/e1"
  grep -q '"status": "complete"' "$out/e1/session.json" || fail "the E1 session is not complete"
  grep -q ',protocol_end,' "$out/e1/streams/events.csv" || fail "E1 has no protocol_end"
  grep -q ',device_lost,"\?kinect: ' "$out/e1/streams/events.csv" || fail "the dump's end is no device_lost event"
  echo "run ok"
fi
