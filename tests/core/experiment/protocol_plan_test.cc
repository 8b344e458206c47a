#include "experiment/protocol_plan.h"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "config/key_value_file.h"

namespace gazelab {
namespace {

const LabConfig& lab() {
  static const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  return cfg;
}
const BaxterKinematics& kinematics() {
  static const BaxterKinematics kin(robotUrdfPath(lab()));
  return kin;
}

// Williams's design: over its rows every item takes every place equally often, and every
// ordered pair of items follows each other equally often (odd n: over 2n rows).
TEST(ProtocolPlan, BalancedLatinSquaresBalancePlacesAndCarryOver) {
  for (int n : {4, 5, 6}) {
    const int rows = n % 2 == 0 ? n : 2 * n;
    std::map<std::pair<int, int>, int> place, follows;
    for (int r = 0; r < rows; ++r) {
      const std::vector<int> row = balancedLatinSquareRow(n, r);
      ASSERT_EQ(std::set<int>(row.begin(), row.end()).size(), static_cast<size_t>(n)) << "row " << r << " is no permutation";
      for (int j = 0; j < n; ++j) ++place[{row[static_cast<size_t>(j)], j}];
      for (int j = 0; j + 1 < n; ++j) ++follows[{row[static_cast<size_t>(j)], row[static_cast<size_t>(j + 1)]}];
    }
    const int per = rows / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        EXPECT_EQ((place[{i, j}]), per) << "n " << n << " item " << i << " place " << j;
        if (i != j) EXPECT_EQ((follows[{i, j}]), per) << "n " << n << " pair " << i << " " << j;
      }
  }
}

TEST(ProtocolPlan, E1DrawsReachablePointsFromTheParticipantsSeed) {
  const Protocol e1 = loadProtocol(protocolFilePath("E1"));
  const ProtocolPlan a = planProtocol(e1, lab(), kinematics(), 7, 1), b = planProtocol(e1, lab(), kinematics(), 7, 1),
                     c = planProtocol(e1, lab(), kinematics(), 8, 1);
  std::vector<Eigen::Vector3d> pa, pc;
  for (const PlannedStep& s : a.steps)
    if (s.action == StepAction::MoveHand) {
      pa.push_back(s.point);
      EXPECT_TRUE(s.calibration);
      EXPECT_EQ(s.target, s.hand == Arm::Left ? "left_hand" : "right_hand");
      EXPECT_DOUBLE_EQ(s.hold_s, 3.0);
      // Reachable: the arm's IK from the start posture puts the hand there.
      IkOptions o;
      o.orientation = false;
      Pose t = Pose::Identity();
      t.translation() = s.point;
      const IkResult ik = kinematics().inverse(s.hand, t, kBaxterNeutral, o);
      EXPECT_TRUE(ik.converged);
      EXPECT_LT((kinematics().forward(s.hand, ik.joints).translation() - s.point).norm(), 1e-3);
    }
  for (const PlannedStep& s : c.steps)
    if (s.action == StepAction::MoveHand) pc.push_back(s.point);
  ASSERT_EQ(pa.size(), 10u);  // 5 per arm
  ASSERT_EQ(pc.size(), 10u);
  size_t k = 0;
  for (const PlannedStep& s : b.steps)
    if (s.action == StepAction::MoveHand) EXPECT_EQ(s.point, pa[k++]);
  double moved = 0;
  for (size_t i = 0; i < pa.size(); ++i) moved += (pa[i] - pc[i]).norm();
  EXPECT_GT(moved, 0.5) << "another seed should draw other points";
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_LT(pa[i].y(), 0.0) << "the right arm's points lie to the robot's right";
    EXPECT_GT(pa[5 + i].y(), 0.0);
    for (size_t j = 0; j < i; ++j) EXPECT_GE((pa[i] - pa[j]).norm(), 0.12);
  }
}

TEST(ProtocolPlan, E2OrdersTheMarkersByTheParticipantsNumber) {
  const Protocol e2 = loadProtocol(protocolFilePath("E2"));
  std::set<std::vector<std::string>> orders;
  for (int number = 0; number < 10; ++number) {
    const ProtocolPlan p = planProtocol(e2, lab(), kinematics(), 1, number);
    std::vector<std::string> order;
    for (const PlannedStep& s : p.steps)
      if (s.action == StepAction::Fixate) {
        order.push_back(s.target);
        EXPECT_NE(s.text.find("marker " + s.target.substr(7)), std::string::npos) << s.text;
      }
    ASSERT_EQ(order.size(), 5u);
    orders.insert(order);
  }
  EXPECT_EQ(orders.size(), 10u) << "ten participants, ten rows of the balanced square";
}

TEST(ProtocolPlan, RefusesWhatTheLabDoesNotHaveOrTheRobotCannotReach) {
  const Protocol p = parseProtocol(
      "[protocol]\nname = X\n\n[step a]\naction = look\ntarget = marker:m9\n\n[step b]\naction = move_hand\narm = right\nto = 3.0 0 0\n\n"
      "[step c]\naction = walk_to\nspot = s42\n\n[step d]\naction = place_objects\nobjects = teapot\non = m1\n",
      "odd.protocol");
  try {
    planProtocol(p, lab(), kinematics(), 1, 1);
    FAIL() << "planned";
  } catch (const FileError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("odd.protocol:4: [step a] target: 'marker:m9' is not a target of the lab"), std::string::npos) << w;
    EXPECT_NE(w.find("odd.protocol:8: [step b] to: out of the right arm's reach"), std::string::npos) << w;
    EXPECT_NE(w.find("odd.protocol:13: [step c] spot: 's42' is not a floor spot"), std::string::npos) << w;
    EXPECT_NE(w.find("odd.protocol:17: [step d] objects: 'teapot' is not an object"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace gazelab
