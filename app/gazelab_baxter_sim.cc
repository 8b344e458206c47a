// gazelab-baxter-sim: the simulated lab's Baxter as a ROS 1 node that speaks the Baxter SDK's
// topics with the robot's own message types (docs/ros-baxter.md), for a lab whose robot backend
// is `ros` with no robot attached. It takes position commands (POSITION_MODE; other modes are
// refused with a warning), speed ratios, head pan and nod commands and face-screen images, and
// publishes the joint states and endpoint states at --rate, the head state, and the head camera's
// images at --camera-rate. It runs in real time until SIGINT or SIGTERM.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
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

#include "config/lab_config.h"
#include "devices/camera.h"
#include "devices/robot.h"
#include "devices/ros/ros_support.h"
#include "sim/sim_lab.h"

namespace {

using namespace gazelab;

std::atomic<bool> g_quit{false};
const char* const kJoints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};

class BaxterNode {
 public:
  BaxterNode(SimLab& sim, ros::NodeHandle& nh) : sim_(sim), robot_(sim.robot()) {
    for (int a = 0; a < 2; ++a) {
      const std::string limb = std::string("/robot/limb/") + (a == 0 ? "left" : "right") + "/";
      endpoint_pub_[a] = nh.advertise<baxter_core_msgs::EndpointState>(limb + "endpoint_state", 10);
    }
    command_sub_[0] = nh.subscribe("/robot/limb/left/joint_command", 10, &BaxterNode::onLeftCommand, this);
    command_sub_[1] = nh.subscribe("/robot/limb/right/joint_command", 10, &BaxterNode::onRightCommand, this);
    ratio_sub_[0] = nh.subscribe("/robot/limb/left/set_speed_ratio", 10, &BaxterNode::onLeftRatio, this);
    ratio_sub_[1] = nh.subscribe("/robot/limb/right/set_speed_ratio", 10, &BaxterNode::onRightRatio, this);
    pan_sub_ = nh.subscribe("/robot/head/command_head_pan", 10, &BaxterNode::onPan, this);
    nod_sub_ = nh.subscribe("/robot/head/command_head_nod", 10, &BaxterNode::onNod, this);
    display_sub_ = nh.subscribe("/robot/xdisplay", 1, &BaxterNode::onDisplay, this);
    states_pub_ = nh.advertise<sensor_msgs::JointState>("/robot/joint_states", 10);
    head_pub_ = nh.advertise<baxter_core_msgs::HeadState>("/robot/head/head_state", 10);
    camera_pub_ = nh.advertise<sensor_msgs::Image>("/cameras/head_camera/image", 2);
  }

  void publishStates() {
    const RobotState s = robot_.state();
    const ros::Time now = ros::Time::now();
    sensor_msgs::JointState js;
    js.header.stamp = now;
    js.name.push_back("head_nod");
    js.position.push_back(0.0);
    js.name.push_back("head_pan");
    js.position.push_back(s.head_pan);
    for (int a = 0; a < 2; ++a)
      for (int j = 0; j < 7; ++j) {
        js.name.push_back(std::string(a == 0 ? "left_" : "right_") + kJoints[j]);
        js.position.push_back(s.arm[a][j]);
      }
    js.name.push_back("torso_t0");
    js.position.push_back(0.0);
    states_pub_.publish(js);
    for (int a = 0; a < 2; ++a) {
      const Pose p = robot_.endpointPose(a == 0 ? Arm::Left : Arm::Right);
      const Eigen::Quaterniond q(p.linear());
      baxter_core_msgs::EndpointState e;
      e.header.stamp = now;
      e.pose.position.x = p.translation().x();
      e.pose.position.y = p.translation().y();
      e.pose.position.z = p.translation().z();
      e.pose.orientation.w = q.w();
      e.pose.orientation.x = q.x();
      e.pose.orientation.y = q.y();
      e.pose.orientation.z = q.z();
      endpoint_pub_[a].publish(e);
    }
    baxter_core_msgs::HeadState h;
    h.pan = static_cast<float>(s.head_pan);
    h.isTurning = std::abs(s.head_pan - head_target_) > 0.01;
    h.isNodding = false;
    h.isPanEnabled = true;
    head_pub_.publish(h);
  }

  void publishCamera() {
    if (camera_pub_.getNumSubscribers() == 0) return;  // rendering costs; nobody looks
    if (auto f = robot_.headCamera()->grab()) {
      sensor_msgs::Image m = imageMessageOf(f->image);
      m.header.stamp = ros::Time::now();
      camera_pub_.publish(m);
    }
  }

 private:
  void onCommand(int a, const baxter_core_msgs::JointCommand::ConstPtr& c) {
    if (c->mode != baxter_core_msgs::JointCommand::POSITION_MODE) {
      ROS_WARN_THROTTLE(1.0, "gazelab-baxter-sim: joint command mode %d refused (only POSITION_MODE is simulated)", c->mode);
      return;
    }
    if (c->names.size() != c->command.size()) {
      ROS_WARN_THROTTLE(1.0, "gazelab-baxter-sim: a joint command with %zu names and %zu values refused", c->names.size(), c->command.size());
      return;
    }
    ArmJoints target = robot_.state().arm[a];
    for (std::size_t k = 0; k < c->names.size(); ++k) {
      bool known = false;
      for (int j = 0; j < 7; ++j)
        if (c->names[k] == std::string(a == 0 ? "left_" : "right_") + kJoints[j]) target[j] = c->command[k], known = true;
      if (!known) {
        ROS_WARN_THROTTLE(1.0, "gazelab-baxter-sim: joint '%s' is not on this arm; command refused", c->names[k].c_str());
        return;
      }
    }
    robot_.moveArm(a == 0 ? Arm::Left : Arm::Right, target, ratio_[a]);
  }
  void onLeftCommand(const baxter_core_msgs::JointCommand::ConstPtr& c) { onCommand(0, c); }
  void onRightCommand(const baxter_core_msgs::JointCommand::ConstPtr& c) { onCommand(1, c); }
  void onLeftRatio(const std_msgs::Float64::ConstPtr& r) { ratio_[0] = std::clamp(r->data, 0.0, 1.0); }
  void onRightRatio(const std_msgs::Float64::ConstPtr& r) { ratio_[1] = std::clamp(r->data, 0.0, 1.0); }
  void onPan(const baxter_core_msgs::HeadPanCommand::ConstPtr& c) {
    head_target_ = c->target;
    robot_.moveHead(c->target, c->speed_ratio);
  }
  void onNod(const std_msgs::Bool::ConstPtr&) {}
  void onDisplay(const sensor_msgs::Image::ConstPtr& m) {
    std::string why;
    const cv::Mat image = bgrImageOf(*m, &why);
    if (image.empty()) ROS_WARN_THROTTLE(1.0, "gazelab-baxter-sim: /robot/xdisplay: %s", why.c_str());
    else robot_.showFace(image);
  }

  SimLab& sim_;
  Robot& robot_;
  double ratio_[2] = {0.3, 0.3};
  double head_target_ = 0;
  ros::Publisher states_pub_, endpoint_pub_[2], head_pub_, camera_pub_;
  ros::Subscriber command_sub_[2], ratio_sub_[2], pan_sub_, nod_sub_, display_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string lab_file = defaultLabFilePath();
  unsigned long seed = 1;
  double rate = 100, camera_rate = 10;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "gazelab-baxter-sim: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--lab") lab_file = value();
    else if (a == "--seed") seed = std::stoul(value());
    else if (a == "--rate") rate = std::stod(value());
    else if (a == "--camera-rate") camera_rate = std::stod(value());
    else if (a.rfind("__", 0) == 0) continue;  // ROS remappings (__master:=...) are ros::init's
    else {
      std::printf("usage: gazelab-baxter-sim [--lab FILE] [--seed S] [--rate HZ] [--camera-rate HZ]\n"
                  "  the simulated lab's Baxter on the Baxter SDK's ROS topics (ROS_MASTER_URI, ROS_IP), until SIGINT or SIGTERM\n");
      return a == "--help" ? 0 : 2;
    }
  }
  try {
    LabConfig lab = LabConfig::load(lab_file);
    lab.robot_backend.name = "sim";
    SimLab sim(lab, seed);
    sim.setFreeViewing(false);
    sim.setRobotReaching(false);
    initRosOnce("", "", "baxter_sim");
    std::signal(SIGINT, [](int) { g_quit = true; });
    std::signal(SIGTERM, [](int) { g_quit = true; });
    ros::NodeHandle nh;
    BaxterNode node(sim, nh);
    std::printf("gazelab-baxter-sim: on %s, %.0f Hz states, %.0f Hz camera\n", ros::master::getURI().c_str(), rate, camera_rate);
    std::fflush(stdout);
    const auto period = std::chrono::duration<double>(1.0 / rate);
    auto next = std::chrono::steady_clock::now();
    double since_camera = 0;
    while (!g_quit && ros::ok()) {
      ros::spinOnce();
      sim.step(1.0 / rate);
      node.publishStates();
      if ((since_camera += 1.0 / rate) >= 1.0 / camera_rate) {
        since_camera = 0;
        node.publishCamera();
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    ros::shutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab-baxter-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
