#pragma once
// The transform between the robot's base and a fixed camera, and the offset of a marker on
// the robot's hand (seed 001 §9, Eq. 60-67). The camera sees the marker (a small chessboard)
// at many hand poses that the robot reports. A closed-form start on the marker's positions
// (Procrustes, alternating with the linear solve for the offset) is refined in Ceres on the
// marker corners' reprojection error.
#include <vector>

#include <opencv2/core/types.hpp>

#include "calibration/board.h"
#include "calibration/camera_calibration.h"

namespace gazelab {

struct RobotMarkerSample {
  Pose base_from_hand = Pose::Identity();  // forward kinematics at the capture
  std::vector<cv::Point2f> corners;        // the marker's inner corners as detected, in any of its symmetric orders
};

struct RobotMarkerCalibration {
  Pose camera_from_base = Pose::Identity();
  Pose hand_from_marker = Pose::Identity();  // the marker frame (board corner 0, z out of the board) in the hand
  Eigen::Vector3d marker_centre_in_hand = Eigen::Vector3d::Zero();
  double rms = 0;                            // corner reprojection error, pixels
  std::vector<double> per_sample_rms;
  double closed_form_position_rms = 0;       // m, of Eq. 63 at the closed-form start
  // Each sample's marker pose in the camera with its symmetric order resolved (for the
  // comparison with OpenCV's hand-eye solvers on the same samples).
  std::vector<Pose> camera_from_marker;
};

// Closed form of Eq. 63 on positions: X_i = R (Y_i + Q_i t) + T, for the marker's centre X_i
// seen by the camera, the hand's position Y_i and orientation Q_i. Returns (R, T) as a pose and t.
struct MarkerPositionFit {
  Pose camera_from_base = Pose::Identity();
  Eigen::Vector3d marker_in_hand = Eigen::Vector3d::Zero();
  double rms = 0;  // m
};
MarkerPositionFit fitMarkerPositions(const std::vector<Pose>& base_from_hand, const std::vector<Eigen::Vector3d>& marker_in_camera);

// Throws CalibrationError with fewer than 6 samples, or hand poses that do not rotate enough
// (less than 20 degrees between some two) for the offset to be observable.
RobotMarkerCalibration calibrateRobotMarker(const CameraModel& camera, const BoardSpec& marker, const std::vector<RobotMarkerSample>& samples);

}  // namespace gazelab
