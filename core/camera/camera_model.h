#pragma once
// Pinhole camera with OpenCV's radial-tangential distortion (k1, k2, p1, p2, k3), which is
// Herrera's colour model (seed 001 Eq. 38-42) with his k3, k4 as OpenCV's p1, p2.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace gazelab {

struct CameraModel {
  int width = 640;
  int height = 480;
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  // Normalised undistorted (x/z, y/z) -> pixel, applying distortion.
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xn) const;
  // Camera-frame point -> pixel; nothing when the point is behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_camera) const;
  // Pixel -> normalised undistorted coordinates (iterative inverse of the distortion).
  Eigen::Vector2d undistortPixel(const Eigen::Vector2d& pixel) const;
  // Unit ray direction in the camera frame through a pixel.
  Eigen::Vector3d pixelRay(const Eigen::Vector2d& pixel) const;
  // pixelRay of every pixel (u, v), row-major. With radial distortion alone the undistortion
  // depends on the distorted radius only: it is tabulated over the image's radii and
  // interpolated (within 1e-8 rad of pixelRay), once per radius instead of once per pixel.
  std::vector<Eigen::Vector3d> pixelRays() const;

  bool hasDistortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
};

// What a real camera can be, for the readers of lab and calibration files: an image of 16 to
// 16384 px each way, focal lengths positive and at most 50 times the image's larger side, the
// principal point inside the image, |k1|, |k2|, |k3| <= 10 and |p1|, |p2| <= 0.1. Each problem
// is returned with the part it concerns ("size", "intrinsics" or "distortion"); NaN fails all.
struct CameraModelProblem {
  std::string part, message;
};
std::vector<CameraModelProblem> cameraModelProblems(const CameraModel& camera);

}  // namespace gazelab
