#include "calibration/robot_marker_poses.h"

#include <cmath>

#include <gtest/gtest.h>

#include "config/lab_config.h"

namespace gazelab {
namespace {

// Every planned pose is within the arm's limits and puts the marker, by the nominal values, in
// the image away from its borders, in the asked distance, facing the camera; the arms alternate
// and the set rotates the hand enough for the marker's offset to be observable.
TEST(RobotMarkerPoses, PlansPosesThatShowTheMarkerToTheCamera) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const BaxterKinematics kin(resourceDirectory() + "/" + lab.robot_urdf);
  const Pose camera = cameraLookAt(lab.kinect.position, lab.kinect.look_at);
  const Pose mount = poseFromXyzRpy(lab.hand_marker_offset, lab.hand_marker_rpy);
  MarkerPosePlanOptions o;
  o.count = 16;
  const auto poses = planMarkerPoses(kin, lab.kinect.color, camera, mount, o);
  ASSERT_EQ(poses.size(), 16u);
  double widest = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const MarkerHandPose& p = poses[i];
    EXPECT_EQ(p.arm, i % 2 ? Arm::Left : Arm::Right);
    const JointLimits& lim = kin.limits(p.arm);
    for (size_t j = 0; j < 7; ++j) {
      EXPECT_GE(p.joints[j], lim.lower[j]);
      EXPECT_LE(p.joints[j], lim.upper[j]);
    }
    const Pose m = kin.forward(p.arm, p.joints) * mount;
    const Vector3d c = camera.inverse() * m.translation();
    EXPECT_GE(c.z(), o.near);
    EXPECT_LE(c.z(), o.far);
    EXPECT_GT(p.predicted.x, o.image_margin * 640 - 1e-9);
    EXPECT_LT(p.predicted.x, 640 * (1 - o.image_margin) + 1e-9);
    EXPECT_GT(m.linear().col(2).dot((camera.translation() - m.translation()).normalized()), std::cos(deg2rad(o.max_facing_deg)) - 1e-9);
    for (size_t k = 0; k < i; ++k) {
      const Pose n = kin.forward(poses[k].arm, poses[k].joints);
      widest = std::max(widest, Eigen::AngleAxisd(n.linear().transpose() * kin.forward(p.arm, p.joints).linear()).angle());
    }
  }
  EXPECT_GT(rad2deg(widest), 20);
  const cv::Rect r = markerSearchRegion({630, 5}, {640, 480}, 80);
  EXPECT_EQ(r, cv::Rect(550, 0, 90, 85));
}

}  // namespace
}  // namespace gazelab
