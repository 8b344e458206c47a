#include "control/head_face_follower.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "config/lab_config.h"
#include "devices/active_head_kinematics.h"

namespace gazelab {
namespace {

// Where a lab point is in camera `which` of the head at state `st`, on the nominal lens.
std::optional<Eigen::Vector2d> seen(const ActiveHeadConfig& hc, const ActiveHeadState& st, int which, const Eigen::Vector3d& point) {
  const CameraModel cam = hc.lens.at(st.zoom[static_cast<size_t>(which)], st.focus[static_cast<size_t>(which)], hc.width, hc.height);
  return cam.project(activeHeadCameraPose(hc, st.position, which).inverse() * point);
}

// The follower's commands integrated over `steps` of `dt` on the head's kinematics; the face as
// camera `which` sees it each step (its width from its distance), `distance` given or not.
ActiveHeadState servoOneCamera(const HeadFaceFollower& follower, const ActiveHeadConfig& hc, ActiveHeadState st, int which,
                               const Eigen::Vector3d& face, bool with_distance, int steps, double dt) {
  const double distance = (face - hc.position).norm();
  for (int i = 0; i < steps; ++i) {
    const auto px = seen(hc, st, which, face);
    if (!px) break;
    HeadFaceFollower::FaceInImage f;
    f.camera = hc.lens.at(st.zoom[static_cast<size_t>(which)], st.focus[static_cast<size_t>(which)], hc.width, hc.height);
    f.centre = {px->x(), px->y()};
    f.width = f.camera.fx * 0.15 / distance;
    const HeadCommand c = follower.updateFromImage(st, which, f, with_distance ? std::optional<double>(distance) : std::nullopt, dt);
    for (size_t j = 0; j < 4; ++j) st.position[j] += c.velocity[j] * dt;
    st.zoom = c.zoom;
    st.focus = c.focus;
  }
  return st;
}

// One camera alone sees the face (the other's view is cut off, or an arm is before it): its servo
// centres the face in it, and with the face's distance the vergence meets there, so that the face
// is centred in the other camera too; without the distance the vergence holds. From a start 0.1 m
// beside and 0.05 m above the face, 4 s at the head cameras' 15 Hz, each camera in turn.
TEST(HeadFaceFollower, OneCameraOnTheFaceCentresItAndTheVergenceMeetsAtItsDistance) {
  const ActiveHeadConfig hc = LabConfig::load(defaultLabFilePath()).active_head;
  HeadFaceFollower follower(hc);
  const Eigen::Vector3d face(1.55, 0.12, 0.28);
  ActiveHeadState start;
  start.position = activeHeadLookAt(hc, face + Eigen::Vector3d(0.0, 0.10, 0.05));
  start.position[2] = -0.02;  // the vergence of a far point
  start.position[3] = 0.02;
  start.zoom = {0.5, 0.5};
  start.focus = {0.5, 0.5};
  for (int which : {0, 1}) {
    const ActiveHeadState st = servoOneCamera(follower, hc, start, which, face, true, 60, 1.0 / 15);
    const CameraModel cam = hc.lens.at(st.zoom[0], st.focus[0], hc.width, hc.height);
    for (int k : {0, 1}) {
      const auto px = seen(hc, st, k, face);
      ASSERT_TRUE(px);
      std::printf("camera %d servoed: the face in camera %d at %.1f, %.1f px from the centre\n", which, k, px->x() - cam.cx, px->y() - cam.cy);
      EXPECT_NEAR(px->x(), cam.cx, k == which ? 1.0 : 3.0);
      EXPECT_NEAR(px->y(), cam.cy, k == which ? 1.0 : 3.0);
    }
    EXPECT_NEAR(st.position[3], std::atan2(hc.baseline / 2, (face - hc.position).norm()), 1e-3);
    EXPECT_NEAR(st.position[2], -st.position[3], 1e-3);
    // The face's width in the image went towards the width wanted.
    EXPECT_GT(st.zoom[0], start.zoom[0]);
    EXPECT_DOUBLE_EQ(st.zoom[0], st.zoom[1]);

    const ActiveHeadState held = servoOneCamera(follower, hc, start, which, face, false, 60, 1.0 / 15);
    const auto px = seen(hc, held, which, face);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), cam.cx, 1.0);
    const auto other = seen(hc, held, 1 - which, face);
    ASSERT_TRUE(other);
    std::printf("camera %d servoed, vergence held: the face in camera %d at %.1f px from the centre\n", which, 1 - which, other->x() - cam.cx);
    EXPECT_GT(std::abs(other->x() - cam.cx), 10.0) << "the vergence, not the pan, centres the other camera";
    EXPECT_DOUBLE_EQ(held.position[2], start.position[2]);
    EXPECT_DOUBLE_EQ(held.position[3], start.position[3]);
  }
}


// The zoom and the focus hold within their dead bands and move outside them: a face 3% narrower
// than wanted, at 0.01 D from the distance in focus, changes neither (each frame's width and
// distance carry that much noise); 20% narrower the zoom moves in, and 0.1 D nearer the focus
// follows. Then the face is sharp and as wide as wanted within the bands.
TEST(HeadFaceFollower, ZoomAndFocusHoldWithinTheirDeadBands) {
  const ActiveHeadConfig hc = LabConfig::load(defaultLabFilePath()).active_head;
  const FaceFollowerOptions o;
  HeadFaceFollower follower(hc, o);
  ActiveHeadState st;
  st.zoom = {0.5, 0.5};
  st.focus = {0.5, 0.5};
  const Eigen::Vector3d& d = hc.focus_dioptres;
  const double sharp = 1.0 / (d.x() + d.y() * 0.5 + d.z() * 0.5);  // m, in focus now
  auto face = [&](double width_share) {
    HeadFaceFollower::FaceInImage f;
    f.camera = hc.lens.at(0.5, 0.5, hc.width, hc.height);
    f.centre = {f.camera.cx, f.camera.cy};
    f.width = width_share * o.face_width_px;
    return f;
  };
  const HeadCommand hold = follower.updateFromImages(st, face(0.97), face(0.97), 1.0 / (1.0 / sharp + 0.01), 1.0 / 15);
  EXPECT_EQ(hold.zoom, st.zoom);
  EXPECT_EQ(hold.focus, st.focus);
  const HeadCommand move = follower.updateFromImages(st, face(0.8), face(0.8), 1.0 / (1.0 / sharp + 0.1), 1.0 / 15);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_GT(move.zoom[k], st.zoom[k]) << "a face too narrow: zoom in";
    EXPECT_NE(move.focus[k], st.focus[k]);
    const double in_focus = d.x() + d.y() * move.focus[k] + d.z() * move.zoom[k];
    EXPECT_NEAR(in_focus, 1.0 / sharp + 0.1, 1e-9) << "the focus is on the face at the zoom commanded";
  }
}

}  // namespace
}  // namespace gazelab
