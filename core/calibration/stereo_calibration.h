#pragma once
// The relative pose of two calibrated cameras that see the same board at the same instants:
// the active head's pair, or any two fixed cameras. Started from the cameras' own
// calibrations and the mean of the per-instant relative poses, then the board's pose per
// instant, the left-to-right pose and (unless held, as OpenCV's CALIB_FIX_INTRINSIC) both
// cameras' intrinsics are refined together in Ceres: the pair constrains each camera's
// principal point better than its own views do.
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "calibration/camera_calibration.h"

namespace gazelab {

struct StereoCalibrationOptions {
  bool refine_intrinsics = true;
  int max_iterations = 100;
  std::function<bool(int iteration, double cost)> progress;  // return false to stop
};

struct StereoCalibration {
  Pose right_from_left = Pose::Identity();  // x_right = R x_left + t, OpenCV's stereoCalibrate (R, T)
  CameraModel left_camera, right_camera;    // as refined (or as given when held)
  double rms = 0;                           // over the corners of both images, pixels
  std::vector<double> per_view_rms;         // per instant, both images
  double rotation_sd_deg = 0;               // largest one-sigma of the rotation's three angles
  double translation_sd_m = 0;              // largest one-sigma of the translation's components
  // The active head's vergence joint angles (left, right; rad) while the pair was captured: the
  // reference of Atienza & Zelinsky's Eq. 3-5 (calibration/vergence.h). Unknown for two fixed
  // cameras, and for a file that does not say.
  std::optional<std::array<double, 2>> vergence_reference;
};

// left[i] and right[i] are the same board at the same instant, corners in the same order.
// Throws CalibrationError for fewer than 3 pairs, mismatched pairs or a stopped solve.
StereoCalibration calibrateStereo(const std::vector<PlanarView>& left, const std::vector<PlanarView>& right,
                                  const CameraModel& left_camera, const CameraModel& right_camera,
                                  const StereoCalibrationOptions& options = {});

// The mean of rotations: the rotation nearest (Frobenius) to their sum, by SVD.
Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d>& rotations);

}  // namespace gazelab
