#pragma once
// The participant's iris radius, measured in the active head's zoomed images. Irises differ by
// a millimetre or more across adults, and the eye model's disc of the average size reads a
// smaller iris's gaze too low and a larger one's too high as the eyes look down, where the lower
// lid hides the iris's lower part and its top edge places the disc: 0.3 mm of radius there is
// about 2 deg (docs/tracking.md). Each reading is the radius whose eye fit leaves the least
// residual (eye_model_fit.h, irisRadiusOfLeastResidual), taken only while the eyes look down:
// looking ahead or up, the lids cut the iris at top and bottom, the residual hardly tells the
// radius and reads it large, and the gaze hardly depends on it. Until enough readings are in,
// the eyes are fitted at the human average; then at the readings' median, which goes on taking
// readings up to a limit and then stands, until no eyes are seen for a while (someone else may
// sit down).
#include <optional>
#include <vector>

#include "tracking/eye_model_fit.h"
#include "util/clock.h"

namespace gazelab {

struct IrisRadiusEstimateOptions {
  bool enabled = true;
  double step = 0.0005;          // m, between a reading's trial radii
  int steps = 2;                 // trial radii either side of the prior: 5-7 mm about 6, adults' range
  double max_tilt_deg = -12.0;   // readings only from eyes looking this far down in the head frame
  double interval_s = 0.1;       // at most one reading per this long (each takes two more eye fits)
  int min_readings = 40;         // readings before their median is used
  int max_readings = 200;        // readings taken in all; then their median stands
  double reset_s = 5.0;          // no eyes for this long: back to the prior
};

class IrisRadiusEstimate {
 public:
  // `prior`: the human average, which the eyes are fitted at until the readings are in.
  IrisRadiusEstimate(double prior, const IrisRadiusEstimateOptions& options = {}) : options_(options), prior_(prior) {}

  // The radius to fit the eyes at, at `stamp` (the prior until the readings are in).
  double radius(TimestampNs stamp);
  // What a frame at `stamp` should read (fitEyeAxes fills it), when a reading is due.
  std::optional<IrisRadiusProbe> probe(TimestampNs stamp);
  // The radii a probe read in the frame at `stamp`.
  void add(const IrisRadiusProbe& probe, TimestampNs stamp);
  // Eyes were seen at `stamp`: the estimate is fresh.
  void eyesSeen(TimestampNs stamp);
  double estimate() const { return readings() >= options_.min_readings ? estimate_ : prior_; }
  int readings() const { return static_cast<int>(readings_.size()); }

 private:
  void dropIfStale(TimestampNs stamp);

  IrisRadiusEstimateOptions options_;
  double prior_;
  std::vector<double> readings_;
  double estimate_ = 0;
  TimestampNs last_reading_ = 0, eyes_seen_ = 0;
};

}  // namespace gazelab
