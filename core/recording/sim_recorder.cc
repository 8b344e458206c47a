#include "recording/sim_recorder.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "control/face_follow_loop.h"
#include "devices/active_head.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "recording/session_writer.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {

namespace {

using F = SessionWriter;

std::string describeTruth(const SimLab& lab) {
  const ParticipantTraits& t = lab.participantTraits();
  const KinectTruth& k = lab.kinectTruth();
  std::ostringstream y;
  y.precision(9);
  y << "# The simulated lab's true parameters: for evaluation only, never for estimators.\n"
    << "participant:\n"
    << "  bias_pan_deg: " << rad2deg(t.bias.x()) << "\n  bias_tilt_deg: " << rad2deg(t.bias.y()) << "\n"
    << "  eyeball_radius: " << t.eyeball_radius << "\n  iris_radius: " << t.iris_radius << "\n"
    << "  ipd: " << t.ipd << "\n  alpha_pan: " << t.alpha_pan << "\n  alpha_tilt: " << t.alpha_tilt << "\n"
    << "  saccade_intercept_s: " << t.saccade_intercept << "\n  saccade_slope_s_per_deg: " << t.saccade_slope << "\n"
    << "kinect:\n"
    << "  color: [" << k.color.fx << ", " << k.color.fy << ", " << k.color.cx << ", " << k.color.cy << ", " << k.color.k1 << ", "
    << k.color.k2 << ", " << k.color.p1 << ", " << k.color.p2 << ", " << k.color.k3 << "]\n"
    << "  depth: [" << k.depth.fx << ", " << k.depth.fy << ", " << k.depth.cx << ", " << k.depth.cy << "]\n"
    << "  c0: " << k.disparity.c0 << "\n  c1: " << k.disparity.c1 << "\n"
    << "  alpha: [" << k.disparity.alpha0 << ", " << k.disparity.alpha1 << "]\n"
    << "  noise_disparity: " << k.noise_disparity << "\n"
    << "  depth_to_color_translation: [" << k.depth_to_color.translation().x() << ", " << k.depth_to_color.translation().y() << ", "
    << k.depth_to_color.translation().z() << "]\n";
  return y.str();
}

}  // namespace

SimFrameRecorder::SimFrameRecorder(SimLab& lab, SessionWriter& writer, const SimRecordOptions& o) : lab_(lab), writer_(writer), options_(o) {
  writer.declareStream("streams/kinect_tilt.csv", {"t_ns", "tilt_deg", "accel_x", "accel_y", "accel_z"});
  std::vector<std::string> robot_cols = {"t_ns"};
  for (const char* side : {"left", "right"})
    for (const char* j : {"s0", "s1", "e0", "e1", "w0", "w1", "w2"}) robot_cols.push_back(std::string(side) + "_" + j);
  robot_cols.insert(robot_cols.end(), {"head_pan", "moving"});
  writer.declareStream("streams/robot_state.csv", robot_cols);
  writer.declareStream("streams/active_head.csv", {"t_ns", "pan", "tilt", "vergence_left", "vergence_right", "zoom_left", "zoom_right", "focus_left", "focus_right"});
  writer.declareStream("truth/ground_truth.csv",
                       {"t_ns", "head_x", "head_y", "head_z", "head_qw", "head_qx", "head_qy", "head_qz", "gaze_ox", "gaze_oy", "gaze_oz",
                        "gaze_dx", "gaze_dy", "gaze_dz", "target", "goal", "event", "eyelid", "face_x", "face_y", "face_w", "face_h"});
  writer.writeFile("truth/parameters.yaml", describeTruth(lab));
  // The live pipeline's face following, on the devices' factory calibration.
  if (o.head_cameras && o.follow_face) follower_ = std::make_unique<FaceFollowLoop>(lab.config());
}

SimFrameRecorder::~SimFrameRecorder() = default;

void SimFrameRecorder::recordFrame() {
  SimLab& lab = lab_;
  SessionWriter& writer = writer_;
  const double period = 1.0 / lab.config().kinect.frame_rate;
  const GroundTruth gt = lab.groundTruth();
  if (gt.goal != last_goal_) {
    writer.writeEvent(gt.stamp, "goal", gt.goal);
    last_goal_ = gt.goal;
  }
  const auto& speech = lab.robotSim().speech;
  for (; speech_seen_ < speech.size(); ++speech_seen_) writer.writeEvent(speech[speech_seen_].first, "speech", speech[speech_seen_].second);

  if (auto f = lab.kinect().grab()) {
    writer.writeKinectFrame(*f);
    ++summary_.kinect_frames;
    if (follower_) follower_->kinectFrame(*f);
    last_kinect_ = std::move(f);
  }
  const TiltState tilt = lab.kinect().tiltState();
  writer.writeRow("streams/kinect_tilt.csv", {F::format(tilt.stamp), F::format(tilt.tilt_deg), F::format(tilt.accelerometer.x()),
                                              F::format(tilt.accelerometer.y()), F::format(tilt.accelerometer.z())});
  const RobotState rs = lab.robot().state();
  std::vector<std::string> row = {F::format(rs.stamp)};
  for (int a = 0; a < 2; ++a)
    for (double q : rs.arm[a]) row.push_back(F::format(q));
  row.push_back(F::format(rs.head_pan));
  row.push_back(rs.moving ? "1" : "0");
  writer.writeRow("streams/robot_state.csv", row);
  const ActiveHeadState hs = lab.activeHead().state();
  writer.writeRow("streams/active_head.csv", {F::format(hs.stamp), F::format(hs.position[0]), F::format(hs.position[1]), F::format(hs.position[2]),
                                              F::format(hs.position[3]), F::format(hs.zoom[0]), F::format(hs.zoom[1]), F::format(hs.focus[0]),
                                              F::format(hs.focus[1])});
  if (options_.head_cameras && frame_ % 2 == 0) {
    std::optional<ImageFrame> images[2];
    for (HeadCamera c : {HeadCamera::Left, HeadCamera::Right})
      if ((images[static_cast<int>(c)] = lab.activeHead().camera(c)->grab())) {
        writer.writeImage(c == HeadCamera::Left ? "head_left" : "head_right", *images[static_cast<int>(c)]);
        ++summary_.head_frames;
      }
    if (follower_) follower_->headFrames(lab.activeHead(), images[0] ? &*images[0] : nullptr, images[1] ? &*images[1] : nullptr, 2 * period);
    for (int c = 0; c < 2; ++c)
      if (images[c]) last_head_[c] = std::move(images[c]);
  }
  const Eigen::Quaterniond q(gt.head_pose.linear());
  writer.writeRow("truth/ground_truth.csv",
                  {F::format(gt.stamp), F::format(gt.head_pose.translation().x()), F::format(gt.head_pose.translation().y()),
                   F::format(gt.head_pose.translation().z()), F::format(q.w()), F::format(q.x()), F::format(q.y()), F::format(q.z()),
                   F::format(gt.gaze.origin.x()), F::format(gt.gaze.origin.y()), F::format(gt.gaze.origin.z()), F::format(gt.gaze.direction.x()),
                   F::format(gt.gaze.direction.y()), F::format(gt.gaze.direction.z()), gt.target, gt.goal, gazeEventName(gt.event),
                   F::format(gt.eyelid), F::format(gt.face_box.x), F::format(gt.face_box.y), F::format(gt.face_box.width),
                   F::format(gt.face_box.height)});
  ++frame_;
}

SimRecordSummary recordSimSession(const LabConfig& config, const SimRecordOptions& o,
                                  const std::function<void(double)>& progress, const std::function<bool()>& should_stop) {
  const auto wall0 = std::chrono::steady_clock::now();
  SimLab lab(config, o.seed);
  SessionMetadata meta;
  meta.session_id = "sim-" + std::to_string(o.seed);
  meta.lab_file = config.source_file;
  meta.lab_name = config.name;
  meta.participant = o.participant;
  meta.seed = o.seed;
  meta.color_format = o.color_format;
  SessionWriter writer(o.out_dir, meta);
  SimFrameRecorder recorder(lab, writer, o);
  writer.writeEvent(lab.now(), "session_start", "simulated lab, seed " + std::to_string(o.seed));

  const double period = 1.0 / config.kinect.frame_rate;
  const auto frames = static_cast<std::int64_t>(std::floor(o.seconds * config.kinect.frame_rate + 1e-9));
  std::string status, why;
  for (std::int64_t i = 0; i < frames; ++i) {
    if (should_stop && should_stop()) {
      status = "aborted";
      why = o.stop_reason ? o.stop_reason() : "stopped";
      break;
    }
    lab.step(period);
    recorder.recordFrame();
    if (progress && (i % 15 == 0 || i + 1 == frames)) progress(static_cast<double>(i + 1) / static_cast<double>(frames));
  }
  SimRecordSummary s = recorder.summary();
  s.status = status.empty() ? "complete" : status;
  writer.writeEvent(lab.now(), "session_end", why.empty() ? s.status : s.status + ": " + why);
  s.events = 0;
  for (const auto& sac : lab.participant().saccades()) {
    s.mean_saccade_amplitude_deg += sac.amplitude_deg;
    ++s.saccades;
  }
  if (s.saccades) s.mean_saccade_amplitude_deg /= s.saccades;
  writer.close(s.status, why);
  if (!writer.lastError().empty()) s.status = "damaged: " + writer.lastError();
  s.sim_seconds = toSeconds(lab.now());
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return s;
}

}  // namespace gazelab
