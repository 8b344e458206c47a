#include "calibration/stereo_calibration.h"

#include <cmath>
#include <memory>

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include "calibration/pose_params.h"
#include "calibration/reprojection.h"

namespace gazelab {

Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& R : rotations) sum += R;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

StereoCalibration calibrateStereo(const std::vector<PlanarView>& left, const std::vector<PlanarView>& right, const CameraModel& left_camera,
                                  const CameraModel& right_camera, const StereoCalibrationOptions& options) {
  if (left.size() != right.size()) throw CalibrationError("stereo calibration needs as many right views as left views");
  if (left.size() < 3) throw CalibrationError("stereo calibration needs at least 3 views of the board by both cameras; got " + std::to_string(left.size()));
  for (size_t i = 0; i < left.size(); ++i)
    if (left[i].board.size() != right[i].board.size() || left[i].board.size() < 4 || left[i].image.size() != left[i].board.size() ||
        right[i].image.size() != right[i].board.size())
      throw CalibrationError("stereo view " + std::to_string(i + 1) + ": both images need the same board corners (at least 4)");

  // Start: each instant's board pose in both cameras gives one relative pose; their mean.
  std::vector<std::array<double, 6>> boards;
  std::vector<Eigen::Matrix3d> rotations;
  Eigen::Vector3d t_sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < left.size(); ++i) {
    const Pose l = boardPose(left_camera, left[i]), r = boardPose(right_camera, right[i]);
    const Pose rel = r * l.inverse();
    rotations.push_back(rel.linear());
    t_sum += rel.translation();
    boards.push_back(poseToParams(l));
  }
  Pose start = Pose::Identity();
  start.linear() = meanRotation(rotations);
  start.translation() = t_sum / static_cast<double>(left.size());
  std::array<double, 6> rel = poseToParams(start);

  double intrinsics[2][4] = {{left_camera.fx, left_camera.fy, left_camera.cx, left_camera.cy},
                              {right_camera.fx, right_camera.fy, right_camera.cx, right_camera.cy}};
  double distortion[2][5] = {{left_camera.k1, left_camera.k2, left_camera.p1, left_camera.p2, left_camera.k3},
                             {right_camera.k1, right_camera.k2, right_camera.p1, right_camera.p2, right_camera.k3}};
  ceres::Problem problem;
  size_t corners = 0;
  using One = ceres::AutoDiffCostFunction<BoardCornerError, 2, 4, 5, 6>;
  using Chained = ceres::AutoDiffCostFunction<BoardCornerError, 2, 4, 5, 6, 6>;
  for (size_t i = 0; i < left.size(); ++i)
    for (size_t j = 0; j < left[i].board.size(); ++j, corners += 2) {
      problem.AddResidualBlock(new One(new BoardCornerError(left[i].board[j], left[i].image[j])), nullptr, intrinsics[0], distortion[0],
                               boards[i].data());
      problem.AddResidualBlock(new Chained(new BoardCornerError(right[i].board[j], right[i].image[j])), nullptr, intrinsics[1], distortion[1],
                               boards[i].data(), rel.data());
    }
  for (int c = 0; c < 2; ++c) {
    if (options.refine_intrinsics) continue;
    problem.SetParameterBlockConstant(intrinsics[c]);
    problem.SetParameterBlockConstant(distortion[c]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  solveCalibration(problem, so, options.progress, "stereo calibration");

  StereoCalibration out;
  out.right_from_left = poseFromParams(rel.data());
  CameraModel cameras[2] = {left_camera, right_camera};
  for (int c = 0; c < 2; ++c) {
    cameras[c].fx = intrinsics[c][0];
    cameras[c].fy = intrinsics[c][1];
    cameras[c].cx = intrinsics[c][2];
    cameras[c].cy = intrinsics[c][3];
    cameras[c].k1 = distortion[c][0];
    cameras[c].k2 = distortion[c][1];
    cameras[c].p1 = distortion[c][2];
    cameras[c].p2 = distortion[c][3];
    cameras[c].k3 = distortion[c][4];
  }
  out.left_camera = cameras[0];
  out.right_camera = cameras[1];
  double total = 0;
  for (size_t i = 0; i < left.size(); ++i) {
    const Pose l = poseFromParams(boards[i].data()), r = out.right_from_left * l;
    double sum = 0;
    for (size_t j = 0; j < left[i].board.size(); ++j) {
      const Eigen::Vector3d X(left[i].board[j].x, left[i].board[j].y, left[i].board[j].z);
      const auto pl = out.left_camera.project(l * X), pr = out.right_camera.project(r * X);
      if (pl) sum += (*pl - Eigen::Vector2d(left[i].image[j].x, left[i].image[j].y)).squaredNorm();
      if (pr) sum += (*pr - Eigen::Vector2d(right[i].image[j].x, right[i].image[j].y)).squaredNorm();
    }
    total += sum;
    out.per_view_rms.push_back(std::sqrt(sum / (2.0 * static_cast<double>(left[i].board.size()))));
  }
  out.rms = std::sqrt(total / static_cast<double>(corners));

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  ceres::Covariance covariance(co);
  const int dof = 2 * static_cast<int>(corners) - 6 * static_cast<int>(left.size() + 1) - (options.refine_intrinsics ? 18 : 0);
  const std::vector<std::pair<const double*, const double*>> block = {{rel.data(), rel.data()}};
  if (dof > 0 && covariance.Compute(block, &problem)) {
    double c[36];
    covariance.GetCovarianceBlock(rel.data(), rel.data(), c);
    const double sigma2 = total / dof;
    for (int k = 0; k < 3; ++k) {
      out.rotation_sd_deg = std::max(out.rotation_sd_deg, rad2deg(std::sqrt(std::max(0.0, c[k * 7] * sigma2))));
      out.translation_sd_m = std::max(out.translation_sd_m, std::sqrt(std::max(0.0, c[(k + 3) * 7] * sigma2)));
    }
  }
  return out;
}

}  // namespace gazelab
