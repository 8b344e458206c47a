#include "calibration/view_coverage.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "geometry/pose.h"

namespace gazelab {

namespace {

// The spans a good set covers (ROS camera_calibration uses the same four measures).
constexpr std::array<double, 4> kWantedSpan = {0.7, 0.7, 0.4, 0.5};

double angleAt(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
  const cv::Point2f u = a - b, v = c - b;
  return std::acos(std::clamp(static_cast<double>(u.dot(v)) / (cv::norm(u) * cv::norm(v) + 1e-12), -1.0, 1.0));
}

}  // namespace

ViewPlace viewPlace(const std::vector<cv::Point2f>& corners, const BoardSpec& board, cv::Size image) {
  ViewPlace p;
  if (corners.size() != static_cast<size_t>(board.cols * board.rows) || image.area() == 0) return p;
  const cv::Point2f tl = corners.front(), tr = corners[static_cast<size_t>(board.cols - 1)], br = corners.back(),
                    bl = corners[static_cast<size_t>((board.rows - 1) * board.cols)];
  const std::vector<cv::Point2f> outline = {tl, tr, br, bl};
  cv::Point2f centre(0, 0);
  for (const auto& c : corners) centre += c;
  centre *= 1.0f / static_cast<float>(corners.size());
  p.x = std::clamp(centre.x / image.width, 0.0f, 1.0f);
  p.y = std::clamp(centre.y / image.height, 0.0f, 1.0f);
  p.size = std::sqrt(std::abs(cv::contourArea(outline)) / image.area());
  // A tilted board's outline loses its right angles.
  p.skew = std::min(1.0, 2.0 * std::abs((kPi / 2) - angleAt(tl, tr, br)) + std::abs((kPi / 2) - angleAt(tr, br, bl)));
  return p;
}

Coverage coverage(const std::vector<ViewPlace>& places, const std::vector<std::vector<cv::Point2f>>& corners, cv::Size image, int min_views) {
  Coverage c;
  if (!places.empty()) {
    for (int m = 0; m < 4; ++m) {
      double lo = 1, hi = 0;
      for (const ViewPlace& p : places) {
        const double v = m == 0 ? p.x : m == 1 ? p.y : m == 2 ? p.size : p.skew;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      c.progress[static_cast<size_t>(m)] = std::min(1.0, (hi - lo) / kWantedSpan[static_cast<size_t>(m)]);
    }
  }
  for (const auto& view : corners) {
    std::array<bool, 16> hit{};
    for (const auto& pt : view) {
      const int cx = std::clamp(static_cast<int>(4 * pt.x / image.width), 0, 3), cy = std::clamp(static_cast<int>(4 * pt.y / image.height), 0, 3);
      hit[static_cast<size_t>(cy * 4 + cx)] = true;
    }
    for (size_t i = 0; i < 16; ++i) c.cells[i] += hit[i];
  }
  c.enough = static_cast<int>(places.size()) >= min_views && std::all_of(c.progress.begin(), c.progress.end(), [](double p) { return p >= 1.0; });
  return c;
}

bool isNovel(const ViewPlace& q, const std::vector<ViewPlace>& places, double min_distance) {
  for (const ViewPlace& p : places)
    if (std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.size - q.size) + std::abs(p.skew - q.skew) < min_distance) return false;
  return true;
}

}  // namespace gazelab
