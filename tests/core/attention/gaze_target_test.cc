#include "attention/gaze_target.h"

#include <cstdio>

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


// One eye's ray starts at that eye; at the table (0.7 m) its direction is the eyes' vergence
// off the one from between the eyes. Re-aimed from between the eyes through the target it is on
// (at the target's distance along it) or the table, it is the two eyes' direction; a ray that
// meets nothing keeps its direction, from between the eyes. Samples of both eyes are left alone.
TEST(GazeTarget, OneEyesRayIsReAimedFromBetweenTheEyes) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const Eigen::Vector3d between(1.5, 0.0, 0.3), right_eye(1.5, -0.032, 0.3);
  const Eigen::Vector3d m3 = lab.markers[2].position;
  const std::vector<NamedTarget> targets = {{"m1", lab.markers[0].position}, {"m3", m3}};
  auto lone = [&](const Eigen::Vector3d& direction) {
    GazeSample s;
    s.source = GazeSource::Eyes;
    s.gaze = {right_eye, direction.normalized()};
    s.between_eyes = between;
    return s;
  };
  // On marker m3, a little off it as a real fit is.
  const Eigen::Vector3d at_m3 = (m3 + Eigen::Vector3d(0.0, 0.01, 0.0) - right_eye).normalized();
  GazeSample s = lone(at_m3);
  const double vergence = rad2deg(angleBetween(s.gaze.direction, (m3 - between).normalized()));
  placeGaze(s, targets, lab, deg2rad(10.0));
  EXPECT_FALSE(s.between_eyes);
  EXPECT_LT((s.gaze.origin - between).norm(), 1e-12);
  const Eigen::Vector3d on_ray = right_eye + (m3 - right_eye).dot(at_m3) * at_m3;
  EXPECT_LT(rad2deg(angleBetween(s.gaze.direction, (on_ray - between).normalized())), 1e-6);
  std::printf("one eye's ray at m3: %.2f deg from the direction from between the eyes, %.2f deg after\n", vergence,
              rad2deg(angleBetween(s.gaze.direction, (m3 - between).normalized())));
  EXPECT_GT(vergence, 2.0);
  EXPECT_LT(rad2deg(angleBetween(s.gaze.direction, (m3 - between).normalized())), 1.0);
  EXPECT_EQ(s.target, "m3");
  ASSERT_TRUE(s.point);
  EXPECT_NEAR(s.point->z(), lab.table_center.z(), 1e-9);

  // On the table, far from any target: through the table's point.
  const Eigen::Vector3d table_point = lab.table_center + Eigen::Vector3d(0.0, 0.3, 0.0);
  GazeSample t = lone(table_point - right_eye);
  placeGaze(t, targets, lab, deg2rad(2.0));
  EXPECT_TRUE(t.target.empty());
  EXPECT_LT(rad2deg(angleBetween(t.gaze.direction, (table_point - between).normalized())), 1e-6);

  // At the ceiling: from between the eyes, the same direction.
  GazeSample u = lone(Eigen::Vector3d(0, 0, 1));
  placeGaze(u, targets, lab, deg2rad(10.0));
  EXPECT_LT((u.gaze.origin - between).norm(), 1e-12);
  EXPECT_LT(angleBetween(u.gaze.direction, Eigen::Vector3d(0, 0, 1)), 1e-12);

  // Both eyes' sample: as it was.
  GazeSample both = lone(at_m3);
  both.between_eyes.reset();
  placeGaze(both, targets, lab, deg2rad(10.0));
  EXPECT_LT((both.gaze.origin - right_eye).norm(), 1e-12);
  EXPECT_LT(angleBetween(both.gaze.direction, at_m3), 1e-12);

  // Placed again after the ray moved off every target: no target is left over.
  both.gaze.direction = Eigen::Vector3d(0, 0, 1);
  placeGaze(both, targets, lab, deg2rad(10.0));
  EXPECT_TRUE(both.target.empty());
}

}  // namespace
}  // namespace gazelab
