#pragma once
// Willson's one focus per zoom (seed 000 §2): for an object at the distance the camera works at,
// the focus setting at which it is sharpest. The focus is swept with the object held still and
// each image's sharpness measured (the variance of its Laplacian over the object); the setting is
// the centre of the span where the sharpness exceeds half its peak. A table holds one such
// setting per zoom for one distance.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gazelab {

// Variance of the Laplacian of the grey image within `region` (empty: all of it).
double imageSharpness(const cv::Mat& image, const cv::Rect& region = {});

// The centre of the span around the sharpest sample where the sharpness exceeds half of its
// rise above the lowest, the span's ends interpolated linearly; focus values in increasing
// order. Nothing when that span reaches an end of the sweep or the peak is not twice the
// sharpness at the sweep's ends: the sweep does not bracket the
// focus, or the object stays within the depth of field over much of it (wide zoom), where the
// caller's nominal focus will do.
// Throws CalibrationError for fewer than 3 samples or mismatched sizes.
std::optional<double> sharpestFocus(const std::vector<double>& focus, const std::vector<double>& sharpness);

// The distance a focus table is made for by default: where the participant sits from the head, m.
constexpr double kFocusTableDistance = 1.2;
// The settings a sweep steps the focus through: 0, 0.05, .., 1.
std::vector<double> focusSweepSettings();
// Where a sweep measures sharpness: the board's outline where it was found, else the image's
// middle third.
cv::Rect sweepRegion(cv::Size image, const std::vector<cv::Point2f>* board_corners);

// One sweep: the focus stepped over its range at one zoom, the object held still at the
// table's distance, and each image's sharpness.
struct FocusSweep {
  double zoom = 0;
  std::vector<double> focus, sharpness;  // focus in increasing order
};

// Willson's table for one object distance: each sweep's sharpest focus, and the tracking line
// focus = a + b zoom fitted to those by least squares. The line is what the lens is driven by:
// at one distance the in-focus setting changes smoothly with zoom, and the line averages out
// the sweeps' jitter, which Eq. 1's fit would otherwise read as focus varying on its own.
struct FocusTable {
  double distance = 0;                         // m, of the object brought into focus
  std::vector<double> zoom;                    // per sweep
  std::vector<std::optional<double>> sharpest; // per sweep; nothing where it found no peak
  double a = 0, b = 0;
  double residual_rms = 0;                     // of the sharpest settings about the line
  double focusAt(double zoom) const;           // the line, within 0..1
};

// Throws CalibrationError (naming the zooms) when fewer than 2 sweeps found a peak.
FocusTable fitFocusTable(double distance, const std::vector<FocusSweep>& sweeps);

}  // namespace gazelab
