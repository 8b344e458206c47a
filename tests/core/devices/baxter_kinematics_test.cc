#include "devices/baxter_kinematics.h"

#include <random>

#include <gtest/gtest.h>

#include "config/lab_config.h"

namespace gazelab {
namespace {

BaxterKinematics& baxter() {
  static BaxterKinematics k(resourceDirectory() + "/baxter/baxter_arms.urdf");
  return k;
}

TEST(BaxterKinematics, LimitsComeFromTheUrdf) {
  const JointLimits& l = baxter().limits(Arm::Right);
  EXPECT_NEAR(l.lower[0], -1.70167993878, 1e-9);
  EXPECT_NEAR(l.upper[1], 1.047, 1e-9);
  EXPECT_NEAR(l.lower[3], -0.05, 1e-9);
  EXPECT_NEAR(l.velocity[6], 4.0, 1e-9);
}

TEST(BaxterKinematics, ArmsAreMirrorImages) {
  const ArmJoints q = kBaxterNeutral;
  const Pose l = baxter().forward(Arm::Left, q);
  const ArmJoints qm = {-q[0], q[1], -q[2], q[3], -q[4], q[5], -q[6]};
  const Pose r = baxter().forward(Arm::Right, qm);
  EXPECT_NEAR(l.translation().x(), r.translation().x(), 1e-6);
  EXPECT_NEAR(l.translation().y(), -r.translation().y(), 1e-6);
  EXPECT_NEAR(l.translation().z(), r.translation().z(), 1e-6);
  // The neutral pose holds the hands in front of the robot, at about waist height.
  EXPECT_GT(l.translation().x(), 0.4);
  EXPECT_GT(l.translation().y(), 0.1);
}

// FK -> IK -> FK over the workspace: every reachable pose comes back within 0.1 mm.
TEST(BaxterKinematics, ForwardInverseRoundTripWithinATenthOfAMillimetre) {
  std::mt19937 rng(7);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const JointLimits& lim = baxter().limits(arm);
    double worst = 0, worst_rot = 0;
    for (int i = 0; i < 60; ++i) {
      ArmJoints q;
      for (int j = 0; j < 7; ++j) {
        const double margin = 0.05 * (lim.upper[j] - lim.lower[j]);
        q[j] = std::uniform_real_distribution<double>(lim.lower[j] + margin, lim.upper[j] - margin)(rng);
      }
      const Pose target = baxter().forward(arm, q);
      IkOptions o;
      o.seed = static_cast<unsigned>(i + 1);
      const IkResult r = baxter().inverse(arm, target, kBaxterNeutral, o);
      ASSERT_TRUE(r.converged) << armName(arm) << " sample " << i;
      const Pose back = baxter().forward(arm, r.joints);
      worst = std::max(worst, (back.translation() - target.translation()).norm());
      worst_rot = std::max(worst_rot, Eigen::AngleAxisd(back.linear().transpose() * target.linear()).angle());
      for (int j = 0; j < 7; ++j) {
        EXPECT_GE(r.joints[j], lim.lower[j] - 1e-12);
        EXPECT_LE(r.joints[j], lim.upper[j] + 1e-12);
      }
    }
    EXPECT_LT(worst, 1e-4) << armName(arm);
    EXPECT_LT(worst_rot, 1e-3) << armName(arm);
  }
}

TEST(BaxterKinematics, UnreachablePointIsReportedNotFaked) {
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  IkOptions o;
  o.orientation = false;
  o.restarts = 2;
  const IkResult r = baxter().inverse(Arm::Left, far, kBaxterNeutral, o);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.position_error, 1.0);
}

TEST(BaxterKinematics, MissingUrdfIsNamed) {
  EXPECT_THROW(BaxterKinematics("/nonexistent/baxter.urdf"), std::runtime_error);
}

}  // namespace
}  // namespace gazelab
