#include "lab/lab_runner.h"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "control/face_follow_loop.h"
#include "devices/active_head.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {

QImage toQImage(const cv::Mat& bgr) {
  if (bgr.empty()) return {};
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
}

QImage disparityToColorMap(const cv::Mat& disparity) {
  if (disparity.empty()) return {};
  cv::Mat d8(disparity.size(), CV_8UC1), color;
  // Near = warm: map raw disparity 400..1050 (about 0.5..4 m) onto the colour map.
  for (int v = 0; v < disparity.rows; ++v)
    for (int u = 0; u < disparity.cols; ++u) {
      const int d = disparity.at<std::uint16_t>(v, u);
      d8.at<uchar>(v, u) = d >= 2047 ? 0 : cv::saturate_cast<uchar>(255 - (d - 400) * 255 / 650);
    }
  cv::applyColorMap(d8, color, cv::COLORMAP_JET);
  color.setTo(cv::Scalar(0, 0, 0), d8 == 0);
  return toQImage(color);
}

LabRunner::LabRunner(const LabConfig& lab, std::uint64_t seed, QObject* parent)
    : QObject(parent), lab_(lab), seed_(seed), sim_(std::make_unique<SimLab>(lab, seed)), follow_(std::make_unique<FaceFollowLoop>(lab)) {}

LabRunner::~LabRunner() { stop(); }

void LabRunner::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void LabRunner::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

LabSnapshot LabRunner::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

void LabRunner::command(DeviceCommand c) {
  std::lock_guard<std::mutex> lock(mutex_);
  commands_.push_back(std::move(c));
}

void LabRunner::setAssistant(std::optional<AssistantRequest> request) {
  std::lock_guard<std::mutex> lock(mutex_);
  assistant_ = std::move(request);
  assistant_changed_ = true;
}

void LabRunner::run() {
  std::optional<BoardHolder> holder;
  AssistantRequest::Facing facing = AssistantRequest::Facing::Kinect;
  double holder_start = 0;
  using clock = std::chrono::steady_clock;
  const double period = 1.0 / lab_.kinect.frame_rate;
  auto last = clock::now();
  std::int64_t frame = 0;
  double fps = 0, last_head_frames = -1;
  while (running_) {
    // Real time: the lab advances by the wall time that passed (at least one frame period).
    const auto now = clock::now();
    const double elapsed = std::chrono::duration<double>(now - last).count();
    last = now;
    std::deque<DeviceCommand> commands;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      commands.swap(commands_);
      if (assistant_changed_) {
        assistant_changed_ = false;
        holder.reset();
        sim_->setBoard(std::nullopt);
        if (assistant_) {
          holder.emplace(assistant_->holder, assistant_->seed);
          facing = assistant_->facing;
          holder_start = toSeconds(sim_->now());
        }
      }
    }
    sim_->setFreeViewing(free_viewing_);
    for (auto& c : commands) c(sim_->robot(), sim_->activeHead());
    sim_->step(std::max(period, std::min(elapsed, 0.2)));
    if (holder) {
      Pose camera = sim_->kinectColorPose();
      if (facing == AssistantRequest::Facing::HeadLeft || facing == AssistantRequest::Facing::HeadRight) {
        camera = sim_->activeHeadCameraPose(facing == AssistantRequest::Facing::HeadLeft ? 0 : 1);
      } else if (facing == AssistantRequest::Facing::HeadPair) {
        // The frame between the head's cameras looking along its zero direction.
        const ActiveHeadConfig& hc = lab_.active_head;
        camera = poseFromXyzRpy(hc.position, {0, 0, hc.yaw}) * bodyFromOptical();
      }
      sim_->setBoard(holder->placement(camera, toSeconds(sim_->now()) - holder_start));
    }
    LabSnapshot s;
    auto f = sim_->kinect().grab();
    s.kinect_color = toQImage(f->color);
    s.kinect_depth = disparityToColorMap(f->disparity);
    s.color_raw = f->color;
    s.disparity_raw = f->disparity;
    s.color_stamp = f->stamp;
    if (free_viewing_) follow_->kinectFrame(*f);
    if (ir_wanted_) s.ir_raw = sim_->renderKinectIr();
    if (head_every_frame_ || frame % 3 == 0) {
      ActiveHeadFrames h;
      h.state = sim_->activeHead().state();
      if (auto l = sim_->activeHead().camera(HeadCamera::Left)->grab()) h.left = *l;
      if (auto r = sim_->activeHead().camera(HeadCamera::Right)->grab()) h.right = *r;
      s.head_left = toQImage(h.left.image);
      s.head_right = toQImage(h.right.image);
      if (auto c = sim_->robot().headCamera()->grab()) s.robot_camera = toQImage(c->image);
      const double head_now = toSeconds(sim_->now());
      if (free_viewing_) follow_->headFrames(sim_->activeHead(), &h.left, &h.right, last_head_frames < 0 ? 3 * period : head_now - last_head_frames);
      last_head_frames = head_now;
      s.head_frames = std::move(h);
    }
    s.robot = sim_->robot().state();
    s.endpoint[0] = sim_->robot().endpointPose(Arm::Left);
    s.endpoint[1] = sim_->robot().endpointPose(Arm::Right);
    s.head = sim_->activeHead().state();
    const double dt = std::chrono::duration<double>(clock::now() - now).count();
    fps = 0.9 * fps + 0.1 * (1.0 / std::max(dt, period));
    s.frame = frame++;
    s.sim_time = toSeconds(sim_->now());
    s.kinect_fps = fps;
    s.devices = {sim_->kinect().status(), sim_->robot().status(), sim_->activeHead().status(),
                 sim_->activeHead().camera(HeadCamera::Left)->status(), sim_->activeHead().camera(HeadCamera::Right)->status(),
                 sim_->robot().headCamera()->status()};
    s.devices[0].frame_rate = fps;
    // The 3D view shows the lab as it is: for the simulated lab that is its ground truth.
    const GroundTruth gt = sim_->groundTruth();
    s.head_pose = gt.head_pose;
    s.gaze = gt.gaze;
    s.target = gt.target;
    for (Arm a : {Arm::Left, Arm::Right}) {
      const auto pts = sim_->kinematics().jointPositions(a, sim_->robot().state().arm[static_cast<int>(a)]);
      s.arm_points[static_cast<int>(a)].assign(pts.begin(), pts.end());
    }
    s.kinect_pose = sim_->kinectColorPose();
    s.head_camera_pose[0] = sim_->activeHeadCameraPose(0);
    s.head_camera_pose[1] = sim_->activeHeadCameraPose(1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Keep the last head-camera images between their updates.
      if (s.head_left.isNull()) {
        s.head_left = latest_.head_left;
        s.head_right = latest_.head_right;
        s.robot_camera = latest_.robot_camera;
        s.head_frames = latest_.head_frames;
      }
      latest_ = std::move(s);
    }
    const double spent = std::chrono::duration<double>(clock::now() - now).count();
    if (spent < period) std::this_thread::sleep_for(std::chrono::duration<double>(period - spent));
  }
}

}  // namespace gazelab
