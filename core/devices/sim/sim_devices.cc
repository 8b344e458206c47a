#include "devices/sim/sim_devices.h"

#include <algorithm>

#include "sim/sim_lab_internal.h"

namespace gazelab {

DeviceStatus SimKinect::status() const { return {"Kinect (simulated)", true, false, "", lab_.config().kinect.frame_rate}; }

std::optional<RgbdFrame> SimKinect::grab() {
  RgbdFrame f;
  lab_.renderKinect(f);
  return f;
}

TiltState SimKinect::tiltState() const {
  TiltState s;
  s.stamp = lab_.now();
  s.tilt_deg = lab_.kinectTilt();
  s.accelerometer = lab_.kinectColorPose().linear().transpose() * Eigen::Vector3d(0, 0, -9.81);
  return s;
}

DeviceStatus SimCamera::status() const {
  switch (which_) {
    case Which::HeadLeft: return {"Active head left (simulated)", true, false, "", 30};
    case Which::HeadRight: return {"Active head right (simulated)", true, false, "", 30};
    case Which::RobotHead: return {"Baxter head camera (simulated)", true, false, "", 30};
  }
  return {};
}

std::optional<ImageFrame> SimCamera::grab() {
  ImageFrame f;
  if (which_ == Which::RobotHead) lab_.renderRobotCamera(f);
  else f = lab_.grabHeadCamera(which_ == Which::HeadLeft ? 0 : 1);
  return f;
}

CameraModel SimCamera::nominalModel() const {
  if (which_ == Which::RobotHead) return baxterHeadCameraModel();
  // The nominal lens at the current zoom and focus, from the lab file's polynomials.
  const ActiveHeadConfig& hc = lab_.config().active_head;
  const int i = which_ == Which::HeadLeft ? 0 : 1;
  return hc.lens.at(lab_.headSim().zoom[i], lab_.headSim().focus[i], hc.width, hc.height);
}

SimBaxter::SimBaxter(SimLab& lab) : lab_(lab), camera_(lab, SimCamera::Which::RobotHead) {}

DeviceStatus SimBaxter::status() const {
  return {"Baxter (simulated)", true, false, lab_.robotSim().stopped ? "stopped" : "", 100};
}

RobotState SimBaxter::state() const {
  const auto& r = lab_.robotSim();
  RobotState s;
  s.stamp = lab_.now();
  s.arm[0] = r.q[0];
  s.arm[1] = r.q[1];
  s.head_pan = r.head_pan;
  s.moving = r.moving();
  s.stopped = r.stopped;
  return s;
}

Pose SimBaxter::endpointPose(Arm arm) const { return lab_.kinematics().forward(arm, lab_.robotSim().q[static_cast<int>(arm)]); }

bool SimBaxter::moveArm(Arm arm, const ArmJoints& target, double speed_ratio) {
  auto& r = lab_.robotSim();
  const int a = static_cast<int>(arm);
  r.stopped = false;
  r.target[a] = lab_.kinematics().clampToLimits(arm, target);
  r.speed_ratio[a] = std::clamp(speed_ratio, 0.0, 1.0);
  return true;
}

bool SimBaxter::moveArmTo(Arm arm, const Vector3d& position, double speed_ratio) {
  const auto joints = lab_.kinematics().reach(arm, position, lab_.robotSim().q[static_cast<int>(arm)]);
  return joints && moveArm(arm, *joints, speed_ratio);
}

bool SimBaxter::moveHead(double pan, double speed_ratio) {
  auto& r = lab_.robotSim();
  r.stopped = false;
  r.head_target = std::clamp(pan, lab_.kinematics().headPanLower(), lab_.kinematics().headPanUpper());
  r.head_speed = std::clamp(speed_ratio, 0.0, 1.0);
  return true;
}

void SimBaxter::showFace(const cv::Mat&) {}

void SimBaxter::say(const std::string& sentence) {
  auto& r = lab_.robotSim();
  r.speech.emplace_back(lab_.now(), sentence);
}

std::vector<DeviceEvent> SimBaxter::takeEvents() {
  std::vector<DeviceEvent> out;
  for (const auto& said = lab_.robotSim().speech; speech_taken_ < said.size(); ++speech_taken_)
    out.push_back({said[speech_taken_].first, "speech", said[speech_taken_].second});
  return out;
}

void SimBaxter::stop() {
  auto& r = lab_.robotSim();
  r.stopped = true;
  r.target[0] = r.q[0];
  r.target[1] = r.q[1];
  r.head_target = r.head_pan;
}

SimActiveHead::SimActiveHead(SimLab& lab)
    : lab_(lab), left_(lab, SimCamera::Which::HeadLeft), right_(lab, SimCamera::Which::HeadRight) {}

DeviceStatus SimActiveHead::status() const {
  return {"Active head (simulated)", true, false, latched_ ? "stopped: re-arm to move" : "", 1000};
}

ActiveHeadState SimActiveHead::state() const {
  const auto& h = lab_.headSim();
  ActiveHeadState s;
  s.stamp = lab_.now();
  s.position = h.q;
  s.velocity = h.v;
  s.zoom = h.zoom;
  s.focus = h.focus;
  return s;
}

void SimActiveHead::commandVelocity(const std::array<double, 4>& velocity) {
  if (latched_) return;
  auto& h = lab_.headSim();
  h.stopping = false;
  h.v_cmd = velocity;
}

void SimActiveHead::setZoomFocus(HeadCamera camera, double zoom, double focus) {
  auto& h = lab_.headSim();
  const int i = static_cast<int>(camera);
  h.zoom[i] = std::clamp(zoom, 0.0, 1.0);
  h.focus[i] = std::clamp(focus, 0.0, 1.0);
}

void SimActiveHead::stop() {
  auto& h = lab_.headSim();
  h.stopping = true;
  h.v_cmd = {0, 0, 0, 0};
  latched_ = true;
}

std::string SimActiveHead::rearm() {
  latched_ = false;
  return "";
}

}  // namespace gazelab
