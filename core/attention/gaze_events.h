#pragma once
// Fixation, saccade, smooth pursuit and blink for each gaze sample (Salvucci and Goldberg's
// velocity threshold, I-VT, with Komogortsev's second velocity band for pursuit, I-VVT):
//  - a blink is a gap in the eyes' samples no longer than a blink lasts in which the face was
//    seen with its lids closed (a gap where the tracker lost the face or its features is not);
//  - a saccade is a sample whose angular velocity from the previous eye sample exceeds the
//    saccade threshold;
//  - pursuit is a sample whose gaze, averaged over a window either side, moves steadily at
//    between the pursuit band's speeds (sample noise averages out over the window; a fixation's
//    drift stays below the band);
//  - the rest are fixations.
#include <vector>

#include "tracking/gaze_sample.h"

namespace gazelab {

struct GazeEventOptions {
  double saccade_deg_s = 220.0;   // above: saccade (a 30 Hz sample's noise reaches 150 deg/s)
  double pursuit_min_deg_s = 20.0; // the pursuit band, of the windowed velocity
  double pursuit_max_deg_s = 60.0;
  double pursuit_window_s = 0.5;
  double max_blink_s = 0.5;       // a longer gap is not a blink (looked away, tracking lost)
  double max_gap_s = 0.1;         // samples further apart than this start afresh
};

// One event per sample, in order. Samples must be in time order.
std::vector<GazeEvent> classifyGazeEvents(const std::vector<GazeSample>& samples, const GazeEventOptions& options = {});

// A fixation filter: each fixation sample's gaze direction becomes the mean of the eye samples
// of the same fixation within +-half_window_s (the run of fixation samples it belongs to), so
// that the samples' noise averages out where the eyes are still; saccades, pursuit and blinks
// are left as they are.
void smoothFixations(std::vector<GazeSample>& samples, const std::vector<GazeEvent>& events, double half_window_s);

}  // namespace gazelab
