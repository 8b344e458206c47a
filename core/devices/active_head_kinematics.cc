#include "devices/active_head_kinematics.h"

#include <algorithm>
#include <cmath>

namespace gazelab {

Pose activeHeadCameraPose(const ActiveHeadConfig& hc, const std::array<double, 4>& q, int which, const Pose& camera_in_joint) {
  const Pose base = poseFromXyzRpy(hc.position, {0, 0, hc.yaw});
  const Pose pan = poseFromXyzRpy({0, 0, 0}, {0, 0, q[0]});
  const Pose tilt = poseFromXyzRpy({0, 0, 0}, {0, -q[1], 0});
  const double side = which == 0 ? 1.0 : -1.0;
  const Pose mount = poseFromXyzRpy({0, side * hc.baseline / 2, 0}, {0, 0, q[static_cast<size_t>(2 + which)]});
  return base * pan * tilt * mount * camera_in_joint;
}

std::array<double, 4> activeHeadLookAt(const ActiveHeadConfig& hc, const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = point - hc.position;
  std::array<double, 4> q{};
  q[0] = std::clamp(wrapAngle(std::atan2(d.y(), d.x()) - hc.yaw), hc.pan_limits.x(), hc.pan_limits.y());
  q[1] = std::clamp(std::atan2(d.z(), d.head<2>().norm()), hc.tilt_limits.x(), hc.tilt_limits.y());
  const double verge = std::atan2(hc.baseline / 2, d.norm());
  q[2] = std::clamp(-verge, hc.vergence_limits.x(), hc.vergence_limits.y());
  q[3] = std::clamp(verge, hc.vergence_limits.x(), hc.vergence_limits.y());
  return q;
}

}  // namespace gazelab
