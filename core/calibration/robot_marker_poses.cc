#include "calibration/robot_marker_poses.h"

#include <cmath>

#include "util/random.h"

namespace gazelab {

std::vector<MarkerHandPose> planMarkerPoses(const BaxterKinematics& kinematics, const CameraModel& camera, const Pose& camera_in_base,
                                            const Pose& marker_in_hand, const MarkerPosePlanOptions& o) {
  Random rng(o.seed * 31 + 7);
  const Pose base_to_camera = camera_in_base.inverse();
  const double mx = o.image_margin * camera.width, my = o.image_margin * camera.height;
  std::vector<MarkerHandPose> out;
  for (int attempt = 0; static_cast<int>(out.size()) < o.count && attempt < 400 * o.count; ++attempt) {
    const Arm arm = out.size() % 2 ? Arm::Left : Arm::Right;
    const JointLimits& limits = kinematics.limits(arm);
    ArmJoints q;
    for (size_t j = 0; j < q.size(); ++j) q[j] = rng.uniform(limits.lower[j], limits.upper[j]);
    const Pose m = kinematics.forward(arm, q) * marker_in_hand;
    const Vector3d in_cam = base_to_camera * m.translation();
    if (in_cam.z() < o.near || in_cam.z() > o.far) continue;
    const auto px = camera.project(in_cam);
    if (!px || px->x() < mx || px->x() > camera.width - mx || px->y() < my || px->y() > camera.height - my) continue;
    if (m.linear().col(2).dot((camera_in_base.translation() - m.translation()).normalized()) < std::cos(deg2rad(o.max_facing_deg))) continue;
    out.push_back({arm, q, cv::Point2d(px->x(), px->y())});
  }
  return out;
}

cv::Rect markerSearchRegion(const cv::Point2d& predicted, cv::Size image, int half) {
  const cv::Rect r(static_cast<int>(predicted.x) - half, static_cast<int>(predicted.y) - half, 2 * half, 2 * half);
  return r & cv::Rect(0, 0, image.width, image.height);
}

}  // namespace gazelab
