#include "experiment/sim_protocol_run.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "recording/session_writer.h"
#include "recording/sim_recorder.h"
#include "sim/sim_lab.h"

namespace gazelab {

namespace {

class SimProtocolWorld : public ProtocolWorld {
 public:
  explicit SimProtocolWorld(SimLab& lab) : lab_(lab) {}
  Robot& robot() override { return lab_.robot(); }
  void lookAt(const std::string& target) override {
    lab_.setFreeViewing(target == "free");
    if (target != "free") lab_.setGazeGoal(target);
  }
  void walkTo(const std::string& spot) override { lab_.walkTo(spot); }
  void placeObject(const std::string& object, const std::string& marker) override { lab_.placeObject(object, marker); }

 private:
  SimLab& lab_;
};

// Presses Next as an operator watching the participant would.
bool operatorPressesNext(const Sequencer& seq, const SimLab& lab, const SimOperatorOptions& o, TimestampNs now) {
  const double waited = toSeconds(now - seq.waitingSince());
  switch (seq.waitingFor()) {
    case KeyWait::None: return false;
    case KeyWait::Fixation: return waited >= o.fixation_s;
    case KeyWait::Answer: return waited >= o.answer_s;
    case KeyWait::Placement: return waited >= o.placement_s;
    case KeyWait::Arrival: return !lab.participantState().walking && waited >= o.arrival_s;
    case KeyWait::Prompt: return waited >= o.prompt_s;
    case KeyWait::Annotation: return waited >= o.annotation_s;
  }
  return false;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ProtocolRunSummary runSimProtocol(const LabConfig& config, const Protocol& protocol, const ParticipantRecord& participant,
                                  const ProtocolRunOptions& o, const std::function<void(double)>& progress,
                                  const std::function<bool()>& should_stop) {
  if (const std::string problem = participant.problem(); !problem.empty()) throw std::invalid_argument(problem);
  const auto wall0 = std::chrono::steady_clock::now();
  SimLab lab(config, o.seed);
  // Planned (and refused if the lab lacks a target or the robot a reach) before anything is written.
  const ProtocolPlan plan = planProtocol(protocol, config, lab.kinematics(), o.seed, participant.number);
  lab.setFreeViewing(false);
  lab.setRobotReaching(false);
  lab.setGazeGoal("robot_face");

  SessionMetadata meta;
  meta.session_id = plan.protocol + "-" + participant.id + "-" + std::to_string(o.seed);
  meta.lab_file = config.source_file;
  meta.lab_name = config.name;
  meta.participant = participant.id;
  meta.seed = o.seed;
  meta.color_format = o.color_format;
  meta.extra["protocol"] = plan.protocol;
  meta.extra["protocol_file"] = protocol.file;
  SessionWriter writer(o.out_dir, meta);
  writer.writeFile("participant.txt", participant.toText());
  writer.writeFile("protocol.txt", readFile(protocol.file));
  SimRecordOptions ro;
  ro.seed = o.seed;
  ro.participant = participant.id;
  ro.head_cameras = o.head_cameras;
  ro.color_format = o.color_format;
  SimFrameRecorder recorder(lab, writer, ro);
  writer.writeEvent(lab.now(), "session_start", "protocol " + plan.protocol + " on the simulated lab, seed " + std::to_string(o.seed));

  SimProtocolWorld world(lab);
  Sequencer seq(plan, world, [&](TimestampNs t, const std::string& kind, const std::string& detail) { writer.writeEvent(t, kind, detail); }, o.sequencer);
  const double period = 1.0 / config.kinect.frame_rate;
  const auto max_frames = static_cast<std::int64_t>(std::ceil(o.max_seconds / period));
  seq.start(lab.now());
  for (std::int64_t i = 0; i < max_frames && !seq.done(); ++i) {
    if (should_stop && should_stop()) {
      seq.key(OperatorKey::Stop, lab.now());
      break;
    }
    lab.step(period);
    seq.update(lab.now());
    if (operatorPressesNext(seq, lab, o.sim_operator, lab.now())) seq.key(OperatorKey::Next, lab.now());
    if (o.on_frame) o.on_frame(seq, lab.now());
    recorder.recordFrame();
    if (progress && i % 15 == 0) progress(seq.progress());
    if (o.realtime) std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(lab.now()));
  }
  if (!seq.done()) seq.abort(lab.now(), "still running after " + std::to_string(static_cast<int>(o.max_seconds)) + " s (the run's limit)");
  ProtocolRunSummary s;
  s.status = seq.status();
  s.steps = static_cast<int>(plan.steps.size());
  s.steps_done = seq.currentStep();
  s.kinect_frames = recorder.summary().kinect_frames;
  const bool finished = seq.state() == SequencerState::Finished;
  writer.writeEvent(lab.now(), "session_end", finished ? "complete" : "aborted");
  writer.close(finished ? "complete" : "aborted", finished ? "" : s.status);
  if (!writer.lastError().empty()) s.status = "damaged: " + writer.lastError();
  if (progress) progress(1.0);
  s.sim_seconds = toSeconds(lab.now());
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return s;
}

}  // namespace gazelab
