#pragma once
// Checks of an RGB-D calibration before it is written.
//   Plausibility: what a Kinect's depth (IR) camera can be: square pixels (fy/fx within 1%), a
//   principal point within 40 px of the image centre, and IR and colour cameras parallel (the
//   depth-to-colour rotation under 5 deg). Each breach is named with its likely causes, read
//   off the views (too few, boards at one distance, no IR corners).
//   Split half: the views calibrated again as two halves (odd and even); each parameter's two
//   values agree when they differ by at most 3 standard deviations of their difference (the
//   3-sigma tolerance Herrera's toolbox prints).
#include <string>
#include <vector>

#include "calibration/rgbd_calibration.h"

namespace gazelab {

struct RgbdPlausibilityLimits {
  double max_aspect_error = 0.01;          // |fy/fx - 1|
  double max_principal_offset_px = 40.0;   // from the image centre
  double max_rotation_deg = 5.0;           // depth to colour
};

// One line per breach ("depth fy/fx = 1.039, 3.9% from square pixels; likely: ..."); empty
// when the calibration is plausible.
std::vector<std::string> rgbdSuspicions(const RgbdCalibration& calibration, const RgbdPlausibilityLimits& limits = {});

struct SplitHalfRow {
  std::string name, unit;
  double odd = 0, odd_sd = 0, even = 0, even_sd = 0;
  // |odd - even| in standard deviations of the difference; infinite for values that differ
  // with no deviation to measure them by.
  double sigmas() const;
  bool agrees() const { return sigmas() <= 3.0; }
};

struct SplitHalfCheck {
  std::vector<SplitHalfRow> rows;  // depth fx fy cx cy, c0 c1 alpha1, rotation x y z, translation x y z
  size_t odd_views = 0, even_views = 0;
  bool agree() const;
};

// Calibrates the odd-numbered views (1st, 3rd, ...) and the even ones apart, side by side on
// two threads (options.progress is called from both: it may only stop them), and compares
// them. Throws CalibrationError when either half cannot be calibrated (fewer than 8 views in
// all) or is stopped, naming the half.
SplitHalfCheck splitHalfCheck(const std::vector<RgbdView>& views, cv::Size color_size, const RgbdCalibrationOptions& options);

}  // namespace gazelab
