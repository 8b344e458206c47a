#pragma once
// Joint calibration of a Kinect's colour and depth cameras (Herrera et al., seed 001 §6):
// colour intrinsics with radial and tangential distortion (Eq. 38-42), depth intrinsics, the
// disparity model z = 1 / (c1 dk + c0) (Eq. 43), the spatial distortion Ddelta(u,v)
// exp(alpha0 - alpha1 d) (Eq. 45) and the depth-to-colour pose. The boards' planes seen by both
// cameras start the pose (Eq. 48-50, orthonormalised by SVD); everything is then refined in
// Ceres on the colour corners and the disparity-space cost (Eq. 52), alternating with Ddelta
// solved per pixel in closed form (Eq. 53).
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calibration/camera_calibration.h"
#include "camera/kinect_disparity_model.h"

namespace gazelab {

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
  // stays at its start.
  CameraModel depth_start;
  Pose depth_to_color_start = Pose::Identity();
  KinectDisparityModel disparity_start;
  int pixel_step = 4;          // disparity samples on every Nth pixel of a board, both ways
  int rounds = 10;             // joint refinement <-> Ddelta rounds (the pattern and the depth intrinsics trade slowly)
  std::function<bool(int round, double cost)> progress;  // return false to stop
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
};

// Throws CalibrationError for fewer than 4 views, disparity images of the wrong size or type,
// or boards with too few disparity readings.
RgbdCalibration calibrateRgbd(const std::vector<RgbdView>& views, cv::Size color_size, const RgbdCalibrationOptions& options);

}  // namespace gazelab
