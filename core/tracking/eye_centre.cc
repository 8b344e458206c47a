#include "tracking/eye_centre.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazelab {

namespace {

struct Gradient {
  float x, y, gx, gy;  // position, unit direction
};

// The objective over `img` (CV_32F) at every non-zero cell of `candidates`; the best cell.
cv::Point searchCentre(const cv::Mat& img, const cv::Mat& candidates, double threshold_k, cv::Mat& objective) {
  cv::Mat gx, gy, mag;
  cv::Sobel(img, gx, CV_32F, 1, 0, 3);
  cv::Sobel(img, gy, CV_32F, 0, 1, 3);
  cv::magnitude(gx, gy, mag);
  cv::Scalar mean, sd;
  cv::meanStdDev(mag, mean, sd);
  const float threshold = static_cast<float>(mean[0] + threshold_k * sd[0]);
  std::vector<Gradient> grads;
  for (int y = 1; y + 1 < img.rows; ++y)  // the border's gradients are the reflection's, not the image's
    for (int x = 1; x + 1 < img.cols; ++x) {
      const float m = mag.at<float>(y, x);
      if (m > threshold && m > 0) grads.push_back({float(x), float(y), gx.at<float>(y, x) / m, gy.at<float>(y, x) / m});
    }
  // Dark centres weigh more: the pupil, not a light reflection's or an eyelid crease's centre.
  cv::Mat dark;
  cv::GaussianBlur(img, dark, cv::Size(5, 5), 0);
  dark = 255.0 - dark;
  objective = cv::Mat::zeros(img.size(), CV_32F);
  cv::Point best(-1, -1);
  float best_value = -1;
  if (grads.empty()) return best;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      if (!candidates.at<uchar>(y, x)) continue;
      float sum = 0;
      for (const Gradient& g : grads) {
        const float dx = g.x - x, dy = g.y - y, d2 = dx * dx + dy * dy;
        if (d2 == 0) continue;
        const float dot = dx * g.gx + dy * g.gy;
        if (dot > 0) sum += dot * dot / d2;
      }
      const float value = sum / static_cast<float>(grads.size()) * dark.at<float>(y, x);
      objective.at<float>(y, x) = value;
      if (value > best_value) {
        best_value = value;
        best = cv::Point(x, y);
      }
    }
  return best;
}

// The peak between cells: a parabola through each axis's three values.
cv::Point2d subCell(const cv::Mat& f, cv::Point p) {
  auto offset = [](float a, float b, float c) {
    const float den = a - 2 * b + c;
    return den < 0 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0;
  };
  cv::Point2d q(p);
  if (p.x > 0 && p.x + 1 < f.cols && f.at<float>(p.y, p.x - 1) > 0 && f.at<float>(p.y, p.x + 1) > 0)
    q.x += offset(f.at<float>(p.y, p.x - 1), f.at<float>(p.y, p.x), f.at<float>(p.y, p.x + 1));
  if (p.y > 0 && p.y + 1 < f.rows && f.at<float>(p.y - 1, p.x) > 0 && f.at<float>(p.y + 1, p.x) > 0)
    q.y += offset(f.at<float>(p.y - 1, p.x), f.at<float>(p.y, p.x), f.at<float>(p.y + 1, p.x));
  return q;
}

// One search over `box` of the image resampled to `width` columns, candidates where `allowed`
// (the box's size) is non-zero; image coordinates.
EyeCentre searchBox(const cv::Mat& grey, const cv::Rect& box, const cv::Mat& allowed, int width, double threshold_k) {
  EyeCentre out;
  const double scale = std::min(1.0, static_cast<double>(width) / box.width);
  const cv::Size size(std::max(3, static_cast<int>(std::lround(box.width * scale))), std::max(3, static_cast<int>(std::lround(box.height * scale))));
  cv::Mat img, cand;
  grey(box).convertTo(img, CV_32F);
  cv::resize(img, img, size, 0, 0, cv::INTER_AREA);
  cv::resize(allowed, cand, size, 0, 0, cv::INTER_NEAREST);
  cv::Mat objective;
  const cv::Point best = searchCentre(img, cand, threshold_k, objective);
  if (best.x < 0) return out;
  const cv::Point2d c = subCell(objective, best);
  const double sx = static_cast<double>(box.width) / size.width, sy = static_cast<double>(box.height) / size.height;
  out.ok = true;
  out.centre = cv::Point2d(box.x + (c.x + 0.5) * sx - 0.5, box.y + (c.y + 0.5) * sy - 0.5);
  out.objective = objective.at<float>(best);
  return out;
}

}  // namespace

EyeCentre locateEyeCentre(const cv::Mat& grey, const cv::Rect& region, const cv::Mat& mask, const EyeCentreOptions& o) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("locateEyeCentre: needs an 8-bit single-channel image");
  const cv::Rect R = region & cv::Rect(0, 0, grey.cols, grey.rows);
  if (R.width < 5 || R.height < 5) return {};
  cv::Mat allowed(R.size(), CV_8U, cv::Scalar(255));
  if (!mask.empty()) {
    if (mask.size() != region.size() || mask.type() != CV_8UC1) throw std::invalid_argument("locateEyeCentre: the mask must be 8-bit, the region's size");
    mask(cv::Rect(R.tl() - region.tl(), R.size())).copyTo(allowed);
  }
  EyeCentre found = searchBox(grey, R, allowed, o.fast_width, o.gradient_threshold);
  // Again on windows about the estimate, each a share of the last, until the search runs at the
  // image's own resolution; the centre kept to each window's middle half, where every
  // direction's gradients are in view.
  for (int side = static_cast<int>(std::lround(o.window_share * R.width)); found.ok && side >= 8; side = static_cast<int>(std::lround(o.window_share * side))) {
    const cv::Rect window =
        cv::Rect(static_cast<int>(std::lround(found.centre.x)) - side / 2, static_cast<int>(std::lround(found.centre.y)) - side / 2, side, side) & R;
    if (window.width < 5 || window.height < 5) break;
    cv::Mat inner = cv::Mat::zeros(window.size(), CV_8U);
    const cv::Rect middle(window.width / 4, window.height / 4, std::max(1, window.width / 2), std::max(1, window.height / 2));
    allowed(cv::Rect(window.tl() - R.tl(), window.size()))(middle).copyTo(inner(middle));
    if (cv::countNonZero(inner) == 0) break;
    const EyeCentre fine = searchBox(grey, window, inner, o.fast_width, o.gradient_threshold);
    if (!fine.ok) break;
    found = fine;
    if (side <= o.fast_width) break;
  }
  return found;
}

}  // namespace gazelab
