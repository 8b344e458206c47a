#include "lab/lab_runner.h"

#include <chrono>
#include <stdexcept>
#include <opencv2/imgproc.hpp>

#include "control/head_control_loop.h"
#include "devices/head_limits.h"
#include "devices/active_head.h"
#include "devices/baxter_kinematics.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "devices/speech_synth.h"
#include "lab/lab.h"
#include "recording/session_recorder.h"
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
    : QObject(parent),
      lab_(lab),
      seed_(seed),
      runtime_(std::make_unique<Lab>(lab, seed)),
      sim_(runtime_->sim()),
      speech_(std::make_unique<SpeechSynth>()) {
  if (runtime_->activeHead()) follow_ = std::make_unique<HeadControlLoop>(lab, runtime_->calibrations());
  if (runtime_->robot()) kinematics_ = std::make_unique<BaxterKinematics>(robotUrdfPath(lab));
}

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

void LabRunner::jogHead(const std::array<double, 4>& velocity) {
  std::lock_guard<std::mutex> lock(mutex_);
  jog_ = velocity;
}

void LabRunner::setAssistant(std::optional<AssistantRequest> request) {
  std::lock_guard<std::mutex> lock(mutex_);
  assistant_ = std::move(request);
  assistant_changed_ = true;
}

void LabRunner::startProtocol(ProtocolRequest request) {
  std::lock_guard<std::mutex> lock(mutex_);
  protocol_request_ = std::move(request);
}

void LabRunner::protocolKey(OperatorKey key, int label) {
  std::lock_guard<std::mutex> lock(mutex_);
  protocol_keys_.emplace_back(key, label);
}

void LabRunner::protocolGaze(const GazeSample& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  protocol_gaze_.push_back(sample);
}

void LabRunner::beginProtocol(ProtocolRequest& r) {
  ProtocolStatus st;
  st.run = protocol_status_.run + 1;
  st.out_dir = r.options.out_dir;
  r.options.simulated_operator = false;
  r.options.rearm_requested = [this] { return rearm_requested_.exchange(false); };
  protocol_realtime_ = r.realtime;
  try {
    // A simulated lab: the run's own, on its seed. Real devices: the lab as it is. Its face
    // following is the recorder's.
    if (runtime_->realtime()) {
      protocol_ = std::make_unique<ProtocolRun>(*runtime_, r.protocol, std::move(r.plan), r.participant, r.options);
    } else {
      auto lab = std::make_unique<Lab>(lab_, r.options.seed);
      auto run = std::make_unique<ProtocolRun>(*lab, r.protocol, std::move(r.plan), r.participant, r.options);
      runtime_ = std::move(lab);
      sim_ = runtime_->sim();
      protocol_ = std::move(run);
    }
    spoken_ = sim_ ? sim_->robotSim().speech.size() : 0;
    st.spoken = protocol_realtime_ && speech_->available();
    st.running = true;
    st.state = SequencerState::Running;
  } catch (const std::exception& e) {
    st.result = e.what();
  }
  protocol_status_ = st;
}

void LabRunner::endProtocol(const std::string& why) {
  const ProtocolRunSummary summary = protocol_->finish(why);
  protocol_status_.running = false;
  protocol_status_.state = protocol_->sequencer().state();
  protocol_status_.step = protocol_->sequencer().currentStep();
  protocol_status_.progress = protocol_->sequencer().progress();
  protocol_status_.waiting = KeyWait::None;
  protocol_status_.result = summary.status;
  protocol_status_.kinect_frames = summary.kinect_frames;
  protocol_.reset();
  // Back to free viewing on the run's lab, from where the protocol left it.
  if (sim_) sim_->setRobotReaching(true);
  if (runtime_->activeHead()) follow_ = std::make_unique<HeadControlLoop>(lab_, runtime_->calibrations());
}

void LabRunner::run() {
  std::optional<BoardHolder> holder;
  AssistantRequest::Facing facing = AssistantRequest::Facing::Kinect;
  double holder_start = 0;
  using clock = std::chrono::steady_clock;
  const double period = 1.0 / lab_.kinect.frame_rate;
  auto last = clock::now();
  auto protocol_wall0 = clock::now();
  TimestampNs protocol_lab0 = 0, shown_head_stamp = -1;
  while (running_) {
    // Real time: the lab advances by the wall time that passed (at least one frame period).
    const auto now = clock::now();
    const double elapsed = std::chrono::duration<double>(now - last).count();
    last = now;
    std::deque<DeviceCommand> commands;
    std::optional<ProtocolRequest> request;
    std::vector<std::pair<OperatorKey, int>> keys;
    std::vector<GazeSample> gaze;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      commands.swap(commands_);
      request.swap(protocol_request_);
      keys.swap(protocol_keys_);
      gaze.swap(protocol_gaze_);
      if (assistant_changed_) {
        assistant_changed_ = false;
        holder.reset();
        if (sim_) sim_->setBoard(std::nullopt);
        if (assistant_ && sim_) {
          holder.emplace(assistant_->holder, assistant_->seed);
          facing = assistant_->facing;
          holder_start = toSeconds(runtime_->now());
        }
      }
    }
    std::optional<std::array<double, 4>> jog;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jog = jog_;
      if (jog && *jog == std::array<double, 4>{}) jog_.reset();  // all zeros: sent once, then the jog ends
    }
    if (stop_requested_.exchange(false)) {
      if (runtime_->activeHead()) runtime_->activeHead()->stop();
      if (runtime_->robot()) runtime_->robot()->stop();
      if (sim_) sim_->setRobotReaching(false);
      motors_stopped_ = true;
    }
    if (motors_stopped_) {
      commands.clear();  // nothing moves a stopped lab until the operator re-arms it
      jog.reset();
    }
    if (request && !protocol_) {
      holder.reset();
      beginProtocol(*request);
      protocol_wall0 = clock::now();
      protocol_lab0 = runtime_->now();
    }
    if (protocol_) {
      // The protocol's lab steps one Kinect period at a time, as `gazelab-cli run` steps it.
      for (const GazeSample& g : gaze) protocol_->gazeSample(g);
      for (const auto& [key, label] : keys) protocol_->key(key, label);
      if (runtime_->robot() && runtime_->activeHead())
        for (auto& c : commands) c(*runtime_->robot(), *runtime_->activeHead());
      protocol_->step();
      // What the simulated robot says, aloud when the run keeps to real time.
      if (sim_)
        for (const auto& said = sim_->robotSim().speech; spoken_ < said.size(); ++spoken_)
          if (protocol_status_.spoken) speech_->say(said[spoken_].second);
      const FrameRecorder& rec = protocol_->recorder();
      std::optional<ActiveHeadFrames> head;
      if (rec.lastHeadImage(0) && rec.lastHeadImage(0)->stamp != shown_head_stamp) {
        shown_head_stamp = rec.lastHeadImage(0)->stamp;
        head.emplace();
        head->state = runtime_->activeHead()->state();
        head->left = *rec.lastHeadImage(0);
        if (rec.lastHeadImage(1)) head->right = *rec.lastHeadImage(1);
      }
      const Sequencer& seq = protocol_->sequencer();
      ProtocolStatus& st = protocol_status_;
      st.step = seq.currentStep();
      st.state = seq.state();
      st.waiting = seq.waitingFor();
      const TimestampNs now = runtime_->now();
      st.elapsed_s = toSeconds(now - protocol_lab0);
      st.step_s = toSeconds(now - seq.stepStarted());
      st.waited_s = st.waiting == KeyWait::None ? 0.0 : toSeconds(now - seq.waitingSince());
      st.progress = seq.progress();
      st.asked_target = seq.askedTarget();
      st.asked_point = !sim_ || st.asked_target.empty() || st.asked_target == "free" ? std::nullopt : sim_->targetPoint(st.asked_target);
      st.kinect_frames = rec.summary().kinect_frames;
      std::optional<LabSnapshot> shown;
      if (rec.lastKinectFrame() || runtime_->realtime()) shown = describe(rec.lastKinectFrame() ? &*rec.lastKinectFrame() : nullptr, std::move(head));
      if (protocol_->done()) endProtocol("stopped");
      if (shown) {
        shown->protocol = protocol_status_;
        publish(std::move(*shown));
      }
      // A lab with real devices keeps to real time in its own advance().
      if (protocol_realtime_ && protocol_ && !runtime_->realtime())
        std::this_thread::sleep_until(protocol_wall0 + std::chrono::nanoseconds(runtime_->now() - protocol_lab0));
      continue;
    }
    Robot* robot = runtime_->robot();
    ActiveHead* head_device = runtime_->activeHead();
    RgbdCamera* kinect = runtime_->kinect();
    if (sim_) sim_->setFreeViewing(free_viewing_);
    if (robot && head_device)
      for (auto& c : commands) c(*robot, *head_device);
    if (head_device && rearm_requested_.exchange(false)) {
      rearm_answer_ = head_device->latched() ? head_device->rearm() : "";
      if (rearm_answer_.empty() && motors_stopped_) {
        motors_stopped_ = false;
        if (sim_) sim_->setRobotReaching(true);
      }
    }
    runtime_->advance(runtime_->realtime() ? period : std::max(period, std::min(elapsed, 0.2)));
    if (holder && sim_) {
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
    // A simulated Kinect renders a frame on each grab; a real one hands over its queue, of which
    // the newest is shown.
    std::optional<RgbdFrame> f;
    if (kinect && runtime_->kinectSimulated()) f = kinect->grab();
    else if (kinect)
      while (auto g = kinect->grab()) f = std::move(g);
    std::optional<ActiveHeadFrames> head;
    if (head_device && (head_every_frame_ || frame_ % 3 == 0)) {
      ActiveHeadFrames& h = head.emplace();
      h.state = head_device->state();
      if (auto l = head_device->camera(HeadCamera::Left)->grab()) h.left = *l;
      if (auto r = head_device->camera(HeadCamera::Right)->grab()) h.right = *r;
    }
    if (jog && head_device) {
      // The operator's jog, within the head's limits; the face following waits meanwhile.
      jog_sent_ = limitHeadVelocity(lab_.active_head, head_device->state().position, *jog, jog_sent_, period);
      head_device->commandVelocity(jog_sent_);
    } else if (follow_ && head_device && free_viewing_) {
      follow_->cycle(*head_device, runtime_->now(), f ? &*f : nullptr, head ? &head->left : nullptr, head ? &head->right : nullptr);
      follow_->takeCycles();
      follow_->takeEvents();
    }
    LabSnapshot s = describe(f ? &*f : nullptr, std::move(head));
    if (s.head_frames && robot)
      if (auto c = robot->headCamera()->grab()) s.robot_camera = toQImage(c->image);
    if (ir_wanted_ && sim_) s.ir_raw = sim_->renderKinectIr();
    publish(std::move(s));
    if (!runtime_->realtime()) {
      const double spent = std::chrono::duration<double>(clock::now() - now).count();
      if (spent < period) std::this_thread::sleep_for(std::chrono::duration<double>(period - spent));
    }
  }
  if (protocol_) endProtocol("the workstation was closed");
}

LabSnapshot LabRunner::describe(const RgbdFrame* f, std::optional<ActiveHeadFrames> head) {
  const double period = 1.0 / lab_.kinect.frame_rate;
  LabSnapshot s;
  if (f) {
    s.kinect_color = toQImage(f->color);
    s.kinect_depth = disparityToColorMap(f->disparity);
    s.color_raw = f->color;
    s.disparity_raw = f->disparity;
    s.color_stamp = f->stamp;
  }
  if (head) {
    s.head_left = toQImage(head->left.image);
    s.head_right = toQImage(head->right.image);
    s.head_frames = std::move(head);
  }
  Robot* robot = runtime_->robot();
  ActiveHead* head_device = runtime_->activeHead();
  if (robot) {
    s.robot = robot->state();
    s.endpoint[0] = robot->endpointPose(Arm::Left);
    s.endpoint[1] = robot->endpointPose(Arm::Right);
  }
  if (head_device) {
    s.head = head_device->state();
    s.head_latched = head_device->latched();
    s.motors_stopped = motors_stopped_;
    s.head_jogging = jog_sent_ != std::array<double, 4>{};
    // Who drives the head: the protocol's recorder during a run, else the free viewing's loop.
    const HeadControlLoop* control = protocol_ ? protocol_->recorder().headControl() : follow_.get();
    if (control) {
      s.head_control = control->lastCycle();
      if (control->lastEvent()) s.head_control_event = control->lastEvent()->detail;
    }
    s.head_rearm_answer = rearm_answer_;
  }
  const auto now = std::chrono::steady_clock::now();
  const double dt = frame_ == 0 ? period : std::chrono::duration<double>(now - last_publish_).count();
  last_publish_ = now;
  frame_dt_ = frame_ == 0 ? dt : 0.9 * frame_dt_ + 0.1 * dt;
  fps_ = 1.0 / std::max(frame_dt_, 1e-3);
  s.frame = frame_++;
  s.sim_time = toSeconds(runtime_->now());
  s.devices = runtime_->devices();
  for (LabDevice& d : s.devices)
    if (d.name == "kinect" && d.backend == "sim") d.status.frame_rate = fps_;  // rendered as often as shown
  s.kinect_fps = runtime_->kinect() ? (runtime_->realtime() ? runtime_->kinect()->status().frame_rate : fps_) : 0.0;
  if (head_device)
    for (HeadCamera c : {HeadCamera::Left, HeadCamera::Right})
      s.devices.push_back({c == HeadCamera::Left ? "head camera left" : "head camera right", lab_.active_head.backend.name, head_device->camera(c)->status()});
  if (robot) s.devices.push_back({"robot head camera", lab_.robot_backend.name, robot->headCamera()->status()});
  // The 3D view shows the participant as they are: in the simulated lab that is its truth.
  s.truth = runtime_->kinectSimulated();
  if (s.truth) {
    const GroundTruth gt = sim_->groundTruth();
    s.head_pose = gt.head_pose;
    s.gaze = gt.gaze;
    s.target = gt.target;
  }
  if (robot && kinematics_)
    for (Arm a : {Arm::Left, Arm::Right}) {
      const auto pts = kinematics_->jointPositions(a, s.robot.arm[static_cast<int>(a)]);
      s.arm_points[static_cast<int>(a)].assign(pts.begin(), pts.end());
    }
  for (const auto& o : (sim_ ? sim_->config() : lab_).objects) s.object_positions.push_back(o.position);
  // A real lab's cameras where its calibrations place them; the simulated lab's where they are.
  const LabCalibrations& calibrations = runtime_->calibrations();
  s.kinect_pose = sim_ ? sim_->kinectColorPose() : calibrations.kinectPose(lab_.kinect);
  const ActiveHeadCalibration head_calibration = calibrations.activeHead(lab_.active_head);
  for (int c = 0; c < 2; ++c) s.head_camera_pose[c] = sim_ ? sim_->activeHeadCameraPose(c) : head_calibration.cameraPose(lab_.active_head, s.head.position, c);
  s.protocol = protocol_status_;
  return s;
}

void LabRunner::publish(LabSnapshot s) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Keep the last head-camera images between their updates.
  if (s.head_left.isNull()) {
    s.head_left = latest_.head_left;
    s.head_right = latest_.head_right;
    s.head_frames = latest_.head_frames;
  }
  if (s.robot_camera.isNull()) s.robot_camera = latest_.robot_camera;
  // And the Kinect's last frame while a real one has none new.
  if (s.kinect_color.isNull()) {
    s.kinect_color = latest_.kinect_color;
    s.kinect_depth = latest_.kinect_depth;
    s.color_raw = latest_.color_raw;
    s.disparity_raw = latest_.disparity_raw;
    s.color_stamp = latest_.color_stamp;
  }
  latest_ = std::move(s);
}

}  // namespace gazelab
