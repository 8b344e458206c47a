#include "camera/camera_model.h"

#include <algorithm>
#include <cmath>

#include "camera/distortion.h"

namespace gazelab {

Eigen::Vector2d CameraModel::distortNormalized(const Eigen::Vector2d& xn) const {
  const double k[5] = {k1, k2, p1, p2, k3};
  double xd, yd;
  distortNormalizedPoint(k, xn.x(), xn.y(), &xd, &yd);
  return {fx * xd + cx, fy * yd + cy};
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p) const {
  if (p.z() <= 1e-9) return std::nullopt;
  return distortNormalized({p.x() / p.z(), p.y() / p.z()});
}

Eigen::Vector2d CameraModel::undistortPixel(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xd((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  if (!hasDistortion()) return xd;
  // Newton-free fixed point as in OpenCV's undistortPoints; converges for moderate distortion,
  // to 1e-12 (a millionth of a pixel) in a handful of steps near the image's centre.
  Eigen::Vector2d x = xd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = x.squaredNorm();
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x.x() * x.y() + p2 * (r2 + 2.0 * x.x() * x.x());
    const double dy = p1 * (r2 + 2.0 * x.y() * x.y()) + 2.0 * p2 * x.x() * x.y();
    const Eigen::Vector2d next((xd.x() - dx) / radial, (xd.y() - dy) / radial);
    const bool converged = (next - x).squaredNorm() < 1e-24;
    x = next;
    if (converged) break;
  }
  return x;
}

Eigen::Vector3d CameraModel::pixelRay(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xn = undistortPixel(pixel);
  return Eigen::Vector3d(xn.x(), xn.y(), 1.0).normalized();
}

std::vector<Eigen::Vector3d> CameraModel::pixelRays() const {
  std::vector<Eigen::Vector3d> rays(static_cast<size_t>(width) * static_cast<size_t>(height));
  if (!hasDistortion() || p1 != 0 || p2 != 0) {
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) rays[static_cast<size_t>(v) * width + u] = pixelRay({u, v});
    return rays;
  }
  // The undistorted point is the distorted one scaled by s(r_d): s tabulated from the centre to
  // the farthest corner.
  double r_max = 0;
  for (const double u : {-0.5, width - 0.5})
    for (const double v : {-0.5, height - 0.5}) r_max = std::max(r_max, std::hypot((u - cx) / fx, (v - cy) / fy));
  constexpr int kSteps = 4096;
  const double step = r_max / kSteps;
  std::vector<double> scale(kSteps + 2, 1.0);
  for (int i = 1; i < kSteps + 2; ++i) {
    const double r = i * step;
    scale[static_cast<size_t>(i)] = undistortPixel({cx + fx * r, cy}).x() / r;
  }
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double xd = (u - cx) / fx, yd = (v - cy) / fy;
      const double t = std::hypot(xd, yd) / step;
      const size_t i = std::min(static_cast<size_t>(t), static_cast<size_t>(kSteps));
      const double w = t - static_cast<double>(i);
      const double s = (1 - w) * scale[i] + w * scale[i + 1];
      rays[static_cast<size_t>(v) * width + u] = Eigen::Vector3d(s * xd, s * yd, 1.0).normalized();
    }
  return rays;
}

std::vector<CameraModelProblem> cameraModelProblems(const CameraModel& c) {
  std::vector<CameraModelProblem> out;
  if (!(c.width >= 16 && c.height >= 16 && c.width <= 16384 && c.height <= 16384)) {
    out.push_back({"size", "image size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " is outside 16..16384 px"});
    return out;  // the rest is judged against the size
  }
  const double side = std::max(c.width, c.height);
  if (!(c.fx > 0 && c.fy > 0 && c.fx <= 50 * side && c.fy <= 50 * side))
    out.push_back({"intrinsics", "focal lengths must be positive and at most 50 times the image's larger side (" + std::to_string(50 * side) + " px)"});
  if (!(c.cx >= 0 && c.cx <= c.width && c.cy >= 0 && c.cy <= c.height)) out.push_back({"intrinsics", "the principal point lies outside the image"});
  const bool radial = std::abs(c.k1) <= 10 && std::abs(c.k2) <= 10 && std::abs(c.k3) <= 10;
  const bool tangential = std::abs(c.p1) <= 0.1 && std::abs(c.p2) <= 0.1;
  if (!radial || !tangential) out.push_back({"distortion", "beyond what a lens has (|k1|, |k2|, |k3| at most 10; |p1|, |p2| at most 0.1)"});
  return out;
}

}  // namespace gazelab
