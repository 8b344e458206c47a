#include "control/head_control_loop.h"

#include <cmath>
#include <utility>

#include "devices/head_limits.h"
#include "tracking/chroma_chart.h"
#include "tracking/face_locator.h"
#include "tracking/gaze_tracker.h"
#include "tracking/skin_face_detector.h"

namespace gazelab {

namespace {
constexpr double kVelocityGapS = 0.2;  // tracker outputs farther apart: their difference is no velocity
constexpr double kEyesBelowTop = 0.5;  // the eyes below a skin patch's top, in its widths
}

HeadControlOptions headControlOptions(const LabConfig& lab) {
  const HeadControlConfig& c = lab.head_control;
  HeadControlOptions o;
  o.arbiter.handover_s = c.handover_s;
  o.watchdog_s = c.watchdog_s;
  o.lens.mode = c.zoom_mode == "table" ? ZoomMode::Table : ZoomMode::Continuous;
  o.lens.table_zooms = c.zoom_positions;
  o.lens.face_width_px = c.face_width_px;
  return o;
}

HeadControlLoop::HeadControlLoop(const LabConfig& lab, const LabCalibrations& calibrations)
    : HeadControlLoop(lab, calibrations, headControlOptions(lab)) {}

HeadControlLoop::HeadControlLoop(const LabConfig& lab, const LabCalibrations& calibrations, const HeadControlOptions& options)
    : head_config_(lab.active_head),
      calibration_(calibrations.activeHead(lab.active_head)),
      options_(options),
      arbiter_(options.arbiter),
      servo_(lab.active_head, options.servo),
      lens_(lab.active_head, calibration_, options.lens),
      tracker_(std::make_unique<GazeTracker>(ChromaChart::defaultChart(), calibrations.kinectModels(lab.kinect), calibrations.kinectPose(lab.kinect),
                                             GazeTrackerOptions{}, &lab.active_head)),
      kinect_skin_(std::make_unique<FaceLocator>(ChromaChart::defaultChart(), calibrations.kinectModels(lab.kinect), calibrations.kinectPose(lab.kinect))),
      head_skin_(std::make_unique<SkinFaceDetector>(ChromaChart::defaultChart())) {
  tracker_->setHeadCalibration(calibration_);
}

HeadControlLoop::~HeadControlLoop() = default;

std::vector<DeviceEvent> HeadControlLoop::takeEvents() { return std::exchange(events_, {}); }
std::vector<HeadControlCycle> HeadControlLoop::takeCycles() { return std::exchange(cycles_, {}); }

void HeadControlLoop::findSkinFaces(const ActiveHeadState& state, const ImageFrame* frames[2], TimestampNs now) {
  for (size_t k = 0; k < 2; ++k) {
    faces_[k].reset();
    const ImageFrame* f = frames[k];
    if (!f || f->image.empty()) continue;
    // The participant's own colours once the Kinect's frames have trained them: the lab's chart
    // alone may take a darker participant's neck, and the servo would aim at it.
    const SkinFaceDetector* own = kinect_skin_->headImageDetector(f->stamp);
    const auto face = (own ? *own : *head_skin_).detect(f->image);
    if (!face) continue;
    // The servo's point is the eyes' level (kEyesBelowTop).
    faces_[k] = HeadServo::FaceInImage{{face->centre.x, face->box.y + kEyesBelowTop * face->box.width},
                                       calibration_.camera(static_cast<int>(k), state.zoom[k], state.focus[k], head_config_)};
    face_width_px_[k] = face->box.width;
    arbiter_.skinOutput(now);
  }
}

void HeadControlLoop::cycle(ActiveHead& head, TimestampNs now, const RgbdFrame* kinect, const ImageFrame* left, const ImageFrame* right) {
  const double dt = last_cycle_ ? std::max(0.0, toSeconds(now - *last_cycle_)) : 0.0;
  last_cycle_ = now;
  const ActiveHeadState state = head.state();
  const ImageFrame* frames[2] = {left, right};
  const bool images = (left && !left->image.empty()) || (right && !right->image.empty());
  if (images || (kinect && !kinect->color.empty())) last_frame_ = now;

  if (kinect && !kinect->color.empty()) {
    std::optional<ActiveHeadFrames> head_frames;
    if (images) {
      head_frames.emplace();
      head_frames->state = state;
      if (left) head_frames->left = *left;
      if (right) head_frames->right = *right;
    }
    sample_ = tracker_->process(*kinect, head_frames ? &*head_frames : nullptr);
    if (sample_.has_head_pose && sample_.tracked_now) {
      const Eigen::Vector3d p = sample_.head_pose.translation();
      const double gap = toSeconds(kinect->stamp - tracked_stamp_);
      // Its velocity from its last outputs, half of each new one taken; after a gap, none.
      if (tracked_head_ && gap > 0 && gap <= kVelocityGapS)
        tracked_velocity_ = 0.5 * tracked_velocity_ + 0.5 * (p - *tracked_head_) / gap;
      else
        tracked_velocity_.setZero();
      tracked_head_ = p;
      tracked_stamp_ = kinect->stamp;
      arbiter_.trackerOutput(now);
    }
    kinect_face_ = kinect_skin_->locate(*kinect);
    if (kinect_face_) arbiter_.skinOutput(now);
  }
  if (images) findSkinFaces(state, frames, now);
  const std::optional<TimestampNs> images_before = last_images_;
  if (images) last_images_ = now;

  const HeadController controller = arbiter_.decide(now);
  for (const Handover& h : arbiter_.takeHandovers()) {
    events_.push_back({h.stamp, "control_handover", std::string(headControllerName(h.from)) + " -> " + headControllerName(h.to) + ": " + h.why});
    servo_.reset();
    skin_velocity_ = {};
  }

  HeadControlCycle c;
  c.stamp = now;
  c.controller = controller;
  std::array<double, 4> want{};
  std::array<double, 2> distance{0, 0};
  auto distancesTo = [&](const Eigen::Vector3d& p) {
    for (int k = 0; k < 2; ++k) distance[static_cast<size_t>(k)] = (p - calibration_.cameraPose(head_config_, state.position, k).translation()).norm();
    c.distance = (p - head_config_.position).norm();
  };
  if (controller == HeadController::Tracker && tracked_head_) {
    want = servo_.towardsPoint(state, *tracked_head_, tracked_velocity_);
    distancesTo(*tracked_head_);
  } else if (controller == HeadController::SkinFollower) {
    if (faces_[0] || faces_[1]) {
      if (images) {
        const double since = images_before ? toSeconds(now - *images_before) : dt;
        skin_velocity_ = servo_.fromImages(state, faces_, kinect_face_ ? std::optional<double>((*kinect_face_ - head_config_.position).norm()) : std::nullopt, since);
      }
      want = skin_velocity_;  // between the head's frames, the last frame's command stands
      if (kinect_face_) {
        distancesTo(*kinect_face_);
      } else {
        for (size_t k = 0; k < 2; ++k)
          if (faces_[k] && face_width_px_[k] > 0) distance[k] = faces_[k]->camera.fx * options_.lens.face_width_m / face_width_px_[k];
        if (distance[0] <= 0) distance[0] = distance[1];
        if (distance[1] <= 0) distance[1] = distance[0];
        c.distance = distance[0];
      }
    } else if (kinect_face_) {
      want = servo_.towardsPoint(state, *kinect_face_);
      distancesTo(*kinect_face_);
    }
  }

  // The watchdog: without frames the loop is blind, and the head halts.
  const bool blind = !last_frame_ || toSeconds(now - *last_frame_) > options_.watchdog_s;
  if (blind != halted_ && last_frame_) {
    events_.push_back({now, "head_watchdog", blind ? "no frame for " + std::to_string(static_cast<int>(std::lround(1000 * toSeconds(now - *last_frame_)))) +
                                                         " ms: the head halts"
                                                   : "frames again: the head moves"});
    halted_ = blind;
  }
  if (blind) {
    want = {};
    distance = {0, 0};
  }
  c.halted = blind;

  c.latched = head.latched();
  if (c.latched) {
    last_sent_ = {};
    c.zoom = state.zoom;
    c.focus = state.focus;
  } else {
    last_sent_ = limitHeadVelocity(head_config_, state.position, want, last_sent_, dt);
    lens_.update(state, distance, dt, c.zoom, c.focus);
    head.commandVelocity(last_sent_);
    head.setZoomFocus(HeadCamera::Left, c.zoom[0], c.focus[0]);
    head.setZoomFocus(HeadCamera::Right, c.zoom[1], c.focus[1]);
  }
  c.velocity = last_sent_;
  cycles_.push_back(c);
  last_ = c;
  if (!events_.empty()) last_event_ = events_.back();
}

}  // namespace gazelab
