#include "tracking/eye_axes.h"

#include <gtest/gtest.h>

#include "geometry/pose.h"

namespace gazelab {
namespace {

EyeAxis axis(int eye, double pan_deg, double tilt_deg, double quality = 0.8) {
  return {eye, directionFromPanTilt(deg2rad(pan_deg), deg2rad(tilt_deg)), Eigen::Vector3d(0.0, eye ? 0.03 : -0.03, 0.0), quality};
}

// Two cameras, both eyes each: the four axes agree within a few degrees, but one camera's fit of
// the right eye lies on the lid, 50 deg off. It is left out: the gaze is the others' mean and the
// confidence theirs. With only that camera's pair, the eyes disagree and the confidence is nil.
TEST(CombineEyeAxes, AnAxisFarFromTheOthersIsLeftOut) {
  const std::vector<EyeAxis> four = {axis(0, 4, -30), axis(1, 1, -31), axis(0, -10, 18), axis(1, 2, -29)};
  const EyePairGaze g = combineEyeAxes(four, 25.0);
  ASSERT_TRUE(g.ok);
  const Eigen::Vector3d others = (directionFromPanTilt(deg2rad(4), deg2rad(-30)) +
                                  (directionFromPanTilt(deg2rad(1), deg2rad(-31)) + directionFromPanTilt(deg2rad(2), deg2rad(-29))).normalized())
                                     .normalized();
  EXPECT_LT(rad2deg(angleBetween(g.direction, others)), 0.5);
  EXPECT_GT(g.confidence, 0.6);

  const EyePairGaze pair = combineEyeAxes({axis(0, -10, 18), axis(1, 2, -29)}, 25.0);
  ASSERT_TRUE(pair.ok);
  EXPECT_EQ(pair.confidence, 0.0);

  // Axes that all agree are all kept: the gaze is the two eyes' mean.
  const EyePairGaze agree = combineEyeAxes({axis(0, 3, -30), axis(1, -1, -30), axis(0, 5, -30), axis(1, 1, -30)}, 25.0);
  EXPECT_LT(rad2deg(angleBetween(agree.direction, directionFromPanTilt(deg2rad(2), deg2rad(-30)))), 0.2);
}


// One eye alone: its centre is the gaze's origin, and given the eyes' points on the face the
// sample carries the point between the eyes, half the way from that eye to the other; a pair's
// sample starts between its eyes already and carries none.
TEST(CombineEyeAxes, OneEyesSampleKnowsThePointBetweenTheEyes) {
  const std::array<Eigen::Vector3d, 2> eye_points = {Eigen::Vector3d(1.49, -0.031, 0.30), Eigen::Vector3d(1.50, 0.033, 0.30)};
  GazeSample s;
  setGazeFromEyes(s, {axis(1, 5, -20)}, 25.0, 0.3, &eye_points);
  ASSERT_EQ(s.source, GazeSource::Eyes);
  ASSERT_TRUE(s.between_eyes);
  EXPECT_LT((s.gaze.origin - Eigen::Vector3d(0.0, 0.03, 0.0)).norm(), 1e-12);
  EXPECT_LT((*s.between_eyes - Eigen::Vector3d(-0.005, -0.002, 0.0)).norm(), 1e-12);
  EXPECT_EQ(combineEyeAxes({axis(1, 5, -20)}, 25.0).lone_eye, 1);

  GazeSample pair;
  setGazeFromEyes(pair, {axis(0, 5, -20), axis(1, 4, -20)}, 25.0, 0.3, &eye_points);
  ASSERT_EQ(pair.source, GazeSource::Eyes);
  EXPECT_FALSE(pair.between_eyes);
  EXPECT_EQ(combineEyeAxes({axis(0, 5, -20), axis(1, 4, -20)}, 25.0).lone_eye, -1);
}

}  // namespace
}  // namespace gazelab
