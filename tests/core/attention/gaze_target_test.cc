#include "attention/gaze_target.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

TEST(GazeTarget, NearestInAngleAndGazePointOnTableOrScreen) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const Eigen::Vector3d eyes(1.5, 0.0, 0.3);
  // Looking at marker m3 (the table's centre) from the seat.
  Ray gaze{eyes, (lab.markers[2].position - eyes).normalized()};
  const std::vector<NamedTarget> targets = {{"m1", lab.markers[0].position}, {"m3", lab.markers[2].position}, {"face", {0.1, 0.0, 0.6}}};
  const auto t = nearestTarget(gaze, targets);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->name, "m3");
  EXPECT_LT(t->angle, 1e-9);
  const auto p = gazePoint(gaze, lab);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), lab.table_center.x(), 0.01);
  EXPECT_NEAR(p->z(), lab.table_center.z(), 1e-9);
  // Looking at the screen's centre: the point is on the screen.
  gaze.direction = (lab.screen_center - eyes).normalized();
  const auto q = gazePoint(gaze, lab);
  ASSERT_TRUE(q);
  EXPECT_LT((*q - lab.screen_center).norm(), 1e-6);
  // Looking up at the ceiling: nothing.
  gaze.direction = Eigen::Vector3d(0, 0, 1);
  EXPECT_FALSE(gazePoint(gaze, lab));
  EXPECT_FALSE(nearestTarget(gaze, {}));
}

}  // namespace
}  // namespace gazelab
