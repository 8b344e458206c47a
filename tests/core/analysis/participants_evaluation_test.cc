#include "analysis/participants_evaluation.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

// A session evaluated as evaluateGazeSession would report it: the uncorrected mean error, then
// LMedS's, at one tau.
GazeEvaluation session(const std::string& name, double before_deg, double after_deg, double events, double accuracy_after) {
  GazeEvaluation e;
  e.session = name;
  e.tau_deg = {5};
  e.event_agreement = events;
  GazeMethodResult none, lmeds;
  none.method = "none";
  none.test.mean_deg = before_deg;
  none.test.accuracy = {0.5};
  lmeds.method = "lmeds";
  lmeds.test.mean_deg = after_deg;
  lmeds.test.accuracy = {accuracy_after};
  e.methods = {none, lmeds};
  return e;
}

TEST(ParticipantsEvaluation, AreSeed001Fig11sMeanAndStdDevRowsOverTheParticipants) {
  // Participant b's own correction removes 40% (3 -> 1.8): below half, though the means' share is more.
  const ParticipantsEvaluation e = summariseParticipants({session("a", 10, 2, 0.95, 0.9), session("b", 3, 1.8, 0.88, 0.7), session("c", 8, 2.2, 0.92, 0.8)});
  ASSERT_EQ(e.methods.size(), 2u);
  const ParticipantsMethodSummary& none = e.methods[0];
  const ParticipantsMethodSummary& lmeds = e.methods[1];
  EXPECT_EQ(none.method, "none");
  EXPECT_DOUBLE_EQ(none.mean_deg, 7.0);
  // Sample standard deviation (n - 1): sqrt((9 + 16 + 1) / 2).
  EXPECT_NEAR(none.std_deg, std::sqrt(13.0), 1e-12);
  EXPECT_DOUBLE_EQ(none.removed, 0.0);
  EXPECT_EQ(none.halved, 0);
  EXPECT_NEAR(lmeds.mean_deg, 2.0, 1e-12);
  EXPECT_NEAR(lmeds.std_deg, 0.2, 1e-12);
  EXPECT_NEAR(lmeds.removed, 1.0 - 2.0 / 7.0, 1e-12);
  EXPECT_EQ(lmeds.halved, 2);
  EXPECT_NEAR(lmeds.accuracy_mean[0], 0.8, 1e-12);
  EXPECT_NEAR(lmeds.accuracy_std[0], 0.1, 1e-12);
  EXPECT_NEAR(e.event_agreement_mean, (0.95 + 0.88 + 0.92) / 3, 1e-12);
  EXPECT_EQ(e.events_at_90, 2);

  const std::string table = participantsEvaluationTable(e);
  EXPECT_NE(table.find("mean     lmeds        2.00       71%  2 of 3"), std::string::npos) << table;
  EXPECT_NE(table.find("std dev  none         3.61"), std::string::npos) << table;
  EXPECT_NE(table.find("b                -   88.0%   3.00           1.80 ( 40%)"), std::string::npos) << table;
  const std::string json = participantsEvaluationJson(e);
  EXPECT_NE(json.find("{\"method\": \"lmeds\", \"mean_error_deg\": 2.0000, \"std_error_deg\": 0.2000, \"removed_share\": 0.7143, \"halved\": 2"),
            std::string::npos)
      << json;
}

TEST(ParticipantsEvaluation, RefusesSessionsEvaluatedOtherwiseNamingTheSession) {
  GazeEvaluation uncalibrated = session("short_session", 5, 5, 0.9, 0.5);
  uncalibrated.methods.resize(1);  // too short to calibrate: "none" alone
  try {
    summariseParticipants({session("a", 10, 2, 0.95, 0.9), uncalibrated});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("short_session: not evaluated as a was"), std::string::npos) << e.what();
  }
  EXPECT_THROW(summariseParticipants({}), std::invalid_argument);
  EXPECT_THROW(evaluateParticipants({"a", "b", "c"}, {"1.yaml", "2.yaml"}, {}, 1), std::invalid_argument);
}

TEST(ParticipantsEvaluation, NamesTheMissingTruthOfASession) {
  try {
    evaluateParticipants({"/nonexistent/gazelab_session"}, {}, {}, 2);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gazelab_session/truth/ground_truth.csv: missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

// Three participants whose head, while the robot speaks, sits between the robot and an object
// (a little nearer the object) while they look at the robot: the speaking context, learned on the
// other two participants each time, tips those frames to the robot; without it they go to the
// object.
TEST(ParticipantsEvaluation, TheSpeakingContextIsLearnedOnTheOthers) {
  std::vector<GazeEvaluation> sessions;
  for (int p = 0; p < 3; ++p) {
    GazeEvaluation e = session("p" + std::to_string(p), 5, 2, 0.9, 0.8);
    VfoaSessionData d;
    d.names = {"robot_face", "object"};
    for (int k = 0; k < 300; ++k) {
      VfoaObservation o;
      o.t = k / 30.0;
      const bool speaking = (k / 60) % 2 == 1;
      o.context = speaking ? 1 : 0;
      o.head = ViewAngles{deg2rad(speaking ? 11.0 : 20.0), 0};  // speaking: ambiguous; else on the object
      o.targets = {ViewAngles{0, 0}, ViewAngles{deg2rad(20), 0}};
      d.track.push_back(o);
      d.truth.push_back(speaking ? 0 : 1);
      d.nearest.push_back(2);
    }
    e.vfoa_data = d;
    VfoaEvaluationOptions options;
    options.alpha_pan = options.alpha_tilt = 1.0;
    e.vfoa_options = options;
    e.vfoa = evaluateVfoa(d, options);
    sessions.push_back(e);
  }
  const ParticipantsEvaluation e = summariseParticipants(sessions);
  ASSERT_EQ(e.vfoa_contexts.size(), 1u);  // no protocol asks for a target here: speaking only
  ASSERT_EQ(e.vfoa_contexts[0].first, VfoaContextKind::Speaking);
  ASSERT_EQ(e.vfoa_contexts[0].second.size(), 3u);
  // results[1]: the baseline, head only, offline.
  const double without = e.sessions[0].vfoa->results[1].rate(), with = e.vfoa_contexts[0].second[0].results[1].rate();
  std::printf("baseline, head only: %.1f%% without the context, %.1f%% with it\n", 100 * without, 100 * with);
  EXPECT_NEAR(without, 0.6, 0.05);
  EXPECT_GT(with, 0.95);
  EXPECT_NE(participantsEvaluationTable(e).find("speaking"), std::string::npos);
}

}  // namespace
}  // namespace gazelab
