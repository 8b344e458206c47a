#include "calibration/robot_marker.h"

#include <cmath>

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include "calibration/pose_params.h"
#include "calibration/reprojection.h"
#include "calibration/stereo_calibration.h"

namespace gazelab {

namespace {

// Kabsch: the rotation and translation taking points a onto points b in least squares.
Pose procrustes(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += (a[i] - ma) * (b[i] - mb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  Pose p = Pose::Identity();
  p.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  p.translation() = mb - p.linear() * ma;
  return p;
}

// The index permutations that turn a board's corner order into its other symmetric orders:
// 180 degrees for any board, and 90 and 270 for a square one.
std::vector<std::vector<size_t>> symmetricOrders(const BoardSpec& b) {
  std::vector<std::vector<size_t>> out;
  const size_t n = static_cast<size_t>(b.cols * b.rows);
  std::vector<size_t> id(n), half(n);
  for (size_t k = 0; k < n; ++k) {
    id[k] = k;
    half[k] = n - 1 - k;
  }
  out.push_back(id);
  out.push_back(half);
  if (b.cols == b.rows) {
    const int m = b.cols;
    std::vector<size_t> quarter(n), three(n);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) {
        quarter[static_cast<size_t>(r * m + c)] = static_cast<size_t>(c * m + (m - 1 - r));
        three[static_cast<size_t>(r * m + c)] = static_cast<size_t>((m - 1 - c) * m + r);
      }
    out.push_back(quarter);
    out.push_back(three);
  }
  return out;
}

// A marker corner: marker -> hand (6, estimated), hand -> base (known), base -> camera (6).
struct MarkerCornerError {
  MarkerCornerError(const CameraModel& c, const cv::Point3f& X, const cv::Point2f& seen, const Pose& base_from_hand)
      : corner(X, seen), intrinsics{c.fx, c.fy, c.cx, c.cy}, distortion{c.k1, c.k2, c.p1, c.p2, c.k3} {
    const auto q = poseToParams(base_from_hand);
    std::copy(q.begin(), q.end(), hand);
  }
  template <typename T>
  bool operator()(const T* hand_from_marker, const T* camera_from_base, T* residual) const {
    const T Xb[3] = {T(corner.X[0]), T(corner.X[1]), T(corner.X[2])};
    const T H[6] = {T(hand[0]), T(hand[1]), T(hand[2]), T(hand[3]), T(hand[4]), T(hand[5])};
    T in_hand[3], in_base[3], in_camera[3];
    transformPoint(hand_from_marker, Xb, in_hand);
    transformPoint(H, in_hand, in_base);
    transformPoint(camera_from_base, in_base, in_camera);
    const T K[4] = {T(intrinsics[0]), T(intrinsics[1]), T(intrinsics[2]), T(intrinsics[3])};
    const T D[5] = {T(distortion[0]), T(distortion[1]), T(distortion[2]), T(distortion[3]), T(distortion[4])};
    return corner.finish(K, D, in_camera, residual);
  }
  BoardCornerError corner;
  double intrinsics[4], distortion[5], hand[6];
};

}  // namespace

MarkerPositionFit fitMarkerPositions(const std::vector<Pose>& base_from_hand, const std::vector<Eigen::Vector3d>& X) {
  // Alternate: Procrustes on the marker's positions in the base for the current offset, then
  // the offset and T by linear least squares for that rotation (Eq. 63), from t = 0.
  MarkerPositionFit fit;
  const size_t n = X.size();
  for (int iteration = 0; iteration < 200; ++iteration) {
    std::vector<Eigen::Vector3d> in_base(n);
    for (size_t i = 0; i < n; ++i) in_base[i] = base_from_hand[i] * fit.marker_in_hand;
    fit.camera_from_base = procrustes(in_base, X);
    const Eigen::Matrix3d R = fit.camera_from_base.linear();
    Eigen::MatrixXd A(3 * n, 6);
    Eigen::VectorXd b(3 * n);
    for (size_t i = 0; i < n; ++i) {
      A.block<3, 3>(static_cast<Eigen::Index>(3 * i), 0) = R * base_from_hand[i].linear();
      A.block<3, 3>(static_cast<Eigen::Index>(3 * i), 3) = Eigen::Matrix3d::Identity();
      b.segment<3>(static_cast<Eigen::Index>(3 * i)) = X[i] - R * base_from_hand[i].translation();
    }
    const Eigen::VectorXd s = A.colPivHouseholderQr().solve(b);
    const Eigen::Vector3d t = s.head<3>();
    const double change = (t - fit.marker_in_hand).norm();
    fit.marker_in_hand = t;
    if (change < 1e-9) break;
  }
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += (fit.camera_from_base * (base_from_hand[i] * fit.marker_in_hand) - X[i]).squaredNorm();
  fit.rms = std::sqrt(sum / static_cast<double>(n));
  return fit;
}

RobotMarkerCalibration calibrateRobotMarker(const CameraModel& camera, const BoardSpec& marker, const std::vector<RobotMarkerSample>& samples) {
  if (samples.size() < 6) throw CalibrationError("robot-marker calibration needs at least 6 hand poses; got " + std::to_string(samples.size()));
  const size_t corners = static_cast<size_t>(marker.cols * marker.rows);
  double widest = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].corners.size() != corners)
      throw CalibrationError("robot-marker sample " + std::to_string(i + 1) + ": " + std::to_string(samples[i].corners.size()) +
                             " corners, the marker has " + std::to_string(corners));
    for (size_t j = 0; j < i; ++j)
      widest = std::max(widest, Eigen::AngleAxisd(samples[i].base_from_hand.linear().transpose() * samples[j].base_from_hand.linear()).angle());
  }
  if (widest < deg2rad(20))
    throw CalibrationError("robot-marker calibration: the hand turned at most " + std::to_string(rad2deg(widest)).substr(0, 4) +
                           " deg between poses; turn the wrist 20 deg or more so the marker's offset can be seen");

  // The marker's centre in the camera does not depend on its symmetric corner order.
  const std::vector<cv::Point3f> board = marker.objectPoints();
  const Eigen::Vector3d centre((marker.cols - 1) * marker.square / 2, (marker.rows - 1) * marker.square / 2, 0);
  std::vector<Pose> hands, seen;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& s : samples) {
    const Pose p = boardPose(camera, {board, s.corners});
    hands.push_back(s.base_from_hand);
    seen.push_back(p);
    centres.push_back(p * centre);
  }
  const MarkerPositionFit start = fitMarkerPositions(hands, centres);

  // Resolve each sample's corner order. With the start's rotation, every sample gives the
  // marker's orientation in the hand; samples detected in another symmetric order disagree by
  // 90 or 180 degrees, so the orientation most samples agree with is the reference, and each
  // sample takes the order whose pose lies nearest to the reference's prediction.
  const auto orders = symmetricOrders(marker);
  std::vector<Eigen::Matrix3d> in_hand;
  for (size_t i = 0; i < samples.size(); ++i)
    in_hand.push_back(hands[i].linear().transpose() * start.camera_from_base.linear().transpose() * seen[i].linear());
  Eigen::Matrix3d reference = in_hand[0];
  size_t best_votes = 0;
  for (size_t i = 0; i < in_hand.size(); ++i) {
    size_t votes = 0;
    for (size_t j = 0; j < in_hand.size(); ++j) votes += Eigen::AngleAxisd(in_hand[i].transpose() * in_hand[j]).angle() < deg2rad(30) ? 1 : 0;
    if (votes > best_votes) {
      best_votes = votes;
      reference = in_hand[i];
    }
  }
  std::vector<std::vector<cv::Point2f>> ordered(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Matrix3d predicted = start.camera_from_base.linear() * hands[i].linear() * reference;
    double best = 1e9;
    for (const auto& order : orders) {
      std::vector<cv::Point2f> c(corners);
      for (size_t k = 0; k < corners; ++k) c[k] = samples[i].corners[order[k]];
      const Pose p = boardPose(camera, {board, c});
      const double angle = Eigen::AngleAxisd(predicted.transpose() * p.linear()).angle();
      if (angle < best) {
        best = angle;
        ordered[i] = c;
        seen[i] = p;
      }
    }
  }
  std::vector<Eigen::Matrix3d> marker_rotations;
  for (size_t i = 0; i < samples.size(); ++i)
    marker_rotations.push_back(hands[i].linear().transpose() * start.camera_from_base.linear().transpose() * seen[i].linear());
  Pose hand_from_marker = Pose::Identity();
  hand_from_marker.linear() = meanRotation(marker_rotations);
  hand_from_marker.translation() = start.marker_in_hand - hand_from_marker.linear() * centre;

  std::array<double, 6> hm = poseToParams(hand_from_marker), cb = poseToParams(start.camera_from_base);
  ceres::Problem problem;
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t k = 0; k < corners; ++k)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<MarkerCornerError, 2, 6, 6>(new MarkerCornerError(camera, board[k], ordered[i][k], hands[i])),
                               nullptr, hm.data(), cb.data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  solveCalibration(problem, so, {}, "robot-marker calibration");

  RobotMarkerCalibration out;
  out.closed_form_position_rms = start.rms;
  out.camera_from_base = poseFromParams(cb.data());
  out.hand_from_marker = poseFromParams(hm.data());
  out.marker_centre_in_hand = out.hand_from_marker * centre;
  double total = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    double sum = 0;
    const Pose cm = out.camera_from_base * hands[i] * out.hand_from_marker;
    for (size_t k = 0; k < corners; ++k)
      if (auto px = camera.project(cm * Eigen::Vector3d(board[k].x, board[k].y, board[k].z)))
        sum += (*px - Eigen::Vector2d(ordered[i][k].x, ordered[i][k].y)).squaredNorm();
    total += sum;
    out.per_sample_rms.push_back(std::sqrt(sum / static_cast<double>(corners)));
    out.camera_from_marker.push_back(seen[i]);
  }
  out.rms = std::sqrt(total / static_cast<double>(corners * samples.size()));
  return out;
}

}  // namespace gazelab
