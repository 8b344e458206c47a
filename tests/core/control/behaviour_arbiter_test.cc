#include "control/behaviour_arbiter.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

constexpr TimestampNs ms(double v) { return fromSeconds(v / 1000.0); }

// A 30 Hz tracker that loses the eyes for 0.5 s while the skin follower goes on seeing the face:
// control passes to the follower once the tracker has been silent for more than 60 ms, at the
// first cycle after, and back at the tracker's next output; each change is a hand-over with why.
TEST(BehaviourArbiter, HandsOverAfterSixtyMillisecondsAndBack) {
  BehaviourArbiter arbiter;
  EXPECT_EQ(arbiter.decide(0), HeadController::None);
  std::vector<Handover> all;
  std::optional<TimestampNs> to_skin, to_tracker;
  for (int k = 0; k <= 60; ++k) {  // 2 s at 30 Hz, a control cycle per frame
    const TimestampNs t = ms(k * 1000.0 / 30);
    const bool eyes_seen = t < ms(1000) || t >= ms(1500);
    if (eyes_seen) arbiter.trackerOutput(t);
    arbiter.skinOutput(t);
    const HeadController c = arbiter.decide(t);
    if (c == HeadController::SkinFollower && !to_skin) to_skin = t;
    if (to_skin && c == HeadController::Tracker && !to_tracker) to_tracker = t;
    for (Handover& h : arbiter.takeHandovers()) all.push_back(h);
  }
  ASSERT_TRUE(to_skin);
  ASSERT_TRUE(to_tracker);
  // The last output came at 966.7 ms; 60 ms later is 1026.7 ms: the first cycle after is 1033.3 ms.
  EXPECT_GT(*to_skin, ms(966.7 + 60));
  EXPECT_LE(*to_skin, ms(966.7 + 60 + 1000.0 / 30 + 1e-3));
  EXPECT_EQ(*to_tracker, ms(1500));
  ASSERT_EQ(all.size(), 3u);  // none -> tracker, tracker -> skin, skin -> tracker
  EXPECT_EQ(all[0].to, HeadController::Tracker);
  EXPECT_EQ(all[1].from, HeadController::Tracker);
  EXPECT_EQ(all[1].to, HeadController::SkinFollower);
  EXPECT_EQ(all[1].why, "no tracker output for 67 ms");
  EXPECT_EQ(all[2].to, HeadController::Tracker);
  EXPECT_EQ(all[2].why, "the tracker's output");
}

// Neither sees the face: nobody drives; the follower alone drives until its face is stale.
TEST(BehaviourArbiter, HoldsWhenNeitherSeesTheFace) {
  BehaviourArbiter arbiter({0.060, 0.5});
  arbiter.skinOutput(ms(100));
  EXPECT_EQ(arbiter.decide(ms(100)), HeadController::SkinFollower);
  EXPECT_EQ(arbiter.decide(ms(600)), HeadController::SkinFollower);
  EXPECT_EQ(arbiter.decide(ms(601)), HeadController::None);
  const auto h = arbiter.takeHandovers();
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[1].why, "no tracker output yet; no skin-colour face for 501 ms");
  EXPECT_STREQ(headControllerName(arbiter.current()), "none");
  EXPECT_THROW(BehaviourArbiter({0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(BehaviourArbiter({0.06, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
