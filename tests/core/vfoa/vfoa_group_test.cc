#include "vfoa/vfoa_group.h"

#include <cmath>

#include <gtest/gtest.h>

#include "geometry/pose.h"

namespace gazelab {
namespace {

// Three objects a, b, c, then three people p0, p1, p2, then unfocused.
const std::vector<std::string> kTargets{"a", "b", "c", "p0", "p1", "p2"};
constexpr int kFirstPerson = 3, kUnfocused = 6;

VfoaOptions plainOptions() {
  VfoaOptions o;
  o.mapping = VfoaMapping::G1;
  o.alpha_pan = o.alpha_tilt = 1;
  return o;
}

double p(const std::vector<double>& log_row, int j) { return std::exp(log_row[static_cast<size_t>(j)]); }

// Fig. 9's rows worked by hand for person 0 (state 3): one second, dwells 1 / 2 / 4 s, a fifth of
// the shifts to unfocused, three tenths following.
TEST(VfoaGroupModel, TiedTransitionRowsAsWorkedByHand) {
  const VfoaModel model(kTargets, plainOptions());
  VfoaGroupOptions g;
  g.dwell_unfocused_s = 1;
  g.dwell_object_s = 2;
  g.dwell_person_s = 2;
  g.dwell_mutual_s = 4;
  g.dwell_person_looking_s = 4;
  g.to_unfocused = 0.2;
  g.follow = 0.3;
  const VfoaGroupModel group(model, kFirstPerson, 3, g);
  std::vector<double> row;
  // From unfocused: stay e^-1, the rest over the five others (never oneself).
  group.transitionRowLog(0, kUnfocused, -1, 1.0, row);
  EXPECT_NEAR(p(row, kUnfocused), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(p(row, 0), (1 - std::exp(-1.0)) / 5, 1e-12);
  EXPECT_EQ(p(row, 3), 0.0);
  // From object a: stay e^-0.5, unfocused 0.2 of the rest, the other four 0.8 / 4 of it.
  group.transitionRowLog(0, 0, -1, 1.0, row);
  const double leave2 = 1 - std::exp(-0.5), leave4 = 1 - std::exp(-0.25);
  EXPECT_NEAR(p(row, 0), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(p(row, kUnfocused), 0.2 * leave2, 1e-12);
  EXPECT_NEAR(p(row, 5), 0.2 * leave2, 1e-12);
  // From p1 who looks back at p0: the mutual dwell, no following.
  group.transitionRowLog(0, 4, 3, 1.0, row);
  EXPECT_NEAR(p(row, 4), std::exp(-0.25), 1e-12);
  EXPECT_NEAR(p(row, 1), 0.8 * leave4 / 4, 1e-12);
  // From p1 who looks at p2: 0.3 of the shifts to p2, 0.5 / 3 to each object.
  group.transitionRowLog(0, 4, 5, 1.0, row);
  EXPECT_NEAR(p(row, 5), 0.3 * leave4, 1e-12);
  EXPECT_NEAR(p(row, 2), 0.5 * leave4 / 3, 1e-12);
  // From p1 who looks at nothing: the plain person's dwell.
  group.transitionRowLog(0, 4, kUnfocused, 1.0, row);
  EXPECT_NEAR(p(row, 4), std::exp(-0.5), 1e-12);
  for (int l : {-1, 0, 3, 5, kUnfocused}) {
    group.transitionRowLog(0, 4, l, 1.0, row);
    double sum = 0;
    for (int j = 0; j <= kUnfocused; ++j) sum += p(row, j);
    EXPECT_NEAR(sum, 1.0, 1e-12) << l;
  }
}

// Joint attention decides what the head alone cannot: p0 looks at p1, who looks at p2; p0 then
// turns to where object a and p2 lie in one direction. Alone, a tie (the first state, a); with
// the coupling, p2, offline and online.
TEST(VfoaGroupModel, FollowingTheLookedAtPersonsFocusBreaksATie) {
  const VfoaModel model(kTargets, plainOptions());
  const ViewAngles to_p1{deg2rad(-40), 0}, ahead{deg2rad(40), 0}, elsewhere{0, deg2rad(30)};
  std::vector<std::vector<VfoaObservation>> tracks(3);
  for (int t = 0; t < 12; ++t) {
    for (int i = 0; i < 3; ++i) {
      VfoaObservation o;
      o.t = t * 0.1;
      o.targets.assign(kTargets.size(), ViewAngles{deg2rad(150), 0});  // far away from every head
      o.targets[static_cast<size_t>(kFirstPerson + i)].reset();
      if (i == 0) {
        o.targets[4] = to_p1;
        o.targets[0] = o.targets[5] = ahead;  // a and p2: one direction
        o.head = t < 6 ? to_p1 : ahead;
      } else if (i == 1) {
        o.targets[5] = elsewhere;  // p1 looks at p2 throughout
        o.head = elsewhere;
      } else {
        o.targets[1] = elsewhere;  // p2 looks at b
        o.head = elsewhere;
      }
      tracks[static_cast<size_t>(i)].push_back(o);
    }
  }
  EXPECT_EQ(model.decode(tracks[0])[9], 0);  // alone: a
  const VfoaGroupModel group(model, kFirstPerson, 3, VfoaGroupOptions{});
  const auto paths = group.decode(tracks);
  EXPECT_EQ(paths[0][3], 4);  // p1 first
  EXPECT_EQ(paths[0][9], 5);  // then p2, where p1 looks
  EXPECT_EQ(paths[1][9], 5);
  EXPECT_EQ(paths[2][9], 1);
  const auto online = group.filter(tracks, 0);
  EXPECT_GT(online[0][9][5], online[0][9][0]);
  EXPECT_EQ(group.filterLabels(tracks, 3)[0][9], 5);
}

// The tied parameters counted from labels: p0 stays 2 s on object a and 1 s on p1 (who looks at
// object b all along), then follows p1 to b.
TEST(VfoaGroupModel, LearnsDwellsAndFollowingFromLabels) {
  std::vector<VfoaGroupLabels> people(2);
  for (int cycle = 0; cycle < 20; ++cycle)
    for (int k = 0; k < 40; ++k) {  // 0.1 s frames: 20 on a, 10 on p1, 10 on b
      const double t = (cycle * 40 + k) * 0.1;
      people[0].t.push_back(t);
      people[0].state.push_back(k < 20 ? 0 : k < 30 ? 3 : 1);
      people[1].t.push_back(t);
      people[1].state.push_back(1);
    }
  // Objects a, b (0, 1); people p0, p1 (2, 3); unfocused 4.
  const VfoaGroupOptions o = learnVfoaGroupOptions(people, 2, 4);
  // On objects: p0's 2 s on a and 1 s on b per cycle (59.9 s, 39 shifts) and p1's 79.9 s on b
  // without one, with the prior's 1.5 s over one shift: 141.3 s / 40.
  EXPECT_NEAR(o.dwell_object_s, 141.3 / 40, 0.01);
  EXPECT_NEAR(o.dwell_person_looking_s, 1.0, 0.05);  // p1 looks at b
  EXPECT_NEAR(o.follow, 1.0, 0.05);
  EXPECT_LT(o.to_unfocused, 0.05);
}

TEST(VfoaGroupModel, RefusesPeopleOutsideTheModelAndBadShares) {
  const VfoaModel model(kTargets, plainOptions());
  EXPECT_THROW(VfoaGroupModel(model, 4, 3, {}), std::invalid_argument);
  VfoaGroupOptions bad;
  bad.follow = 0.9;
  EXPECT_THROW(VfoaGroupModel(model, kFirstPerson, 3, bad), std::invalid_argument);
  bad = {};
  bad.dwell_mutual_s = 0;
  EXPECT_THROW(VfoaGroupModel(model, kFirstPerson, 3, bad), std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
