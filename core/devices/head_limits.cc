#include "devices/head_limits.h"

#include <algorithm>
#include <cmath>

namespace gazelab {

std::array<Eigen::Vector2d, 4> headJointLimits(const ActiveHeadConfig& head) {
  return {head.pan_limits, head.tilt_limits, head.vergence_limits, head.vergence_limits};
}

const char* headJointName(size_t joint) {
  static const char* const kNames[4] = {"pan", "tilt", "left vergence", "right vergence"};
  return joint < 4 ? kNames[joint] : "?";
}

std::array<double, 4> limitHeadVelocity(const ActiveHeadConfig& head, const std::array<double, 4>& q, const std::array<double, 4>& want,
                                        const std::array<double, 4>& last, double dt) {
  const std::array<Eigen::Vector2d, 4> limit = headJointLimits(head);
  const double vmax = head.max_velocity, amax = head.max_acceleration, step = amax * std::max(dt, 0.0);
  std::array<double, 4> v{};
  for (size_t j = 0; j < 4; ++j) {
    double w = std::isfinite(want[j]) ? std::clamp(want[j], -vmax, vmax) : 0.0;
    // Room to brake before the joint's range ends, at the acceleration limit.
    if (w > 0) w = std::min(w, std::sqrt(2 * amax * std::max(0.0, limit[j].y() - q[j])));
    if (w < 0) w = std::max(w, -std::sqrt(2 * amax * std::max(0.0, q[j] - limit[j].x())));
    v[j] = std::clamp(w, last[j] - step, last[j] + step);
  }
  return v;
}

}  // namespace gazelab
