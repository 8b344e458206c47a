#pragma once
// Fixation, saccade, smooth pursuit and blink for each gaze sample (Salvucci and Goldberg's
// velocity threshold, I-VT, with Komogortsev's second velocity band for pursuit, I-VVT):
//  - a blink is a gap in the eyes' samples no longer than a blink lasts in which the face was
//    seen with its lids closed on at least two samples (a gap where the tracker lost the face or
//    its features is not, nor one frame in which the Kinect's 10-pixel eyes were missed);
//    The samples just before and after the gap are the blink's too: the lids were already
//    lowering, or still rising, while the eyes were found;
//  - a saccade is a sample whose angular velocity from the previous measured eye sample exceeds
//    the saccade threshold, and the samples between the two. The threshold adapts to each
//    camera's noise (Nystrom and Holmqvist 2010): from the velocities below it, their mean plus
//    a number of standard deviations, iterated until it settles, and never below the option's
//    threshold (the Kinect's 10-pixel eyes are far noisier than the zoomed cameras'). Samples whose eyes are held from
//    the active head's slower cameras (GazeSample::eyes_held) are no measurement: between them
//    the gaze would seem to stand still and then jump. The samples within a margin either side
//    count too, as the eyes begin to move somewhere between two measurements;
//  - pursuit is a sample whose gaze, averaged over each third of a window about it, moves
//    steadily (from third to third at between the pursuit band's speeds, and the same way;
//    sample noise averages out over each third, and a fixation's drift stays below the band);
//  - the rest are fixations.
#include <vector>

#include "tracking/gaze_sample.h"

namespace gazelab {

struct GazeEventOptions {
  double saccade_deg_s = 220.0;   // above: saccade (a 30 Hz sample's noise reaches 150 deg/s); the adaptive threshold's floor
  double saccade_noise_sd = 4.0;  // the adaptive threshold: mean + this many standard deviations of the velocities below it (0: fixed)
  double saccade_margin_s = 0.034; // samples this close to a saccade's are part of it (a frame at 30 Hz)
  double pursuit_min_deg_s = 20.0; // the pursuit band, of the windowed velocity
  double pursuit_max_deg_s = 60.0;
  double pursuit_window_s = 0.5;
  double max_blink_s = 0.5;       // a longer gap is not a blink (looked away, tracking lost)
  int min_blink_closed = 2;       // samples with the lids seen closed a gap needs to be a blink
  double blink_margin_s = 0.034;  // samples this close to a blink's gap are part of it (a frame at 30 Hz)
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
