# Checks of a protocol run recorded on a lab with real-time devices, sourced by the tests that
# drive emulated or simulated devices (serial_head_run.sh, ros_serial_run.sh). Each prints its
# figures and calls fail (the caller's) when the session falls short.

# The session complete and its protocol finished, all 27 steps of E1.
check_finished() { # SESSION RUNLOG
  grep -q '"status": "complete"' "$1/session.json" || fail "the session is not complete"
  grep -q ',protocol_end,' "$1/streams/events.csv" || fail "no protocol_end"
  grep -q 'finished (27 of 27 steps)' "$2" || fail "the protocol did not finish: $(grep status "$2")"
}

# Where the participant's head is (the simulator's truth) and where the head's pan and tilt
# point it over the last second: the face follower has brought the head onto them.
check_head_on_participant() { # SESSION LAB
  awk -F, -v lab="$2" '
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
    }' "$1/truth/ground_truth.csv" "$1/streams/active_head.csv" || fail "the head does not point at the participant"
  awk -F, 'NR > 1 && $6 > z { z = $6 } END { printf "left zoom up to %.2f\n", z; exit !(z > 0.3) }' "$1/streams/active_head.csv" || fail "the zoom never moved"
}

# The Kinect's frames go on through everything: at least 97% of 30 a second, none a second late
# (a device that blocked the lab would stop them; a real-time lab on a busy machine may run a
# few hundred ms late and catch up, as a real Kinect's reader would).
check_kinect_continuous() { # SESSION
  awk -F, 'NR == 2 { t0 = $1 } NR > 2 && $1 - p > g { g = $1 - p } { p = $1; n++ }
    END { s = (p - t0) / 1e9; printf "kinect: %d frames over %.1f s (%.1f%% of 30 Hz), longest gap %.0f ms\n", n - 1, s, 100 * (n - 2) / (30 * s), g / 1e6
          exit !((n - 2) >= 0.97 * 30 * s && g < 1e9) }' "$1/streams/kinect.csv" || fail "the Kinect's stream has a gap"
}

# A stream's one long gap, between MIN and MAX seconds, with readings on both sides of it.
check_one_gap() { # STREAM MIN MAX WHAT
  awk -F, -v lo="$2" -v hi="$3" -v what="$4" 'NR > 2 && $1 - p > g { g = $1 - p; at = p } { p = $1; n++ }
    END { printf "%s: %d readings, their longest gap %.2f s from %.2f s\n", what, n - 1, g / 1e9, at / 1e9; exit !(g > lo * 1e9 && g < hi * 1e9) }' "$1" ||
    fail "the $4 stream has no gap of $2-$3 s"
}
