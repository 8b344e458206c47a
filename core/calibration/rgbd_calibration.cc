#include "calibration/rgbd_calibration.h"

#include <cmath>
#include <memory>

#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <opencv2/imgproc.hpp>

#include "calibration/pose_params.h"
#include "calibration/reprojection.h"
#include "calibration/stereo_calibration.h"

namespace gazelab {

namespace {

// Pixel -> normalised undistorted coordinates, by the fixed point OpenCV's undistortPoints uses.
template <typename T>
void undistortPixel(const T* K, const T* D, double u, double v, T* x, T* y) {
  const T xd = (T(u) - K[2]) / K[0], yd = (T(v) - K[3]) / K[1];
  *x = xd;
  *y = yd;
  for (int i = 0; i < 8; ++i) {
    const T r2 = *x * *x + *y * *y;
    const T radial = T(1.0) + r2 * (D[0] + r2 * (D[1] + r2 * D[4]));
    const T dx = T(2.0) * D[2] * *x * *y + D[3] * (r2 + T(2.0) * *x * *x);
    const T dy = D[2] * (r2 + T(2.0) * *y * *y) + T(2.0) * D[3] * *x * *y;
    *x = (xd - dx) / radial;
    *y = (yd - dy) / radial;
  }
}

// Eq. 52's disparity term for one depth pixel on a board: the measured disparity corrected by
// Eq. 45 against the disparity Eq. 46 predicts where the pixel's ray meets the board's plane
// (the board's pose in the colour camera taken into the depth camera).
struct DisparityOnPlane {
  DisparityOnPlane(double u, double v, double d, double ddelta, double weight) : u(u), v(v), d(d), ddelta(ddelta), weight(weight) {}

  template <typename T>
  bool operator()(const T* K, const T* D, const T* c01, const T* alpha, const T* depth_to_color, const T* board_in_color, T* residual) const {
    // Plane in the colour frame: normal R e_z through the board's origin t.
    T e_z[3] = {T(0), T(0), T(1)}, n_c[3];
    ceres::AngleAxisRotatePoint(board_in_color, e_z, n_c);
    const T w_inv[3] = {-depth_to_color[0], -depth_to_color[1], -depth_to_color[2]};
    T n_d[3], diff[3], p_d[3];
    for (int i = 0; i < 3; ++i) diff[i] = board_in_color[3 + i] - depth_to_color[3 + i];
    ceres::AngleAxisRotatePoint(w_inv, n_c, n_d);
    ceres::AngleAxisRotatePoint(w_inv, diff, p_d);
    T x, y;
    undistortPixel(K, D, u, v, &x, &y);
    const T z = (n_d[0] * p_d[0] + n_d[1] * p_d[1] + n_d[2] * p_d[2]) / (n_d[0] * x + n_d[1] * y + n_d[2]);
    const T dk_predicted = (T(1.0) / z - c01[0]) / c01[1];
    const T dk_measured = T(d) + T(ddelta) * exp(alpha[0] - alpha[1] * T(d));
    residual[0] = T(weight) * (dk_measured - dk_predicted);
    return true;
  }

  double u, v, d, ddelta, weight;
};

// A board corner in the IR (depth) camera: the board's pose in the colour camera taken into
// the depth camera through the inverse of depth-to-colour.
struct IrCornerError {
  IrCornerError(const cv::Point3f& X, const cv::Point2f& seen) : corner(X, seen) {}
  template <typename T>
  bool operator()(const T* K, const T* D, const T* board_in_color, const T* depth_to_color, T* residual) const {
    const T Xb[3] = {T(corner.X[0]), T(corner.X[1]), T(corner.X[2])};
    T xc[3], diff[3], xd[3];
    transformPoint(board_in_color, Xb, xc);
    for (int i = 0; i < 3; ++i) diff[i] = xc[i] - depth_to_color[3 + i];
    const T w_inv[3] = {-depth_to_color[0], -depth_to_color[1], -depth_to_color[2]};
    ceres::AngleAxisRotatePoint(w_inv, diff, xd);
    return corner.finish(K, D, xd, residual);
  }
  BoardCornerError corner;
};

struct DepthSample {
  int u, v;
  double d;
};

// The board's inner-corner rectangle, a third of a square inside, as a depth-image mask.
cv::Mat boardMask(const PlanarView& view, const Pose& board_in_depth, const CameraModel& depth) {
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (const auto& p : view.board) {
    x0 = std::min(x0, p.x); x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y); y1 = std::max(y1, p.y);
  }
  const double inset = view.board.size() > 1 ? 0.33 * cv::norm(view.board[1] - view.board[0]) : 0.0;
  std::vector<cv::Point> poly;
  for (const auto& [bx, by] : {std::pair{x0 + inset, y0 + inset}, std::pair{x1 - inset, y0 + inset}, std::pair{x1 - inset, y1 - inset}, std::pair{x0 + inset, y1 - inset}}) {
    const auto px = depth.project(board_in_depth * Eigen::Vector3d(bx, by, 0));
    if (!px) return {};
    poly.emplace_back(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y())));
  }
  cv::Mat mask = cv::Mat::zeros(depth.height, depth.width, CV_8U);
  cv::fillConvexPoly(mask, poly, 255);
  return mask;
}

// Plane through points (centroid and the direction of least spread), normal facing away from the origin.
void fitPlane(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& n, double& delta) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) S += (p - c) * (p - c).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU);
  n = svd.matrixU().col(2);
  delta = n.dot(c);
  if (delta < 0) {
    n = -n;
    delta = -delta;
  }
}

}  // namespace

RgbdCalibration calibrateRgbd(const std::vector<RgbdView>& views, cv::Size color_size, const RgbdCalibrationOptions& options) {
  if (views.size() < 4) throw CalibrationError("RGB-D calibration needs at least 4 views of the board; got " + std::to_string(views.size()));
  const CameraModel& depth0 = options.depth_start;
  for (size_t i = 0; i < views.size(); ++i) {
    const cv::Mat& d = views[i].disparity;
    if (d.type() != CV_16UC1 || d.cols != depth0.width || d.rows != depth0.height)
      throw CalibrationError("RGB-D view " + std::to_string(i + 1) + ": the disparity image must be " + std::to_string(depth0.width) + "x" +
                             std::to_string(depth0.height) + " 16-bit single channel (raw 11-bit values)");
  }

  // The colour camera alone first (Zhang), for its intrinsics and the boards' poses.
  std::vector<PlanarView> color_views;
  for (const auto& v : views) color_views.push_back(v.color);
  const CameraCalibration color = calibrateCamera(color_views, color_size);

  // With IR corners (in at least 4 views: the IR image misses the board now and then), the
  // depth camera's own Zhang calibration replaces the factory start.
  std::vector<PlanarView> ir_views;
  std::vector<size_t> ir_of;  // the view of each IR view
  for (size_t i = 0; i < views.size(); ++i)
    if (!views[i].ir.board.empty()) {
      ir_views.push_back(views[i].ir);
      ir_of.push_back(i);
    }
  const bool use_ir = ir_views.size() >= 4;
  CameraModel depth_start = depth0;
  Pose rel_start = options.depth_to_color_start;
  CameraCalibration ir;
  if (use_ir) {
    ir = calibrateCamera(ir_views, {depth0.width, depth0.height});
    depth_start = ir.camera;
    std::vector<Eigen::Matrix3d> rotations;
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < ir_views.size(); ++k) {
      const Pose r = color.board_to_camera[ir_of[k]] * ir.board_to_camera[k].inverse();
      rotations.push_back(r.linear());
      t += r.translation();
    }
    rel_start.linear() = meanRotation(rotations);
    rel_start.translation() = t / static_cast<double>(ir_views.size());
  }

  // Each board's depth pixels, found through the start, and its plane in both cameras.
  std::vector<std::vector<DepthSample>> samples(views.size()), all(views.size());
  Eigen::Matrix3Xd Mc(3, views.size()), Md(3, views.size());
  Eigen::VectorXd bc(views.size()), bd(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    const Pose board_in_depth = rel_start.inverse() * color.board_to_camera[i];
    const cv::Mat mask = boardMask(views[i].color, board_in_depth, depth_start);
    std::vector<Eigen::Vector3d> pts;
    for (int v = 0; !mask.empty() && v < mask.rows; ++v)
      for (int u = 0; u < mask.cols; ++u) {
        const std::uint16_t d = views[i].disparity.at<std::uint16_t>(v, u);
        if (!mask.at<uchar>(v, u) || d >= KinectDisparityModel::kInvalid) continue;
        all[i].push_back({u, v, static_cast<double>(d)});
        if (u % options.pixel_step || v % options.pixel_step) continue;
        samples[i].push_back({u, v, static_cast<double>(d)});
        const double z = options.disparity_start.depthFromCorrected(d);
        const Eigen::Vector2d xn = depth_start.undistortPixel({u, v});
        pts.push_back(z * Eigen::Vector3d(xn.x(), xn.y(), 1.0));
      }
    if (pts.size() < 50)
      throw CalibrationError("RGB-D view " + std::to_string(i + 1) + ": the board has " + std::to_string(pts.size()) +
                             " disparity readings where the factory calibration puts it; is the disparity image from the same instant?");
    Eigen::Vector3d nd;
    double dd;
    fitPlane(pts, nd, dd);
    Eigen::Vector3d nc = color.board_to_camera[i].linear().col(2);
    double dc = nc.dot(color.board_to_camera[i].translation());
    if (dc < 0) {
      nc = -nc;
      dc = -dc;
    }
    Mc.col(static_cast<Eigen::Index>(i)) = nc;
    Md.col(static_cast<Eigen::Index>(i)) = nd;
    bc(static_cast<Eigen::Index>(i)) = dc;
    bd(static_cast<Eigen::Index>(i)) = dd;
  }
  // Eq. 49-50: n_c = R n_d and n_c . t = delta_c - delta_d, R made orthonormal by SVD.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(Mc * Md.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  RgbdCalibration out;
  out.depth_to_color_start = Pose::Identity();
  out.depth_to_color_start.linear() = svd.matrixU() * fix * svd.matrixV().transpose();
  out.depth_to_color_start.translation() = (Mc * Mc.transpose()).ldlt().solve(Mc * (bc - bd));
  const Pose start = use_ir ? rel_start : out.depth_to_color_start;

  // Parameters.
  double Kc[4] = {color.camera.fx, color.camera.fy, color.camera.cx, color.camera.cy};
  double Dc[5] = {color.camera.k1, color.camera.k2, color.camera.p1, color.camera.p2, color.camera.k3};
  double Kd[4] = {depth_start.fx, depth_start.fy, depth_start.cx, depth_start.cy};
  double Dd[5] = {depth_start.k1, depth_start.k2, use_ir ? depth_start.p1 : 0.0, use_ir ? depth_start.p2 : 0.0, use_ir ? depth_start.k3 : 0.0};
  double c01[2] = {options.disparity_start.c0, options.disparity_start.c1};
  double alpha[2] = {options.disparity_start.alpha0, options.disparity_start.alpha1};
  std::array<double, 6> rel = poseToParams(start);
  std::vector<std::array<double, 6>> boards;
  for (const auto& p : color.board_to_camera) boards.push_back(poseToParams(p));
  cv::Mat ddelta = cv::Mat::zeros(depth0.height, depth0.width, CV_32F);
  const double sigma_c = std::max(0.05, color.rms / std::sqrt(2.0));  // per coordinate

  auto residualRms = [&](const cv::Mat& pattern, bool all_pixels) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& s : all_pixels ? all[i] : samples[i]) {
        DisparityOnPlane f(s.u, s.v, s.d, pattern.at<float>(s.v, s.u), 1.0);
        double r;
        f(Kd, Dd, c01, alpha, rel.data(), boards[i].data(), &r);
        sum += r * r;
        ++n;
      }
    return std::make_pair(n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, n);
  };

  // The corners of both cameras, each weighted by its camera's corner noise.
  auto addCorners = [&](ceres::Problem& problem) {
    const double wc = 1.0 / sigma_c;
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].color.board.size(); ++j)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoardCornerError, 2, 4, 5, 6>(new BoardCornerError(views[i].color.board[j], views[i].color.image[j])),
                                 new ceres::ScaledLoss(nullptr, wc * wc, ceres::TAKE_OWNERSHIP), Kc, Dc, boards[i].data());
    if (!use_ir) return;
    const double wi = 1.0 / std::max(0.05, ir.rms / std::sqrt(2.0));
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].ir.board.size(); ++j)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<IrCornerError, 2, 4, 5, 6, 6>(new IrCornerError(views[i].ir.board[j], views[i].ir.image[j])),
                                 new ceres::ScaledLoss(nullptr, wi * wi, ceres::TAKE_OWNERSHIP), Kd, Dd, boards[i].data(), rel.data());
  };

  // With IR corners the depth camera's geometry (intrinsics and pose) comes from the corners
  // of both cameras alone: the disparity samples, 10^5 of them against 10^3 corners, would
  // otherwise bend it towards what Ddelta and the disparity model cannot absorb (it measured
  // 1.3 px off in the depth principal point and 0.19 deg in the pose). The disparity model is
  // then fitted on that geometry.
  if (use_ir) {
    ceres::Problem problem;
    addCorners(problem);
    problem.SetManifold(Dd, new ceres::SubsetManifold(5, {4}));
    problem.SetParameterBlockConstant(Kc);
    problem.SetParameterBlockConstant(Dc);
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.max_num_iterations = 100;
    so.function_tolerance = 1e-12;
    so.parameter_tolerance = 1e-10;
    solveCalibration(problem, so, {}, "RGB-D calibration (colour and IR corners)");
  }

  double sigma_d = 1.0;
  for (int round = 0; round < options.rounds; ++round) {
    ceres::Problem problem;
    addCorners(problem);
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& s : samples[i])
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DisparityOnPlane, 1, 4, 5, 2, 2, 6, 6>(
                                     new DisparityOnPlane(s.u, s.v, s.d, ddelta.at<float>(s.v, s.u), 1.0 / sigma_d)),
                                 nullptr, Kd, Dd, c01, alpha, rel.data(), boards[i].data());
    problem.SetManifold(Dd, new ceres::SubsetManifold(5, {4}));  // the depth lens: k1, k2, p1, p2
    // The colour camera keeps its own calibration: hundreds of thousands of disparity samples
    // would otherwise outweigh its corners and bend it towards what the disparity model misses.
    problem.SetParameterBlockConstant(Kc);
    problem.SetParameterBlockConstant(Dc);
    if (use_ir) {  // the geometry from the corners above
      problem.SetParameterBlockConstant(Kd);
      problem.SetParameterBlockConstant(Dd);
      problem.SetParameterBlockConstant(rel.data());
    }
    if (round == 0) problem.SetParameterBlockConstant(alpha);          // no pattern yet: alpha has no effect
    else problem.SetManifold(alpha, new ceres::SubsetManifold(2, {0}));  // only Ddelta exp(alpha0) is observable
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.max_num_iterations = 20;  // a step of the alternation; the rounds carry it on
    so.function_tolerance = 1e-12;
    so.parameter_tolerance = 1e-10;
    const ceres::Solver::Summary summary = solveCalibration(problem, so, {}, "RGB-D calibration");
    if (round == 0) out.disparity_rms_before = residualRms(ddelta, false).first;
    sigma_d = std::max(0.1, residualRms(ddelta, false).first);

    // Eq. 53: with everything else held, each pixel's Ddelta minimises a quadratic over the
    // views in which that pixel saw a board.
    cv::Mat num = cv::Mat::zeros(ddelta.size(), CV_64F), den = cv::Mat::zeros(ddelta.size(), CV_64F);
    const cv::Mat none = cv::Mat::zeros(ddelta.size(), CV_32F);
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& s : all[i]) {
        DisparityOnPlane f(s.u, s.v, s.d, 0.0, 1.0);
        double r;  // = d - dk_predicted with no pattern
        f(Kd, Dd, c01, alpha, rel.data(), boards[i].data(), &r);
        const double e = std::exp(alpha[0] - alpha[1] * s.d);
        num.at<double>(s.v, s.u) += -r * e;
        den.at<double>(s.v, s.u) += e * e;
      }
    for (int v = 0; v < ddelta.rows; ++v)
      for (int u = 0; u < ddelta.cols; ++u)
        ddelta.at<float>(v, u) = den.at<double>(v, u) > 0 ? static_cast<float>(num.at<double>(v, u) / den.at<double>(v, u)) : 0.f;
    if (options.progress && !options.progress(round, summary.final_cost)) throw CalibrationError("RGB-D calibration stopped");
  }

  out.color = color.camera;
  out.color.fx = Kc[0]; out.color.fy = Kc[1]; out.color.cx = Kc[2]; out.color.cy = Kc[3];
  out.color.k1 = Dc[0]; out.color.k2 = Dc[1]; out.color.p1 = Dc[2]; out.color.p2 = Dc[3]; out.color.k3 = Dc[4];
  out.depth = depth0;
  out.depth.fx = Kd[0]; out.depth.fy = Kd[1]; out.depth.cx = Kd[2]; out.depth.cy = Kd[3];
  out.depth.k1 = Dd[0]; out.depth.k2 = Dd[1]; out.depth.p1 = Dd[2]; out.depth.p2 = Dd[3]; out.depth.k3 = Dd[4];
  out.depth_to_color = poseFromParams(rel.data());
  out.disparity = options.disparity_start;
  out.disparity.c0 = c01[0];
  out.disparity.c1 = c01[1];
  out.disparity.alpha0 = alpha[0];
  out.disparity.alpha1 = alpha[1];
  out.disparity.distortion = ddelta;
  const auto [rms, n] = residualRms(ddelta, true);
  out.disparity_rms = rms;
  out.disparity_samples = n;
  double sum = 0;
  size_t m = 0;
  for (size_t i = 0; i < views.size(); ++i)
    for (size_t j = 0; j < views[i].color.board.size(); ++j, ++m) {
      const cv::Point3f& X = views[i].color.board[j];
      if (auto px = out.color.project(poseFromParams(boards[i].data()) * Eigen::Vector3d(X.x, X.y, X.z)))
        sum += (*px - Eigen::Vector2d(views[i].color.image[j].x, views[i].color.image[j].y)).squaredNorm();
    }
  out.color_rms = std::sqrt(sum / static_cast<double>(m));
  if (use_ir) {
    double s2 = 0;
    size_t k = 0;
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].ir.board.size(); ++j, ++k) {
        const cv::Point3f& X = views[i].ir.board[j];
        const Pose board_in_depth = out.depth_to_color.inverse() * poseFromParams(boards[i].data());
        if (auto px = out.depth.project(board_in_depth * Eigen::Vector3d(X.x, X.y, X.z)))
          s2 += (*px - Eigen::Vector2d(views[i].ir.image[j].x, views[i].ir.image[j].y)).squaredNorm();
      }
    out.ir_rms = std::sqrt(s2 / static_cast<double>(k));
  }
  return out;
}

}  // namespace gazelab
