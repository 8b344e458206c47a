#include "analysis/session_tracking.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "attention/gaze_target.h"
#include "calibration/calibration_file.h"
#include "lab/lab_calibrations.h"
#include "recording/session_reader.h"
#include "tracking/gaze_tracker.h"

namespace gazelab {

SessionTrackingSetup sessionTrackingSetup(const std::string& dir, const std::string& chart_file, const std::string& rgbd_calibration) {
  const SessionReader session(dir);
  std::string lab_file = session.metadata("lab_file");
  if (lab_file.empty() || !std::filesystem::exists(lab_file)) lab_file = defaultLabFilePath();
  SessionTrackingSetup s{LabConfig::load(lab_file), chart_file.empty() ? ChromaChart::defaultChart() : ChromaChart::load(chart_file), {}, {}, {}, {}};
  const LabCalibrationFiles files = sessionCalibrationFiles(dir);
  const LabCalibrations kept = loadCalibrationFiles(files, dir);
  s.kinect = rgbd_calibration.empty() ? kept.kinectModels(s.lab.kinect) : loadRgbdCalibration(rgbd_calibration);
  s.camera_to_lab = kept.kinectPose(s.lab.kinect);
  s.head = kept.activeHead(s.lab.active_head);
  if (!rgbd_calibration.empty()) s.calibrations.push_back("rgbd " + rgbd_calibration);
  else if (kept.rgbd) s.calibrations.push_back("rgbd " + files.rgbd.path);
  if (kept.robot_marker) s.calibrations.push_back("robot_marker " + files.robot_marker.path);
  if (kept.stereo) s.calibrations.push_back("stereo " + files.stereo.path);
  if (kept.zoom[0]) s.calibrations.push_back("zoom_left " + files.zoom_left.path);
  if (kept.zoom[1]) s.calibrations.push_back("zoom_right " + files.zoom_right.path);
  return s;
}

std::optional<Eigen::Vector3d> TrackedSession::targetPoint(std::size_t i, const std::string& name) const {
  if (i >= targets.size()) return std::nullopt;
  for (const NamedTarget& t : targets[i])
    if (t.name == name) return t.point;
  return std::nullopt;
}

namespace {

// The robot's posture over time, from streams/robot_state.csv (none: the start posture).
std::vector<std::pair<std::int64_t, RobotPosture>> readPostures(const std::string& dir) {
  const std::string file = dir + "/streams/robot_state.csv";
  std::vector<std::pair<std::int64_t, RobotPosture>> out;
  if (!std::filesystem::exists(file)) return out;
  const CsvTable rs = readCsv(file);
  static const char* kLeft[] = {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"};
  static const char* kRight[] = {"right_s0", "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2"};
  auto col = [&](const char* name) {
    const int c = rs.column(name);
    if (c < 0) throw std::runtime_error(file + ": missing column " + name);
    return static_cast<size_t>(c);
  };
  for (size_t i = 0; i < rs.rows.size(); ++i) {
    try {
      RobotPosture p;
      for (int j = 0; j < 7; ++j) {
        p.left[static_cast<size_t>(j)] = std::stod(rs.rows[i][col(kLeft[j])]);
        p.right[static_cast<size_t>(j)] = std::stod(rs.rows[i][col(kRight[j])]);
      }
      p.head_pan = std::stod(rs.rows[i][col("head_pan")]);
      out.emplace_back(std::stoll(rs.rows[i][col("t_ns")]), p);
    } catch (const std::logic_error& e) {  // stod / stoll
      throw std::runtime_error(file + ":" + std::to_string(i + 2) + ": not a number");
    }
  }
  return out;
}

}  // namespace

TrackedSession trackRecordedSession(const std::string& dir, const SessionTrackingOptions& o) {
  const SessionReader session(dir);
  TrackedSession t{sessionTrackingSetup(dir, o.chart_file, o.rgbd_calibration), session.kinectFrameCount(), {}, {}, {}, false, 0, 0, {}};
  t.notes = session.notes();
  for (const std::string& c : t.setup.calibrations) t.notes.push_back("calibration " + c);
  // Objects the operator placed on markers (E3) are where the session's events put them.
  if (std::filesystem::exists(dir + "/streams/events.csv")) {
    const CsvTable ev = readCsv(dir + "/streams/events.csv");
    const int kind = ev.column("kind"), detail = ev.column("detail");
    for (const auto& row : ev.rows) {
      if (kind < 0 || detail < 0 || row[static_cast<size_t>(kind)] != "object_placement") continue;
      const std::string& d = row[static_cast<size_t>(detail)];
      const size_t space = d.find(' ');
      if (space != std::string::npos) placeObjectOnMarker(t.setup.lab, d.substr(0, space), d.substr(space + 1));
    }
  }
  const LabConfig& lab = t.setup.lab;
  GazeTracker tracker(t.setup.chart, t.setup.kinect, t.setup.camera_to_lab, {}, o.use_head_cameras ? &lab.active_head : nullptr);
  tracker.setHeadCalibration(t.setup.head);
  const size_t to = std::min(o.to, session.kinectFrameCount());
  for (size_t i = o.from; i < to; ++i) {
    if (o.should_stop && o.should_stop()) {
      t.stopped = true;
      break;
    }
    const RgbdFrame frame = session.kinectFrame(i);
    const std::optional<ActiveHeadFrames> head = o.use_head_cameras ? session.headFrames(frame.stamp) : std::nullopt;
    t.samples.push_back(tracker.process(frame, head ? &*head : nullptr));
    if (o.on_frame) o.on_frame(i, frame, t.samples.back());
    if (o.progress) o.progress(static_cast<double>(i + 1 - o.from) / static_cast<double>(to - o.from));
  }
  t.iris_radius = tracker.irisRadius().estimate();
  t.iris_readings = tracker.irisRadius().readings();
  // Where every target is at each sample's time (the robot's face and hands move). A lone eye's
  // ray is re-aimed from between the eyes first, so that events and smoothing see one eye's
  // samples as they see both eyes'; then each smoothed sample's gaze point and looked-at target.
  const std::vector<std::pair<std::int64_t, RobotPosture>> postures = readPostures(dir);
  auto postureAt = [&](std::int64_t stamp) {  // the last posture at or before the stamp
    const auto after = std::upper_bound(postures.begin(), postures.end(), stamp, [](std::int64_t v, const auto& row) { return v < row.first; });
    return after == postures.begin() ? RobotPosture() : std::prev(after)->second;
  };
  const BaxterKinematics kinematics(robotUrdfPath(lab));
  const std::vector<std::string> names = labTargetNames(lab);
  t.targets.resize(t.samples.size());
  const double tau = deg2rad(o.tau_deg);
  for (size_t i = 0; i < t.samples.size(); ++i) {
    GazeSample& s = t.samples[i];
    if (!s.hasGaze() && !s.has_head_pose) continue;
    t.targets[i] = labTargets(lab, kinematics, postureAt(s.stamp), names);
    if (s.hasGaze()) reaimFromBetweenTheEyes(s, t.targets[i], lab, tau);
  }
  // Events need the whole sequence (a blink is a gap bounded by eye samples).
  t.events = classifyGazeEvents(t.samples, o.events);
  for (size_t i = 0; i < t.samples.size(); ++i) t.samples[i].event = t.events[i];
  smoothFixations(t.samples, t.events, o.smooth_fixations_s);
  for (size_t i = 0; i < t.samples.size(); ++i) placeGaze(t.samples[i], t.targets[i], lab, tau);
  return t;
}

}  // namespace gazelab
