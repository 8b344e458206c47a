#include "tracking/registered_depth.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gazelab {

namespace {

cv::Mat normalisedRays(const CameraModel& camera) {
  cv::Mat rays(camera.height, camera.width, CV_32FC2);
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector2d xn = camera.undistortPixel({u, v});
      rays.at<cv::Vec2f>(v, u) = cv::Vec2f(static_cast<float>(xn.x()), static_cast<float>(xn.y()));
    }
  return rays;
}

}  // namespace

RegisteredDepth::RegisteredDepth(const RgbdCalibration& calibration)
    : cal_(calibration), depth_rays_(normalisedRays(cal_.depth)), color_rays_(normalisedRays(cal_.color)) {}

void RegisteredDepth::update(const cv::Mat& disparity, const cv::Rect& roi, double nearest_m) {
  roi_ = roi & cv::Rect(0, 0, cal_.color.width, cal_.color.height);
  z_ = cv::Mat::zeros(roi_.size(), CV_32F);
  if (roi_.empty() || disparity.empty() || disparity.type() != CV_16UC1 || disparity.size() != depth_rays_.size()) return;
  // The cameras sit centimetres apart: a point at the nearest depth shifts by f t / nearest
  // between the images; the cameras' different lenses and a small rotation add a few pixels more.
  const double nearest = std::max(kNearestDepth, nearest_m);
  const Eigen::Matrix3d R = cal_.depth_to_color.linear();
  const Eigen::Vector3d t = cal_.depth_to_color.translation();
  const double turn = Eigen::AngleAxisd(R).angle();
  const cv::Point margin(static_cast<int>(std::ceil(cal_.color.fx * (std::abs(t.x()) / nearest + turn))) + 6,
                         static_cast<int>(std::ceil(cal_.color.fy * (std::abs(t.y()) / nearest + turn))) + 6);
  const cv::Rect search =
      cv::Rect(roi_.x - margin.x, roi_.y - margin.y, roi_.width + 2 * margin.x, roi_.height + 2 * margin.y) & cv::Rect(0, 0, disparity.cols, disparity.rows);
  for (int v = search.y; v < search.br().y; ++v) {
    const auto* d = disparity.ptr<std::uint16_t>(v);
    const auto* ray = depth_rays_.ptr<cv::Vec2f>(v);
    for (int u = search.x; u < search.br().x; ++u) {
      if (d[u] >= KinectDisparityModel::kInvalid) continue;
      const double z = cal_.disparity.depthFromRaw(d[u], u, v);
      if (!(z >= nearest && z < 12.0)) continue;
      const Eigen::Vector3d p = R * Eigen::Vector3d(ray[u][0] * z, ray[u][1] * z, z) + t;
      if (p.z() <= 0) continue;
      const Eigen::Vector2d px = cal_.color.distortNormalized({p.x() / p.z(), p.y() / p.z()});
      const int cu = static_cast<int>(std::lround(px.x())) - roi_.x, cv_ = static_cast<int>(std::lround(px.y())) - roi_.y;
      if (cu < 0 || cv_ < 0 || cu >= roi_.width || cv_ >= roi_.height) continue;
      float& cell = z_.at<float>(cv_, cu);
      if (cell == 0 || p.z() < cell) cell = static_cast<float>(p.z());  // the nearer surface hides the farther
    }
  }
}

Eigen::Vector3d RegisteredDepth::pointFromDepth(const cv::Point2d& pixel, double z) const {
  const Eigen::Vector2d xn = cal_.color.undistortPixel({pixel.x, pixel.y});
  return Eigen::Vector3d(xn.x() * z, xn.y() * z, z);
}

std::optional<Eigen::Vector3d> RegisteredDepth::pointAt(const cv::Point2d& pixel, double radius) const {
  std::vector<float> zs;
  const int r = static_cast<int>(std::ceil(radius));
  const int cx = static_cast<int>(std::lround(pixel.x)) - roi_.x, cy = static_cast<int>(std::lround(pixel.y)) - roi_.y;
  for (int y = std::max(0, cy - r); y <= std::min(z_.rows - 1, cy + r); ++y)
    for (int x = std::max(0, cx - r); x <= std::min(z_.cols - 1, cx + r); ++x) {
      const float z = z_.at<float>(y, x);
      if (z > 0 && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) zs.push_back(z);
    }
  if (zs.size() < 3) return std::nullopt;
  const size_t m = zs.size() / 2;
  std::nth_element(zs.begin(), zs.begin() + static_cast<long>(m), zs.end());
  return pointFromDepth(pixel, zs[m]);
}

std::vector<Eigen::Vector3d> RegisteredDepth::pointsIn(const cv::Rect& rect) const {
  std::vector<Eigen::Vector3d> out;
  const cv::Rect r = (rect - roi_.tl()) & cv::Rect(0, 0, z_.cols, z_.rows);
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x < r.br().x; ++x)
      if (const float z = z_.at<float>(y, x); z > 0) {
        const cv::Vec2f& xn = color_rays_.at<cv::Vec2f>(y + roi_.y, x + roi_.x);
        out.emplace_back(xn[0] * z, xn[1] * z, z);
      }
  return out;
}

}  // namespace gazelab
