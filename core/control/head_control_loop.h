#pragma once
// The live loop that drives the active head (Atienza & Zelinsky §5, their Fig. 6), one cycle per
// Kinect period. Two behaviours compete for the head, arbitrated by BehaviourArbiter:
//  - the gaze and head-pose tracker (GazeTracker on the Kinect frame and the head's images) has
//    priority: its head position drives the servo's 3D law (pan and tilt P speed control,
//    vergence alpha/2 = atan((b/2)/x)) and the zoom and focus from each camera's distance to it;
//  - after `arbiter.handover_s` without the tracker's output, the skin-colour follower: the face
//    by skin colour in the head's images (the participant's own chart once the Kinect has trained
//    it) drives the image servo (Eq. 2 per camera, PI on the symmetry angle gamma for the pan);
//    when neither head camera sees it, the Kinect's skin-colour face drives the 3D law.
// Every command passes the head's limits (devices/head_limits.h) before it is sent. The watchdog
// halts the head (zero velocity, at its acceleration limit) when no frame has reached the loop for
// `watchdog_s`, and lets it move again at the next frame. A latched head (the operator's Stop, a
// fault) gets no commands until it is re-armed. Takes the frames as they arrive (any may be
// missing) and the session clock's time; gives the commands sent, each cycle's record, and the
// `control_handover` and `head_watchdog` events for the session.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "control/behaviour_arbiter.h"
#include "control/head_servo.h"
#include "control/lens_control.h"
#include "devices/active_head.h"
#include "devices/samples.h"
#include "lab/lab_calibrations.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

class FaceLocator;
class GazeTracker;
class SkinFaceDetector;

struct HeadControlOptions {
  ArbiterOptions arbiter;
  HeadServoOptions servo;
  LensControlOptions lens;
  double watchdog_s = 0.1;  // no frame this long: the head halts
};
// The options a lab file sets ([head_control]), the rest at their defaults.
HeadControlOptions headControlOptions(const LabConfig& lab);

// One control cycle, as the session's streams/head_control.csv records it.
struct HeadControlCycle {
  TimestampNs stamp = 0;
  HeadController controller = HeadController::None;
  std::array<double, 4> velocity{};  // rad/s, sent (after the limits)
  std::array<double, 2> zoom{}, focus{};
  std::optional<double> distance;    // m, of the face from the head, as the loop had it
  bool halted = false;               // by the watchdog
  bool latched = false;              // the head was latched: nothing was sent
};

class HeadControlLoop {
 public:
  // With the lab file's options (headControlOptions), or with `options`.
  HeadControlLoop(const LabConfig& lab, const LabCalibrations& calibrations);
  HeadControlLoop(const LabConfig& lab, const LabCalibrations& calibrations, const HeadControlOptions& options);
  ~HeadControlLoop();

  // One cycle at `now`: the Kinect frame and the head's images that arrived since the last
  // cycle (each null when none did).
  void cycle(ActiveHead& head, TimestampNs now, const RgbdFrame* kinect, const ImageFrame* left, const ImageFrame* right);

  HeadController controller() const { return arbiter_.current(); }
  const GazeSample& lastSample() const { return sample_; }  // the tracker's, of the last Kinect frame
  const LensControl& lens() const { return lens_; }
  const std::optional<HeadControlCycle>& lastCycle() const { return last_; }
  const std::optional<DeviceEvent>& lastEvent() const { return last_event_; }
  std::vector<DeviceEvent> takeEvents();
  std::vector<HeadControlCycle> takeCycles();

 private:
  // Where the skin-colour face is in each head image (its eyes' level), on that camera's lens.
  void findSkinFaces(const ActiveHeadState& state, const ImageFrame* frames[2], TimestampNs now);

  ActiveHeadConfig head_config_;
  ActiveHeadCalibration calibration_;
  HeadControlOptions options_;
  BehaviourArbiter arbiter_;
  HeadServo servo_;
  LensControl lens_;
  std::unique_ptr<GazeTracker> tracker_;
  std::unique_ptr<FaceLocator> kinect_skin_;
  std::unique_ptr<SkinFaceDetector> head_skin_;  // the lab's chart, until the participant's is trained

  GazeSample sample_;
  std::optional<Eigen::Vector3d> tracked_head_;  // lab frame, the tracker's last
  Eigen::Vector3d tracked_velocity_ = Eigen::Vector3d::Zero();  // m/s, filtered over its last outputs
  TimestampNs tracked_stamp_ = 0;
  std::optional<Eigen::Vector3d> kinect_face_;   // lab frame, the Kinect's skin-colour face, last frame
  std::optional<HeadServo::FaceInImage> faces_[2];
  std::array<double, 2> face_width_px_{};        // in each head image, where seen
  std::array<double, 4> skin_velocity_{};        // the image servo's, held between the head's frames
  std::array<double, 4> last_sent_{};
  std::optional<TimestampNs> last_cycle_, last_frame_, last_images_;
  bool halted_ = false;
  std::vector<DeviceEvent> events_;
  std::vector<HeadControlCycle> cycles_;
  std::optional<HeadControlCycle> last_;
  std::optional<DeviceEvent> last_event_;
};

}  // namespace gazelab
