#include "devices/ros/ros_baxter.h"

#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>
#include <ros/message_traits.h>

#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/HeadState.h>
#include <baxter_core_msgs/JointCommand.h>

#include "devices/camera.h"
#include "../device_waits.h"

extern char** environ;

namespace gazelab {
namespace {

// The generated messages hash as the robot's (RSDK 1.x): a robot refuses a connection whose md5
// differs. The first three as Rethink's SDK lists them; HeadState's is the md5 of its four
// fields' text, computed apart from gencpp.
TEST(BaxterMessages, HashAsTheRobotsDo) {
  using ros::message_traits::MD5Sum;
  EXPECT_STREQ(MD5Sum<baxter_core_msgs::JointCommand>::value(), "19bfec8434dd568ab3c633d187c36f2e");
  EXPECT_STREQ(MD5Sum<baxter_core_msgs::EndpointState>::value(), "44bea01d596ff699fa1447bec34167ac");
  EXPECT_STREQ(MD5Sum<baxter_core_msgs::HeadPanCommand>::value(), "23b8a3f4b7ee9de7099d029e57660a8c");
  EXPECT_STREQ(MD5Sum<baxter_core_msgs::HeadState>::value(), "71c43b264307205358e7e49be5601348");
  std::printf("md5 JointCommand %s\nmd5 EndpointState %s\nmd5 HeadPanCommand %s\nmd5 HeadState %s\n", MD5Sum<baxter_core_msgs::JointCommand>::value(),
              MD5Sum<baxter_core_msgs::EndpointState>::value(), MD5Sum<baxter_core_msgs::HeadPanCommand>::value(),
              MD5Sum<baxter_core_msgs::HeadState>::value());
}

int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  return pid;
}

void end(pid_t pid, int sig = SIGTERM) {
  if (pid <= 0) return;
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

// A master of the test's own on loopback at a free port, and the simulated Baxter's node on it.
class RosLab : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    port_ = freePort();
    uri_ = "http://127.0.0.1:" + std::to_string(port_);
    ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    master_ = spawn({"rosmaster", "--core", "-p", std::to_string(port_)});
    ASSERT_GT(master_, 0) << "rosmaster cannot be started";
  }
  static void TearDownTestSuite() { end(master_, SIGINT); }
  static pid_t startNode() { return spawn({GAZELAB_BAXTER_SIM}); }
  static inline int port_ = 0;
  static inline std::string uri_;
  static inline pid_t master_ = -1;
};

// The backend drives the simulated robot over real ROS: joint targets clamped to the limits and
// reached, Cartesian targets through the lab's IK (the unreachable refused), the head pan, the
// head camera's images, the endpoint on the robot's own topic, and stop() holding every joint
// where it was.
TEST_F(RosLab, DrivesTheSimulatedBaxterOverRos) {
  const pid_t node = startNode();
  ASSERT_GT(node, 0);
  LabConfig lab = LabConfig::load(defaultLabFilePath());
  lab.robot_backend.name = "ros";
  lab.ros_master = uri_;
  lab.ros_ip = "127.0.0.1";
  SteadyClock clock;
  RosBaxter robot(lab, clock);
  ASSERT_TRUE(waitFor([&] { return robot.status().connected; }, 15.0)) << robot.status().message;
  EXPECT_NEAR(robot.state().arm[0][1], kBaxterNeutral[1], 1e-6);  // the simulated robot starts at neutral

  // A joint target, s1 beyond its URDF limit: clamped, and reached at full speed.
  BaxterKinematics kinematics(robotUrdfPath(lab));
  ArmJoints target = kBaxterNeutral;
  target[0] = 0.3;
  target[1] = -5.0;
  ASSERT_TRUE(robot.moveArm(Arm::Left, target, 1.0));
  const double s1_low = kinematics.limits(Arm::Left).lower[1];
  ASSERT_TRUE(waitFor([&] { return std::abs(robot.state().arm[0][0] - 0.3) < 2e-3 && std::abs(robot.state().arm[0][1] - s1_low) < 2e-3; }, 10.0))
      << robot.state().arm[0][0] << " " << robot.state().arm[0][1];
  // The endpoint from the robot's topic is where the lab's kinematics put that arm.
  ASSERT_TRUE(waitFor([&] { return (robot.endpointPose(Arm::Left).translation() - kinematics.forward(Arm::Left, robot.state().arm[0]).translation()).norm() < 2e-3; }, 2.0));

  // A Cartesian target ahead of the robot, then one it cannot reach.
  const Vector3d point(0.75, 0.25, 0.1);
  ASSERT_TRUE(robot.moveArmTo(Arm::Left, point, 1.0));
  ASSERT_TRUE(waitFor([&] { return (robot.endpointPose(Arm::Left).translation() - point).norm() < 5e-3; }, 10.0))
      << robot.endpointPose(Arm::Left).translation().transpose();
  EXPECT_FALSE(robot.moveArmTo(Arm::Left, Vector3d(3.0, 0.0, 0.0), 1.0));
  ASSERT_TRUE(robot.moveHead(0.4, 1.0));
  ASSERT_TRUE(waitFor([&] { return std::abs(robot.state().head_pan - 0.4) < 5e-3; }, 10.0)) << robot.state().head_pan;

  // Stop mid-motion: every joint held where it was.
  ASSERT_TRUE(robot.moveArm(Arm::Right, {0.5, 0.3, 0.5, 1.2, 0.5, 0.5, 0.5}, 0.3));
  ASSERT_TRUE(waitFor([&] { return robot.state().moving; }, 3.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const RobotState at_stop = robot.state();
  robot.stop();
  // It settles where it was (the measured position, a few joint-state periods old, is its
  // target), and stays there.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const RobotState held = robot.state();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(held.arm[1][j], at_stop.arm[1][j], 0.02) << "joint " << j;
    EXPECT_NEAR(robot.state().arm[1][j], held.arm[1][j], 1e-3) << "joint " << j;
  }
  EXPECT_GT(std::abs(held.arm[1][3] - 1.2), 0.1);  // it had started and had not arrived

  // The head camera's images, and the joint states' stamps mapped onto the session clock.
  ASSERT_TRUE(waitFor([&] { return robot.headCamera()->grab().has_value(); }, 5.0));
  const auto samples = robot.takeClockSamples();
  ASSERT_GT(samples.size(), 100u);
  EXPECT_LT(std::abs(samples.back().residual_ns), 50e6);
  end(node);
}

// The robot's node killed mid-run: the gap is an event and the status says why; commands sent
// meanwhile are kept, and a restarted node gets them: the robot moves on.
TEST_F(RosLab, SurvivesItsNodeRestarting) {
  pid_t node = startNode();
  ASSERT_GT(node, 0);
  LabConfig lab = LabConfig::load(defaultLabFilePath());
  lab.robot_backend.name = "ros";
  SteadyClock clock;
  RosBaxter robot(lab, clock);
  ASSERT_TRUE(waitFor([&] { return robot.status().connected; }, 15.0)) << robot.status().message;
  std::vector<DeviceEvent> events;
  end(node, SIGKILL);
  ASSERT_TRUE(waitFor([&] { return !robot.status().connected; }, 3.0));
  EXPECT_NE(robot.status().message.find("no joint states"), std::string::npos) << robot.status().message;
  for (auto& e : robot.takeEvents()) events.push_back(e);
  EXPECT_TRUE(hasEvent(events, "device_lost"));
  ArmJoints target = kBaxterNeutral;
  target[0] = -0.4;
  EXPECT_TRUE(robot.moveArm(Arm::Left, target, 1.0));
  node = startNode();
  ASSERT_TRUE(waitFor([&] { return robot.status().connected; }, 15.0)) << robot.status().message;
  ASSERT_TRUE(waitFor([&] { return std::abs(robot.state().arm[0][0] + 0.4) < 2e-3; }, 10.0)) << robot.state().arm[0][0];
  for (auto& e : robot.takeEvents()) events.push_back(e);
  EXPECT_TRUE(hasEvent(events, "device_back"));
  end(node);
}

}  // namespace
}  // namespace gazelab
