#include "vfoa/view_angles.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "geometry/pose.h"

namespace gazelab {

AngleFrame::AngleFrame(const Eigen::Vector3d& up) : up_(up.normalized()) {
  const Eigen::Vector3d x = std::abs(up_.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  ahead_ = (x - x.dot(up_) * up_).normalized();
  left_ = up_.cross(ahead_);
}

bool AngleFrame::angles(const Eigen::Vector3d& d, ViewAngles& out) const {
  const double n = d.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) return false;
  const Eigen::Vector3d u = d / n;
  out.pan = std::atan2(u.dot(left_), u.dot(ahead_));
  out.tilt = std::asin(std::clamp(u.dot(up_), -1.0, 1.0));
  return true;
}

Eigen::Vector3d AngleFrame::direction(const ViewAngles& a) const {
  return std::cos(a.tilt) * (std::cos(a.pan) * ahead_ + std::sin(a.pan) * left_) + std::sin(a.tilt) * up_;
}

}  // namespace gazelab
