#pragma once
// The experiment sequencer: a state machine that runs a protocol plan step by step on the
// session clock it is given (`update(now)`), so it runs in real time with devices or as fast as
// the simulated lab steps. Every step's start and end, every instruction, key and fixation or
// pursuit window is an event (seed 001 §8.7-§8.11); calibration windows drop the first and last
// 0.6 s of each hold (§8.7.1). Robot motions are the robot's limited, stoppable commands; Stop
// and Pause stop the robot at once.
#include <functional>
#include <string>

#include "devices/robot.h"
#include "experiment/fixation_acceptance.h"
#include "experiment/protocol_plan.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

// What a protocol acts on besides the robot: the participant's instructions and the operator's
// placements. With devices these are shown to the operator, who tells the participant; the
// simulated lab's participant follows them.
class ProtocolWorld {
 public:
  virtual ~ProtocolWorld() = default;
  virtual Robot& robot() = 0;
  virtual void lookAt(const std::string& target) = 0;  // "free": wherever they like
  virtual void walkTo(const std::string& spot) = 0;
  virtual void placeObject(const std::string& object, const std::string& marker) = 0;
};

enum class OperatorKey { Next, Stop, Pause, Resume, Label };
enum class SequencerState { Ready, Running, Paused, Finished, Aborted };
// What the current step waits for the operator's Next to mark.
enum class KeyWait { None, Fixation, Answer, Arrival, Placement, Prompt, Annotation };
const char* keyWaitName(KeyWait w);

struct SequencerOptions {
  double calibration_trim_s = 0.6;  // dropped at each end of a hold (§8.7.1)
  double move_timeout_s = 20;       // a hand that has not arrived by then aborts the protocol
  double speech_s_per_word = 0.36;  // how long the robot takes to say a sentence
  double speech_pause_s = 0.4;
};

using EventSink = std::function<void(TimestampNs stamp, const std::string& kind, const std::string& detail)>;

class Sequencer {
 public:
  Sequencer(ProtocolPlan plan, ProtocolWorld& world, EventSink events, const SequencerOptions& options = {});

  void start(TimestampNs now);
  // Advances on the session clock; call at frame rate.
  void update(TimestampNs now);
  // Next: ends the wait of the current step; Stop: aborts (the robot stops); Pause / Resume:
  // the robot stops, and on resume the current step starts again; Label: annotation `label`
  // (1-9) in an annotate step.
  void key(OperatorKey key, TimestampNs now, int label = 0);
  // The live gaze, for wait_fixation.
  void gazeSample(const GazeSample& sample);
  // Aborts for a reason other than the operator's Stop (a run's time limit, a device lost).
  void abort(TimestampNs now, const std::string& why);

  SequencerState state() const { return state_; }
  bool done() const { return state_ == SequencerState::Finished || state_ == SequencerState::Aborted; }
  const ProtocolPlan& plan() const { return plan_; }
  int currentStep() const { return index_; }  // plan().steps.size() when finished
  KeyWait waitingFor() const { return state_ == SequencerState::Running ? wait_ : KeyWait::None; }
  TimestampNs waitingSince() const { return wait_since_; }
  TimestampNs stepStarted() const { return step_start_; }
  double progress() const;
  const std::string& status() const { return status_; }  // "finished", or why it aborted
  // What the participant was last asked to look at ("free", "marker:m3", "right_hand"; empty
  // before the first instruction).
  const std::string& askedTarget() const { return asked_target_; }
  // How long the robot takes to say `sentence`.
  double speechSeconds(const std::string& sentence) const;

 private:
  void beginStep(TimestampNs now);
  bool runStep(TimestampNs now);  // true when the step ended (and the next began)
  void endStep(TimestampNs now, const std::string& how);
  void window(const char* kind, const std::string& target, TimestampNs from, TimestampNs to, bool calibration);
  bool armArrived(TimestampNs now);
  void logEvent(TimestampNs stamp, const std::string& kind, const std::string& detail);
  void ask(TimestampNs now, const std::string& target);  // the participant's instruction to look

  ProtocolPlan plan_;
  ProtocolWorld& world_;
  EventSink events_;
  SequencerOptions options_;
  SequencerState state_ = SequencerState::Ready;
  std::string status_;
  int index_ = 0;
  int phase_ = 0;
  TimestampNs now_ = 0, step_start_ = 0, phase_start_ = 0, paused_at_ = 0;
  KeyWait wait_ = KeyWait::None;
  TimestampNs wait_since_ = 0;
  bool next_pressed_ = false;
  FixationAcceptance fixation_;
  std::string asked_target_;
};

}  // namespace gazelab
