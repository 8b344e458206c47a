#include "calibration/camera_calibration.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <opencv2/calib3d.hpp>

#include "calibration/pose_params.h"
#include "calibration/reprojection.h"

namespace gazelab {

namespace {

Eigen::Matrix3d homography(const PlanarView& view) {
  std::vector<cv::Point2f> plane;
  plane.reserve(view.board.size());
  for (const auto& p : view.board) plane.emplace_back(p.x, p.y);
  const cv::Mat H = cv::findHomography(plane, view.image, 0);
  if (H.empty()) throw CalibrationError("a view's corners give no homography (are they collinear?)");
  Eigen::Matrix3d h;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h(r, c) = H.at<double>(r, c);
  return h;
}

// Zhang's v_ij (Eq. 26) so that h_i^T B h_j = v_ij^T b, b = (B11, B12, B22, B13, B23, B33).
// (The seed's text has a typo in the 4th and 5th entries; this is the paper's form.)
Eigen::Matrix<double, 6, 1> vij(const Eigen::Matrix3d& H, int i, int j) {
  const Eigen::Vector3d hi = H.col(i), hj = H.col(j);
  Eigen::Matrix<double, 6, 1> v;
  v << hi(0) * hj(0), hi(0) * hj(1) + hi(1) * hj(0), hi(1) * hj(1), hi(2) * hj(0) + hi(0) * hj(2), hi(2) * hj(1) + hi(1) * hj(2),
      hi(2) * hj(2);
  return v;
}

// Closed-form intrinsics from B (Eq. 27-30 and the formulas of Fig. 14); false when B is not
// the image of a camera (too few or too similar views for the general solution).
bool intrinsicsFromB(const std::vector<Eigen::Matrix3d>& Hs, Eigen::Matrix3d& K) {
  Eigen::MatrixXd V(2 * Hs.size(), 6);
  for (size_t k = 0; k < Hs.size(); ++k) {
    V.row(static_cast<Eigen::Index>(2 * k)) = vij(Hs[k], 0, 1).transpose();
    V.row(static_cast<Eigen::Index>(2 * k + 1)) = (vij(Hs[k], 0, 0) - vij(Hs[k], 1, 1)).transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(V, Eigen::ComputeFullV);
  Eigen::Matrix<double, 6, 1> b = svd.matrixV().col(5);
  if (b(0) < 0) b = -b;  // B is positive definite up to the sign of the null vector
  const double B11 = b(0), B12 = b(1), B22 = b(2), B13 = b(3), B23 = b(4), B33 = b(5);
  const double den = B11 * B22 - B12 * B12;
  if (!(B11 > 0) || !(den > 0)) return false;
  const double v0 = (B12 * B13 - B11 * B23) / den;
  const double lambda = B33 - (B13 * B13 + v0 * (B12 * B13 - B11 * B23)) / B11;
  if (!(lambda / B11 > 0)) return false;
  const double alpha = std::sqrt(lambda / B11);
  const double beta = std::sqrt(lambda * B11 / den);
  const double gamma = -B12 * alpha * alpha * beta / lambda;
  const double u0 = gamma * v0 / beta - B13 * alpha * alpha / lambda;
  K << alpha, 0.0, u0, 0.0, beta, v0, 0.0, 0.0, 1.0;  // GazeLab's cameras have no skew
  return std::isfinite(alpha) && std::isfinite(beta) && std::isfinite(u0) && std::isfinite(v0);
}

// The simpler start OpenCV also uses: principal point at the image centre, zero skew, and the
// two focal lengths from the same constraints (B = diag(1/fx^2, 1/fy^2, 1) up to scale).
bool focalWithCentredPrincipalPoint(const std::vector<Eigen::Matrix3d>& Hs, cv::Size size, Eigen::Matrix3d& K) {
  Eigen::Matrix3d C_inv = Eigen::Matrix3d::Identity();
  C_inv(0, 2) = -(size.width - 1) / 2.0;
  C_inv(1, 2) = -(size.height - 1) / 2.0;
  Eigen::MatrixXd A(2 * Hs.size(), 3);
  for (size_t k = 0; k < Hs.size(); ++k) {
    const Eigen::Matrix3d H = C_inv * Hs[k];
    const Eigen::Vector3d h1 = H.col(0), h2 = H.col(1);
    A.row(static_cast<Eigen::Index>(2 * k)) << h1(0) * h2(0), h1(1) * h2(1), h1(2) * h2(2);
    A.row(static_cast<Eigen::Index>(2 * k + 1)) << h1(0) * h1(0) - h2(0) * h2(0), h1(1) * h1(1) - h2(1) * h2(1), h1(2) * h1(2) - h2(2) * h2(2);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  Eigen::Vector3d b = svd.matrixV().col(2);
  if (b(2) < 0) b = -b;
  if (!(b(0) > 0) || !(b(1) > 0) || !(b(2) > 0)) return false;
  K << std::sqrt(b(2) / b(0)), 0.0, -C_inv(0, 2), 0.0, std::sqrt(b(2) / b(1)), -C_inv(1, 2), 0.0, 0.0, 1.0;
  return true;
}

// Board pose from its homography and the intrinsics (Fig. 14), rotation made orthonormal.
Pose poseFromHomography(const Eigen::Matrix3d& K, const Eigen::Matrix3d& H) {
  const Eigen::Matrix3d M = K.inverse() * H;
  double lambda = 1.0 / M.col(0).norm();
  if (M(2, 2) * lambda < 0) lambda = -lambda;  // the board is in front of the camera
  const Eigen::Vector3d r1 = lambda * M.col(0), r2 = lambda * M.col(1), t = lambda * M.col(2);
  Eigen::Matrix3d R;
  R << r1, r2, r1.cross(r2);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) R = -R;
  Pose pose = Pose::Identity();
  pose.linear() = R;
  pose.translation() = t;
  return pose;
}

// Linear least squares for k1, k2 given the pinhole model and poses (Eq. 34-35).
void radialFromPinhole(const std::vector<PlanarView>& views, const Eigen::Matrix3d& K, const std::vector<Pose>& poses, double& k1, double& k2) {
  Eigen::Matrix2d DtD = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Dtd = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < views.size(); ++i)
    for (size_t j = 0; j < views[i].board.size(); ++j) {
      const cv::Point3f& X = views[i].board[j];
      const Eigen::Vector3d p = poses[i] * Eigen::Vector3d(X.x, X.y, X.z);
      const double x = p.x() / p.z(), y = p.y() / p.z(), r2 = x * x + y * y;
      const double u = K(0, 0) * x + K(0, 2), v = K(1, 1) * y + K(1, 2);
      const Eigen::Vector2d row_u((u - K(0, 2)) * r2, (u - K(0, 2)) * r2 * r2), row_v((v - K(1, 2)) * r2, (v - K(1, 2)) * r2 * r2);
      DtD += row_u * row_u.transpose() + row_v * row_v.transpose();
      Dtd += row_u * (views[i].image[j].x - u) + row_v * (views[i].image[j].y - v);
    }
  const Eigen::Vector2d k = DtD.ldlt().solve(Dtd);
  k1 = std::isfinite(k(0)) ? k(0) : 0.0;
  k2 = std::isfinite(k(1)) ? k(1) : 0.0;
}

// Normals of the boards, from the homographies alone: for any guessed intrinsics M, the
// estimated normal is a fixed function of the true one, so parallel boards stay parallel.
double largestOrientationChange(const std::vector<Eigen::Matrix3d>& Hs, cv::Size size) {
  Eigen::Matrix3d K0;
  const double f = std::max(size.width, size.height);
  K0 << f, 0, size.width / 2.0, 0, f, size.height / 2.0, 0, 0, 1;
  std::vector<Eigen::Vector3d> n;
  for (const auto& H : Hs) {
    const Eigen::Matrix3d M = K0.inverse() * H;
    n.push_back(M.col(0).cross(M.col(1)).normalized());
  }
  double worst = 0;
  for (size_t a = 0; a < n.size(); ++a)
    for (size_t b = a + 1; b < n.size(); ++b) worst = std::max(worst, std::acos(std::min(1.0, std::abs(n[a].dot(n[b])))));
  return worst;
}

}  // namespace

CameraCalibration calibrateCamera(const std::vector<PlanarView>& views, cv::Size image_size, const CameraCalibrationOptions& options) {
  if (views.size() < 3)
    throw CalibrationError("camera calibration needs at least 3 views of the board; got " + std::to_string(views.size()));
  if (image_size.width <= 0 || image_size.height <= 0) throw CalibrationError("camera calibration needs the image size");
  for (size_t i = 0; i < views.size(); ++i)
    if (views[i].board.size() != views[i].image.size() || views[i].board.size() < 4)
      throw CalibrationError("view " + std::to_string(i + 1) + ": needs at least 4 corners, as many seen as on the board");

  std::vector<Eigen::Matrix3d> Hs;
  for (const auto& v : views) Hs.push_back(homography(v));
  const double change = largestOrientationChange(Hs, image_size);
  if (change < deg2rad(3.0))
    throw CalibrationError("degenerate views: the board has the same orientation in all " + std::to_string(views.size()) +
                           " views (largest change " + std::to_string(rad2deg(change)).substr(0, 4) +
                           " deg); tilt it by 10-45 deg in different directions between views");

  // Closed-form start on conditioned homographies (pixels scaled to about [-1, 1]).
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  const double s = (image_size.width + image_size.height) / 2.0;
  T(0, 0) = T(1, 1) = s;
  T(0, 2) = image_size.width / 2.0;
  T(1, 2) = image_size.height / 2.0;
  std::vector<Eigen::Matrix3d> Hn;
  for (const auto& H : Hs) Hn.push_back(T.inverse() * H);
  Eigen::Matrix3d Kn, K;
  const bool general = intrinsicsFromB(Hn, Kn);
  K = T * Kn;
  const bool plausible = general && K(0, 2) > 0 && K(0, 2) < image_size.width && K(1, 2) > 0 && K(1, 2) < image_size.height &&
                         K(0, 0) / K(1, 1) > 0.5 && K(0, 0) / K(1, 1) < 2.0;
  if (!plausible && !focalWithCentredPrincipalPoint(Hs, image_size, K))
    throw CalibrationError("the views give no closed-form start (Eq. 30 has no camera solution); add views with the board tilted");
  if (options.fix_aspect_ratio) {
    const double f = std::sqrt(K(0, 0) * K(1, 1) / options.aspect_ratio);
    K(0, 0) = f;
    K(1, 1) = f * options.aspect_ratio;
  }

  CameraCalibration out;
  out.initial.width = image_size.width;
  out.initial.height = image_size.height;
  out.initial.fx = K(0, 0);
  out.initial.fy = K(1, 1);
  out.initial.cx = K(0, 2);
  out.initial.cy = K(1, 2);
  std::vector<Pose> poses;
  for (const auto& H : Hs) poses.push_back(poseFromHomography(K, H));
  radialFromPinhole(views, K, poses, out.initial.k1, out.initial.k2);

  // Maximum-likelihood refinement of everything together (Eq. 37).
  double intrinsics[4] = {K(0, 0), K(1, 1), K(0, 2), K(1, 2)};
  double distortion[5] = {out.initial.k1, out.initial.k2, 0, 0, 0};
  std::vector<std::array<double, 6>> pose_params;
  for (const Pose& p : poses) pose_params.push_back(poseToParams(p));
  ceres::Problem problem;
  const double aspect = options.fix_aspect_ratio ? options.aspect_ratio : 0.0;
  size_t corners = 0;
  for (size_t i = 0; i < views.size(); ++i)
    for (size_t j = 0; j < views[i].board.size(); ++j, ++corners)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoardCornerError, 2, 4, 5, 6>(new BoardCornerError(views[i].board[j], views[i].image[j], aspect)),
                               nullptr, intrinsics, distortion, pose_params[i].data());
  int free_params = 4 + 5 + 6 * static_cast<int>(views.size());
  if (options.fix_aspect_ratio) {
    problem.SetManifold(intrinsics, new ceres::SubsetManifold(4, {1}));
    --free_params;
  }
  std::vector<int> fixed_distortion;
  if (options.zero_tangential_distortion) {
    fixed_distortion.push_back(2);
    fixed_distortion.push_back(3);
  }
  if (options.fix_k3) fixed_distortion.push_back(4);
  if (!fixed_distortion.empty()) {
    problem.SetManifold(distortion, new ceres::SubsetManifold(5, fixed_distortion));
    free_params -= static_cast<int>(fixed_distortion.size());
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.num_threads = 1;
  const ceres::Solver::Summary summary = solveCalibration(problem, so, options.progress, "camera calibration");
  if (!(intrinsics[0] > 0) || !(intrinsics[1] > 0)) throw CalibrationError("camera calibration diverged (negative focal length); add more varied views");

  CameraModel& cam = out.camera;
  cam.width = image_size.width;
  cam.height = image_size.height;
  cam.fx = intrinsics[0];
  cam.fy = options.fix_aspect_ratio ? intrinsics[0] * options.aspect_ratio : intrinsics[1];
  cam.cx = intrinsics[2];
  cam.cy = intrinsics[3];
  cam.k1 = distortion[0];
  cam.k2 = distortion[1];
  cam.p1 = distortion[2];
  cam.p2 = distortion[3];
  cam.k3 = distortion[4];
  out.iterations = static_cast<int>(summary.iterations.size());

  double total = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const Pose pose = poseFromParams(pose_params[i].data());
    out.board_to_camera.push_back(pose);
    double sum = 0;
    for (size_t j = 0; j < views[i].board.size(); ++j) {
      const cv::Point3f& X = views[i].board[j];
      const auto px = cam.project(pose * Eigen::Vector3d(X.x, X.y, X.z));
      const Eigen::Vector2d e = px ? Eigen::Vector2d(*px - Eigen::Vector2d(views[i].image[j].x, views[i].image[j].y)) : Eigen::Vector2d(1e3, 1e3);
      sum += e.squaredNorm();
    }
    total += sum;
    out.per_view_rms.push_back(std::sqrt(sum / static_cast<double>(views[i].board.size())));
  }
  out.rms = std::sqrt(total / static_cast<double>(corners));

  // Standard deviations: (J^T J)^-1 scaled by the residual variance, as OpenCV's
  // calibrateCameraExtended reports them.
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  co.num_threads = 1;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks = {{intrinsics, intrinsics}, {distortion, distortion}};
  const int dof = 2 * static_cast<int>(corners) - free_params;
  if (dof > 0 && covariance.Compute(blocks, &problem)) {
    const double sigma2 = total / dof;
    double ci[16], cd[25];
    covariance.GetCovarianceBlock(intrinsics, intrinsics, ci);
    covariance.GetCovarianceBlock(distortion, distortion, cd);
    for (int k = 0; k < 4; ++k) out.stddev[static_cast<size_t>(k)] = std::sqrt(std::max(0.0, ci[k * 5] * sigma2));
    if (options.fix_aspect_ratio) out.stddev[1] = out.stddev[0] * options.aspect_ratio;
    for (int k = 0; k < 5; ++k) out.stddev[static_cast<size_t>(4 + k)] = std::sqrt(std::max(0.0, cd[k * 6] * sigma2));
  }
  return out;
}

Pose boardPose(const CameraModel& c, const PlanarView& view) {
  const cv::Matx33d K(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  const cv::Vec<double, 5> dist(c.k1, c.k2, c.p1, c.p2, c.k3);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(view.board, view.image, K, dist, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
    throw CalibrationError("a board pose could not be solved from its corners");
  const double q[6] = {rvec[0], rvec[1], rvec[2], tvec[0], tvec[1], tvec[2]};
  return poseFromParams(q);
}

double heldOutRms(const CameraModel& camera, const std::vector<PlanarView>& views) {
  double total = 0;
  size_t n = 0;
  for (const auto& v : views) {
    const Pose pose = boardPose(camera, v);
    for (size_t j = 0; j < v.board.size(); ++j, ++n) {
      const auto px = camera.project(pose * Eigen::Vector3d(v.board[j].x, v.board[j].y, v.board[j].z));
      if (px) total += (*px - Eigen::Vector2d(v.image[j].x, v.image[j].y)).squaredNorm();
    }
  }
  return n ? std::sqrt(total / static_cast<double>(n)) : 0.0;
}

}  // namespace gazelab
