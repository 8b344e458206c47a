#include "experiment/protocol_run.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "devices/active_head.h"
#include "devices/robot.h"
#include "lab/lab.h"
#include "recording/session_recorder.h"
#include "recording/session_writer.h"
#include "sim/sim_lab.h"
#include "util/text_file.h"

namespace gazelab {

// The steps' instructions reach the simulated participant and operator when the lab has them;
// a real participant hears them, and a real operator places the objects.
class ProtocolRun::World : public ProtocolWorld {
 public:
  World(Robot& robot, SimLab* sim) : robot_(robot), sim_(sim) {}
  Robot& robot() override { return robot_; }
  void lookAt(const std::string& target) override {
    if (!sim_) return;
    sim_->setFreeViewing(target == "free");
    if (target != "free") sim_->setGazeGoal(target);
  }
  void walkTo(const std::string& spot) override {
    if (sim_) sim_->walkTo(spot);
  }
  void placeObject(const std::string& object, const std::string& marker) override {
    if (sim_) sim_->placeObject(object, marker);
  }

 private:
  Robot& robot_;
  SimLab* sim_;
};

namespace {

// Presses Next as an operator watching the participant would.
bool operatorPressesNext(const Sequencer& seq, const SimLab* sim, const SimOperatorOptions& o, TimestampNs now) {
  const double waited = toSeconds(now - seq.waitingSince());
  switch (seq.waitingFor()) {
    case KeyWait::None: return false;
    case KeyWait::Fixation: return waited >= o.fixation_s;
    case KeyWait::Answer: return waited >= o.answer_s;
    case KeyWait::Placement: return waited >= o.placement_s;
    case KeyWait::Arrival: return !(sim && sim->participantState().walking) && waited >= o.arrival_s;
    case KeyWait::Prompt: return waited >= o.prompt_s;
    case KeyWait::Annotation: return waited >= o.annotation_s;
  }
  return false;
}

}  // namespace

ProtocolRun::ProtocolRun(Lab& lab, const Protocol& protocol, ProtocolPlan plan, const ParticipantRecord& participant,
                         const ProtocolRunOptions& o)
    : lab_(lab), options_(o), wall0_(std::chrono::steady_clock::now()), start_(lab.now()) {
  if (const std::string problem = participant.problem(); !problem.empty()) throw std::invalid_argument(problem);
  if (!lab.robot()) throw std::invalid_argument("a protocol needs a robot; the lab's robot backend is 'none'");
  if (SimLab* sim = lab.sim()) {
    sim->setFreeViewing(false);
    sim->setRobotReaching(false);
    sim->setGazeGoal("robot_face");
  }
  const LabConfig& config = lab.config();
  SessionMetadata meta;
  meta.session_id = plan.protocol + "-" + participant.id + "-" + std::to_string(o.seed);
  meta.lab_file = config.source_file;
  meta.lab_name = config.name;
  meta.participant = participant.id;
  meta.seed = o.seed;
  meta.color_format = o.color_format;
  const bool simulated = !lab.realtime();  // no real device (a protocol needs the robot, so one is simulated)
  meta.source = simulated ? "sim" : "devices";
  meta.extra["protocol"] = plan.protocol;
  meta.extra["protocol_file"] = protocol.file;
  writer_ = std::make_unique<SessionWriter>(o.out_dir, meta);
  writer_->writeFile("participant.txt", participant.toText());
  writer_->writeFile("protocol.txt", readTextFile(protocol.file, 4 << 20, "a protocol file"));
  RecordOptions ro;
  ro.participant = participant.id;
  ro.head_cameras = o.head_cameras;
  ro.color_format = o.color_format;
  recorder_ = std::make_unique<FrameRecorder>(lab, *writer_, ro);
  writer_->writeEvent(lab.now(), "session_start",
                      "protocol " + plan.protocol + (simulated ? " on the simulated lab" : " on lab " + config.name) + ", seed " + std::to_string(o.seed));
  world_ = std::make_unique<World>(*lab.robot(), lab.sim());
  SessionWriter& writer = *writer_;
  sequencer_ = std::make_unique<Sequencer>(std::move(plan), *world_,
                                           [&writer](TimestampNs t, const std::string& kind, const std::string& detail) { writer.writeEvent(t, kind, detail); },
                                           o.sequencer);
  sequencer_->start(lab.now());
}

ProtocolRun::~ProtocolRun() {
  if (!finished_) finish();
}

bool ProtocolRun::done() const {
  return sequencer_->done() || toSeconds(lab_.now() - start_) >= options_.max_seconds;
}

void ProtocolRun::step() {
  if (sequencer_->done()) return;
  lab_.advance(1.0 / lab_.config().kinect.frame_rate);
  sequencer_->update(lab_.now());
  if (options_.simulated_operator && operatorPressesNext(*sequencer_, lab_.sim(), options_.sim_operator, lab_.now()))
    sequencer_->key(OperatorKey::Next, lab_.now());
  if (options_.on_frame) options_.on_frame(*sequencer_, lab_.now());
  if (options_.rearm_requested && options_.rearm_requested())
    if (ActiveHead* head = lab_.activeHead(); head && head->latched()) {
      const std::string why = head->rearm();
      writer_->writeEvent(lab_.now(), "operator_rearm", why.empty() ? "active head: re-armed" : "active head: " + why);
    }
  recorder_->recordFrame();
}

void ProtocolRun::key(OperatorKey k, int label) { sequencer_->key(k, lab_.now(), label); }

void ProtocolRun::gazeSample(const GazeSample& sample) { sequencer_->gazeSample(sample); }

ProtocolRunSummary ProtocolRun::finish(const std::string& why) {
  ProtocolRunSummary s;
  if (finished_) return s;
  finished_ = true;
  std::string reason;
  if (!sequencer_->done()) {
    const bool late = toSeconds(lab_.now() - start_) >= options_.max_seconds;
    reason = late ? "still running after " + std::to_string(static_cast<int>(options_.max_seconds)) + " s (the run's limit)" : why;
    sequencer_->abort(lab_.now(), reason);
  }
  s.status = sequencer_->status();
  s.steps = static_cast<int>(sequencer_->plan().steps.size());
  s.steps_done = sequencer_->currentStep();
  s.kinect_frames = recorder_->summary().kinect_frames;
  const bool complete = sequencer_->state() == SequencerState::Finished;
  writer_->writeEvent(lab_.now(), "session_end", complete ? "complete" : reason.empty() ? "aborted" : "aborted: " + reason);
  writer_->close(complete ? "complete" : "aborted", complete ? "" : s.status);
  if (!writer_->lastError().empty()) s.status = "damaged: " + writer_->lastError();
  s.sim_seconds = toSeconds(lab_.now());
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  return s;
}

ProtocolRunSummary runProtocol(const LabConfig& config, const Protocol& protocol, const ParticipantRecord& participant,
                                  const ProtocolRunOptions& o, const std::function<void(double)>& progress,
                                  const std::function<bool()>& should_stop) {
  if (const std::string problem = participant.problem(); !problem.empty()) throw std::invalid_argument(problem);
  const auto wall0 = std::chrono::steady_clock::now();
  Lab lab(config, o.seed);
  // Planned (and refused if the lab lacks a target or the robot a reach) before anything is written.
  const BaxterKinematics kinematics(robotUrdfPath(config));
  ProtocolPlan plan = planProtocol(protocol, config, kinematics, o.seed, participant.number);
  ProtocolRun run(lab, protocol, std::move(plan), participant, o);
  std::string why = "stopped";
  for (std::int64_t i = 0; !run.done(); ++i) {
    if (should_stop && should_stop()) {
      if (o.stop_reason) why = o.stop_reason();
      else run.key(OperatorKey::Stop);  // the operator's Stop, as the workstation's button
      break;
    }
    run.step();
    if (progress && i % 15 == 0) progress(run.sequencer().progress());
    if (o.realtime && !lab.realtime()) std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(lab.now()));
  }
  const ProtocolRunSummary s = run.finish(why);
  if (progress) progress(1.0);
  return s;
}

}  // namespace gazelab
