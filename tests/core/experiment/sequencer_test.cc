#include "experiment/sequencer.h"

#include <gtest/gtest.h>

#include "sim/sim_lab.h"

namespace gazelab {
namespace {

struct Event {
  TimestampNs stamp;
  std::string kind, detail;
};

// The simulated lab as the world a plan acts on.
class LabWorld : public ProtocolWorld {
 public:
  explicit LabWorld(SimLab& lab) : lab_(lab) {}
  Robot& robot() override { return lab_.robot(); }
  void lookAt(const std::string& target) override { lab_.setGazeGoal(target); }
  void walkTo(const std::string& spot) override { lab_.walkTo(spot); }
  void placeObject(const std::string& object, const std::string& marker) override { lab_.placeObject(object, marker); }

 private:
  SimLab& lab_;
};

struct Fixture {
  LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab{cfg, 5};
  LabWorld world{lab};
  std::vector<Event> events;
  std::unique_ptr<Sequencer> seq;

  explicit Fixture(const std::string& steps) {
    lab.setFreeViewing(false);
    lab.setRobotReaching(false);
    const Protocol p = parseProtocol("[protocol]\nname = T\n" + steps, "test.protocol");
    seq = std::make_unique<Sequencer>(planProtocol(p, cfg, lab.kinematics(), 5, 1), world,
                                      [this](TimestampNs t, const std::string& k, const std::string& d) { events.push_back({t, k, d}); });
    seq->start(lab.now());
  }
  // Steps the lab and the sequencer at 30 Hz for up to `seconds`, or until the sequencer is done.
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 30) && !seq->done(); ++i) {
      lab.step(1.0 / 30);
      seq->update(lab.now());
    }
  }
  std::vector<Event> of(const std::string& kind) const {
    std::vector<Event> out;
    for (const Event& e : events)
      if (e.kind == kind) out.push_back(e);
    return out;
  }
};

// A 3-s hold of the hand is a calibration window without its first and last 0.6 s: 1.8 s,
// ending 0.6 s before the step does, which is when the hand had been still for 3 s.
TEST(Sequencer, HoldsTheHandAndTrimsTheCalibrationWindow) {
  Fixture f("[step hold]\naction = move_hand\narm = right\nto = 0.7 -0.3 0.2\nhold = 3\ncalibration = yes\n");
  f.run(30);
  ASSERT_EQ(f.seq->state(), SequencerState::Finished) << f.seq->status();
  const auto w = f.of("fixation_window");
  ASSERT_EQ(w.size(), 1u);
  TimestampNs from = 0, to = 0;
  char kind[32] = {0}, target[32] = {0};
  ASSERT_EQ(std::sscanf(w[0].detail.c_str(), "%31s %lld %lld %31s", target, reinterpret_cast<long long*>(&from), reinterpret_cast<long long*>(&to), kind), 4);
  EXPECT_STREQ(target, "right_hand");
  EXPECT_STREQ(kind, "calibration");
  const auto end = f.of("step_end");
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(to, end[0].stamp - fromSeconds(0.6));
  EXPECT_NEAR(toSeconds(to - from), 1.8, 1.0 / 30 + 1e-9);
  // The hand is where the step sent it.
  const Eigen::Vector3d hand = f.lab.robot().endpointPose(Arm::Right).translation();
  EXPECT_LT((hand - Eigen::Vector3d(0.7, -0.3, 0.2)).norm(), 0.01);
}

TEST(Sequencer, StopHoldsTheRobotWhereItIsAndAbortsTheProtocol) {
  Fixture f("[step reach]\naction = move_hand\narm = left\nto = 0.75 0.4 0.3\nspeed = 0.1\nhold = 2\n\n[step later]\naction = pause\nseconds = 1\n");
  f.run(0.5);
  ASSERT_TRUE(f.lab.robot().state().moving);
  f.seq->key(OperatorKey::Stop, f.lab.now());
  EXPECT_EQ(f.seq->state(), SequencerState::Aborted);
  EXPECT_EQ(f.seq->status(), "aborted by the operator");
  const ArmJoints q = f.lab.robot().state().arm[0];
  f.lab.step(1.0);
  const ArmJoints q1 = f.lab.robot().state().arm[0];
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(q1[static_cast<size_t>(j)], q[static_cast<size_t>(j)], 0.02) << "joint " << j << " moved after Stop";
  ASSERT_FALSE(f.events.empty());
  EXPECT_EQ(f.events.back().kind, "protocol_end");
  EXPECT_EQ(f.events.back().detail, "aborted: aborted by the operator");
  EXPECT_EQ(f.of("step_start").size(), 1u) << "the later step never starts";
}

TEST(Sequencer, PauseStopsTheRobotAndResumeStartsTheStepAgain) {
  Fixture f("[step reach]\naction = move_hand\narm = right\nto = 0.75 -0.4 0.3\nspeed = 0.15\nhold = 1\n");
  f.run(0.5);
  f.seq->key(OperatorKey::Pause, f.lab.now());
  EXPECT_EQ(f.seq->state(), SequencerState::Paused);
  f.lab.step(0.3);  // the joints decelerate to a stop
  const ArmJoints q = f.lab.robot().state().arm[1];
  for (int i = 0; i < 30; ++i) {
    f.lab.step(1.0 / 30);
    f.seq->update(f.lab.now());  // paused: nothing advances
  }
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(f.lab.robot().state().arm[1][static_cast<size_t>(j)], q[static_cast<size_t>(j)], 0.02);
  f.seq->key(OperatorKey::Resume, f.lab.now());
  f.run(30);
  EXPECT_EQ(f.seq->state(), SequencerState::Finished) << f.seq->status();
  EXPECT_EQ(f.of("step_start").size(), 2u) << "the step starts again on resume";
  EXPECT_LT((f.lab.robot().endpointPose(Arm::Right).translation() - Eigen::Vector3d(0.75, -0.4, 0.3)).norm(), 0.01);
}

TEST(Sequencer, NextEndsOnlyAWaitAndIsLogged) {
  Fixture f("[step hello]\naction = say\ntext = Hello there, how are you today?\n\n[step ready]\naction = wait_key\nprompt = Ready?\n");
  f.run(0.5);
  f.seq->key(OperatorKey::Next, f.lab.now());  // during the sentence: no wait to end
  EXPECT_EQ(f.seq->currentStep(), 0);
  f.run(3);
  ASSERT_EQ(f.seq->currentStep(), 1);
  EXPECT_EQ(f.seq->waitingFor(), KeyWait::Prompt);
  f.run(5);
  EXPECT_EQ(f.seq->currentStep(), 1) << "a prompt waits for the operator however long";
  f.seq->key(OperatorKey::Next, f.lab.now());
  EXPECT_EQ(f.seq->state(), SequencerState::Finished);
  const auto keys = f.of("key");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0].detail, "next none");
  EXPECT_EQ(keys[1].detail, "next prompt");
  EXPECT_EQ(f.of("speech").size(), 0u);  // the sim's device log is the recorder's, not the sequencer's
  EXPECT_EQ(f.of("say").size(), 1u);
}

GazeSample sampleAt(TimestampNs t, const std::string& target) {
  GazeSample s;
  s.stamp = t;
  s.source = GazeSource::Eyes;
  s.target = target;
  s.event = GazeEvent::Fixation;
  return s;
}

TEST(Sequencer, WaitFixationAcceptsAHeldGazeAndOtherwiseTimesOut) {
  Fixture f("[step on_robot]\naction = wait_fixation\ntarget = robot_face\nmin = 1.0\ntimeout = 4\n\n[step on_marker]\naction = wait_fixation\ntarget = marker:m1\nmin = 1.0\ntimeout = 2\n");
  // Glances that break off before 1 s are not accepted (0.5 s, a break, 0.13 s); then 1.3 s on
  // the face is.
  for (int i = 0; i < 150 && f.seq->currentStep() == 0; ++i) {
    f.lab.step(1.0 / 30);
    const bool on = (i < 20 && i != 15) || (i >= 30 && i < 70);
    f.seq->gazeSample(sampleAt(f.lab.now(), on ? "robot_face" : "screen"));
    f.seq->update(f.lab.now());
  }
  const auto accepted = f.of("fixation_accepted");
  ASSERT_EQ(accepted.size(), 1u);
  const auto ends = f.of("step_end");
  ASSERT_GE(ends.size(), 1u);
  EXPECT_EQ(ends[0].detail, "0 done");
  // Gaze never on the marker: the step times out after 2 s and the protocol goes on.
  f.run(5);
  EXPECT_EQ(f.seq->state(), SequencerState::Finished);
  EXPECT_EQ(f.of("step_end").back().detail, "1 timeout");
}

}  // namespace
}  // namespace gazelab
