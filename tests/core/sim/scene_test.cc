#include "sim/scene.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

using K = Primitive::Kind;

Hit cast(const Primitive& p, const Vector3d& origin, const Vector3d& dir) {
  Hit h;
  intersect(p, Ray{origin, dir.normalized()}, h);
  return h;
}

// A cylinder along lab x (local z), radius 0.05, 0.4 long, centred at (1, 0, 0).
Primitive armSegment() {
  return Primitive::make(K::Cylinder, poseFromXyzRpy({1, 0, 0}, {0, kPi / 2, 0}), {0.05, 0.05, 0.2}, {128, 26, 26});
}

TEST(Scene, CylinderSideCapInsideAndMiss) {
  const Primitive c = armSegment();
  // Side: from above, straight down onto the middle.
  Hit h = cast(c, {1, 0, 1}, {0, 0, -1});
  EXPECT_NEAR(h.t, 0.95, 1e-9);
  EXPECT_NEAR(h.normal.z(), 1.0, 1e-9);
  // Cap: along the axis from the -x side.
  h = cast(c, {0, 0.01, 0}, {1, 0, 0});
  EXPECT_NEAR(h.t, 0.8, 1e-9);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-9);
  // Slanted ray entering through the cap, although it lies inside the infinite cylinder's entry.
  h = cast(c, {0.7, 0.0, 0.02}, {1, 0.0, -0.05});
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-9) << "entered through the cap";
  EXPECT_NEAR((Vector3d(0.7, 0, 0.02) + h.t * Vector3d(1, 0, -0.05).normalized()).x(), 0.8, 1e-9);
  // Past the end: the infinite cylinder is hit, the finite one missed.
  EXPECT_GE(cast(c, {1.5, 0, 1}, {0, 0, -1}).t, 1e29);
  // Beside it: missed.
  EXPECT_GE(cast(c, {1, 0.2, 1}, {0, 0, -1}).t, 1e29);
  // A nearer hit already found is kept.
  Hit nearer;
  nearer.t = 0.5;
  EXPECT_FALSE(intersect(c, Ray{{1, 0, 1}, {0, 0, -1}}, nearer));
  EXPECT_EQ(nearer.t, 0.5);
}

TEST(Scene, BoxEllipsoidAndCheckerboard) {
  const Primitive box = Primitive::make(K::Box, poseFromXyzRpy({2, 0, 0}, {0, 0, 0.3}), {0.1, 0.2, 0.3}, {1, 2, 3});
  Hit h = cast(box, {2, 0, 2}, {0, 0, -1});
  EXPECT_NEAR(h.t, 1.7, 1e-9);
  EXPECT_NEAR(h.normal.z(), 1.0, 1e-9);
  const Primitive ell = Primitive::make(K::Ellipsoid, poseFromXyzRpy({0, 0, 0}, {0, 0, 0}), {0.1, 0.2, 0.3}, {1, 2, 3});
  EXPECT_NEAR(cast(ell, {-1, 0, 0}, {1, 0, 0}).t, 0.9, 1e-9);
  EXPECT_NEAR(cast(ell, {0, 0, 1}, {0, 0, -1}).t, 0.7, 1e-9);
  Primitive board = Primitive::make(K::Rect, Pose::Identity(), {0.1375, 0.1, 0}, {235, 235, 235});
  board.cols = 10;
  board.rows = 7;
  board.square = 0.025;
  // Square (0, 0) at the corner is black, its neighbours white.
  const double x0 = -5 * 0.025 + 0.0125, y0 = -3.5 * 0.025 + 0.0125;
  EXPECT_LT(cast(board, {x0, y0, 1}, {0, 0, -1}).color.x(), 0.2);
  EXPECT_GT(cast(board, {x0 + 0.025, y0, 1}, {0, 0, -1}).color.x(), 0.8);
  EXPECT_GT(cast(board, {x0, y0 + 0.025, 1}, {0, 0, -1}).color.x(), 0.8);
}

}  // namespace
}  // namespace gazelab
