#pragma once
// Camera intrinsics from views of a planar board (Zhang, seed 001 §5): homographies, the
// closed-form start from the matrix B = A^-T A^-1 (Eq. 24-30), a linear start for the radial
// distortion (Eq. 34-35), then maximum-likelihood refinement of the intrinsics, the distortion
// (k1, k2, p1, p2, k3) and every view's pose together in Ceres (Eq. 37).
#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "camera/camera_model.h"
#include "geometry/pose.h"

namespace gazelab {

// A calibration that cannot be computed from what it was given (too few views, a degenerate
// set of views, a solver that did not converge); the message says what to change.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraCalibrationOptions {
  bool fix_aspect_ratio = false;         // fy / fx held at aspect_ratio (OpenCV's CALIB_FIX_ASPECT_RATIO)
  double aspect_ratio = 1.0;
  bool zero_tangential_distortion = false;  // p1 = p2 = 0
  bool fix_k3 = false;                    // k3 = 0
  int max_iterations = 200;
  // Called after every solver iteration with its number and cost; return false to stop.
  std::function<bool(int iteration, double cost)> progress;
};

// Corners of one view: board points (z = 0, metres) and where they were seen (pixels).
struct PlanarView {
  std::vector<cv::Point3f> board;
  std::vector<cv::Point2f> image;
};

struct CameraCalibration {
  CameraModel camera;
  std::vector<Pose> board_to_camera;   // one per view
  double rms = 0;                      // sqrt(mean squared corner error), pixels, as OpenCV reports it
  std::vector<double> per_view_rms;
  // One standard deviation of fx, fy, cx, cy, k1, k2, p1, p2, k3 from the solver's covariance
  // scaled by the residual variance; 0 for a parameter held fixed.
  std::array<double, 9> stddev{};
  CameraModel initial;                 // the closed-form start, for diagnostics
  int iterations = 0;
};

// Throws CalibrationError for fewer than 3 views, views with fewer than 4 corners or a
// mismatched count, boards that do not change orientation between views (the degenerate
// case of §5), a solve stopped by `progress`, or one that did not converge.
CameraCalibration calibrateCamera(const std::vector<PlanarView>& views, cv::Size image_size,
                                  const CameraCalibrationOptions& options = {});

// The board's pose in a calibrated camera (board -> camera), from its corners (solvePnP).
Pose boardPose(const CameraModel& camera, const PlanarView& view);

// RMS reprojection error of views that were not in the fit: each view's board pose is solved
// with the intrinsics held fixed (solvePnP), so only the intrinsics are tested.
double heldOutRms(const CameraModel& camera, const std::vector<PlanarView>& views);

}  // namespace gazelab
