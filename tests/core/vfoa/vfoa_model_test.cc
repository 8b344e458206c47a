#include "vfoa/vfoa_model.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/pose.h"

namespace gazelab {
namespace {

// One target straight ahead and `unfocused`; the head mapped fully onto the target (alpha 1), so
// that each density is a number worked out by hand: a 10-degree Gaussian per angle and a uniform
// over 180 x 120 degrees; one frame a second and a stay probability of 0.9.
VfoaOptions handOptions() {
  VfoaOptions o;
  o.mapping = VfoaMapping::G1;
  o.alpha_pan = o.alpha_tilt = 1;
  o.sigma_pan_deg = o.sigma_tilt_deg = 10;
  o.unfocused_pan_range_deg = 180;
  o.unfocused_tilt_range_deg = 120;
  o.mean_dwell_s = -1 / std::log(0.9);
  return o;
}

VfoaObservation frameAt(double t, double head_pan_deg) {
  VfoaObservation o;
  o.t = t;
  o.head = ViewAngles{deg2rad(head_pan_deg), 0};
  o.targets = {ViewAngles{0, 0}};
  return o;
}

// By hand: N(0) = 1 / (2 pi s^2) with s = 10 deg = 0.174533 rad: 5.22480 per rad^2; 30 deg off
// (3 sigma) 5.22480 e^-4.5 = 0.0580423; 45 deg off 5.22480 e^-10.125 = 2.09352e-4; the uniform
// 1 / (pi * 2 pi / 3) = 0.151982.
constexpr double kAt0 = 5.22480, kAt30 = 0.0580423, kAt45 = 2.09352e-4, kUniform = 0.151982;

TEST(VfoaModel, TwoStatesViterbiPathAsWorkedByHand) {
  const VfoaModel model({"a"}, handOptions());
  ASSERT_EQ(model.states(), (std::vector<std::string>{"a", "unfocused"}));
  // a a a: 5.2248 * 0.9 * 0.0580 * 0.9 * 5.2248 = 1.283; a u a: 5.2248 * 0.1 * 0.1520 * 0.1 * 5.2248 = 0.0415.
  EXPECT_EQ(model.decode({frameAt(0, 0), frameAt(1, 30), frameAt(2, 0)}), (std::vector<int>{0, 0, 0}));
  // 45 deg off: a a a 5.2248^2 * 0.81 * 2.094e-4 = 0.00463 < a u a 0.0415.
  EXPECT_EQ(model.decode({frameAt(0, 0), frameAt(1, 45), frameAt(2, 0)}), (std::vector<int>{0, 1, 0}));
}

TEST(VfoaModel, TwoStatesForwardAndSmoothedPosteriorsAsWorkedByHand) {
  const VfoaModel model({"a"}, handOptions());
  VfoaModel::Filter online = model.filter(0);
  const std::vector<double> p0 = online.push(frameAt(0, 0));
  ASSERT_EQ(p0.size(), 2u);
  EXPECT_NEAR(p0[0], kAt0 / (kAt0 + kUniform), 1e-5);
  const std::vector<double> p1 = online.push(frameAt(1, 30));
  const double a = p0[0], u = p0[1];
  const double fa = (0.9 * a + 0.1 * u) * kAt30, fu = (0.1 * a + 0.9 * u) * kUniform;
  EXPECT_NEAR(p1[0], fa / (fa + fu), 1e-5);  // 0.7321

  // With a lag of one frame, frame 0 given frames 0 and 1: alpha_0(f) sum_g A(f, g) E_1(g).
  VfoaModel::Filter lagged = model.filter(1);
  EXPECT_TRUE(lagged.push(frameAt(0, 0)).empty());
  const std::vector<double> s0 = lagged.push(frameAt(1, 30));
  const double ba = a * (0.9 * kAt30 + 0.1 * kUniform), bu = u * (0.1 * kAt30 + 0.9 * kUniform);
  EXPECT_NEAR(s0[0], ba / (ba + bu), 1e-5);
  // The last frame, when the track ends: its forward posterior.
  const auto rest = lagged.finish();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_NEAR(rest[0][0], p1[0], 1e-9);
}

// A gap (no head) carries no observation: the transitions bridge it and it is labelled unfocused;
// a NaN direction is a gap too, and an absent target cannot be the focus.
TEST(VfoaModel, GapsAndAbsentTargetsNeverGiveANanOrATarget) {
  const VfoaModel model({"a", "b"}, handOptions());
  std::vector<VfoaObservation> track;
  for (int k = 0; k < 6; ++k) {
    VfoaObservation o = frameAt(k, 0);
    o.targets.push_back(ViewAngles{deg2rad(40), 0});
    track.push_back(o);
  }
  track[2].head.reset();
  track[3].head = ViewAngles{std::nan(""), 0};
  track[4].targets[0].reset();  // a is not there: the head at a's direction is unfocused or b
  for (const std::vector<int>& labels : {model.decode(track), model.filterTrack(track), model.filterTrack(track, 3)}) {
    ASSERT_EQ(labels.size(), track.size());
    EXPECT_EQ(labels[0], 0);
    EXPECT_EQ(labels[2], model.unfocused());
    EXPECT_EQ(labels[3], model.unfocused());
    EXPECT_NE(labels[4], 0);
    EXPECT_EQ(labels[5], 0);
  }
  VfoaModel::Filter f = model.filter(0);
  for (const VfoaObservation& o : track)
    for (double p : f.push(o)) EXPECT_TRUE(std::isfinite(p));
}

// Dirichlet MAP: B_cf proportional to n_cf + alpha, alpha = 0.1 N / (K N_C).
TEST(VfoaModel, ContextTableIsTheDirichletMap) {
  // 2 contexts, 3 states, 20 frames: alpha = 0.1 * 20 / (3 * 2) = 1/3.
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < 12; ++k) pairs.push_back({0, 0});
  for (int k = 0; k < 4; ++k) pairs.push_back({0, 2});
  for (int k = 0; k < 4; ++k) pairs.push_back({1, 1});
  const VfoaContextTable t = VfoaContextTable::learn(pairs, 2, 3);
  const double al = 1.0 / 3;
  EXPECT_NEAR(t.b[0][0], (12 + al) / (16 + 3 * al), 1e-12);
  EXPECT_NEAR(t.b[0][1], al / (16 + 3 * al), 1e-12);
  EXPECT_NEAR(t.b[1][1], (4 + al) / (4 + 3 * al), 1e-12);
  EXPECT_NEAR(t.b[1][0], al / (4 + 3 * al), 1e-12);
}

// A context that says "the robot is talking" and a table that puts the focus on the robot then:
// an ambiguous head pose between the robot and another target goes to the robot.
TEST(VfoaModel, TheContextPriorTipsAnAmbiguousHeadPose) {
  VfoaContextTable table;
  table.b = {{0.8, 0.1, 0.1}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};  // robot, object, unfocused
  const VfoaModel with({"robot", "object"}, handOptions(), table), without({"robot", "object"}, handOptions());
  std::vector<VfoaObservation> track;
  for (int k = 0; k < 5; ++k) {
    VfoaObservation o;
    o.t = k;
    o.head = ViewAngles{deg2rad(11), 0};  // a little nearer the object at 20 deg than the robot at 0
    o.targets = {ViewAngles{0, 0}, ViewAngles{deg2rad(20), 0}};
    o.context = 0;
    track.push_back(o);
  }
  EXPECT_EQ(without.decode(track), std::vector<int>(5, 1));
  EXPECT_EQ(with.decode(track), std::vector<int>(5, 0));
}

// A person whose body turns while they look between two targets: the head is alpha of the way
// from the body to the target. With the reference fixed where the body started, the baseline
// misreads the turned person; G1's reference, the mean head pose of the last seconds, moves with
// the body (by 0.4 of it here, as the mean head pose does).
TEST(VfoaModel, G1FollowsATurningBodyThatTheBaselineMisreads) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, deg2rad(1.5));
  std::vector<VfoaObservation> track;
  std::vector<int> truth;
  const ViewAngles targets[2] = {{deg2rad(-25), 0}, {deg2rad(25), 0}};
  for (int k = 0; k < 3000; ++k) {  // 100 s at 30 Hz; the body turns from 0 to 50 degrees
    const double t = k / 30.0, body = deg2rad(50) * std::min(1.0, t / 40.0);
    const int f = (k / 60) % 2;  // two seconds on each
    VfoaObservation o;
    o.t = t;
    o.head = ViewAngles{body + 0.6 * (targets[f].pan - body) + noise(rng), noise(rng)};
    o.targets = {targets[0], targets[1]};
    track.push_back(o);
    truth.push_back(f);
  }
  auto rate = [&](const std::vector<int>& labels) {
    int right = 0;
    for (size_t k = 0; k < labels.size(); ++k) right += labels[k] == truth[k];
    return static_cast<double>(right) / static_cast<double>(labels.size());
  };
  VfoaOptions baseline = paperVfoaOptions(VfoaMapping::Baseline), g1 = paperVfoaOptions(VfoaMapping::G1);
  baseline.alpha_pan = g1.alpha_pan = 0.6;
  baseline.fixed_reference = ViewAngles{0, 0};
  g1.reference_window_s = 4;  // a whole cycle of the two targets, so its mean is the body
  const double b = rate(VfoaModel({"left", "right"}, baseline).decode(track)), g = rate(VfoaModel({"left", "right"}, g1).decode(track));
  std::printf("turning body: baseline %.1f%%, G1 %.1f%% of frames right\n", 100 * b, 100 * g);
  EXPECT_GT(g, 0.9);
  EXPECT_GT(g, b + 0.1);
}

}  // namespace
}  // namespace gazelab
