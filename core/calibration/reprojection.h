#pragma once
// The projection of a board point that every calibration cost shares, templated for Ceres'
// automatic differentiation: pose (angle-axis, translation) then pinhole and lens distortion.
#include <ceres/rotation.h>
#include <opencv2/core/types.hpp>

#include "camera/distortion.h"

namespace gazelab {

// intrinsics {fx, fy, cx, cy} (with fixed_aspect > 0, fy = fixed_aspect * fx and intrinsics[1]
// is unused), distortion {k1, k2, p1, p2, k3}; the point is in the camera frame.
template <typename T>
void projectCameraPoint(const T* intrinsics, const T* distortion, const T* p, double fixed_aspect, T* uv) {
  T xd, yd;
  distortNormalizedPoint(distortion, p[0] / p[2], p[1] / p[2], &xd, &yd);
  const T fy = fixed_aspect > 0 ? intrinsics[0] * T(fixed_aspect) : intrinsics[1];
  uv[0] = intrinsics[0] * xd + intrinsics[2];
  uv[1] = fy * yd + intrinsics[3];
}

// x -> R x + t for pose {angle-axis (3), translation (3)}.
template <typename T>
void transformPoint(const T* pose, const T* x, T* out) {
  ceres::AngleAxisRotatePoint(pose, x, out);
  for (int i = 0; i < 3; ++i) out[i] += pose[3 + i];
}

// Reprojection error of one board corner (seed 001 Eq. 37): parameter blocks intrinsics (4),
// distortion (5) and the board's pose in the camera (6); with `chained`, a second pose (6)
// takes the first pose's frame into the camera that saw the corner (a stereo pair's right).
struct BoardCornerError {
  BoardCornerError(const cv::Point3f& board, const cv::Point2f& seen, double fixed_aspect = 0.0)
      : X{board.x, board.y, board.z}, u(seen.x), v(seen.y), aspect(fixed_aspect) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* distortion, const T* pose, T* residual) const {
    const T Xb[3] = {T(X[0]), T(X[1]), T(X[2])};
    T p[3];
    transformPoint(pose, Xb, p);
    return finish(intrinsics, distortion, p, residual);
  }
  template <typename T>
  bool operator()(const T* intrinsics, const T* distortion, const T* pose, const T* second, T* residual) const {
    const T Xb[3] = {T(X[0]), T(X[1]), T(X[2])};
    T p[3], q[3];
    transformPoint(pose, Xb, p);
    transformPoint(second, p, q);
    return finish(intrinsics, distortion, q, residual);
  }
  template <typename T>
  bool finish(const T* intrinsics, const T* distortion, const T* p, T* residual) const {
    T uv[2];
    projectCameraPoint(intrinsics, distortion, p, aspect, uv);
    residual[0] = uv[0] - T(u);
    residual[1] = uv[1] - T(v);
    return true;
  }

  double X[3];
  double u, v;
  double aspect;  // > 0: fy = aspect * fx
};

}  // namespace gazelab
