#pragma once
// The Kinect's depth seen from its colour camera: raw disparity turned into depth (Herrera's
// model, seed 001 Eq. 43-45), each depth pixel moved into the colour camera's frame and
// projected into the colour image. Done only inside a region of interest (the face), which keeps
// it well under a millisecond.
#include <algorithm>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "calibration/rgbd_calibration.h"
#include "config/lab_config.h"

namespace gazelab {

class RegisteredDepth {
 public:
  explicit RegisteredDepth(const RgbdCalibration& calibration);

  // Depth of the colour pixels in `roi` (colour image pixels) from a raw 11-bit disparity image,
  // of surfaces at `nearest_m` or farther. The nearer the nearest surface, the farther its depth
  // pixel lands from its colour pixel, and the wider the disparity image searched: a caller who
  // knows what it looks at (a face of so many pixels is no nearer than so far) saves that time.
  void update(const cv::Mat& disparity, const cv::Rect& roi, double nearest_m = kNearestDepth);
  static constexpr double kNearestDepth = 0.3;  // m, the Kinect's nearest reading
  // How near a face `face_width_px` wide in the colour image can be: an adult's narrowest face
  // (0.12 m, hairline to chin) at that width, its nose a fifth nearer.
  double nearestFace(int face_width_px) const { return 0.8 * cal_.color.fx * 0.12 / std::max(1, face_width_px); }
  // The point seen at a colour pixel, colour camera frame: the median depth of the registered
  // pixels within `radius` px (nothing when fewer than 3 have depth).
  std::optional<Eigen::Vector3d> pointAt(const cv::Point2d& pixel, double radius) const;
  // Every registered point in a colour-image rectangle (colour camera frame).
  std::vector<Eigen::Vector3d> pointsIn(const cv::Rect& rect) const;
  const RgbdCalibration& calibration() const { return cal_; }

 private:
  Eigen::Vector3d pointFromDepth(const cv::Point2d& pixel, double z) const;

  RgbdCalibration cal_;
  cv::Mat depth_rays_;  // CV_32FC2: undistorted normalised x, y of each depth pixel
  cv::Mat color_rays_;  // the same for each colour pixel
  cv::Rect roi_;
  cv::Mat z_;           // CV_32F over roi_, depth along the colour camera's axis; 0 = none
};

}  // namespace gazelab
