#include "tracking/stereo_head_pose.h"

#include <Eigen/SVD>

namespace gazelab {

namespace {

struct Triangulated {
  Eigen::Vector3d point;
  double gap = 0;
};

// The midpoint of two rays' closest approach; nothing for parallel rays or a point behind either.
std::optional<Triangulated> triangulate(const Ray& a, const Ray& b) {
  const Eigen::Vector3d w = a.origin - b.origin;
  const double ab = a.direction.dot(b.direction), da = a.direction.dot(w), db = b.direction.dot(w);
  const double denom = 1.0 - ab * ab;  // unit directions
  if (denom < 1e-9) return std::nullopt;
  const double s = (ab * db - da) / denom, t = (db - ab * da) / denom;
  if (s <= 0 || t <= 0) return std::nullopt;
  const Eigen::Vector3d pa = a.origin + s * a.direction, pb = b.origin + t * b.direction;
  return Triangulated{0.5 * (pa + pb), (pa - pb).norm()};
}

Ray rayThrough(const CameraModel& camera, const Pose& pose, const cv::Point2d& px) {
  return {pose.translation(), (pose.linear() * camera.pixelRay({px.x, px.y})).normalized()};
}

}  // namespace

std::optional<StereoHeadPose> stereoHeadPose(const FaceFeatures& l, const CameraModel& lc, const Pose& lp, const FaceFeatures& r,
                                             const CameraModel& rc, const Pose& rp, const StereoHeadPoseOptions& o) {
  // The four corners lie near one line: the mouth is what tilts the plane about it.
  if (!l.found || !r.found || !l.has_mouth || !r.has_mouth) return std::nullopt;
  StereoHeadPose out;
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d corners[2][2];
  auto add = [&](const cv::Point2d& a, const cv::Point2d& b) -> std::optional<Eigen::Vector3d> {
    const auto t = triangulate(rayThrough(lc, lp, a), rayThrough(rc, rp, b));
    if (!t || t->gap > o.max_ray_gap_m) return std::nullopt;
    out.ray_gap_m = std::max(out.ray_gap_m, t->gap);
    points.push_back(t->point);
    return t->point;
  };
  // Both cameras see the face from the front: the image's left eye is the participant's right
  // in both, and each eye's left corner is the left in both.
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 2; ++c) {
      const auto p = add(l.eye[k].corners[c], r.eye[k].corners[c]);
      if (!p) return std::nullopt;
      corners[k][c] = *p;
    }
  const auto mouth = add(l.mouth, r.mouth);
  if (!mouth) return std::nullopt;
  out.points = static_cast<int>(points.size());

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::MatrixXd A(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) A.row(static_cast<Eigen::Index>(i)) = (points[i] - centroid).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  Eigen::Vector3d x = svd.matrixV().col(2);
  const Eigen::Vector3d cameras = 0.5 * (lp.translation() + rp.translation());
  if (x.dot(cameras - centroid) < 0) x = -x;
  const Eigen::Vector3d right_eye = 0.5 * (corners[0][0] + corners[0][1]), left_eye = 0.5 * (corners[1][0] + corners[1][1]);
  Eigen::Vector3d y = left_eye - right_eye;
  const double eyes_apart = y.norm();
  const Eigen::Vector3d eye_line = y / std::max(eyes_apart, 1e-9);
  const Eigen::Vector3d to_mouth = *mouth - 0.5 * (right_eye + left_eye);
  const double mouth_below = (to_mouth - to_mouth.dot(eye_line) * eye_line).norm();
  if (eyes_apart < o.min_eye_distance_m || eyes_apart > o.max_eye_distance_m || mouth_below < o.min_mouth_below_m ||
      mouth_below > o.max_mouth_below_m)
    return std::nullopt;
  y = y - y.dot(x) * x;
  if (y.norm() < 1e-6) return std::nullopt;
  y.normalize();
  out.head.linear() << x, y, x.cross(y);
  out.head.translation() = 0.5 * (right_eye + left_eye);
  return out;
}

}  // namespace gazelab
