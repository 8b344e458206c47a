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
. "$(dirname "$0")/lab_run_checks.sh"
check_finished "$s" "$out/run.log"

check_head_on_participant "$s" "$out/serial.lab"
check_kinect_continuous "$s"

if [ "$mode" = fault ]; then
  grep -q ',device_lost,.*servo line is gone' "$s/streams/events.csv" || fail "the unplugged line is no device_lost event"
  grep -q ',device_back,.*re-arm' "$s/streams/events.csv" || fail "the line plugged in again is no device_back event"
  grep -q ',operator_rearm,active head: re-armed' "$s/streams/events.csv" || fail "the operator's re-arm is not in the events"
  check_one_gap "$s/streams/active_head.csv" 2.5 5 "head"
  # Held until the re-arm: the head does not move between its return and the operator's r.
  back=$(grep ',device_back,' "$s/streams/events.csv" | head -1 | cut -d, -f1)
  rearm=$(grep ',operator_rearm,' "$s/streams/events.csv" | head -1 | cut -d, -f1)
  awk -F, -v b="$back" -v r="$rearm" 'NR > 1 && $1 > b && $1 < r { if (!n++) { p0 = $2; t0 = $3 } if ($2 != p0 || $3 != t0) moved = 1 }
    END { printf "held for %.2f s between the line'"'"'s return and the re-arm (%d readings)\n", (r - b) / 1e9, n; exit moved || n == 0 }' "$s/streams/active_head.csv" ||
    fail "the head moved before the operator re-armed it"
  grep ',device_lost,\|,device_back,\|,operator_rearm,' "$s/streams/events.csv"
fi
echo "serial head $mode ok"
