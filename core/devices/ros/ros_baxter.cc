#include "devices/ros/ros_baxter.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>

#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/HeadState.h>
#include <baxter_core_msgs/JointCommand.h>

#include "devices/camera.h"
#include "devices/rate_meter.h"
#include "devices/ros/ros_support.h"
#include "sim/sim_lab.h"

namespace gazelab {

namespace {

const char* const kJoints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
constexpr double kStatesLostS = 0.5, kCommandPeriodS = 0.01, kCommandTimeoutS = 0.25;

std::string jointName(int arm, int j) { return std::string(arm == 0 ? "left_" : "right_") + kJoints[j]; }

TimestampNs steadyNow() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

// Baxter's head camera: the newest image of /cameras/head_camera/image.
class RosHeadCamera final : public Camera {
 public:
  explicit RosHeadCamera(const Clock& clock) : clock_(clock) {}
  DeviceStatus status() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return {"Baxter head camera (/cameras/head_camera/image)", frames_ > 0, !problem_.empty(), problem_, rate_.hz(steadyNow())};
  }
  std::optional<ImageFrame> grab() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(newest_, std::nullopt);
  }
  CameraModel nominalModel() const override { return baxterHeadCameraModel(); }
  void onImage(const sensor_msgs::Image::ConstPtr& msg) {
    std::string why;
    cv::Mat image = bgrImageOf(*msg, &why);
    std::lock_guard<std::mutex> lock(mutex_);
    if (image.empty()) {
      problem_ = "/cameras/head_camera/image: " + why;
      return;
    }
    problem_.clear();
    newest_ = ImageFrame{clock_.now(), frames_++, image};
    rate_.tick(steadyNow());
  }

 private:
  const Clock& clock_;
  mutable std::mutex mutex_;
  std::optional<ImageFrame> newest_;
  std::int64_t frames_ = 0;
  std::string problem_;
  RateMeter rate_;
};

struct RosBaxter::Node {
  Node(const LabConfig& l, const Clock& c) : lab(l), clock(c), kinematics(robotUrdfPath(l)), camera(c) {}
  LabConfig lab;
  const Clock& clock;
  BaxterKinematics kinematics;
  RosHeadCamera camera;

  mutable std::mutex mutex;  // the state and the commands below, between the callers, the spinner and the command thread
  RobotState state;
  bool have_state = false;
  TimestampNs last_state_steady = 0;
  Pose endpoint[2] = {Pose::Identity(), Pose::Identity()};
  bool have_endpoint[2] = {false, false};
  bool head_turning = false;
  std::optional<ArmJoints> target[2];
  double speed_ratio[2] = {0.3, 0.3};
  bool ratio_sent[2] = {false, false};
  std::optional<std::pair<double, double>> head_command;
  std::optional<cv::Mat> face;
  std::optional<bool> nod;
  bool stopped = false;
  std::vector<DeviceEvent> events;
  std::vector<DeviceClockSample> clock_samples;
  DeviceClock device_clock{1e9, 62};
  RateMeter states_rate;
  std::string problem = "registering with the ROS master";
  bool registered = false, lost = false;

  std::unique_ptr<ros::NodeHandle> nh;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  ros::Publisher command_pub[2], ratio_pub[2], timeout_pub[2], pan_pub, nod_pub, display_pub;
  ros::Subscriber states_sub, endpoint_sub[2], head_sub, camera_sub;
  std::atomic<bool> quit{false};
  std::thread thread;

  std::string master() const { return ros::master::getURI(); }
  void event(const std::string& kind, const std::string& detail) { events.push_back({clock.now(), kind, detail}); }

  void registerNode() {
    nh = std::make_unique<ros::NodeHandle>();
    for (int a = 0; a < 2; ++a) {
      const std::string limb = std::string("/robot/limb/") + (a == 0 ? "left" : "right") + "/";
      command_pub[a] = nh->advertise<baxter_core_msgs::JointCommand>(limb + "joint_command", 10);
      ratio_pub[a] = nh->advertise<std_msgs::Float64>(limb + "set_speed_ratio", 1, true);
      timeout_pub[a] = nh->advertise<std_msgs::Float64>(limb + "joint_command_timeout", 1, true);
      std_msgs::Float64 timeout;
      timeout.data = kCommandTimeoutS;
      timeout_pub[a].publish(timeout);
    }
    pan_pub = nh->advertise<baxter_core_msgs::HeadPanCommand>("/robot/head/command_head_pan", 10);
    nod_pub = nh->advertise<std_msgs::Bool>("/robot/head/command_head_nod", 10);
    display_pub = nh->advertise<sensor_msgs::Image>("/robot/xdisplay", 1, true);
    states_sub = nh->subscribe("/robot/joint_states", 10, &Node::onJointStates, this);
    endpoint_sub[0] = nh->subscribe("/robot/limb/left/endpoint_state", 10, &Node::onEndpointLeft, this);
    endpoint_sub[1] = nh->subscribe("/robot/limb/right/endpoint_state", 10, &Node::onEndpointRight, this);
    head_sub = nh->subscribe("/robot/head/head_state", 10, &Node::onHeadState, this);
    camera_sub = nh->subscribe("/cameras/head_camera/image", 2, &RosHeadCamera::onImage, &camera);
    spinner = std::make_unique<ros::AsyncSpinner>(1);
    spinner->start();
  }

  void onJointStates(const sensor_msgs::JointState::ConstPtr& msg) {
    const TimestampNs arrival = clock.now();
    std::lock_guard<std::mutex> lock(mutex);
    RobotState s = state;
    int found = 0;
    for (std::size_t k = 0; k < msg->name.size() && k < msg->position.size(); ++k) {
      const std::string& n = msg->name[k];
      if (n == "head_pan") s.head_pan = msg->position[k], ++found;
      for (int a = 0; a < 2; ++a)
        for (int j = 0; j < 7; ++j)
          if (n == jointName(a, j)) s.arm[a][j] = msg->position[k], ++found;
    }
    if (found == 0) return;  // the grippers' states come on the same topic
    const std::uint64_t stamp = static_cast<std::uint64_t>(msg->header.stamp.toNSec());
    if (stamp > 0) {
      const DeviceClockSample sample = device_clock.map(stamp, arrival);
      s.stamp = sample.mapped;
      clock_samples.push_back(sample);
    } else {
      s.stamp = arrival;
    }
    bool moving = head_turning;
    for (int a = 0; a < 2; ++a)
      if (target[a])
        for (int j = 0; j < 7; ++j) moving = moving || std::abs((*target[a])[j] - s.arm[a][j]) > 0.01;
    s.moving = moving;
    s.stopped = stopped;
    state = s;
    have_state = true;
    last_state_steady = steadyNow();
    states_rate.tick(last_state_steady);
  }
  void onEndpoint(int a, const baxter_core_msgs::EndpointState::ConstPtr& msg) {
    const auto& p = msg->pose;
    Pose pose = Pose::Identity();
    pose.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
    pose.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
    std::lock_guard<std::mutex> lock(mutex);
    endpoint[a] = pose;
    have_endpoint[a] = true;
  }
  void onEndpointLeft(const baxter_core_msgs::EndpointState::ConstPtr& msg) { onEndpoint(0, msg); }
  void onEndpointRight(const baxter_core_msgs::EndpointState::ConstPtr& msg) { onEndpoint(1, msg); }
  void onHeadState(const baxter_core_msgs::HeadState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    head_turning = msg->isTurning;
  }

  // Each 10 ms: register when the master answers, send what is commanded, watch the joint states.
  void run() {
    auto last_master_check = std::chrono::steady_clock::now();
    bool master_answers = true;
    while (!quit) {
      if (!nh) {
        if (ros::master::check()) {
          registerNode();
          std::lock_guard<std::mutex> lock(mutex);
          registered = true;
          problem = "waiting for the robot's joint states on /robot/joint_states";
        } else {
          {
            std::lock_guard<std::mutex> lock(mutex);
            problem = "the ROS master at " + master() + " does not answer";
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(500));
          continue;
        }
      }
      if (std::chrono::steady_clock::now() - last_master_check > std::chrono::seconds(1)) {
        last_master_check = std::chrono::steady_clock::now();
        const bool answers = ros::master::check();
        std::lock_guard<std::mutex> lock(mutex);
        if (answers != master_answers)
          event(answers ? "device_back" : "device_fault",
                answers ? "robot: the ROS master at " + master() + " answers again"
                        : "robot: the ROS master at " + master() + " stopped answering; the topics already connected go on");
        master_answers = answers;
      }
      send();
      {
        std::lock_guard<std::mutex> lock(mutex);
        const double silent = toSeconds(steadyNow() - last_state_steady);
        if (have_state && !lost && silent > kStatesLostS) {
          lost = true;
          problem = "no joint states on /robot/joint_states for " + std::to_string(static_cast<int>(silent * 1000)) +
                    " ms: the robot's node, or the ROS master, is gone";
          event("device_lost", "robot: " + problem);
        } else if (lost && silent < kStatesLostS) {
          lost = false;
          problem.clear();
          event("device_back", "robot: joint states on /robot/joint_states again; its commands resume");
        } else if (have_state && !lost) {
          problem = master_answers ? "" : "the ROS master at " + master() + " does not answer (connected topics go on)";
        }
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(kCommandPeriodS));
    }
  }

  void send() {
    std::optional<ArmJoints> t[2];
    double ratio[2];
    bool ratio_due[2];
    std::optional<std::pair<double, double>> head;
    std::optional<cv::Mat> screen;
    std::optional<bool> nodding;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (int a = 0; a < 2; ++a) {
        t[a] = target[a];
        ratio[a] = speed_ratio[a];
        ratio_due[a] = !ratio_sent[a];
        ratio_sent[a] = true;
      }
      head = std::exchange(head_command, std::nullopt);
      screen = std::exchange(face, std::nullopt);
      nodding = std::exchange(nod, std::nullopt);
    }
    for (int a = 0; a < 2; ++a) {
      if (ratio_due[a]) {
        std_msgs::Float64 r;
        r.data = ratio[a];
        ratio_pub[a].publish(r);
      }
      if (!t[a]) continue;
      baxter_core_msgs::JointCommand c;
      c.mode = baxter_core_msgs::JointCommand::POSITION_MODE;
      for (int j = 0; j < 7; ++j) {
        c.names.push_back(jointName(a, j));
        c.command.push_back((*t[a])[j]);
      }
      command_pub[a].publish(c);
    }
    if (head) {
      baxter_core_msgs::HeadPanCommand c;
      c.target = static_cast<float>(head->first);
      c.speed_ratio = static_cast<float>(head->second);
      c.enable_pan_request = baxter_core_msgs::HeadPanCommand::REQUEST_PAN_ENABLE;
      pan_pub.publish(c);
    }
    if (nodding) {
      std_msgs::Bool b;
      b.data = *nodding;
      nod_pub.publish(b);
    }
    if (screen) display_pub.publish(imageMessageOf(*screen));
  }
};

RosBaxter::RosBaxter(const LabConfig& lab, const Clock& clock) : node_(std::make_unique<Node>(lab, clock)) {
  initRosOnce(lab.ros_master, lab.ros_ip, "gazelab");
  node_->thread = std::thread([this] { node_->run(); });
}

RosBaxter::~RosBaxter() {
  node_->quit = true;
  if (node_->thread.joinable()) node_->thread.join();
  if (node_->spinner) node_->spinner->stop();
}

DeviceStatus RosBaxter::status() const {
  std::lock_guard<std::mutex> lock(node_->mutex);
  DeviceStatus s;
  s.name = "Baxter (ROS, " + ros::master::getURI() + ")";
  s.connected = node_->have_state && !node_->lost;
  s.fault = !node_->problem.empty();
  s.message = node_->problem;
  s.frame_rate = s.connected ? node_->states_rate.hz(steadyNow()) : 0.0;
  return s;
}

RobotState RosBaxter::state() const {
  std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->state;
}

Pose RosBaxter::endpointPose(Arm arm) const {
  std::lock_guard<std::mutex> lock(node_->mutex);
  const int a = static_cast<int>(arm);
  return node_->have_endpoint[a] ? node_->endpoint[a] : node_->kinematics.forward(arm, node_->state.arm[a]);
}

bool RosBaxter::moveArm(Arm arm, const ArmJoints& target, double speed_ratio) {
  for (double q : target)
    if (!std::isfinite(q)) return false;
  const int a = static_cast<int>(arm);
  const ArmJoints clamped = node_->kinematics.clampToLimits(arm, target);
  std::lock_guard<std::mutex> lock(node_->mutex);
  const double ratio = std::isfinite(speed_ratio) ? std::clamp(speed_ratio, 0.0, 1.0) : 0.0;
  if (ratio != node_->speed_ratio[a]) node_->ratio_sent[a] = false;
  node_->speed_ratio[a] = ratio;
  node_->target[a] = clamped;
  node_->stopped = false;
  return true;
}

bool RosBaxter::moveArmTo(Arm arm, const Vector3d& position, double speed_ratio) {
  ArmJoints seed;
  {
    std::lock_guard<std::mutex> lock(node_->mutex);
    const int a = static_cast<int>(arm);
    seed = node_->target[a] ? *node_->target[a] : node_->state.arm[a];
  }
  const auto joints = node_->kinematics.reach(arm, position, seed);
  return joints && moveArm(arm, *joints, speed_ratio);
}

bool RosBaxter::moveHead(double pan, double speed_ratio) {
  if (!std::isfinite(pan)) return false;
  std::lock_guard<std::mutex> lock(node_->mutex);
  node_->head_command = std::make_pair(std::clamp(pan, node_->kinematics.headPanLower(), node_->kinematics.headPanUpper()),
                                       std::isfinite(speed_ratio) ? std::clamp(speed_ratio, 0.0, 1.0) : 0.0);
  node_->stopped = false;
  return true;
}

void RosBaxter::showFace(const cv::Mat& image) {
  std::lock_guard<std::mutex> lock(node_->mutex);
  node_->face = image.clone();
}

void RosBaxter::say(const std::string& sentence) {
  // The SDK has no voice of its own: the sentence is the session's event, spoken by the workstation.
  std::lock_guard<std::mutex> lock(node_->mutex);
  node_->event("speech", sentence);
}

std::vector<DeviceEvent> RosBaxter::takeEvents() {
  std::lock_guard<std::mutex> lock(node_->mutex);
  return std::exchange(node_->events, {});
}

std::vector<DeviceClockSample> RosBaxter::takeClockSamples() {
  std::lock_guard<std::mutex> lock(node_->mutex);
  return std::exchange(node_->clock_samples, {});
}

void RosBaxter::stop() {
  std::lock_guard<std::mutex> lock(node_->mutex);
  for (int a = 0; a < 2; ++a) node_->target[a] = node_->state.arm[a];
  node_->head_command = std::make_pair(node_->state.head_pan, 1.0);
  node_->stopped = true;
}

Camera* RosBaxter::headCamera() { return &node_->camera; }

}  // namespace gazelab
