#include "calibration/pose_params.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

TEST(PoseParams, RoundTripsPosesIncludingTheIdentityAndHalfTurns) {
  for (const Pose& p : {Pose(Pose::Identity()), poseFromXyzRpy({0.1, -0.2, 0.9}, {0.3, -1.2, 2.0}), poseFromXyzRpy({0, 0, 1}, {kPi - 1e-6, 0, 0})}) {
    const auto q = poseToParams(p);
    EXPECT_TRUE(poseFromParams(q.data()).isApprox(p, 1e-9));
    EXPECT_NEAR(Eigen::Vector3d(q[0], q[1], q[2]).norm(), Eigen::AngleAxisd(p.linear()).angle(), 1e-9);
  }
}

TEST(PoseParams, ProgressRelayStopsWhenTheCallbackSaysSo) {
  int calls = 0;
  const std::function<bool(int, double)> f = [&](int iteration, double) { return ++calls, iteration < 3; };
  ProgressRelay relay(f);
  ceres::IterationSummary s;
  s.iteration = 1;
  EXPECT_EQ(relay(s), ceres::SOLVER_CONTINUE);
  s.iteration = 3;
  EXPECT_EQ(relay(s), ceres::SOLVER_ABORT);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace gazelab
