#pragma once
// Baxter over ROS 1 (docs/ros-baxter.md): the Robot interface on the Baxter SDK's topics, with
// the robot's own messages (baxter_core_msgs, generated at build time):
//   out  /robot/limb/{left,right}/joint_command (JointCommand, POSITION_MODE, re-sent at 100 Hz),
//        /robot/limb/{side}/set_speed_ratio and joint_command_timeout (std_msgs/Float64, latched),
//        /robot/head/command_head_pan (HeadPanCommand), /robot/head/command_head_nod (Bool),
//        /robot/xdisplay (sensor_msgs/Image, the face screen)
//   in   /robot/joint_states (sensor_msgs/JointState), /robot/limb/{side}/endpoint_state
//        (EndpointState), /robot/head/head_state (HeadState), /cameras/head_camera/image (the
//        head camera, as a Camera)
// Every target is clamped to the URDF's joint limits and the speed ratio to 0..1 before it is
// sent; Cartesian targets go through the lab's own inverse kinematics and are refused when they
// cannot be reached. stop() sends each joint's measured position as its target at once.
//
// The node registers with the master on a thread of its own, so a master that is down never
// blocks the caller: until it answers, and while no joint states arrive (the robot's node gone),
// status() says why, commands are refused, and device_lost / device_back events mark the gap.
// The joint states' header stamps are mapped onto the session clock (device_clock.h).
// Takes the lab configuration and the session clock.
#include <memory>

#include "config/lab_config.h"
#include "devices/robot.h"
#include "util/clock.h"

namespace gazelab {

class RosBaxter final : public Robot {
 public:
  RosBaxter(const LabConfig& lab, const Clock& clock);
  ~RosBaxter() override;
  RosBaxter(const RosBaxter&) = delete;
  RosBaxter& operator=(const RosBaxter&) = delete;

  DeviceStatus status() const override;
  RobotState state() const override;
  Pose endpointPose(Arm arm) const override;
  bool moveArm(Arm arm, const ArmJoints& target, double speed_ratio) override;
  bool moveArmTo(Arm arm, const Vector3d& position, double speed_ratio) override;
  bool moveHead(double pan, double speed_ratio) override;
  void showFace(const cv::Mat& image) override;
  void say(const std::string& sentence) override;
  std::vector<DeviceEvent> takeEvents() override;
  std::vector<DeviceClockSample> takeClockSamples() override;
  void stop() override;
  Camera* headCamera() override;

 private:
  struct Node;
  std::unique_ptr<Node> node_;
};

}  // namespace gazelab
