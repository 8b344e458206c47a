#include "tracking/iris_radius_estimate.h"

#include <algorithm>

#include "geometry/pose.h"

namespace gazelab {

void IrisRadiusEstimate::dropIfStale(TimestampNs stamp) {
  if (!readings_.empty() && (stamp < eyes_seen_ || stamp - eyes_seen_ > fromSeconds(options_.reset_s))) {
    readings_.clear();
    last_reading_ = 0;
  }
}

double IrisRadiusEstimate::radius(TimestampNs stamp) {
  dropIfStale(stamp);
  return estimate();
}

std::optional<IrisRadiusProbe> IrisRadiusEstimate::probe(TimestampNs stamp) {
  dropIfStale(stamp);
  if (!options_.enabled || readings() >= options_.max_readings ||
      (last_reading_ > 0 && stamp >= last_reading_ && stamp - last_reading_ < fromSeconds(options_.interval_s)))
    return std::nullopt;
  IrisRadiusProbe p;
  p.around = prior_;
  p.step = options_.step;
  p.steps = options_.steps;
  p.max_tilt_rad = deg2rad(options_.max_tilt_deg);
  return p;
}

void IrisRadiusEstimate::add(const IrisRadiusProbe& probe, TimestampNs stamp) {
  if (probe.radii.empty()) return;
  for (double r : probe.radii)
    if (readings() < options_.max_readings) readings_.push_back(r);
  last_reading_ = stamp;
  eyes_seen_ = std::max(eyes_seen_, stamp);
  if (readings() < options_.min_readings) return;
  std::vector<double> sorted = readings_;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  estimate_ = sorted[sorted.size() / 2];
}

void IrisRadiusEstimate::eyesSeen(TimestampNs stamp) { eyes_seen_ = std::max(eyes_seen_, stamp); }

}  // namespace gazelab
