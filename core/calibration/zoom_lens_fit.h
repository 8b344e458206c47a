#pragma once
// Zoom-lens tables (seed 000 §2, Eq. 1): from camera calibrations at sampled (zoom, focus)
// settings, each intrinsic (fx, fy, ox, oy, k1, k2, k3) as p = K0 + K1 z + K2 f + K3 z^2 +
// K4 f^2 + K5 z f by linear least squares, with the fit's residuals and its leave-one-out
// prediction error. With Willson's one focus per zoom, focus follows zoom and the six terms are
// not all independent: the minimum-norm solution keeps predictions along the sampled settings.
#include <array>
#include <vector>

#include "camera/camera_model.h"
#include "config/lab_config.h"

namespace gazelab {

struct ZoomCalibrationSample {
  double zoom = 0, focus = 0;  // the lens settings, 0..1
  CameraModel camera;          // its calibration at them
};

struct ZoomLensFit {
  ZoomLens lens;
  int rank = 0;                              // independent terms among Eq. 1's six at these samples
  std::array<double, 7> residual_rms{};      // fx, fy, ox, oy (px) and k1, k2, k3, over the samples
  std::vector<double> leave_one_out_fx;      // per sample: |predicted - calibrated| / calibrated fx
  double leave_one_out_fx_max = 0;
};

// Needs at least 7 samples (6 terms and one to leave out); throws CalibrationError otherwise.
ZoomLensFit fitZoomLens(const std::vector<ZoomCalibrationSample>& samples);

}  // namespace gazelab
