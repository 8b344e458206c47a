#pragma once
// The eye's centre (pupil, iris) from image gradients, after Timm and Barth (VISAPP 2011): the
// iris and pupil are dark discs in a lighter sclera, so the image gradients on their edges point
// away from their centre. The centre is the point c that maximises the mean of the squared dot
// products between each strong gradient's direction and the direction from c to that gradient
// (negative ones, from lighter discs, count nothing), weighted by how dark the image is at c.
// Found on the region shrunk to `fast_width` pixels, then again on a window about the first
// estimate, the peak placed between grid cells by a parabola.
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazelab {

struct EyeCentreOptions {
  int fast_width = 48;            // the region is resampled to this width for the search
  double gradient_threshold = 0.3;  // gradients below mean + this x sigma of the magnitudes are left out
  double window_share = 0.5;      // the second search's window, a share of the region's width
};

struct EyeCentre {
  bool ok = false;
  cv::Point2d centre;    // image pixels
  double objective = 0;  // the maximum, 0..255 (a perfect dark disc on white nears 255)
};

// `grey`: 8-bit single channel image; `region`: the eye's box in it; `mask` (optional, the
// region's size, 8-bit): where the centre may lie (the eye opening), gradients being taken
// over the whole region.
EyeCentre locateEyeCentre(const cv::Mat& grey, const cv::Rect& region, const cv::Mat& mask = cv::Mat(), const EyeCentreOptions& options = {});

}  // namespace gazelab
