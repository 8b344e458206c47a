#include "tracking/live_gaze_tracker.h"

#include <algorithm>
#include <chrono>

#include "attention/gaze_target.h"
#include "lab/lab_targets.h"
#include "devices/baxter_kinematics.h"
#include "tracking/chroma_chart.h"
#include "tracking/gaze_tracker.h"
#include "tracking/registered_depth.h"
#include "vfoa/gaze_observation.h"

namespace gazelab {

namespace {

// The live lab's head cameras give a frame every third Kinect frame (10 Hz): their eyes stand
// until the next.
GazeTrackerOptions liveOptions() {
  GazeTrackerOptions o;
  o.max_hold_s = 0.11;
  return o;
}

}  // namespace

VfoaOptions liveVfoaOptions() {
  VfoaOptions o = paperVfoaOptions(VfoaMapping::G1);
  o.use_eyes = true;
  return o;
}

LiveGazeTracker::LiveGazeTracker(const LabConfig& lab, const RgbdCalibration& kinect, const Pose& camera_to_lab, double tau_deg,
                                 const ActiveHeadCalibration* head)
    : lab_(lab),
      configured_(lab),
      placed_(lab),
      tau_deg_(tau_deg),
      kinematics_(std::make_unique<BaxterKinematics>(robotUrdfPath(lab))),
      tracker_([&] {
        auto t = std::make_unique<GazeTracker>(ChromaChart::defaultChart(), kinect, camera_to_lab, liveOptions(), &lab_.active_head);
        if (head) t->setHeadCalibration(*head);
        return t;
      }()),
      vfoa_options_(liveVfoaOptions()),
      thread_([this] { run(); }) {}

LiveGazeTracker::~LiveGazeTracker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LiveGazeTracker::submit(const LabSnapshot& s) {
  if (s.color_raw.empty()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = s;
  }
  wake_.notify_one();
}

std::optional<LiveGaze> LiveGazeTracker::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::vector<LiveGaze> LiveGazeTracker::takeHistory() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<LiveGaze> out(history_.begin(), history_.end());
  history_.clear();
  return out;
}

std::int64_t LiveGazeTracker::processed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return processed_;
}

void LiveGazeTracker::setBias(const std::optional<GazeBias>& bias) {
  std::lock_guard<std::mutex> lock(mutex_);
  bias_ = bias;
}

std::optional<GazeBias> LiveGazeTracker::bias() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bias_;
}

void LiveGazeTracker::placeObject(const std::string& object, const std::string& marker) {
  std::lock_guard<std::mutex> lock(mutex_);
  placeObjectOnMarker(placed_, object, marker);
  placed_changed_ = true;
}

void LiveGazeTracker::resetObjects() {
  std::lock_guard<std::mutex> lock(mutex_);
  placed_ = configured_;
  placed_changed_ = true;
}

void LiveGazeTracker::setVfoaOptions(const VfoaOptions& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  vfoa_options_ = options;
  vfoa_changed_ = true;
}

void LiveGazeTracker::run() {
  std::vector<std::string> names = labTargetNames(lab_);
  for (;;) {
    LabSnapshot s;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      s = std::move(*pending_);
      pending_.reset();
      if (placed_changed_) {
        placed_changed_ = false;
        lab_ = placed_;
        names = labTargetNames(lab_);
        vfoa_changed_ = true;
      }
      if (vfoa_changed_) {
        vfoa_changed_ = false;
        vfoa_ = std::make_unique<VfoaModel>(names, vfoa_options_);
        vfoa_filter_.emplace(vfoa_->filter(0));
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    RgbdFrame frame;
    frame.stamp = s.color_stamp;
    frame.index = s.frame;
    frame.color = s.color_raw;
    frame.disparity = s.disparity_raw;
    LiveGaze g;
    // The head's images once each, on the first Kinect frame after them; the tracker holds their
    // eyes until the next.
    const bool fresh = s.head_frames && s.head_frames->left.stamp > last_head_stamp_;
    if (fresh) last_head_stamp_ = s.head_frames->left.stamp;
    g.sample = tracker_->process(frame, fresh ? &*s.head_frames : nullptr);
    g.sim_time = s.sim_time;
    g.known_target = s.target;
    g.bias = bias();
    g.measured = g.sample.gaze.direction;
    std::vector<NamedTarget> targets;
    if (g.sample.hasGaze() || g.sample.has_head_pose) {
      const RobotPosture posture{s.robot.arm[static_cast<int>(Arm::Left)], s.robot.arm[static_cast<int>(Arm::Right)], s.robot.head_pan};
      targets = labTargets(lab_, *kinematics_, posture, names);
    }
    if (g.sample.hasGaze()) {
      for (const NamedTarget& t : targets)
        if (t.name == "robot_face") g.robot_face_point = t.point;
      // A lone eye's ray re-aimed from between the eyes first: what a profile was fitted on.
      reaimFromBetweenTheEyes(g.sample, targets, lab_, deg2rad(tau_deg_));
      g.measured = g.sample.gaze.direction;
      if (g.bias && g.sample.source == GazeSource::Eyes) g.sample.gaze.direction = correctGaze(g.sample.head_pose, g.sample.gaze.direction, *g.bias);
      if (g.bias && g.sample.source == GazeSource::Head && g.robot_face_point)
        g.sample.gaze.direction = standInGaze(g.sample.head_pose, *g.robot_face_point, g.bias->head);
      placeGaze(g.sample, targets, lab_, deg2rad(tau_deg_));
      for (const NamedTarget& t : targets) {
        if (t.name == g.known_target) {
          g.known_target_point = t.point;
          g.error_deg = rad2deg(angleBetween(g.sample.gaze.direction, t.point - g.sample.gaze.origin));
        }
        if (t.name == g.sample.target) g.target_point = t.point;
      }
    }
    // The focus: the head's direction, the eyes' where they were read, each target from the head.
    VfoaObservation o = vfoaObservation(g.sample, targets, names);
    o.t = s.sim_time;
    const std::vector<double>& posterior = vfoa_filter_->push(o);
    if (!posterior.empty()) {
      const auto best = static_cast<size_t>(std::max_element(posterior.begin(), posterior.end()) - posterior.begin());
      g.focus = vfoa_->states()[best];
      g.focus_probability = posterior[best];
      for (const NamedTarget& t : targets)
        if (t.name == g.focus) g.focus_point = t.point;
    }
    g.process_ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = g;
    history_.push_back(std::move(g));
    while (history_.size() > 600) history_.pop_front();
    ++processed_;
  }
}

}  // namespace gazelab
