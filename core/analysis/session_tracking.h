#pragma once
// A recorded session tracked as the live pipeline tracks: every Kinect frame's gaze sample (the
// eyes read in the active head's images where the session has them), then the events over the
// whole sequence, the fixation filter, and each sample's gaze point and looked-at target with
// the robot where the session's robot_state says it was. Reads only what a real session holds
// (frames, streams, the lab file): the evaluations compare it with the truth, or with the
// targets a protocol's events name.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "attention/gaze_events.h"
#include "calibration/active_head_calibration.h"
#include "calibration/rgbd_calibration.h"
#include "lab/lab_targets.h"
#include "config/lab_config.h"
#include "devices/samples.h"
#include "tracking/chroma_chart.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

// What tracking a session takes: its lab file (session.json's lab_file, or the default lab), the skin chart, and the calibrations it was
// recorded with (its calibration/ copies) where it has them, else the lab file's values; an
// RGB-D file given for the tracking replaces the session's.
struct SessionTrackingSetup {
  LabConfig lab;
  ChromaChart chart;
  RgbdCalibration kinect;
  Pose camera_to_lab = Pose::Identity();
  ActiveHeadCalibration head;
  std::vector<std::string> calibrations;  // which files were used ("rgbd FILE", ...); empty: all nominal
};
SessionTrackingSetup sessionTrackingSetup(const std::string& session_dir, const std::string& chart_file,
                                          const std::string& rgbd_calibration);

struct SessionTrackingOptions {
  std::string chart_file;           // empty: the default skin chart
  std::string rgbd_calibration;     // empty: the lab file's factory Kinect values
  bool use_head_cameras = true;
  std::size_t from = 0, to = static_cast<std::size_t>(-1);  // Kinect frames [from, to)
  GazeEventOptions events;
  double smooth_fixations_s = 0.1;  // the fixation filter's half window (0: none)
  double tau_deg = 10;              // a sample's looked-at target: the nearest within tau (Eq. 18)
  // Each frame as it is tracked (overlays); before events and the fixation filter.
  std::function<void(std::size_t index, const RgbdFrame& frame, const GazeSample& sample)> on_frame;
  std::function<void(double)> progress;
  std::function<bool()> should_stop;
};

struct TrackedSession {
  SessionTrackingSetup setup;
  std::size_t kinect_frames = 0;         // the session's, tracked or not
  std::vector<GazeSample> samples;       // one per tracked frame, in order
  std::vector<GazeEvent> events;         // as classified, before the fixation filter
  std::vector<std::vector<NamedTarget>> targets;  // where each lab target was at each sample (empty without gaze or head pose)
  bool stopped = false;
  double iris_radius = 0;                // m, the participant's iris as the tracker measured it at the end
  int iris_readings = 0;                 // how many readings (none: the human average)
  std::vector<std::string> notes;        // SessionReader::notes() (not closed, damaged, read in part), and the calibrations used
  std::optional<Eigen::Vector3d> targetPoint(std::size_t sample, const std::string& name) const;
};

// Throws std::runtime_error naming the file when the session or a stream is unreadable.
TrackedSession trackRecordedSession(const std::string& session_dir, const SessionTrackingOptions& options = {});

}  // namespace gazelab
