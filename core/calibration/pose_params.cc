#include "calibration/pose_params.h"

namespace gazelab {

std::array<double, 6> poseToParams(const Pose& p) {
  const Eigen::AngleAxisd aa(p.linear());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  return {w.x(), w.y(), w.z(), p.translation().x(), p.translation().y(), p.translation().z()};
}

Pose poseFromParams(const double* q) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d w(q[0], q[1], q[2]);
  if (w.norm() > 0) p.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(q[3], q[4], q[5]);
  return p;
}

}  // namespace gazelab
