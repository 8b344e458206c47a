#pragma once
// Joint calibration of a Kinect's colour and depth cameras (Herrera, Kannala & Heikkilä 2012):
// colour intrinsics with radial and tangential distortion (Eq. 38-42), depth intrinsics, the
// disparity model z = 1 / (c1 dk + c0) (Eq. 43), the spatial distortion Ddelta(u,v)
// exp(alpha0 - alpha1 d) (Eq. 45) and the depth-to-colour pose. The boards' planes seen by both
// cameras start the pose (Eq. 48-50, orthonormalised by SVD); everything is then refined in
// Ceres on the colour corners and the disparity-space cost (Eq. 52), alternating with Ddelta
// solved per pixel in closed form (Eq. 53).
//
// Takes views of a chessboard with the raw disparity grabbed at the same instant (and, where
// there are some, the board's corners in the IR image). Gives the calibration with standard
// deviations from the covariance of the final joint problem. The weights of Eq. 52 (sigma_c,
// sigma_d) are set once and held, so that every round of the alternation lowers one joint
// cost; the best round is kept and the reason for stopping said. The depth camera's lens
// distortion is fitted only where IR corners observe it: planes alone do not (Herrera's
// toolbox holds it too), and left free it bends into what Ddelta and the disparity model carry.
// Refuses (CalibrationError) fewer than 4 views, disparity images of the wrong size or type,
// boards with too few disparity readings, and a stop asked by `progress`.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calibration/camera_calibration.h"
#include "camera/kinect_disparity_model.h"

namespace gazelab {

struct KinectConfig;

struct RgbdView {
  PlanarView color;    // the board's corners in the colour image
  cv::Mat disparity;   // CV_16UC1 raw 11-bit disparity as the Kinect (or fakenect) writes it; 2047 = none
  // Optional: the same board's corners in the IR image (libfreenect's IR mode, projector
  // covered). Planes alone hold the depth camera's principal point weakly; its own corners do.
  // Used when at least 4 views have them.
  PlanarView ir;
};

struct RgbdCalibrationOptions {
  // The factory values the solve starts from (lab file [kinect]): depth intrinsics, the
  // depth-to-colour offset, c0, c1 and alpha. Only Ddelta * exp(alpha0) is observable, so alpha0
  // stays at its start; without IR corners so does the depth camera's lens distortion.
  CameraModel depth_start;
  Pose depth_to_color_start = Pose::Identity();
  KinectDisparityModel disparity_start;
  int pixel_step = 4;          // disparity samples on every Nth pixel of a board, both ways
  int max_rounds = 20;         // joint refinement <-> Ddelta rounds
  double min_decrease = 1e-3;  // stop when a round lowers the joint cost by less than this share of it
  // After each round: its number (0 is the start: Eq. 43 without Ddelta) and the joint cost;
  // return false to stop.
  std::function<bool(int round, double cost)> progress;
};

// One standard deviation of each fitted parameter, from the final joint problem's covariance
// scaled by its residual variance; 0 for a parameter held.
struct RgbdUncertainty {
  std::array<double, 4> depth_intrinsics{};  // fx, fy, cx, cy (px)
  std::array<double, 2> disparity{};         // c0, c1
  double alpha1 = 0;
  std::array<double, 3> rotation{};          // the depth-to-colour rotation vector (rad)
  std::array<double, 3> translation{};       // the depth-to-colour translation (m)
};

struct RgbdCalibration {
  CameraModel color, depth;
  Pose depth_to_color = Pose::Identity();   // x_color = T x_depth
  KinectDisparityModel disparity;           // c0, c1, alpha0, alpha1 and Ddelta (CV_32F, depth image size)
  double color_rms = 0;                     // px
  double disparity_rms = 0;                 // corrected-disparity residual, disparity units
  double disparity_rms_before = 0;          // the same before Ddelta and alpha (plain Eq. 43)
  size_t disparity_samples = 0;
  Pose depth_to_color_start;                // the plane-based start of Eq. 49-50
  double ir_rms = 0;                        // px, when IR corners were given
  bool depth_distortion_fitted = false;     // true only with IR corners
  RgbdUncertainty stddev;
  // How much the disparity residuals' spatial correlation inflates their variance (1: white
  // noise; about 7 on a real Kinect); the deviations above take it into account.
  double disparity_correlation = 1;
  std::vector<double> round_costs;          // the joint cost after each round (round 0: the start)
  int best_round = 0;                       // the round whose state this is
  std::string stop_reason;
  // What the views span, for the plausibility check: the boards' distances from the colour
  // camera (m) and how many views had IR corners.
  double nearest_board_m = 0, farthest_board_m = 0;
  size_t views = 0, views_with_ir = 0;
};

RgbdCalibration calibrateRgbd(const std::vector<RgbdView>& views, cv::Size color_size, const RgbdCalibrationOptions& options);

// The factory values of a lab file's [kinect] section, for when no RGB-D calibration is loaded.
RgbdCalibration nominalRgbdCalibration(const KinectConfig& kinect);

}  // namespace gazelab
