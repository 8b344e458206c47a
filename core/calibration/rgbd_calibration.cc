#include "calibration/rgbd_calibration.h"
#include "config/lab_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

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

// The variance inflation of the disparity samples' residuals as a correlated field: the sum of
// their autocorrelation over every lag of a (2L+1)^2 window of the sample grid, within each
// view (1 for independent samples). L = 8 samples covers the 9x9 block matching of the Kinect
// several times over and where a real Kinect's correlation has died out (about 0.08 along the
// columns at 32 px).
double disparityCorrelationInflation(const std::vector<std::vector<DepthSample>>& samples, const std::vector<double>& residuals, size_t first_row,
                                     int step) {
  constexpr int L = 8, W = 2 * L + 1;
  std::vector<double> products(W * W, 0.0), pairs(W * W, 0.0);
  double squares = 0, n = 0;
  size_t r = first_row;
  for (const auto& view : samples) {
    std::map<std::pair<int, int>, double> grid;
    for (const auto& p : view) grid[{p.u / step, p.v / step}] = residuals[r++];
    for (const auto& [at, x] : grid) {
      squares += x * x;
      n += 1;
      for (int dy = -L; dy <= L; ++dy)
        for (int dx = -L; dx <= L; ++dx) {
          const auto it = grid.find({at.first + dx, at.second + dy});
          if (it == grid.end()) continue;
          products[static_cast<size_t>((dy + L) * W + dx + L)] += x * it->second;
          pairs[static_cast<size_t>((dy + L) * W + dx + L)] += 1;
        }
    }
  }
  if (squares <= 0) return 1.0;
  double f = 0;
  for (size_t k = 0; k < products.size(); ++k)
    if (pairs[k] > 0) f += (products[k] / pairs[k]) / (squares / n);
  return std::max(1.0, f);
}

// The parameters the joint problem refines, with the pattern it holds during a solve.
struct JointState {
  double Kc[4], Dc[5], Kd[4], Dd[5], c01[2], alpha[2];
  std::array<double, 6> rel;
  std::vector<std::array<double, 6>> boards;
  cv::Mat ddelta;  // CV_32F
};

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

  JointState s;
  const CameraModel& c = color.camera;
  std::copy_n(std::array<double, 4>{c.fx, c.fy, c.cx, c.cy}.data(), 4, s.Kc);
  std::copy_n(std::array<double, 5>{c.k1, c.k2, c.p1, c.p2, c.k3}.data(), 5, s.Dc);
  std::copy_n(std::array<double, 4>{depth_start.fx, depth_start.fy, depth_start.cx, depth_start.cy}.data(), 4, s.Kd);
  std::copy_n(std::array<double, 5>{depth_start.k1, depth_start.k2, depth_start.p1, depth_start.p2, depth_start.k3}.data(), 5, s.Dd);
  s.c01[0] = options.disparity_start.c0;
  s.c01[1] = options.disparity_start.c1;
  s.alpha[0] = options.disparity_start.alpha0;
  s.alpha[1] = options.disparity_start.alpha1;
  s.rel = poseToParams(start);
  for (const auto& p : color.board_to_camera) s.boards.push_back(poseToParams(p));
  s.ddelta = cv::Mat::zeros(depth0.height, depth0.width, CV_32F);
  const double sigma_c = std::max(0.05, color.rms / std::sqrt(2.0));  // per coordinate
  const double sigma_ir = use_ir ? std::max(0.05, ir.rms / std::sqrt(2.0)) : 1.0;

  // The disparity residuals (unweighted) of every sample, or of every board pixel.
  auto disparityResiduals = [&](const JointState& st, bool all_pixels, auto&& each) {
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& p : all_pixels ? all[i] : samples[i]) {
        DisparityOnPlane f(p.u, p.v, p.d, st.ddelta.at<float>(p.v, p.u), 1.0);
        double r;
        f(st.Kd, st.Dd, st.c01, st.alpha, st.rel.data(), st.boards[i].data(), &r);
        each(r);
      }
  };
  auto disparityRms = [&](const JointState& st, bool all_pixels) {
    double sum = 0;
    size_t n = 0;
    disparityResiduals(st, all_pixels, [&](double r) {
      sum += r * r;
      ++n;
    });
    return std::make_pair(n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, n);
  };

  // The corners of both cameras, each weighted by its camera's corner noise.
  auto addCorners = [&](ceres::Problem& problem, JointState& st) {
    const double wc = 1.0 / sigma_c;
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].color.board.size(); ++j)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoardCornerError, 2, 4, 5, 6>(new BoardCornerError(views[i].color.board[j], views[i].color.image[j])),
                                 new ceres::ScaledLoss(nullptr, wc * wc, ceres::TAKE_OWNERSHIP), st.Kc, st.Dc, st.boards[i].data());
    if (!use_ir) return;
    const double wi = 1.0 / sigma_ir;
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].ir.board.size(); ++j)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<IrCornerError, 2, 4, 5, 6, 6>(new IrCornerError(views[i].ir.board[j], views[i].ir.image[j])),
                                 new ceres::ScaledLoss(nullptr, wi * wi, ceres::TAKE_OWNERSHIP), st.Kd, st.Dd, st.boards[i].data(), st.rel.data());
  };

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.num_threads = 1;

  // With IR corners the depth camera's geometry (intrinsics, lens and pose) comes from the
  // corners of both cameras alone: the disparity samples, 10^5 of them against 10^3 corners,
  // would otherwise bend it towards what Ddelta and the disparity model cannot absorb (it
  // measured 1.3 px off in the depth principal point and 0.19 deg in the pose). The disparity
  // model is then fitted on that geometry.
  if (use_ir) {
    ceres::Problem problem;
    addCorners(problem, s);
    problem.SetManifold(s.Dd, new ceres::SubsetManifold(5, {4}));
    problem.SetParameterBlockConstant(s.Kc);
    problem.SetParameterBlockConstant(s.Dc);
    so.max_num_iterations = 100;
    solveCalibration(problem, so, {}, "RGB-D calibration (colour and IR corners)");
    // Its deviations with the colour camera free: it was fitted on these colour corners, and
    // its error moves the boards that the IR corners measure the depth camera against.
    ceres::Problem full;
    addCorners(full, s);
    full.SetManifold(s.Dd, new ceres::SubsetManifold(5, {4}));
    const int free_params = 4 + 5 + 4 + 4 + 6 + 6 * static_cast<int>(views.size());
    size_t corners = 0;
    for (const auto& v : views) corners += v.color.board.size() + v.ir.board.size();
    ceres::Covariance::Options co;
    co.num_threads = 1;
    ceres::Covariance covariance(co);
    double cost = 0;
    full.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    const int dof = 2 * static_cast<int>(corners) - free_params;
    if (dof > 0 && covariance.Compute({{s.Kd, s.Kd}, {s.rel.data(), s.rel.data()}}, &full)) {
      const double scale = 2 * cost / dof;
      double ck[16], cr[36];
      covariance.GetCovarianceBlock(s.Kd, s.Kd, ck);
      covariance.GetCovarianceBlock(s.rel.data(), s.rel.data(), cr);
      for (int k = 0; k < 4; ++k) out.stddev.depth_intrinsics[static_cast<size_t>(k)] = std::sqrt(std::max(0.0, ck[k * 5] * scale));
      for (int k = 0; k < 3; ++k) {
        out.stddev.rotation[static_cast<size_t>(k)] = std::sqrt(std::max(0.0, cr[k * 7] * scale));
        out.stddev.translation[static_cast<size_t>(k)] = std::sqrt(std::max(0.0, cr[(k + 3) * 7] * scale));
      }
    }
  }

  // Eq. 52 with Ddelta held: the corners and every disparity sample weighted by 1 / sigma_d.
  auto buildJoint = [&](ceres::Problem& problem, JointState& st, double sigma_d, bool hold_alpha, bool hold_color = true) {
    addCorners(problem, st);
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& p : samples[i])
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DisparityOnPlane, 1, 4, 5, 2, 2, 6, 6>(
                                     new DisparityOnPlane(p.u, p.v, p.d, st.ddelta.at<float>(p.v, p.u), 1.0 / sigma_d)),
                                 nullptr, st.Kd, st.Dd, st.c01, st.alpha, st.rel.data(), st.boards[i].data());
    // The colour camera keeps its own calibration: hundreds of thousands of disparity samples
    // would otherwise outweigh its corners and bend it towards what the disparity model misses.
    if (hold_color) {
      problem.SetParameterBlockConstant(st.Kc);
      problem.SetParameterBlockConstant(st.Dc);
    }
    if (use_ir) {  // the geometry from the corners above
      problem.SetParameterBlockConstant(st.Kd);
      problem.SetParameterBlockConstant(st.rel.data());
    }
    problem.SetParameterBlockConstant(st.Dd);
    if (hold_alpha) problem.SetParameterBlockConstant(st.alpha);     // no pattern yet: alpha has no effect
    else problem.SetManifold(st.alpha, new ceres::SubsetManifold(2, {0}));  // only Ddelta exp(alpha0) is observable
  };
  // Eq. 53: with everything else held, each pixel's Ddelta minimises a quadratic over the
  // views in which that pixel saw a board. At a sample's pixel those views are exactly its
  // samples, so this step never raises the joint cost.
  auto solvePattern = [&](JointState& st) {
    cv::Mat num = cv::Mat::zeros(st.ddelta.size(), CV_64F), den = cv::Mat::zeros(st.ddelta.size(), CV_64F);
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& p : all[i]) {
        DisparityOnPlane f(p.u, p.v, p.d, 0.0, 1.0);
        double r;  // = d - dk_predicted with no pattern
        f(st.Kd, st.Dd, st.c01, st.alpha, st.rel.data(), st.boards[i].data(), &r);
        const double e = std::exp(st.alpha[0] - st.alpha[1] * p.d);
        num.at<double>(p.v, p.u) += -r * e;
        den.at<double>(p.v, p.u) += e * e;
      }
    for (int v = 0; v < st.ddelta.rows; ++v)
      for (int u = 0; u < st.ddelta.cols; ++u)
        st.ddelta.at<float>(v, u) = den.at<double>(v, u) > 0 ? static_cast<float>(num.at<double>(v, u) / den.at<double>(v, u)) : 0.f;
  };
  // Eq. 52's cost at a state (Ceres' convention: half the sum of squares).
  auto jointCost = [&](JointState& st, double sigma_d) {
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    buildJoint(problem, st, sigma_d, false);
    double cost = 0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    return cost;
  };
  auto report = [&](int round, double cost) {
    out.round_costs.push_back(cost);
    if (options.progress && !options.progress(round, cost)) throw CalibrationError("RGB-D calibration stopped");
  };

  // Round 0, the start: Eq. 43 alone (no pattern) with a Kinect's typical disparity noise as
  // its weight; then the first pattern, whose residual sets sigma_d for every later round.
  {
    ceres::Problem problem;
    buildJoint(problem, s, 1.0, true);
    so.max_num_iterations = 50;
    solveCalibration(problem, so, {}, "RGB-D calibration");
  }
  out.disparity_rms_before = disparityRms(s, false).first;
  solvePattern(s);
  const double sigma_d = std::max(0.1, disparityRms(s, false).first);
  double best_cost = jointCost(s, sigma_d);
  report(0, best_cost);
  JointState best = s;
  best.ddelta = s.ddelta.clone();
  out.stop_reason = "stopped after " + std::to_string(options.max_rounds) + " rounds, the limit";
  so.max_num_iterations = 20;  // a step of the alternation; the rounds carry it on
  for (int round = 1; round <= options.max_rounds; ++round) {
    {
      ceres::Problem problem;
      buildJoint(problem, s, sigma_d, false);
      solveCalibration(problem, so, {}, "RGB-D calibration");
    }
    solvePattern(s);
    const double cost = jointCost(s, sigma_d);
    report(round, cost);
    const double before = best_cost;
    if (cost < best_cost) {
      best_cost = cost;
      best = s;
      best.ddelta = s.ddelta.clone();
      out.best_round = round;
    }
    if (cost >= before) {
      out.stop_reason = "round " + std::to_string(round) + " did not lower the joint cost; round " + std::to_string(out.best_round) + "'s state is kept";
      break;
    }
    if (before - cost < options.min_decrease * before) {
      char text[160];
      std::snprintf(text, sizeof text, "converged: round %d lowered the joint cost by %.3g%%, less than %.3g%%", round, 100 * (before - cost) / before,
                    100 * options.min_decrease);
      out.stop_reason = text;
      break;
    }
  }
  s = best;

  // Standard deviations of what the rounds fitted, from the final joint problem. Ddelta is a
  // free parameter per pixel too, solved between the rounds: it is marginalised out (the Schur
  // complement of its diagonal block), or every deviation that trades with the pattern (the
  // depth principal point and the pose above all) would come out many times too small. And a
  // real Kinect's disparity errors are correlated over tens of pixels (along the columns above
  // all), so its samples are not independent: their information is divided by the variance
  // inflation of a correlated field, f = sum of the residuals' autocorrelation over the lags of
  // a window (N / f independent samples).
  {
    // The colour camera was fitted on these corners too: its uncertainty is the poses' as well.
    ceres::Problem problem;
    buildJoint(problem, s, sigma_d, false, false);
    std::vector<double*> blocks = {s.c01, s.alpha};
    if (!use_ir) {
      blocks.push_back(s.Kd);
      blocks.push_back(s.rel.data());
    }
    blocks.push_back(s.Kc);
    blocks.push_back(s.Dc);
    for (auto& b : s.boards) blocks.push_back(b.data());
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    eo.num_threads = 1;
    double cost = 0;
    std::vector<double> residuals;
    ceres::CRSMatrix J;
    problem.Evaluate(eo, &cost, &residuals, nullptr, &J);
    const int m = J.num_cols;
    size_t corner_rows = 0;
    for (const auto& v : views) corner_rows += 2 * (v.color.board.size() + (use_ir ? v.ir.board.size() : 0));
    std::vector<const DepthSample*> row_sample(corner_rows, nullptr);
    for (size_t i = 0; i < views.size(); ++i)
      for (const auto& p : samples[i]) row_sample.push_back(&p);
    if (row_sample.size() != static_cast<size_t>(J.num_rows)) throw std::logic_error("RGB-D covariance: the rows do not match the problem");

    out.disparity_correlation = disparityCorrelationInflation(samples, residuals, corner_rows, options.pixel_step);
    Eigen::MatrixXd Hc = Eigen::MatrixXd::Zero(m, m), Hd = Eigen::MatrixXd::Zero(m, m);
    std::map<int, std::pair<Eigen::VectorXd, double>> pixel;  // v * width + u -> (sum of d J_r, sum of d^2)
    Eigen::VectorXd row(m);
    for (int r = 0; r < J.num_rows; ++r) {
      row.setZero();
      for (int k = J.rows[static_cast<size_t>(r)]; k < J.rows[static_cast<size_t>(r) + 1]; ++k)
        row(J.cols[static_cast<size_t>(k)]) = J.values[static_cast<size_t>(k)];
      const DepthSample* p = row_sample[static_cast<size_t>(r)];
      (p ? Hd : Hc).selfadjointView<Eigen::Lower>().rankUpdate(row);
      if (!p) continue;
      const double dp = std::exp(s.alpha[0] - s.alpha[1] * p->d) / sigma_d;  // d(residual)/d(Ddelta at its pixel)
      auto& [g, h] = pixel.try_emplace(p->v * depth0.width + p->u, Eigen::VectorXd::Zero(m), 0.0).first->second;
      g += dp * row;
      h += dp * dp;
    }
    for (const auto& [key, gh] : pixel)
      if (gh.second > 0) Hd.selfadjointView<Eigen::Lower>().rankUpdate(gh.first, -1.0 / gh.second);
    const Eigen::MatrixXd H = Eigen::MatrixXd(Hc.selfadjointView<Eigen::Lower>()) + Eigen::MatrixXd(Hd.selfadjointView<Eigen::Lower>()) / out.disparity_correlation;
    const double dof = static_cast<double>(J.num_rows) - m - static_cast<double>(pixel.size());
    // Jacobi scaling first: c1's column is 10^8 times fx's.
    const Eigen::VectorXd scale = H.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(scale.asDiagonal() * H * scale.asDiagonal(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (dof > 0 && svd.singularValues()(m - 1) > 1e-12 * svd.singularValues()(0)) {
      const Eigen::MatrixXd cov = scale.asDiagonal() * svd.solve(Eigen::MatrixXd::Identity(m, m)) * scale.asDiagonal() * (2 * cost / dof);
      auto sd = [&](int column) { return std::sqrt(std::max(0.0, cov(column, column))); };
      // Columns in the order of `blocks`, each block by its tangent size (alpha: alpha1 only).
      out.stddev.disparity = {sd(0), sd(1)};
      out.stddev.alpha1 = sd(2);
      if (!use_ir) {
        for (int k = 0; k < 4; ++k) out.stddev.depth_intrinsics[static_cast<size_t>(k)] = sd(3 + k);
        for (int k = 0; k < 3; ++k) {
          out.stddev.rotation[static_cast<size_t>(k)] = sd(7 + k);
          out.stddev.translation[static_cast<size_t>(k)] = sd(10 + k);
        }
      }
    }
  }

  out.color = color.camera;
  out.depth = depth0;
  out.depth.fx = s.Kd[0]; out.depth.fy = s.Kd[1]; out.depth.cx = s.Kd[2]; out.depth.cy = s.Kd[3];
  out.depth.k1 = s.Dd[0]; out.depth.k2 = s.Dd[1]; out.depth.p1 = s.Dd[2]; out.depth.p2 = s.Dd[3]; out.depth.k3 = s.Dd[4];
  out.depth_distortion_fitted = use_ir;
  out.depth_to_color = poseFromParams(s.rel.data());
  out.disparity = options.disparity_start;
  out.disparity.c0 = s.c01[0];
  out.disparity.c1 = s.c01[1];
  out.disparity.alpha0 = s.alpha[0];
  out.disparity.alpha1 = s.alpha[1];
  out.disparity.distortion = s.ddelta;
  const auto [rms, n] = disparityRms(s, true);
  out.disparity_rms = rms;
  out.disparity_samples = n;
  double sum = 0;
  size_t m = 0;
  for (size_t i = 0; i < views.size(); ++i)
    for (size_t j = 0; j < views[i].color.board.size(); ++j, ++m) {
      const cv::Point3f& X = views[i].color.board[j];
      if (auto px = out.color.project(poseFromParams(s.boards[i].data()) * Eigen::Vector3d(X.x, X.y, X.z)))
        sum += (*px - Eigen::Vector2d(views[i].color.image[j].x, views[i].color.image[j].y)).squaredNorm();
    }
  out.color_rms = std::sqrt(sum / static_cast<double>(m));
  out.views = views.size();
  out.views_with_ir = use_ir ? ir_views.size() : 0;
  out.nearest_board_m = 1e9;
  for (size_t i = 0; i < views.size(); ++i) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& X : views[i].color.board) centre += Eigen::Vector3d(X.x, X.y, X.z);
    centre /= static_cast<double>(std::max<size_t>(1, views[i].color.board.size()));
    const double z = (color.board_to_camera[i] * centre).z();
    out.nearest_board_m = std::min(out.nearest_board_m, z);
    out.farthest_board_m = std::max(out.farthest_board_m, z);
  }
  if (use_ir) {
    double s2 = 0;
    size_t k = 0;
    for (size_t i = 0; i < views.size(); ++i)
      for (size_t j = 0; j < views[i].ir.board.size(); ++j, ++k) {
        const cv::Point3f& X = views[i].ir.board[j];
        const Pose board_in_depth = out.depth_to_color.inverse() * poseFromParams(s.boards[i].data());
        if (auto px = out.depth.project(board_in_depth * Eigen::Vector3d(X.x, X.y, X.z)))
          s2 += (*px - Eigen::Vector2d(views[i].ir.image[j].x, views[i].ir.image[j].y)).squaredNorm();
      }
    out.ir_rms = std::sqrt(s2 / static_cast<double>(k));
  }
  return out;
}

RgbdCalibration nominalRgbdCalibration(const KinectConfig& k) {
  RgbdCalibration c;
  c.color = k.color;
  c.depth = k.depth;
  c.depth_to_color = Pose::Identity();
  c.depth_to_color.translation() = k.depth_to_color_translation;
  c.disparity = k.disparity;
  c.disparity.distortion.release();  // the pattern is what calibration measures; nominal is none
  return c;
}

}  // namespace gazelab
