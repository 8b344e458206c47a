#include "sim/participant.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

// Saccades measured from the simulated gaze itself (1 kHz velocity, 30 deg/s threshold), not
// from the simulator's own schedule, against the participant's main sequence.
TEST(Participant, SaccadeDurationsFollowTheMainSequence) {
  for (std::uint64_t seed : {3u, 11u, 42u}) {
    ParticipantConfig cfg;
    Random rng(seed);
    const ParticipantTraits traits = ParticipantTraits::draw(cfg, rng);
    const Eigen::Vector3d robot_face(0.1, 0, 0.45);
    Participant p(cfg, traits, robot_face, Random(seed).derive("motion"));
    Random goals(seed + 1000);
    const double dt = 0.001;
    std::vector<Eigen::Vector3d> dirs;
    GazeGoal goal{"g0", robot_face};
    int n = 0;
    for (int step = 0; step < 120000; ++step) {  // 120 s
      if (step % 1500 == 0) {
        goal.name = "g" + std::to_string(++n);
        goal.point = Eigen::Vector3d(goals.uniform(0.3, 1.0), goals.uniform(-0.9, 0.9), goals.uniform(-0.3, 0.6));
      }
      p.step(dt, goal);
      dirs.push_back(p.state().gazeRay(traits).direction);
    }
    // Segment by angular speed; keep saccades larger than 3 degrees.
    std::vector<double> amp, dur;
    bool in = false;
    size_t start = 0;
    for (size_t i = 1; i < dirs.size(); ++i) {
      const double speed = rad2deg(angleBetween(dirs[i], dirs[i - 1])) / dt;
      if (!in && speed > 30.0) {
        in = true;
        start = i - 1;
      } else if (in && speed < 30.0) {
        in = false;
        const double a = rad2deg(angleBetween(dirs[i], dirs[start]));
        if (a > 3.0) {
          amp.push_back(a);
          dur.push_back((i - start) * dt);
        }
      }
    }
    ASSERT_GT(amp.size(), 40u) << "seed " << seed;
    // Least-squares line duration = intercept + slope * amplitude.
    double sa = 0, sd = 0, saa = 0, sad = 0;
    const double m = static_cast<double>(amp.size());
    for (size_t i = 0; i < amp.size(); ++i) {
      sa += amp[i];
      sd += dur[i];
      saa += amp[i] * amp[i];
      sad += amp[i] * dur[i];
    }
    const double slope = (m * sad - sa * sd) / (m * saa - sa * sa);
    const double intercept = (sd - slope * sa) / m;
    // A threshold detector sees less than the whole minimum-jerk profile: the measured line sits
    // below the true one by a near-constant share, so compare the slope with 35% and the
    // population ranges of the literature (about 2-3 ms/deg, 20-30 ms).
    EXPECT_NEAR(slope, traits.saccade_slope, 0.35 * traits.saccade_slope) << "seed " << seed;
    EXPECT_GT(slope * 1e3, 1.2);
    EXPECT_LT(slope * 1e3, 3.5);
    EXPECT_GT(intercept * 1e3, 5.0);
    EXPECT_LT(intercept * 1e3, 35.0);
    // Durations grow with amplitude: correlation well above chance.
    double var_a = saa / m - (sa / m) * (sa / m), var_d = 0, cov = sad / m - (sa / m) * (sd / m);
    for (double d : dur) var_d += (d - sd / m) * (d - sd / m);
    var_d /= m;
    EXPECT_GT(cov / std::sqrt(var_a * var_d), 0.9) << "seed " << seed;
  }
}

TEST(Participant, TraitsVaryBetweenParticipants) {
  ParticipantConfig cfg;
  Random a(1), b(2);
  const ParticipantTraits ta = ParticipantTraits::draw(cfg, a), tb = ParticipantTraits::draw(cfg, b);
  EXPECT_NE(ta.ipd, tb.ipd);
  EXPECT_NE(ta.bias.x(), tb.bias.x());
  const double mag = rad2deg(ta.bias.norm());
  EXPECT_GE(mag, cfg.bias_deg.x() - 1e-9);
  EXPECT_LE(mag, cfg.bias_deg.y() + 1e-9);
}

TEST(Participant, HeadCoversAFractionOfTheGazeShift) {
  ParticipantConfig cfg;
  Random rng(5);
  ParticipantTraits traits = ParticipantTraits::draw(cfg, rng);
  traits.alpha_pan = 0.6;
  const Eigen::Vector3d face(0.1, 0, 0.28);
  Participant p(cfg, traits, face, Random(6));
  GazeGoal goal{"face", face};
  for (int i = 0; i < 3000; ++i) p.step(0.001, goal);
  const double head0 = p.state().head_pan, gaze0 = p.state().gaze.x();
  goal = {"left", Eigen::Vector3d(1.2, 1.0, 0.28)};  // ~60 degrees to the side
  for (int i = 0; i < 4000; ++i) p.step(0.001, goal);
  const double gaze_shift = wrapAngle(p.state().gaze.x() - gaze0), head_shift = wrapAngle(p.state().head_pan - head0);
  EXPECT_GT(std::abs(rad2deg(gaze_shift)), 40.0);
  // The body reference drifts a little, so allow +-0.15 around alpha.
  EXPECT_NEAR(head_shift / gaze_shift, traits.alpha_pan, 0.15);
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

TEST(Participant, PursuitFollowsAMovingTargetAndSaysSo) {
  ParticipantConfig cfg;
  Random rng(9);
  const ParticipantTraits traits = ParticipantTraits::draw(cfg, rng);
  Participant p(cfg, traits, Eigen::Vector3d(0.1, 0, 0.45), Random(10));
  int pursuit = 0, n = 0;
  double worst_error = 0;
  for (int i = 0; i < 8000; ++i) {
    const double t = i * 0.001;
    // A hand sweeping 0.6 m side to side at 0.25 Hz, 1.2 m away: ~10-15 deg/s.
    const GazeGoal goal{"hand", Eigen::Vector3d(0.5, 0.3 * std::sin(2 * kPi * 0.25 * t), 0.2)};
    p.step(0.001, goal);
    if (t > 2.0 && p.state().event != GazeEvent::Blink && p.state().event != GazeEvent::Saccade) {
      ++n;
      pursuit += p.state().event == GazeEvent::Pursuit;
      const Eigen::Vector3d to_goal = (goal.point - p.state().cyclopeanEye(traits)).normalized();
      worst_error = std::max(worst_error, rad2deg(angleBetween(p.state().gazeRay(traits).direction, to_goal)));
    }
  }
  EXPECT_GT(static_cast<double>(pursuit) / n, 0.8);
  EXPECT_LT(worst_error, 4.0);  // catch-up saccades keep the eyes on the hand
}

TEST(Participant, BlinksCloseTheEyesAtTheTraitRate) {
  ParticipantConfig cfg;
  Random rng(12);
  const ParticipantTraits traits = ParticipantTraits::draw(cfg, rng);
  Participant p(cfg, traits, Eigen::Vector3d(0.1, 0, 0.45), Random(13));
  const GazeGoal goal{"face", Eigen::Vector3d(0.1, 0, 0.45)};
  int blinks = 0;
  bool closed = false;
  double min_eyelid = 1;
  for (int i = 0; i < 120000; ++i) {
    p.step(0.001, goal);
    const bool now = p.state().event == GazeEvent::Blink;
    if (now && !closed) ++blinks;
    closed = now;
    min_eyelid = std::min(min_eyelid, p.state().eyelid);
  }
  EXPECT_LT(min_eyelid, 0.05);
  // Blinks are spaced by duration + 0.3 s + an exponential gap: expect the rate below the trait's.
  const double expected = 120.0 / (traits.blink_duration + 0.3 + 1.0 / traits.blink_rate);
  EXPECT_NEAR(blinks, expected, 0.35 * expected + 3);
}

TEST(Participant, WalkingParticipantReachesTheSpotAtWalkingSpeed) {
  ParticipantConfig cfg;
  cfg.mode = "walking";
  Random rng(14);
  const ParticipantTraits traits = ParticipantTraits::draw(cfg, rng);
  Participant p(cfg, traits, Eigen::Vector3d(0.1, 0, 0.45), Random(15));
  const Eigen::Vector2d start = p.state().head_position.head<2>(), spot(2.8, -0.6);
  p.walkTo(spot);
  const GazeGoal goal{"face", Eigen::Vector3d(0.1, 0, 0.45)};
  double max_speed = 0;
  Eigen::Vector2d last = start;
  bool was_walking = false;
  for (int i = 0; i < 6000; ++i) {
    p.step(0.001, goal);
    was_walking |= p.state().walking;
    if (i % 100 == 99) {
      const Eigen::Vector2d now = p.state().head_position.head<2>();
      max_speed = std::max(max_speed, (now - last).norm() / 0.1);
      last = now;
    }
  }
  EXPECT_TRUE(was_walking);
  EXPECT_FALSE(p.state().walking);
  EXPECT_LT((p.state().head_position.head<2>() - spot).norm(), 0.06);  // head sway stays within a few cm
  EXPECT_LT(max_speed, 1.2);   // 0.9 m/s walking plus sway
  EXPECT_GT(max_speed, 0.6);
}

}  // namespace
}  // namespace gazelab
