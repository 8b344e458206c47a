#include "analysis/vfoa_evaluation.h"

#include <cstdio>
#include <filesystem>

#include <unistd.h>
#include <gtest/gtest.h>

#include "analysis/gaze_evaluation.h"
#include "lab/lab.h"
#include "recording/session_recorder.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// A simulated participant's session tracked as the live pipeline does, its focus recognised by
// every model and compared with the truth's: with the eyes the models reach the gaze ray's own
// target (the floor) or better; from the head alone they still find most of it, far above chance.
TEST(VfoaEvaluation, TheModelsOnATrackedSimulatedSession) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-vfoa-evaluation-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  Lab lab(LabConfig::load(defaultLabFilePath()), 3);
  RecordOptions r;
  r.seconds = 20;
  r.out_dir = dir.string();
  ASSERT_EQ(recordSession(lab, r).status, "complete");
  GazeEvaluationOptions o;
  o.vfoa = VfoaEvaluationOptions{};
  const GazeEvaluation e = evaluateGazeSession(dir.string(), o);
  ASSERT_TRUE(e.vfoa);
  const VfoaEvaluation& v = *e.vfoa;
  std::printf("%s", vfoaEvaluationTable(v).c_str());
  EXPECT_GT(v.frames, 500);
  ASSERT_EQ(v.results.size(), 1u + 4 * 4);
  const VfoaModelResult& nearest = v.results[0];
  EXPECT_EQ(nearest.model, "nearest");
  const double chance = 1.0 / static_cast<double>(labTargetNames(lab.config()).size() + 1);
  for (const VfoaModelResult& m : v.results) {
    EXPECT_EQ(m.frames, v.frames);
    if (m.model == "nearest") continue;
    if (m.eyes && !m.online) EXPECT_GT(m.rate(), nearest.rate() - 0.02) << m.model;
    if (!m.eyes) EXPECT_GT(m.rate(), std::max(0.5, 3 * chance)) << m.model << (m.online ? " online" : "");
  }
  fs::remove_all(dir);
}

// Frames without a truth are not scored; a truth naming no target is `unfocused`; the floor is
// the sample's own target.
TEST(VfoaEvaluation, ScoresOnlyFramesWithATruth) {
  std::vector<GazeSample> samples(4);
  std::vector<std::vector<NamedTarget>> targets(4, {{"robot_face", {0, 0, 1.2}}, {"screen", {0.5, 1.5, 1.2}}});
  for (int k = 0; k < 4; ++k) {
    GazeSample& s = samples[static_cast<size_t>(k)];
    s.stamp = k * 33'000'000LL;
    s.has_head_pose = true;
    s.head_pose = Pose::Identity();
    s.head_pose.translation() = Eigen::Vector3d(1.6, 0, 1.2);
    s.head_pose.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // facing the robot
    s.source = GazeSource::Head;
    s.target = k < 3 ? "robot_face" : "";
  }
  const std::vector<std::optional<std::string>> truth = {std::string("robot_face"), std::nullopt, std::string(""), std::string("robot_face")};
  const VfoaEvaluation e = evaluateVfoa(vfoaSessionData(samples, targets, truth, {"robot_face", "screen"}));
  EXPECT_EQ(e.frames, 3);
  EXPECT_EQ(e.unfocused_truth, 1);
  EXPECT_EQ(e.results[0].model, "nearest");
  EXPECT_EQ(e.results[0].right, 1);  // frame 0 right; frame 2 (truth none) wrong; frame 3 (no target) wrong
  for (const VfoaModelResult& m : e.results)
    if (m.model != "nearest") EXPECT_EQ(m.right, 2) << m.model;  // looking straight at the robot: frames 0 and 3
}

// The asked-target context, tied over targets so that sessions asking for different targets
// teach one another: two training sessions with their own target names, each looking at the
// asked target on 3 frames of 4; a third session whose head lies halfway between two targets is
// decided by which one the protocol asks for. The prior acts through the transitions (Eq. 8), so
// a shift it alone supports must pay for itself over the step: 5-s steps do (2-s steps do not).
TEST(VfoaEvaluation, TheAskedTargetContextIsLearnedOnSessionsWithOtherTargets) {
  auto session = [](std::vector<std::string> names, double head_pan_deg, bool with_truth) {
    VfoaSessionData d;
    d.names = std::move(names);
    for (int k = 0; k < 600; ++k) {
      VfoaObservation o;
      o.t = k / 30.0;
      o.head = ViewAngles{deg2rad(head_pan_deg), 0};
      o.targets = {ViewAngles{0, 0}, ViewAngles{deg2rad(20), 0}};
      d.track.push_back(o);
      const int asked = (k / 150) % 2;  // five seconds each, as a protocol's step
      d.asked.push_back(asked);
      d.truth.push_back(with_truth ? (k % 4 == 3 ? 1 - asked : asked) : asked);
      d.nearest.push_back(2);
    }
    return d;
  };
  const VfoaSessionData a = session({"marker:a", "marker:b"}, 10, true), b = session({"cube", "ball"}, 10, true);
  const VfoaLearnedContext learned = learnVfoaContext({&a, &b});
  // 900 of 1200 frames on the asked target, alpha = 120 / 3: (900 + 40) / (1200 + 120).
  EXPECT_NEAR(learned.asked_share, 940.0 / 1320.0, 1e-9);
  EXPECT_EQ(learned.asked_frames, 1200);
  // The third session: each frame's focus is the asked target; the head, at 10 deg, says nothing.
  const VfoaSessionData test = session({"robot_face", "screen"}, 10, false);
  VfoaEvaluationOptions options;
  options.alpha_pan = options.alpha_tilt = 1.0;
  const double without = evaluateVfoa(test, options).results[1].rate();
  const auto [with_data, table] = withVfoaContext(test, learned, VfoaContextKind::Asked);
  EXPECT_EQ(table.b.size(), 2u * 4u);  // speaking or not, times nothing asked or one of the 3 states
  EXPECT_EQ(with_data.track[170].context, 2 * (1 + 1));
  const double with = evaluateVfoa(with_data, options, &table).results[1].rate();
  std::printf("baseline, head halfway between two targets: %.1f%% without the asked target, %.1f%% with it\n", 100 * without, 100 * with);
  EXPECT_LT(without, 0.6);
  EXPECT_GT(with, 0.95);
}

}  // namespace
}  // namespace gazelab
