#include "calibration/pose_params.h"

#include <memory>

#include "calibration/camera_calibration.h"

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

ceres::Solver::Summary solveCalibration(ceres::Problem& problem, ceres::Solver::Options options,
                                        const std::function<bool(int, double)>& progress, const std::string& what) {
  std::unique_ptr<ProgressRelay> relay;
  if (progress) {
    relay = std::make_unique<ProgressRelay>(progress);
    options.callbacks.push_back(relay.get());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (summary.termination_type == ceres::USER_SUCCESS || summary.termination_type == ceres::USER_FAILURE)
    throw CalibrationError(what + " stopped before it converged");
  if (summary.termination_type == ceres::FAILURE) throw CalibrationError(what + " failed: " + summary.message);
  return summary;
}

}  // namespace gazelab
