#pragma once
// A Baxter robot: two 7-DoF arms, a head pan joint, a face screen and speech. Every motion is
// limited (joint limits, speed ratio) and stoppable: stop() holds every joint where it is.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "devices/baxter_kinematics.h"
#include "devices/device_clock.h"
#include "devices/samples.h"

namespace gazelab {

class Camera;

struct RobotState {
  TimestampNs stamp = 0;
  ArmJoints arm[2]{};  // indexed by Arm
  double head_pan = 0;
  bool moving = false;
  bool stopped = false;  // true after stop() until the next command
};

class Robot {
 public:
  virtual ~Robot() = default;
  virtual DeviceStatus status() const = 0;
  virtual RobotState state() const = 0;
  virtual Pose endpointPose(Arm arm) const = 0;
  // Position command; the robot moves there no faster than speed_ratio (0-1) of each joint's
  // velocity limit. Out-of-limit targets are clamped; returns false if the robot refuses.
  virtual bool moveArm(Arm arm, const ArmJoints& target, double speed_ratio) = 0;
  // Cartesian command through the robot's IK; false when the point cannot be reached.
  virtual bool moveArmTo(Arm arm, const Vector3d& position, double speed_ratio) = 0;
  virtual bool moveHead(double pan, double speed_ratio) = 0;
  virtual void showFace(const cv::Mat& image) = 0;
  virtual void say(const std::string& sentence) = 0;
  // What the robot did since the last call that the session records as events: "speech" (the
  // sentence, stamped when the robot began to say it), and for a real robot its faults.
  virtual std::vector<DeviceEvent> takeEvents() = 0;
  // A real robot's joint readings' clock mapping (its own stamps onto the session clock).
  virtual std::vector<DeviceClockSample> takeClockSamples() { return {}; }
  virtual void stop() = 0;
  virtual Camera* headCamera() = 0;
};

}  // namespace gazelab
