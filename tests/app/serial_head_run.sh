#!/bin/sh
# The serial head end to end, with no head attached: gazelab-head-emulator stands in for its
# servo chain and its VISCA cameras on pseudo-terminals, and E1 runs on a lab whose active head
# is `serial` (resources/labs/serial-head.lab, its lines moved into OUT), the face follower
# driving the emulated servos through the real driver.
#   serial_head_run.sh CLI EMULATOR LAB OUT          a whole run: the head ends on the participant
#   serial_head_run.sh CLI EMULATOR LAB OUT fault    the servo line unplugged for 3 s mid-run:
#                                                    the session complete, the gap an event and
#                                                    a gap in the head's stream only, the head
#                                                    held until the operator's re-arm (r on stdin)
set -eu
cli=$1 emulator=$2 lab=$3 out=$4 mode=${5:-run}
fail() { echo "FAIL: $*"; kill "$emu" 2> /dev/null || true; exit 1; }

rm -rf "$out" && mkdir -p "$out/lines"
sed "s|/tmp/gazelab-head|$out/lines|g" "$lab" > "$out/serial.lab"
if [ "$mode" = fault ]; then
  "$emulator" --dir "$out/lines" --unplug-at 25 --unplug-for 3 > "$out/emulator.log" 2>&1 &
else
  "$emulator" --dir "$out/lines" > "$out/emulator.log" 2>&1 &
fi
emu=$!
for i in $(seq 50); do [ -e "$out/lines/servos" ] && [ -e "$out/lines/cameras" ] && break; sleep 0.1; done
[ -e "$out/lines/servos" ] || fail "the emulator made no lines: $(cat "$out/emulator.log")"

# The operator re-arms (r on stdin) 8 s after the line is plugged in again.
(if [ "$mode" = fault ]; then sleep 36; echo r; fi) |
  timeout 600 "$cli" run E1 --lab "$out/serial.lab" --participant P01 --seed 3 --out "$out/e1" > "$out/run.log" 2>&1 ||
  fail "the run failed: $(tail -5 "$out/run.log")"
kill "$emu"
cat "$out/run.log" | grep -v '^running'
s=$out/e1
grep -q '"status": "complete"' "$s/session.json" || fail "the session is not complete"
grep -q ',protocol_end,' "$s/streams/events.csv" || fail "no protocol_end"
grep -q 'finished (27 of 27 steps)' "$out/run.log" || fail "the protocol did not finish"

# Where the participant's head is (the simulator's truth) and where the head's pan and tilt
# point it over the last second: the face follower has brought the emulated head onto them.
awk -F, -v lab="$out/serial.lab" '
  BEGIN { while ((getline l < lab) > 0) if (l ~ /^\[active_head\]/) a = 1; else if (a && l ~ /^position/) { split(l, p, " "); hx = p[3]; hy = p[4]; hz = p[5]; a = 0 } }
  FNR == 1 { f++ ; next }
  f == 1 { x += $2; y += $3; z += $4; n++ }
  f == 2 { t[m] = $1; pan[m] = $2; tilt[m] = $3; m++ }
  END {
    x /= n; y /= n; z /= n
    want_pan = atan2(y - hy, x - hx); want_tilt = atan2(z - hz, sqrt((x - hx) ^ 2 + (y - hy) ^ 2))
    for (k = 0; k < m; k++) if (t[k] >= t[m - 1] - 1e9) { sp += pan[k]; st += tilt[k]; c++ }
    sp /= c; st /= c
    printf "head on the participant: pan %.3f rad (their direction %.3f), tilt %.3f rad (%.3f), over the last %d readings\n", sp, want_pan, st, want_tilt, c
    if (sp - want_pan > 0.06 || want_pan - sp > 0.06 || st - want_tilt > 0.08 || want_tilt - st > 0.08) exit 1
  }' "$s/truth/ground_truth.csv" "$s/streams/active_head.csv" || fail "the head does not point at the participant"
awk -F, 'NR > 1 && $6 > z { z = $6 } END { printf "left zoom up to %.2f\n", z; exit !(z > 0.3) }' "$s/streams/active_head.csv" || fail "the zoom never moved"

# The Kinect's frames go on through everything: at least 97% of 30 a second, none 0.3 s late (a
# real-time lab on a busy machine may drop the odd one, as a real Kinect's reader would).
awk -F, 'NR == 2 { t0 = $1 } NR > 2 && $1 - p > g { g = $1 - p } { p = $1; n++ }
  END { s = (p - t0) / 1e9; printf "kinect: %d frames over %.1f s (%.1f%% of 30 Hz), longest gap %.0f ms\n", n - 1, s, 100 * (n - 2) / (30 * s), g / 1e6
        exit !((n - 2) >= 0.97 * 30 * s && g < 3e8) }' "$s/streams/kinect.csv" || fail "the Kinect's stream has a gap"

if [ "$mode" = fault ]; then
  grep -q ',device_lost,.*servo line is gone' "$s/streams/events.csv" || fail "the unplugged line is no device_lost event"
  grep -q ',device_back,.*re-arm' "$s/streams/events.csv" || fail "the line plugged in again is no device_back event"
  grep -q ',operator_rearm,active head: re-armed' "$s/streams/events.csv" || fail "the operator's re-arm is not in the events"
  # The head's stream: one gap, as long as the line was out, and readings on both sides of it.
  awk -F, 'NR > 2 && $1 - p > g { g = $1 - p; at = p } { p = $1; n++ }
    END { printf "head readings: %d, their one gap %.2f s from %.2f s\n", n - 1, g / 1e9, at / 1e9; exit !(g > 2.5e9 && g < 5e9) }' "$s/streams/active_head.csv" ||
    fail "the head's stream has no gap of the unplugged line's length"
  # Held until the re-arm: the head does not move between its return and the operator's r.
  back=$(grep ',device_back,' "$s/streams/events.csv" | head -1 | cut -d, -f1)
  rearm=$(grep ',operator_rearm,' "$s/streams/events.csv" | head -1 | cut -d, -f1)
  awk -F, -v b="$back" -v r="$rearm" 'NR > 1 && $1 > b && $1 < r { if (!n++) { p0 = $2; t0 = $3 } if ($2 != p0 || $3 != t0) moved = 1 }
    END { printf "held for %.2f s between the line'"'"'s return and the re-arm (%d readings)\n", (r - b) / 1e9, n; exit moved || n == 0 }' "$s/streams/active_head.csv" ||
    fail "the head moved before the operator re-armed it"
  grep ',device_lost,\|,device_back,\|,operator_rearm,' "$s/streams/events.csv"
fi
echo "serial head $mode ok"
