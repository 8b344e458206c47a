#pragma once
// Willson's one focus per zoom (seed 000 §2): for an object at the distance the camera works at,
// the focus setting at which it is sharpest. The focus is swept with the object held still and
// each image's sharpness measured (the variance of its Laplacian over the object); the setting is
// the centre of the span where the sharpness exceeds half its peak.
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

struct FocusTableEntry {
  double zoom = 0, distance = 0, focus = 0;  // distance: of the object in focus, m
};

// The focus per zoom, interpolated linearly between the entries (held beyond them).
struct FocusTable {
  std::vector<FocusTableEntry> entries;  // increasing zoom
  double focusAt(double zoom) const;
};

}  // namespace gazelab
