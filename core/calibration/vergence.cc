#include "calibration/vergence.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>

#include "calibration/pose_params.h"
#include "calibration/reprojection.h"
#include "calibration/stereo_calibration.h"

namespace gazelab {

Pose cameraFromReference(const VergenceAxis& axis, double delta) {
  // The camera turns by delta about the axis; fixed points turn by -delta in its frame.
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(-delta, axis.direction.normalized()).toRotationMatrix();
  p.translation() = axis.point - p.linear() * axis.point;
  return p;
}

Pose VergenceModel::rightFromLeft(double left_angle, double right_angle) const {
  return cameraFromReference(axis[1], right_angle - reference_angle[1]) * right_from_left_reference *
         cameraFromReference(axis[0], left_angle - reference_angle[0]).inverse();
}

namespace {

// A corner of the still board seen after the joint turned by delta: the board's pose at the
// reference (6), the axis direction (3, on the sphere) and the axis point's offsets (2) along
// two directions across the starting axis.
struct TurnedBoardCorner {
  TurnedBoardCorner(const CameraModel& c, const cv::Point3f& X, const cv::Point2f& seen, double delta, const Eigen::Vector3d& e1,
                    const Eigen::Vector3d& e2)
      : corner(X, seen), intrinsics{c.fx, c.fy, c.cx, c.cy}, distortion{c.k1, c.k2, c.p1, c.p2, c.k3}, delta(delta), e1(e1), e2(e2) {}

  template <typename T>
  bool operator()(const T* board, const T* direction, const T* offset, T* residual) const {
    const T Xb[3] = {T(corner.X[0]), T(corner.X[1]), T(corner.X[2])};
    T p[3];
    transformPoint(board, Xb, p);  // in the camera at the reference
    T c[3], w[3], q[3];
    for (int i = 0; i < 3; ++i) {
      c[i] = offset[0] * T(e1(i)) + offset[1] * T(e2(i));
      w[i] = -T(delta) * direction[i];
      p[i] -= c[i];
    }
    ceres::AngleAxisRotatePoint(w, p, q);
    for (int i = 0; i < 3; ++i) q[i] += c[i];
    const T K[4] = {T(intrinsics[0]), T(intrinsics[1]), T(intrinsics[2]), T(intrinsics[3])};
    const T D[5] = {T(distortion[0]), T(distortion[1]), T(distortion[2]), T(distortion[3]), T(distortion[4])};
    return corner.finish(K, D, q, residual);
  }

  BoardCornerError corner;
  double intrinsics[4], distortion[5];
  double delta;
  Eigen::Vector3d e1, e2;
};

}  // namespace

VergenceAxisFit fitVergenceAxis(const CameraModel& camera, const std::vector<PlanarView>& views, const std::vector<double>& angles, size_t reference) {
  if (views.size() != angles.size() || reference >= views.size())
    throw CalibrationError("vergence axis fit: one joint angle per view, and a reference among them");
  const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
  if (views.size() < 3 || *hi - *lo < 0.1)
    throw CalibrationError("vergence axis fit needs at least 3 views over 0.1 rad or more of the joint; got " + std::to_string(views.size()) +
                           " over " + std::to_string(*hi - *lo) + " rad");

  // Start: the turn between the reference and the farthest angle, from the board's poses.
  std::vector<Pose> poses;
  for (const auto& v : views) poses.push_back(boardPose(camera, v));
  const size_t far = static_cast<size_t>(std::max_element(angles.begin(), angles.end(), [&](double a, double b) {
                                            return std::abs(a - angles[reference]) < std::abs(b - angles[reference]);
                                          }) - angles.begin());
  const Eigen::AngleAxisd turn((poses[reference] * poses[far].inverse()).linear());  // camera motion, in the reference frame
  Eigen::Vector3d direction = turn.axis() * (turn.angle() * (angles[far] - angles[reference]) >= 0 ? 1.0 : -1.0);
  const Eigen::Vector3d e1 = direction.unitOrthogonal(), e2 = direction.cross(e1);

  std::array<double, 6> board = poseToParams(poses[reference]);
  double dir[3] = {direction.x(), direction.y(), direction.z()};
  double offset[2] = {0, 0};
  ceres::Problem problem;
  size_t n = 0;
  for (size_t k = 0; k < views.size(); ++k)
    for (size_t j = 0; j < views[k].board.size(); ++j, ++n)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TurnedBoardCorner, 2, 6, 3, 2>(
                                   new TurnedBoardCorner(camera, views[k].board[j], views[k].image[j], angles[k] - angles[reference], e1, e2)),
                               nullptr, board.data(), dir, offset);
  problem.SetManifold(dir, new ceres::SphereManifold<3>());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  const ceres::Solver::Summary summary = solveCalibration(problem, so, {}, "vergence axis fit");

  VergenceAxisFit out;
  out.axis.direction = Eigen::Vector3d(dir[0], dir[1], dir[2]).normalized();
  out.axis.point = offset[0] * e1 + offset[1] * e2;
  out.rms = std::sqrt(2.0 * summary.final_cost / static_cast<double>(n));
  return out;
}

}  // namespace gazelab
