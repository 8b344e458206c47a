#include "control/lens_control.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gazelab {

const char* zoomModeName(ZoomMode m) { return m == ZoomMode::Table ? "table" : "continuous"; }

LensControl::LensControl(const ActiveHeadConfig& head, const ActiveHeadCalibration& calibration, const LensControlOptions& options)
    : head_(head), calibration_(calibration), options_(options) {}

double LensControl::faceWidth(int which, double zoom, double focus, double distance) const {
  return calibration_.camera(which, zoom, focus, head_).fx * options_.face_width_m / distance;
}

double LensControl::zoomFor(int which, double distance) const {
  const double want = options_.face_width_px;
  if (options_.mode == ZoomMode::Table) {
    double best = 0, best_error = std::numeric_limits<double>::infinity();
    for (double z : options_.table_zooms) {
      const double e = std::abs(std::log(faceWidth(which, z, 0.5, distance) / want));
      if (e < best_error) best = z, best_error = e;
    }
    return best;
  }
  // The width grows with zoom over the lens's range: bisection.
  if (faceWidth(which, 0, 0.5, distance) >= want) return 0;
  if (faceWidth(which, 1, 0.5, distance) <= want) return 1;
  double lo = 0, hi = 1;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (faceWidth(which, mid, 0.5, distance) < want ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void LensControl::update(const ActiveHeadState& state, const std::array<double, 2>& distance, double dt, std::array<double, 2>& zoom,
                         std::array<double, 2>& focus) const {
  const double margin = std::log1p(options_.zoom_deadband), step = options_.zoom_rate * std::max(dt, 0.0);
  for (size_t k = 0; k < 2; ++k) {
    const int which = static_cast<int>(k);
    zoom[k] = std::clamp(state.zoom[k], 0.0, 1.0);
    focus[k] = std::clamp(state.focus[k], 0.0, 1.0);
    const double d = distance[k];
    if (!(d > 0) || !std::isfinite(d)) continue;
    auto error = [&](double z) { return std::abs(std::log(faceWidth(which, z, state.focus[k], d) / options_.face_width_px)); };
    double present = zoom[k];
    if (options_.mode == ZoomMode::Table) {  // the table's position nearest the present zoom
      present = *std::min_element(options_.table_zooms.begin(), options_.table_zooms.end(),
                                  [&](double a, double b) { return std::abs(a - zoom[k]) < std::abs(b - zoom[k]); });
    }
    const double candidate = zoomFor(which, d);
    const double target = error(present) - error(candidate) > margin ? candidate : present;
    zoom[k] = std::clamp(target, zoom[k] - step, zoom[k] + step);
    const double sharp = calibration_.focusFor(which, zoom[k], d, head_);
    if (std::abs(sharp - focus[k]) * std::abs(head_.focus_dioptres.y()) > options_.focus_deadband_dioptres) focus[k] = sharp;
  }
}

}  // namespace gazelab
