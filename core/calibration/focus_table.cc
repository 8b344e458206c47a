#include "calibration/focus_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <Eigen/QR>

#include <opencv2/imgproc.hpp>

#include "calibration/camera_calibration.h"

namespace gazelab {

double imageSharpness(const cv::Mat& image, const cv::Rect& region) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (region.area() > 0) grey = grey(region & cv::Rect(0, 0, grey.cols, grey.rows));
  cv::Mat lap;
  cv::Laplacian(grey, lap, CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(lap, mean, sd);
  return sd[0] * sd[0];
}

std::optional<double> sharpestFocus(const std::vector<double>& f, const std::vector<double>& s) {
  if (f.size() < 3 || f.size() != s.size()) throw CalibrationError("a focus sweep needs at least 3 settings, each with its sharpness");
  const size_t k = static_cast<size_t>(std::max_element(s.begin(), s.end()) - s.begin());
  const double low = *std::min_element(s.begin(), s.end()), half = low + 0.5 * (s[k] - low);

  // The centre of the span above half the peak, its ends interpolated: the depth of field makes
  // the curve's top flat, and noise picks its highest sample anywhere on it.
  size_t a = k, b = k;
  while (a > 0 && s[a - 1] >= half) --a;
  while (b + 1 < s.size() && s[b + 1] >= half) ++b;
  // The span reaches an end, or the peak stands less than twice above the sweep's ends: the
  // sweep does not bracket the focus, or the object stays within the depth of field over much
  // of it (wide zoom). No focus to find.
  if (a == 0 || b + 1 == s.size() || s[k] < 2 * std::max(s.front(), s.back())) return std::nullopt;
  const double left = f[a - 1] + (f[a] - f[a - 1]) * (half - s[a - 1]) / (s[a] - s[a - 1]);
  const double right = f[b] + (f[b + 1] - f[b]) * (s[b] - half) / (s[b] - s[b + 1]);
  return 0.5 * (left + right);
}

std::vector<double> focusSweepSettings() {
  std::vector<double> f;
  for (int k = 0; k <= 20; ++k) f.push_back(k / 20.0);
  return f;
}

cv::Rect sweepRegion(cv::Size image, const std::vector<cv::Point2f>* corners) {
  if (corners && !corners->empty()) return cv::boundingRect(*corners);
  return cv::Rect(image.width / 3, image.height / 3, image.width / 3, image.height / 3);
}

double FocusTable::focusAt(double z) const { return std::clamp(a + b * z, 0.0, 1.0); }

FocusTable fitFocusTable(double distance, const std::vector<FocusSweep>& sweeps) {
  FocusTable t;
  t.distance = distance;
  Eigen::MatrixXd A(0, 2);
  Eigen::VectorXd y(0);
  std::string flat;
  for (const FocusSweep& s : sweeps) {
    t.zoom.push_back(s.zoom);
    t.sharpest.push_back(sharpestFocus(s.focus, s.sharpness));
    if (!t.sharpest.back()) {
      char zoom[32];
      std::snprintf(zoom, sizeof zoom, "%s%.2f", flat.empty() ? "" : ", ", s.zoom);
      flat += zoom;
      continue;
    }
    A.conservativeResize(A.rows() + 1, 2);
    y.conservativeResize(y.rows() + 1);
    A.row(A.rows() - 1) << 1.0, s.zoom;
    y(y.rows() - 1) = *t.sharpest.back();
  }
  if (A.rows() < 2 || (A.col(1).array() - A(0, 1)).abs().maxCoeff() < 1e-9)
    throw CalibrationError("focus table: the sweeps found a sharpest focus at fewer than 2 zooms (no peak at zoom " + flat +
                           "); hold the object at the table's distance, centred, and sweep again");
  const Eigen::Vector2d line = A.colPivHouseholderQr().solve(y);
  t.a = line(0);
  t.b = line(1);
  t.residual_rms = std::sqrt((A * line - y).squaredNorm() / static_cast<double>(y.rows()));
  return t;
}

}  // namespace gazelab
