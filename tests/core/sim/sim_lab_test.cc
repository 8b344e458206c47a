#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "devices/active_head.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "lab/lab.h"
#include "recording/session_recorder.h"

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
    RecordOptions o;
    o.seconds = 1.5;
    o.out_dir = freshDir(name).string();
    Lab simulated(lab, std::string(name) == "c" ? 8 : 7);
    const RecordSummary s = recordSession(simulated, o);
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

// The head's two cameras are triggered together: the first grab at a lab time renders both (the
// other on the helper thread), the other's grab at that time takes its frame. Each frame is
// bit for bit the one two renders in turn give on a lab of the same seed, with the face in view
// and the head moving between frames; a grab at a later time renders anew.
TEST(SimLab, TheHeadsTwoCamerasGrabbedTogetherGiveTheFramesOfTwoRendersInTurn) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab paired(lab, 5), in_turn(lab, 5);
  for (SimLab* l : {&paired, &in_turn}) {
    l->aimActiveHead(l->groundTruth().head_pose.translation(), 0.6);
    l->activeHead().commandVelocity({0.05, -0.03, 0.01, -0.01});
  }
  for (int frame = 0; frame < 4; ++frame) {
    for (SimLab* l : {&paired, &in_turn}) l->step(1.0 / 15);
    ImageFrame expected[2];
    in_turn.renderHeadCamera(0, expected[0]);
    in_turn.renderHeadCamera(1, expected[1]);
    // Right first in odd frames: either camera's grab renders the pair.
    const HeadCamera first = frame % 2 ? HeadCamera::Right : HeadCamera::Left, second = frame % 2 ? HeadCamera::Left : HeadCamera::Right;
    const auto a = paired.activeHead().camera(first)->grab(), b = paired.activeHead().camera(second)->grab();
    ASSERT_TRUE(a && b);
    const ImageFrame& left = frame % 2 ? *b : *a;
    const ImageFrame& right = frame % 2 ? *a : *b;
    for (int k = 0; k < 2; ++k) {
      const ImageFrame& got = k == 0 ? left : right;
      ASSERT_EQ(got.image.size(), expected[k].image.size());
      EXPECT_EQ(got.stamp, expected[k].stamp);
      EXPECT_EQ(got.index, expected[k].index);
      EXPECT_EQ(cv::norm(got.image, expected[k].image, cv::NORM_INF), 0.0) << "frame " << frame << " camera " << k;
    }
    if (frame == 0) EXPECT_GT(cv::norm(left.image, right.image, cv::NORM_L1), 0.0) << "two cameras, two views";
  }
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

// The face box is the face as detectors box it, hairline to chin: most of it is the
// participant's skin (its chromaticity, whatever the shading), little of it hair or background;
// its top rows are skin too, not the hair above the hairline.
TEST(SimLab, TheFaceBoxHoldsTheFaceNotTheHair) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  for (std::uint64_t seed : {3u, 5u}) {
    SimLab sim(lab, seed);
    sim.step(0.5);
    const auto f = sim.kinect().grab();
    ASSERT_TRUE(f);
    const cv::Rect box = cv::Rect(sim.groundTruth().face_box) & cv::Rect(0, 0, f->color.cols, f->color.rows);
    ASSERT_GT(box.area(), 500);
    const Rgb& skin = sim.participantTraits().skin;
    const double sum = skin.r + skin.g + skin.b;
    auto isSkin = [&](const cv::Vec3b& p) {
      const double s = p[0] + p[1] + p[2] + 1e-9;
      return std::abs(p[2] / s - skin.r / sum) < 0.03 && std::abs(p[1] / s - skin.g / sum) < 0.03 && p[0] + p[1] + p[2] > 60;
    };
    int in_box = 0, top = 0;
    for (int y = box.y; y < box.br().y; ++y)
      for (int x = box.x; x < box.br().x; ++x) {
        const bool is = isSkin(f->color.at<cv::Vec3b>(y, x));
        in_box += is;
        if (y < box.y + box.height / 10) top += is;
      }
    const double share = static_cast<double>(in_box) / box.area(), top_share = static_cast<double>(top) / (box.width * (box.height / 10));
    std::printf("seed %llu: face box %d x %d, skin %.2f of it, %.2f of its top tenth\n", static_cast<unsigned long long>(seed), box.width, box.height, share, top_share);
    EXPECT_GT(share, 0.6);
    EXPECT_GT(top_share, 0.3);
  }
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

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace gazelab {
namespace {

// The rendered checkerboard is good enough for calibration: OpenCV finds all its corners, and
// after sub-pixel refinement they lie where the true camera projects the board's corners.
TEST(SimLab, PosedCheckerboardIsFoundWhereTheTrueCameraProjectsIt) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 8);
  const Pose cam = sim.kinectColorPose();
  BoardPlacement board;  // 10x7 squares of 25 mm: 9x6 inner corners
  // 0.7 m in front of the camera, turned 20 degrees about its vertical and 10 about its horizontal.
  board.pose = cam * poseFromXyzRpy({0.03, -0.02, 0.7}, {deg2rad(10), deg2rad(20), 0}) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
  sim.setBoard(board);
  const RgbdFrame f = *sim.kinect().grab();
  cv::Mat grey;
  cv::cvtColor(f.color, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCorners(grey, cv::Size(9, 6), corners));
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1), cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  // True corners: inner corner (i, j) of the board in its plane, projected by the true camera.
  const Pose to_cam = cam.inverse() * board.pose;
  double worst = 0, sum = 0;
  for (const cv::Point2f& c : corners) {
    double best = 1e9;
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 9; ++i) {
        const Eigen::Vector3d p = to_cam * Eigen::Vector3d((i - 4) * board.square, (j - 2.5) * board.square, 0);
        const Eigen::Vector2d px = *sim.kinectTruth().color.project(p);
        best = std::min(best, std::hypot(px.x() - c.x, px.y() - c.y));
      }
    worst = std::max(worst, best);
    sum += best;
  }
  // What is left is the sensor noise's share (measured here: mean 0.10 px, worst 0.23 px, no bias).
  EXPECT_LT(sum / corners.size(), 0.15) << "pixels, mean";
  EXPECT_LT(worst, 0.3) << "pixels, worst";
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

// The robot's remarks in free viewing: one every 4-6 s, and each participant turns to the robot
// (the speaker) after most of them, a moment after its first word, as their own traits say.
TEST(SimLab, AParticipantTurnsToTheRobotWhenItSpeaks) {
  LabConfig lab = LabConfig::load(defaultLabFilePath());
  lab.robot_remarks_every_s = Eigen::Vector2d(4, 6);
  SimLab sim(lab, 8);
  std::vector<GroundTruth> truth;
  for (int k = 0; k < 60 * 30; ++k) {
    sim.step(1.0 / 30);
    truth.push_back(sim.groundTruth());
  }
  const auto& speech = sim.robotSim().speech;
  ASSERT_GE(speech.size(), 9u);
  ASSERT_LE(speech.size(), 16u);
  // After each onset, whether the goal became the robot's face within the latency and a half second.
  const double latency = sim.participantTraits().speaker_latency;
  int turned = 0;
  for (const auto& [onset, sentence] : speech) {
    bool on_robot = false;
    for (const GroundTruth& g : truth)
      if (g.stamp >= onset + fromSeconds(latency) && g.stamp <= onset + fromSeconds(latency + 0.5)) on_robot = on_robot || g.goal == "robot_face";
    turned += on_robot;
  }
  std::printf("%zu remarks; turned to the robot after %d (the participant's chance %.2f, latency %.2f s)\n", speech.size(), turned,
              sim.participantTraits().speaker_look, latency);
  EXPECT_GE(turned, static_cast<int>(0.5 * static_cast<double>(speech.size())));
}

// Speech from outside the lab's own remarks (an operator, a calibration page) is heard too, but
// not what was said while the participant was not free to turn (more than half a second ago).
TEST(SimLab, AParticipantHearsTheRobotWhoeverMakesItSpeak) {
  SimLab sim(LabConfig::load(defaultLabFilePath()), 3);
  int turned = 0, said = 0;
  for (int k = 0; k < 60 * 30; ++k) {
    if (k % 150 == 30) {
      sim.robot().say("Look at me, please.");
      ++said;
    }
    sim.step(1.0 / 30);
    if (k % 150 == 30 + static_cast<int>(30 * (sim.participantTraits().speaker_latency + 0.3))) turned += sim.groundTruth().goal == "robot_face";
  }
  std::printf("%d remarks from outside; on the robot's face after %d (the participant's chance %.2f)\n", said, turned, sim.participantTraits().speaker_look);
  EXPECT_GE(turned, said / 2);
}

}  // namespace
}  // namespace gazelab
