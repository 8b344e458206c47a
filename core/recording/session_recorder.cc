#include "recording/session_recorder.h"

#include <chrono>
#include <cmath>

#include "control/head_control_loop.h"
#include "devices/active_head.h"
#include "devices/camera.h"
#include "devices/freenect/fakenect_dump.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "lab/lab.h"
#include "lab/lab_calibrations.h"
#include "recording/session_writer.h"

namespace gazelab {

namespace {

using F = SessionWriter;

// A real device's clock fit, one row per sample (devices/device_clock.h).
void declareClockStream(SessionWriter& writer, const std::string& path) {
  writer.declareStream(path, {"t_ns", "device_ticks", "arrival_ns", "offset_ns", "drift_ppm", "residual_ns"});
}

void writeClockSamples(SessionWriter& writer, const std::string& path, const std::vector<DeviceClockSample>& samples) {
  for (const DeviceClockSample& s : samples)
    writer.writeRow(path, {F::format(s.mapped), std::to_string(s.ticks), F::format(s.arrival), F::format(s.offset_ns), F::format(s.drift_ppm),
                           F::format(s.residual_ns)});
}

}  // namespace

FrameRecorder::FrameRecorder(Lab& lab, SessionWriter& writer, const RecordOptions& o) : lab_(lab), writer_(writer), options_(o) {
  if (lab.kinect()) writer.declareStream("streams/kinect_tilt.csv", {"t_ns", "tilt_deg", "accel_x", "accel_y", "accel_z"});
  if (lab.kinect() && lab.config().kinect.backend.name != "sim") {
    kinect_clock_ = true;
    declareClockStream(writer, "streams/clock_kinect.csv");
  }
  if (lab.robot()) {
    std::vector<std::string> robot_cols = {"t_ns"};
    for (const char* side : {"left", "right"})
      for (const char* j : {"s0", "s1", "e0", "e1", "w0", "w1", "w2"}) robot_cols.push_back(std::string(side) + "_" + j);
    robot_cols.insert(robot_cols.end(), {"head_pan", "moving"});
    writer.declareStream("streams/robot_state.csv", robot_cols);
    if (lab.config().robot_backend.name != "sim") {
      robot_clock_ = true;
      declareClockStream(writer, "streams/clock_robot.csv");
    }
  }
  if (lab.activeHead())
    writer.declareStream("streams/active_head.csv", {"t_ns", "pan", "tilt", "vergence_left", "vergence_right", "zoom_left", "zoom_right", "focus_left", "focus_right"});
  if (lab.activeHead() && lab.config().active_head.backend.name != "sim") {
    head_clock_ = true;
    declareClockStream(writer, "streams/clock_active_head.csv");
  }
  truth_ = lab.truthRecorder(writer);
  // The calibrations the session was recorded with stay with it (calibration/), for its tracking.
  copyLabCalibrations(lab.config(), [&writer](const std::string& path, const std::string& text) { writer.writeFile(path, text); });
  // The live pipeline's head control, on the lab's calibrations.
  if (lab.activeHead() && o.head_cameras && o.follow_face) {
    control_ = std::make_unique<HeadControlLoop>(lab.config(), lab.calibrations());
    writer.declareStream("streams/head_control.csv", {"t_ns", "controller", "v_pan", "v_tilt", "v_vergence_left", "v_vergence_right", "zoom_left",
                                                      "zoom_right", "focus_left", "focus_right", "distance_m", "halted", "latched"});
  }
  if (!o.fakenect_dump.empty()) dump_ = std::make_unique<FakenectDumpWriter>(o.fakenect_dump);
}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::kinectFrame(RgbdFrame&& f) {
  writer_.writeKinectFrame(f);
  if (dump_) dump_->write(f, lab_.kinect()->tiltState());
  ++summary_.kinect_frames;
  last_kinect_ = std::move(f);
  kinect_new_ = true;
}

void FrameRecorder::recordFrame() {
  SessionWriter& writer = writer_;
  if (truth_) truth_->frame(writer);
  kinect_new_ = false;
  if (Robot* robot = lab_.robot())
    for (const DeviceEvent& e : robot->takeEvents()) writer.writeEvent(e.stamp, e.kind, e.detail);

  if (RgbdCamera* kinect = lab_.kinect()) {
    // A simulated Kinect renders a frame on each grab (in a real-time lab too, beside a real
    // head or robot); a real one hands over what it queued.
    if (lab_.kinectSimulated()) {
      if (auto f = kinect->grab()) kinectFrame(std::move(*f));
    } else {
      while (auto f = kinect->grab()) kinectFrame(std::move(*f));
    }
    for (const DeviceEvent& e : kinect->takeEvents()) {
      writer.writeEvent(e.stamp, e.kind, e.detail);
      ++summary_.device_events;
    }
    const auto kinect_samples = kinect->takeClockSamples();
    if (kinect_clock_) writeClockSamples(writer, "streams/clock_kinect.csv", kinect_samples);
    const TiltState tilt = kinect->tiltState();
    writer.writeRow("streams/kinect_tilt.csv", {F::format(tilt.stamp), F::format(tilt.tilt_deg), F::format(tilt.accelerometer.x()),
                                                F::format(tilt.accelerometer.y()), F::format(tilt.accelerometer.z())});
  }
  if (Robot* robot = lab_.robot()) {
    const auto robot_samples = robot->takeClockSamples();
    if (robot_clock_) writeClockSamples(writer, "streams/clock_robot.csv", robot_samples);
    const RobotState rs = robot->state();
    std::vector<std::string> row = {F::format(rs.stamp)};
    for (int a = 0; a < 2; ++a)
      for (double q : rs.arm[a]) row.push_back(F::format(q));
    row.push_back(F::format(rs.head_pan));
    row.push_back(rs.moving ? "1" : "0");
    if (rs.stamp > last_robot_stamp_) writer.writeRow("streams/robot_state.csv", row);
    last_robot_stamp_ = std::max(last_robot_stamp_, rs.stamp);
  }
  if (ActiveHead* head = lab_.activeHead()) {
    for (const DeviceEvent& e : head->takeEvents()) {
      writer.writeEvent(e.stamp, e.kind, e.detail);
      ++summary_.device_events;
    }
    const auto head_samples = head->takeClockSamples();
    if (head_clock_) writeClockSamples(writer, "streams/clock_active_head.csv", head_samples);
    const ActiveHeadState hs = head->state();
    if (hs.stamp > last_head_stamp_)
      writer.writeRow("streams/active_head.csv", {F::format(hs.stamp), F::format(hs.position[0]), F::format(hs.position[1]), F::format(hs.position[2]),
                                                  F::format(hs.position[3]), F::format(hs.zoom[0]), F::format(hs.zoom[1]), F::format(hs.focus[0]),
                                                  F::format(hs.focus[1])});
    last_head_stamp_ = std::max(last_head_stamp_, hs.stamp);
    std::optional<ImageFrame> images[2];
    if (options_.head_cameras && frame_ % 2 == 0)
      for (HeadCamera c : {HeadCamera::Left, HeadCamera::Right})
        if ((images[static_cast<int>(c)] = head->camera(c)->grab())) {
          writer.writeImage(c == HeadCamera::Left ? "head_left" : "head_right", *images[static_cast<int>(c)]);
          ++summary_.head_frames;
        }
    if (control_) {
      control_->cycle(*head, lab_.now(), kinect_new_ ? &*last_kinect_ : nullptr, images[0] ? &*images[0] : nullptr, images[1] ? &*images[1] : nullptr);
      writeHeadControl();
    }
    for (int c = 0; c < 2; ++c)
      if (images[c]) last_head_[c] = std::move(images[c]);
  }
  ++frame_;
}

void FrameRecorder::writeHeadControl() {
  for (const DeviceEvent& e : control_->takeEvents()) writer_.writeEvent(e.stamp, e.kind, e.detail);
  for (const HeadControlCycle& c : control_->takeCycles()) {
    std::vector<std::string> row = {F::format(c.stamp), headControllerName(c.controller)};
    for (double v : c.velocity) row.push_back(F::format(v));
    for (double z : c.zoom) row.push_back(F::format(z));
    for (double f : c.focus) row.push_back(F::format(f));
    row.push_back(c.distance ? F::format(*c.distance) : "");
    row.push_back(c.halted ? "1" : "0");
    row.push_back(c.latched ? "1" : "0");
    writer_.writeRow("streams/head_control.csv", row);
  }
}

RecordSummary recordSession(Lab& lab, const RecordOptions& o, const std::function<void(double)>& progress, const std::function<bool()>& should_stop) {
  const auto wall0 = std::chrono::steady_clock::now();
  const LabConfig& config = lab.config();
  const bool simulated = !lab.realtime();  // no real device
  SessionMetadata meta;
  meta.session_id = (simulated ? "sim-" : "lab-") + std::to_string(lab.seed());
  meta.lab_file = config.source_file;
  meta.lab_name = config.name;
  meta.participant = o.participant;
  meta.source = simulated ? "sim" : "devices";
  meta.seed = lab.seed();
  meta.color_format = o.color_format;
  SessionWriter writer(o.out_dir, meta);
  FrameRecorder recorder(lab, writer, o);
  std::string start = simulated ? "simulated lab, seed " + std::to_string(lab.seed()) : "lab " + config.name + ":";
  if (!simulated)
    for (const LabDevice& d : lab.devices()) start += " " + d.name + " " + d.backend + (d.status.message.empty() ? "" : " (" + d.status.message + ")");
  writer.writeEvent(lab.now(), "session_start", start);

  const double period = 1.0 / config.kinect.frame_rate;
  const auto frames = static_cast<std::int64_t>(std::floor(o.seconds * config.kinect.frame_rate + 1e-9));
  std::string status, why;
  for (std::int64_t i = 0; i < frames; ++i) {
    if (should_stop && should_stop()) {
      status = "aborted";
      why = o.stop_reason ? o.stop_reason() : "stopped";
      break;
    }
    if (o.before_frame) o.before_frame(toSeconds(lab.now()));
    lab.advance(period);
    recorder.recordFrame();
    if (progress && (i % 15 == 0 || i + 1 == frames)) progress(static_cast<double>(i + 1) / static_cast<double>(frames));
  }
  RecordSummary s = recorder.summary();
  s.status = status.empty() ? "complete" : status;
  writer.writeEvent(lab.now(), "session_end", why.empty() ? s.status : s.status + ": " + why);
  writer.close(s.status, why);
  if (!writer.lastError().empty()) s.status = "damaged: " + writer.lastError();
  s.lab_seconds = toSeconds(lab.now());
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return s;
}

}  // namespace gazelab
