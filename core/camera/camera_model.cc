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

}  // namespace gazelab
