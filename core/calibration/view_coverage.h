#pragma once
// How well a set of board views covers what a calibration needs, from the corners alone (as
// ROS camera_calibration's X, Y, size and skew bars): where on the image the board has been,
// how large and how tilted. A wizard shows it while the operator captures.
#include <array>
#include <vector>

#include <opencv2/core/types.hpp>

#include "calibration/board.h"

namespace gazelab {

// One view's place: x and y of the board's centre (0..1 across the image), size (the board's
// outline area over the image's, square-rooted, 0..1) and skew (0 for a board seen square on,
// growing with its tilt, 0..1).
struct ViewPlace {
  double x = 0, y = 0, size = 0, skew = 0;
};
ViewPlace viewPlace(const std::vector<cv::Point2f>& corners, const BoardSpec& board, cv::Size image);

struct Coverage {
  // Per measure (x, y, size, skew): the span covered over the span wanted, 0..1.
  std::array<double, 4> progress{};
  // 4x4 cells of the image: how many views' boards cover each.
  std::array<int, 16> cells{};
  bool enough = false;  // every measure spanned and at least `min_views` views
};
Coverage coverage(const std::vector<ViewPlace>& places, const std::vector<std::vector<cv::Point2f>>& corners, cv::Size image,
                  int min_views = 10);

// Whether a new view adds to the set: its place differs from every view's by at least `min_distance`
// (the sum of the four measures' differences), so that holding the board still does not fill the set.
bool isNovel(const ViewPlace& candidate, const std::vector<ViewPlace>& places, double min_distance = 0.15);

}  // namespace gazelab
