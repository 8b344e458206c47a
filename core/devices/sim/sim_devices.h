#pragma once
// The simulated lab's devices: the same interfaces as the real backends, reading only what a
// real device would give (images, disparity, joint states). They render on demand at the lab's
// current time; whoever steps the lab decides the rate.
#include "devices/active_head.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "sim/sim_lab.h"

namespace gazelab {

class SimKinect final : public RgbdCamera {
 public:
  explicit SimKinect(SimLab& lab) : lab_(lab) {}
  DeviceStatus status() const override;
  std::optional<RgbdFrame> grab() override;
  CameraModel nominalColorModel() const override { return lab_.config().kinect.color; }
  CameraModel nominalDepthModel() const override { return lab_.config().kinect.depth; }
  void setTilt(double degrees) override { lab_.setKinectTiltTarget(degrees); }
  TiltState tiltState() const override;

 private:
  SimLab& lab_;
};

class SimCamera final : public Camera {
 public:
  enum class Which { HeadLeft, HeadRight, RobotHead };
  SimCamera(SimLab& lab, Which which) : lab_(lab), which_(which) {}
  DeviceStatus status() const override;
  std::optional<ImageFrame> grab() override;
  CameraModel nominalModel() const override;

 private:
  SimLab& lab_;
  Which which_;
};

class SimBaxter final : public Robot {
 public:
  explicit SimBaxter(SimLab& lab);
  DeviceStatus status() const override;
  RobotState state() const override;
  Pose endpointPose(Arm arm) const override;
  bool moveArm(Arm arm, const ArmJoints& target, double speed_ratio) override;
  bool moveArmTo(Arm arm, const Vector3d& position, double speed_ratio) override;
  bool moveHead(double pan, double speed_ratio) override;
  void showFace(const cv::Mat& image) override;
  void say(const std::string& sentence) override;
  std::vector<DeviceEvent> takeEvents() override;
  void stop() override;
  Camera* headCamera() override { return &camera_; }

 private:
  SimLab& lab_;
  SimCamera camera_;
  std::size_t speech_taken_ = 0;
};

class SimActiveHead final : public ActiveHead {
 public:
  explicit SimActiveHead(SimLab& lab);
  DeviceStatus status() const override;
  ActiveHeadState state() const override;
  void commandVelocity(const std::array<double, 4>& velocity) override;
  void setZoomFocus(HeadCamera camera, double zoom, double focus) override;
  void stop() override;
  std::string rearm() override;
  bool latched() const override { return latched_; }
  Camera* camera(HeadCamera which) override { return which == HeadCamera::Left ? &left_ : &right_; }

 private:
  SimLab& lab_;
  SimCamera left_, right_;
  bool latched_ = false;
};

}  // namespace gazelab
