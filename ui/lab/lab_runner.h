#pragma once
// Runs a lab (lab/lab.h: simulated, real or mixed) on its own thread in real time and publishes
// the latest frames and state; the UI takes a snapshot at display rate and never blocks the
// pipeline. What only the simulator has (its truth in the 3D view, the assistant holding a
// board, the IR image) is there when the lab simulates it.
#include <QImage>
#include <QObject>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <mutex>
#include <thread>
#include <vector>

#include "config/lab_config.h"
#include "control/head_control_loop.h"
#include "devices/active_head.h"
#include "devices/robot.h"
#include "devices/samples.h"
#include "experiment/protocol_run.h"
#include "geometry/pose.h"
#include "lab/lab.h"
#include "sim/board_holder.h"

namespace gazelab {

class BaxterKinematics;
class HeadControlLoop;
class SimLab;
class SpeechSynth;

// A protocol for the lab's thread to run. A simulated lab starts afresh on the run's seed, so a
// run's lab is the one `gazelab-cli run` makes with that seed; a lab with real devices runs it
// on the devices as they are.
struct ProtocolRequest {
  Protocol protocol;
  ProtocolPlan plan;
  ParticipantRecord participant;
  ProtocolRunOptions options;  // the operator's keys replace the simulated operator's
  bool realtime = true;        // pace the lab to the wall clock; else as fast as it steps
};

// The running (or last) protocol, as each snapshot sees it.
struct ProtocolStatus {
  std::int64_t run = 0;    // how many protocols have been started (0: none)
  bool running = false;
  int step = 0;            // into the plan's steps; their number when finished
  SequencerState state = SequencerState::Ready;
  KeyWait waiting = KeyWait::None;
  double elapsed_s = 0, step_s = 0, waited_s = 0, progress = 0;  // on the lab's clock
  std::string asked_target;                     // what the participant was asked to look at
  std::optional<Eigen::Vector3d> asked_point;   // where that is now
  std::string result;      // once ended: "finished", why it aborted, or why it did not start
  std::string out_dir;
  std::int64_t kinect_frames = 0;
  bool spoken = false;     // the robot's sentences are spoken aloud (real time, espeak-ng found)
};

struct LabSnapshot {
  std::int64_t frame = 0;
  double sim_time = 0;
  double kinect_fps = 0;
  QImage kinect_color, kinect_depth, head_left, head_right, robot_camera;
  std::vector<LabDevice> devices;  // each with its backend and status (the cameras under their device's)
  bool head_latched = false;       // the head is held (stopped, or after a fault) until re-armed
  std::string head_rearm_answer;   // the last re-arm's: "" when it moves again, else why not
  std::optional<HeadControlCycle> head_control;  // the head control loop's last cycle: who drives, the lens, the distance
  std::string head_control_event;  // its last hand-over or watchdog event
  bool motors_stopped = false;     // the operator's Stop holds (until the head is re-armed)
  bool head_jogging = false;       // the operator jogs the head: the face following pauses
  // 3D scene state: the participant's head, gaze and target are the simulator's truth, shown
  // only when `truth` (a simulated Kinect's lab).
  bool truth = false;
  Pose head_pose = Pose::Identity();
  Ray gaze;
  std::string target;
  std::vector<Eigen::Vector3d> arm_points[2];
  std::vector<Eigen::Vector3d> object_positions;  // the lab file's objects, in its order
  Pose kinect_pose = Pose::Identity(), head_camera_pose[2];
  // The devices' own data, for calibration: images as grabbed, the raw disparity, the IR image
  // (when asked for), the robot's and the head's joint readings.
  cv::Mat color_raw, disparity_raw, ir_raw;
  TimestampNs color_stamp = 0;
  // The head's newest images, with the head's state when they were taken (their stamps say
  // how old they are: the head cameras run at a third of the Kinect's rate here).
  std::optional<ActiveHeadFrames> head_frames;
  // The head camera's newest image as grabbed (0 left, 1 right); empty before the first.
  cv::Mat headImage(int which) const { return !head_frames ? cv::Mat() : which == 0 ? head_frames->left.image : head_frames->right.image; }
  RobotState robot;
  Pose endpoint[2] = {Pose::Identity(), Pose::Identity()};  // hand poses in the robot's base, indexed by Arm
  ActiveHeadState head;
  ProtocolStatus protocol;
};

// The simulated lab's assistant, asked to hold a board in front of a camera (a real lab's
// operator asks a person). Cameras: the Kinect's, one of the head's, or the head's pair.
struct AssistantRequest {
  enum class Facing { Kinect, HeadLeft, HeadRight, HeadPair } facing = Facing::Kinect;
  BoardHolderOptions holder;
  std::uint64_t seed = 1;
};

class LabRunner : public QObject {
  Q_OBJECT
 public:
  // Opens the lab's devices; throws FileError for a backend this build lacks or a calibration
  // file that does not load.
  LabRunner(const LabConfig& lab, std::uint64_t seed, QObject* parent = nullptr);
  ~LabRunner() override;

  void start();
  void stop();
  LabSnapshot snapshot() const;
  const LabConfig& lab() const { return lab_; }
  // The lab's calibration files, loaded (lab/lab_calibrations.h).
  const LabCalibrations& calibrations() const { return runtime_->calibrations(); }

  // Commands to the devices, run on the lab's thread before its next step (motion commands
  // keep the devices' own limits; Robot::stop and ActiveHead::stop always work).
  using DeviceCommand = std::function<void(Robot&, ActiveHead&)>;
  void command(DeviceCommand c);
  // The operator's re-arm of a head held after a fault or a stop: on the lab's thread before
  // its next step; during a protocol run it is the run's event (operator_rearm).
  void rearmHead() { rearm_requested_ = true; }
  // The operator's Stop: on the lab's thread before its next step, the head stops (and stays
  // latched until re-armed), the robot stops and stops reaching, and no device command is run
  // until the head is re-armed.
  void stopMotors() { stop_requested_ = true; }
  // The operator's jog of the head's joints (rad/s, within the head's limits): the face
  // following pauses while a jog is held; all zeros ends it. Ignored during a protocol run.
  void jogHead(const std::array<double, 4>& velocity);
  void setAssistant(std::optional<AssistantRequest> request);
  void setIrWanted(bool on) { ir_wanted_ = on; }
  // The simulated lab's free viewing (the participant picks targets, the robot reaches
  // around); a calibration turns it off so that only its own commands move the devices.
  void setFreeViewing(bool on) { free_viewing_ = on; }
  // While free viewing, the active head follows the participant's face (HeadControlLoop).
  // Every frame renders the head cameras too (at a third of the rate otherwise).
  void setHeadCamerasEveryFrame(bool on) { head_every_frame_ = on; }

  // Runs a protocol on the lab's thread, recording its session, until it ends; meanwhile free
  // viewing, the face following and the assistant are the protocol's. The operator's keys and
  // the live gaze (for wait_fixation) reach its sequencer before its next step. A protocol still
  // running when the runner stops is aborted, its session complete up to then.
  void startProtocol(ProtocolRequest request);
  void protocolKey(OperatorKey key, int label = 0);
  void protocolGaze(const GazeSample& sample);

 private:
  void run();
  void beginProtocol(ProtocolRequest& request);
  void endProtocol(const std::string& why);
  // The state published with the frames of one step (the head's only when they are new).
  LabSnapshot describe(const RgbdFrame* kinect, std::optional<ActiveHeadFrames> head);
  void publish(LabSnapshot s);
  LabConfig lab_;
  std::uint64_t seed_;
  std::unique_ptr<Lab> runtime_;
  SimLab* sim_ = nullptr;  // runtime_'s simulated world, if any
  std::unique_ptr<BaxterKinematics> kinematics_;  // to draw the arms
  std::unique_ptr<HeadControlLoop> follow_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> rearm_requested_{false}, stop_requested_{false};
  bool motors_stopped_ = false;  // the lab thread's: the operator's Stop holds until a re-arm
  std::optional<std::array<double, 4>> jog_;  // under mutex_
  std::array<double, 4> jog_sent_{};          // the lab thread's
  std::string rearm_answer_;  // the lab's thread's
  std::atomic<bool> ir_wanted_{false}, head_every_frame_{false}, free_viewing_{true};
  std::deque<DeviceCommand> commands_;
  std::optional<AssistantRequest> assistant_;
  bool assistant_changed_ = false;
  std::optional<ProtocolRequest> protocol_request_;
  std::vector<std::pair<OperatorKey, int>> protocol_keys_;
  std::vector<GazeSample> protocol_gaze_;
  std::unique_ptr<ProtocolRun> protocol_;  // the lab thread's alone
  ProtocolStatus protocol_status_;            // the lab thread's; published in snapshots
  bool protocol_realtime_ = true;
  std::unique_ptr<SpeechSynth> speech_;
  std::size_t spoken_ = 0;  // of the protocol lab's sentences
  std::int64_t frame_ = 0;
  double fps_ = 0, frame_dt_ = 0;  // the published frames' rate, from their mean interval
  std::chrono::steady_clock::time_point last_publish_;
  mutable std::mutex mutex_;
  LabSnapshot latest_;
};

QImage toQImage(const cv::Mat& bgr);
QImage disparityToColorMap(const cv::Mat& disparity);

}  // namespace gazelab
