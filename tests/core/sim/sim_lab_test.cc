#include "sim/sim_lab.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "recording/sim_recorder.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gazelab-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(SimLab, SameSeedGivesIdenticalSessions) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  std::vector<fs::path> dirs;
  for (const char* name : {"a", "b", "c"}) {
    SimRecordOptions o;
    o.seconds = 1.5;
    o.seed = std::string(name) == "c" ? 8 : 7;
    o.out_dir = freshDir(name).string();
    const SimRecordSummary s = recordSimSession(lab, o);
    ASSERT_EQ(s.status, "complete");
    ASSERT_EQ(s.kinect_frames, 45);
    dirs.push_back(o.out_dir);
  }
  // Every file but session.json (which carries the wall-clock time) is identical, byte for byte.
  size_t compared = 0;
  bool any_differs_for_other_seed = false;
  for (const auto& e : fs::recursive_directory_iterator(dirs[0])) {
    if (!e.is_regular_file() || e.path().filename() == "session.json") continue;
    const fs::path rel = fs::relative(e.path(), dirs[0]);
    ASSERT_TRUE(fs::exists(dirs[1] / rel)) << rel;
    EXPECT_EQ(slurp(e.path()), slurp(dirs[1] / rel)) << rel;
    if (fs::exists(dirs[2] / rel) && slurp(e.path()) != slurp(dirs[2] / rel)) any_differs_for_other_seed = true;
    ++compared;
  }
  EXPECT_GT(compared, 90u);
  EXPECT_TRUE(any_differs_for_other_seed);
  for (const auto& d : dirs) fs::remove_all(d);
}

TEST(SimLab, FramesHaveTheKinectFormatAndShowTheParticipant) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 3);
  sim.step(0.5);
  auto f = sim.kinect().grab();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->color.size(), cv::Size(640, 480));
  EXPECT_EQ(f->color.type(), CV_8UC3);
  EXPECT_EQ(f->disparity.type(), CV_16UC1);
  double mn, mx;
  cv::minMaxLoc(f->disparity, &mn, &mx);
  EXPECT_LE(mx, 2047);
  const GroundTruth gt = sim.groundTruth();
  ASSERT_GT(gt.face_box.area(), 500.0);
  // Inside the face box the image is skin-coloured: red above green above blue on average.
  const cv::Rect box(gt.face_box);
  const cv::Scalar mean = cv::mean(f->color(box));
  EXPECT_GT(mean[2], mean[1]);
  EXPECT_GT(mean[1], mean[0]);
}

TEST(SimLab, RobotMotionIsLimitedAndStoppable) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 4);
  sim.setFreeViewing(false);
  Robot& robot = sim.robot();
  const ArmJoints far = {1.0, -1.0, 1.0, 1.5, 1.0, 1.0, 1.0};
  robot.moveArm(Arm::Left, far, 0.2);
  const ArmJoints q0 = robot.state().arm[0];
  sim.step(0.5);
  const ArmJoints q1 = robot.state().arm[0];
  const JointLimits& lim = sim.kinematics().limits(Arm::Left);
  for (int j = 0; j < 7; ++j) EXPECT_LE(std::abs(q1[j] - q0[j]), 0.2 * lim.velocity[j] * 0.5 + 1e-6) << "joint " << j;
  robot.stop();
  const ArmJoints q2 = robot.state().arm[0];
  sim.step(0.5);
  EXPECT_EQ(robot.state().arm[0], q2);
  EXPECT_TRUE(robot.state().stopped);
  // Targets beyond the joint limits are clamped.
  robot.moveArm(Arm::Left, {9, 9, 9, 9, 9, 9, 9}, 1.0);
  sim.step(5.0);
  for (int j = 0; j < 7; ++j) EXPECT_LE(robot.state().arm[0][j], lim.upper[j] + 1e-9);
}

TEST(SimLab, ActiveHeadRespectsVelocityAndAccelerationLimits) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 5);
  ActiveHead& head = sim.activeHead();
  const double p0 = head.state().position[0];
  head.commandVelocity({100.0, 0, 0, 0});
  sim.step(0.05);
  const ActiveHeadState s = head.state();
  EXPECT_LE(s.velocity[0], lab.active_head.max_acceleration * 0.05 + 1e-6);
  sim.step(1.0);
  EXPECT_LE(head.state().velocity[0], lab.active_head.max_velocity + 1e-9);
  EXPECT_LE(head.state().position[0], lab.active_head.pan_limits.y() + 1e-9);
  EXPECT_GT(head.state().position[0], p0);
  head.stop();
  sim.step(1.0);
  EXPECT_NEAR(head.state().velocity[0], 0.0, 1e-9);
}

TEST(SimLab, KinectTiltMotorIsLimitedAndTheAccelerometerFollows) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 6);
  RgbdCamera& kinect = sim.kinect();
  const Eigen::Vector3d g0 = kinect.tiltState().accelerometer;
  EXPECT_NEAR(g0.norm(), 9.81, 1e-9);
  kinect.setTilt(45.0);  // beyond the motor's +-27 degrees
  sim.step(1.0);
  EXPECT_NEAR(kinect.tiltState().tilt_deg, 15.0, 1e-6);  // 15 deg/s
  sim.step(2.0);
  EXPECT_NEAR(kinect.tiltState().tilt_deg, 27.0, 1e-9);
  const Eigen::Vector3d g1 = kinect.tiltState().accelerometer;
  EXPECT_NEAR(rad2deg(angleBetween(g0, g1)), 27.0, 1e-6);  // gravity turns with the camera
}

}  // namespace
}  // namespace gazelab
