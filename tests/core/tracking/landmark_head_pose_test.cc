#include "tracking/landmark_head_pose.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "util/random.h"

namespace gazelab {
namespace {

// A face that is not the model's (every point moved by 3 mm sd, as faces differ) posed in front
// of a head camera and seen with half a pixel of noise, its mouth closed, or open with the chin
// dropped 25 mm: the pose is recovered within a few degrees and the distance within the faces'
// difference in size.
class HeadPoseFromLandmarks : public testing::TestWithParam<bool> {};

TEST_P(HeadPoseFromLandmarks, RecoversPosesOfAFaceThatIsNotTheModel) {
  const bool mouth_open = GetParam();
  Random rng(mouth_open ? 12 : 11);
  CameraModel camera;
  camera.fx = camera.fy = 1100;  // a zoomed head camera: the face some 200 px across
  double sum_deg = 0, worst_deg = 0, worst_depth = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    FaceLandmarks lm;
    // The face's forward axis towards the camera (-z), turned by up to 35 deg of yaw, 20 of pitch.
    const double yaw = deg2rad(rng.uniform(-35, 35)), pitch = deg2rad(rng.uniform(-20, 20)), roll = deg2rad(rng.uniform(-10, 10));
    const Eigen::Matrix3d facing = (Eigen::Matrix3d() << 0, -1, 0, 0, 0, -1, -1, 0, 0).finished();  // head x -> -z, y -> -x, z -> -y
    Pose head = Pose::Identity();
    head.linear() = facing * (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
    head.translation() = Eigen::Vector3d(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(0.7, 1.2));
    auto see = [&](int index, const Eigen::Vector3d& point) {
      const Eigen::Vector2d px = *camera.project(head * point);
      lm.points[static_cast<size_t>(index)] = cv::Point2d(px.x() + rng.normal(0, 0.5), px.y() + rng.normal(0, 0.5));
    };
    for (const FaceModelPoint& p : genericFaceModel()) {
      const Eigen::Vector3d drop = p.index == landmark::kChin && mouth_open ? Eigen::Vector3d(0, 0, -0.025) : Eigen::Vector3d::Zero();
      see(p.index, p.head + drop + Eigen::Vector3d(rng.normal(0, 0.003), rng.normal(0, 0.003), rng.normal(0, 0.003)));
    }
    see(landmark::kInnerLipTop, {0.0, 0.0, -0.070});
    see(landmark::kInnerLipBottom, {0.0, 0.0, mouth_open ? -0.090 : -0.071});
    const LandmarkHeadPose pose = headPoseFromLandmarks(lm, camera);
    ASSERT_TRUE(pose.ok);
    const double err = rad2deg(Eigen::AngleAxisd(pose.head_to_camera.linear().transpose() * head.linear()).angle());
    sum_deg += err;
    worst_deg = std::max(worst_deg, err);
    worst_depth = std::max(worst_depth, std::abs(pose.head_to_camera.translation().z() - head.translation().z()) / head.translation().z());
  }
  std::printf("landmark head pose, mouth %s: %.2f deg mean, %.2f worst; depth worst %.1f%%\n", mouth_open ? "open" : "closed", sum_deg / n, worst_deg, 100 * worst_depth);
  EXPECT_LT(sum_deg / n, mouth_open ? 5.0 : 4.0);
  EXPECT_LT(worst_deg, mouth_open ? 16.0 : 10.0);
  EXPECT_LT(worst_depth, mouth_open ? 0.15 : 0.1);
}

INSTANTIATE_TEST_SUITE_P(Mouth, HeadPoseFromLandmarks, testing::Bool(), [](const auto& info) { return info.param ? "Open" : "Closed"; });

}  // namespace
}  // namespace gazelab
