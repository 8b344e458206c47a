#include "experiment/fixation_acceptance.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

GazeSample sample(double t, const std::string& target, GazeEvent event = GazeEvent::Fixation, GazeSource source = GazeSource::Eyes) {
  GazeSample s;
  s.stamp = fromSeconds(t);
  s.source = source;
  s.target = target;
  s.event = event;
  return s;
}

// Samples at 30 Hz from t0 to t1 (exclusive).
void feed(FixationAcceptance& f, double t0, double t1, const std::string& target, GazeEvent event = GazeEvent::Fixation) {
  for (int i = 0; t0 + i / 30.0 < t1 - 1e-9; ++i) f.add(sample(t0 + i / 30.0, target, event));
}

TEST(FixationAcceptance, AcceptsOnlyAnUnbrokenFixationOnTheTargetThatLastsMinSeconds) {
  FixationAcceptance f;
  f.reset("marker:m3", 1.0);
  feed(f, 0.0, 0.8, "marker:m3");
  EXPECT_NEAR(f.heldSeconds(), 0.8 - 1 / 30.0, 1e-6);
  EXPECT_FALSE(f.accepted());
  feed(f, 0.8, 0.9, "marker:m1");  // a glance elsewhere breaks the hold
  EXPECT_EQ(f.heldSeconds(), 0.0);
  feed(f, 0.9, 1.9, "marker:m3", GazeEvent::Saccade);  // on it, but not fixating
  EXPECT_FALSE(f.accepted());
  feed(f, 1.9, 2.8, "marker:m3");
  EXPECT_FALSE(f.accepted());
  feed(f, 2.8, 3.2, "marker:m3");
  ASSERT_TRUE(f.accepted());
  EXPECT_NEAR(toSeconds(f.acceptedAt()), 2.9, 1e-6);  // the first sample a full second after 1.9
  feed(f, 3.2, 3.4, "screen");
  EXPECT_TRUE(f.accepted()) << "an acceptance stays until the next reset";
  EXPECT_EQ(f.heldSeconds(), 0.0);
}

TEST(FixationAcceptance, NoGazeOrNoTargetIsNeverAccepted) {
  FixationAcceptance f;
  f.reset("robot_face", 0.5);
  for (int i = 0; i < 60; ++i) f.add(sample(i / 30.0, "robot_face", GazeEvent::Fixation, GazeSource::None));
  EXPECT_FALSE(f.accepted());
  f.reset("", 0.5);
  feed(f, 0, 2, "");
  EXPECT_FALSE(f.accepted());
  f.reset("robot_face", 0.5);
  feed(f, 0, 1, "robot_face");
  EXPECT_TRUE(f.accepted());
  f.reset("robot_face", 0.5);
  EXPECT_FALSE(f.accepted()) << "reset starts again";
}

}  // namespace
}  // namespace gazelab
