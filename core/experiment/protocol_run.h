#pragma once
// Runs a protocol plan end to end on a lab (lab/lab.h: simulated, real or mixed) and records the
// session: the lab is advanced at the Kinect's frame rate, the sequencer runs on the lab's
// clock (as fast as a simulated lab steps, or paced to the wall clock with `realtime`; a lab
// with a real device is always real time), and a simulated operator presses Next as a person
// would (after the participant has held a fixation, answered, arrived). Where the lab simulates
// the participant, the steps' instructions (look at, walk to, the objects placed) reach the
// simulated participant and operator; in a real lab the participant hears them and the operator
// places the objects. The session folder gets participant.txt, protocol.txt (the file as run)
// and every event; an abort (the stop check, or the sequencer's own) leaves it complete up to
// that moment, marked "aborted".
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "config/lab_config.h"
#include "experiment/participant_record.h"
#include "experiment/protocol_plan.h"
#include "experiment/sequencer.h"

namespace gazelab {

// How long the simulated operator waits before pressing Next, by what the step waits for.
struct SimOperatorOptions {
  double fixation_s = 3.0;    // after the instruction: a 3-s hold as in E1 (§8.7.1)
  double answer_s = 2.5;      // the participant's answer to a question
  double placement_s = 2.0;   // placing the objects
  double arrival_s = 1.0;     // after the participant has stopped walking
  double prompt_s = 1.0;
  double annotation_s = 20.0; // an annotate step without a timeout
};

struct ProtocolRunOptions {
  std::uint64_t seed = 1;        // the lab's and the participant's draws, and the plan's
  std::string out_dir;
  bool realtime = false;         // pace the lab to the wall clock
  bool head_cameras = true;
  std::string color_format = "jpg";
  double max_seconds = 1800;     // a protocol still running then is aborted
  bool simulated_operator = true;  // else the operator's keys come from key() (the workstation)
  SimOperatorOptions sim_operator;
  SequencerOptions sequencer;
  // Called once per frame after the sequencer's update (tests press keys here); may be empty.
  std::function<void(Sequencer&, TimestampNs)> on_frame;
  // Why the run ended when runProtocol's should_stop asked it to ("interrupted by SIGINT"):
  // the protocol_end event's reason. Empty: the operator's Stop key.
  std::function<std::string()> stop_reason;
  // Polled once per frame: true when the operator asks to re-arm a head held after a fault or
  // a stop (the CLI's `r` on stdin, the workstation's button). The answer is an event.
  std::function<bool()> rearm_requested;
};

struct ProtocolRunSummary {
  std::string status;     // "finished", or why it aborted
  double sim_seconds = 0, wall_seconds = 0;
  std::int64_t kinect_frames = 0;
  int steps = 0, steps_done = 0;
};

class FrameRecorder;
class Lab;
class SessionWriter;

// One protocol run on a lab, frame by frame, for whoever advances it: runProtocol
// below (headless) or the workstation's lab runner (the operator's keys from its panel). The
// constructor opens the session and starts the sequencer; finish() ends and closes it.
class ProtocolRun {
 public:
  // `lab` is the run's and was made with the options' seed; `plan` is planProtocol's for it.
  // Throws std::invalid_argument for a refused participant, std::runtime_error for a folder that
  // cannot be made or already holds a session.
  ProtocolRun(Lab& lab, const Protocol& protocol, ProtocolPlan plan, const ParticipantRecord& participant,
              const ProtocolRunOptions& options);
  ~ProtocolRun();
  ProtocolRun(const ProtocolRun&) = delete;
  ProtocolRun& operator=(const ProtocolRun&) = delete;

  // One Kinect period: the lab, the sequencer, the simulated operator (if any), the recording.
  void step();
  void key(OperatorKey key, int label = 0);
  void gazeSample(const GazeSample& sample);
  bool done() const;
  // Ends the run (aborting it with `why` if it is still running) and closes the session.
  ProtocolRunSummary finish(const std::string& why = "stopped");
  const Sequencer& sequencer() const { return *sequencer_; }
  const FrameRecorder& recorder() const { return *recorder_; }
  Lab& lab() { return lab_; }

 private:
  class World;
  Lab& lab_;
  ProtocolRunOptions options_;
  std::unique_ptr<SessionWriter> writer_;
  std::unique_ptr<FrameRecorder> recorder_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Sequencer> sequencer_;
  std::chrono::steady_clock::time_point wall0_;
  TimestampNs start_ = 0;
  bool finished_ = false;
};

ProtocolRunSummary runProtocol(const LabConfig& lab, const Protocol& protocol, const ParticipantRecord& participant,
                                  const ProtocolRunOptions& options, const std::function<void(double fraction)>& progress = {},
                                  const std::function<bool()>& should_stop = {});

}  // namespace gazelab
