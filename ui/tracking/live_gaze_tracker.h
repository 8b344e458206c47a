#pragma once
// Runs the gaze tracker on the live lab's newest frames on its own thread, so the UI never waits
// on it; frames that arrive while it is busy are dropped. Each sample also gets its looked-at
// target (seed 001 Eq. 18) and, when the lab says which target the participant is on, the
// angle between the gaze and that target: the live gaze error of seed 000 Fig. 8.
#include <array>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "attention/bias_correction.h"
#include "lab/lab_runner.h"
#include "tracking/gaze_sample.h"
#include "vfoa/vfoa_model.h"

namespace gazelab {

struct ActiveHeadCalibration;

class BaxterKinematics;
class GazeTracker;
struct RgbdCalibration;

struct LiveGaze {
  GazeSample sample;
  double sim_time = 0;
  std::string known_target;              // what the lab says the participant looks at ("" when in flight)
  std::optional<double> error_deg;       // gaze against that target's direction, when both exist
  std::optional<Eigen::Vector3d> target_point;  // where the looked-at target (sample.target) is
  std::optional<Eigen::Vector3d> known_target_point;  // where known_target is
  std::optional<Eigen::Vector3d> robot_face_point;    // the head-to-gaze model's reference (a seated participant faces the robot)
  std::optional<GazeBias> bias;          // the participant's correction applied to the eyes' gaze, and its head model to the head pose's
  Eigen::Vector3d measured = Eigen::Vector3d::UnitX();  // the gaze's direction before it (lab frame)
  // The visual focus of attention, online (the forward filter of vfoa/vfoa_model.h on the head
  // pose and the eyes): a lab target's name or "unfocused", its posterior, and where it is.
  std::string focus = "unfocused";
  double focus_probability = 0;
  std::optional<Eigen::Vector3d> focus_point;
  double process_ms = 0;                 // the tracker's time for this frame
};

// The live focus's model by default: G1 (its reference follows a participant who turns), with the
// eyes where they are read.
VfoaOptions liveVfoaOptions();

class LiveGazeTracker {
 public:
  // `kinect`: the RGB-D calibration in use; `camera_to_lab`: the colour camera's pose;
  // `head`: the active head's calibrations (null: the lab file's lens and kinematics).
  LiveGazeTracker(const LabConfig& lab, const RgbdCalibration& kinect, const Pose& camera_to_lab, double tau_deg = 10.0,
                  const ActiveHeadCalibration* head = nullptr);
  ~LiveGazeTracker();
  LiveGazeTracker(const LiveGazeTracker&) = delete;
  LiveGazeTracker& operator=(const LiveGazeTracker&) = delete;

  void submit(const LabSnapshot& s);
  std::optional<LiveGaze> latest() const;
  // The samples since the last call, oldest first (for plots and logs; at most the last 600).
  std::vector<LiveGaze> takeHistory();
  std::int64_t processed() const;
  // The participant's bias correction, applied to every later sample whose gaze is from the
  // eyes (seed 001 Eq. 55), and its head-to-gaze model to those whose gaze is the head pose's
  // (Eq. 2); nothing to measure uncorrected.
  void setBias(const std::optional<GazeBias>& bias);
  std::optional<GazeBias> bias() const;
  // Where the lab's objects are, for the targets: a protocol's placement moves one onto a
  // marker (hiding the marker), and a new protocol puts them back where the lab file has them.
  void placeObject(const std::string& object, const std::string& marker);
  void resetObjects();
  // The attention model of the live focus (from the next frame on, starting afresh).
  void setVfoaOptions(const VfoaOptions& options);

 private:
  void run();

  LabConfig lab_;            // the tracker thread's
  const LabConfig configured_;
  LabConfig placed_;         // with the placements since the last reset; under mutex_
  bool placed_changed_ = false;
  double tau_deg_;
  std::unique_ptr<BaxterKinematics> kinematics_;
  std::unique_ptr<GazeTracker> tracker_;
  TimestampNs last_head_stamp_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<LabSnapshot> pending_;
  std::optional<LiveGaze> latest_;
  std::deque<LiveGaze> history_;
  std::int64_t processed_ = 0;
  std::optional<GazeBias> bias_;
  VfoaOptions vfoa_options_;  // under mutex_
  bool vfoa_changed_ = true;
  std::unique_ptr<VfoaModel> vfoa_;  // the tracker thread's
  std::optional<VfoaModel::Filter> vfoa_filter_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace gazelab
