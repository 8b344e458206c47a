#include "control/head_servo.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "devices/active_head_kinematics.h"

namespace gazelab {
namespace {

ActiveHeadConfig defaultHead() { return LabConfig::load(defaultLabFilePath()).active_head; }

// Where camera `which` of the head at joints `q` sees a lab point, on the nominal lens.
std::optional<HeadServo::FaceInImage> seen(const ActiveHeadConfig& hc, const ActiveHeadState& st, int which, const Eigen::Vector3d& point) {
  const CameraModel cam = hc.lens.at(st.zoom[static_cast<size_t>(which)], st.focus[static_cast<size_t>(which)], hc.width, hc.height);
  const auto px = cam.project(activeHeadCameraPose(hc, st.position, which).inverse() * point);
  if (!px || px->x() < 0 || px->y() < 0 || px->x() >= hc.width || px->y() >= hc.height) return std::nullopt;
  return HeadServo::FaceInImage{{px->x(), px->y()}, cam};
}

ActiveHeadState startState(const ActiveHeadConfig& hc, const Eigen::Vector3d& aim) {
  ActiveHeadState st;
  st.position = activeHeadLookAt(hc, aim);
  st.zoom = {0.3, 0.3};
  st.focus = {0.5, 0.5};
  return st;
}

// The image servo's commands integrated over `seconds` at the head cameras' 15 Hz; the face
// moves by `face(t)`. `cameras`: which cameras see it (both, or one).
ActiveHeadState servoImages(HeadServo& servo, const ActiveHeadConfig& hc, ActiveHeadState st, const std::function<Eigen::Vector3d(double)>& face,
                            double seconds, bool left = true, bool right = true, std::optional<double> distance = std::nullopt) {
  const double dt = 1.0 / 15;
  for (double t = 0; t < seconds; t += dt) {
    std::optional<HeadServo::FaceInImage> faces[2];
    if (left) faces[0] = seen(hc, st, 0, face(t));
    if (right) faces[1] = seen(hc, st, 1, face(t));
    const auto v = servo.fromImages(st, faces, distance, dt);
    for (size_t j = 0; j < 4; ++j) st.position[j] += std::clamp(v[j], -hc.max_velocity, hc.max_velocity) * dt;
  }
  return st;
}

TEST(HeadServo, Eq2AngleAndItsSpeedLaw) {
  EXPECT_NEAR(imageAngle(260, 160, 100), kPi / 4, 1e-12);  // 100 px right at f = 100 px: 45 deg
  EXPECT_NEAR(imageAngle(60, 160, 100), -kPi / 4, 1e-12);
  EXPECT_NEAR(eq2Speed(kPi / 4, 3.0), 1.5, 1e-12) << "45 deg of error: half of V_max";
  EXPECT_NEAR(eq2Speed(-kPi / 6, 3.0), -1.0, 1e-12);
  EXPECT_EQ(eq2Speed(kPi / 2 + 0.01, 3.0), 0.0) << "beyond 90 deg the law gives nothing";
}

// Gamma is the direction from the baseline's middle to where the two cameras' rays meet: for
// points of the head's plane, from the two cameras' angles to them alone.
TEST(HeadServo, SymmetryAngleIsTheDirectionOfTheFixationPoint) {
  const double b = 0.3;
  for (const Eigen::Vector2d f : {Eigen::Vector2d(1.2, 0.0), Eigen::Vector2d(1.0, 0.4), Eigen::Vector2d(0.6, -0.5), Eigen::Vector2d(3.0, 1.5)}) {
    const double left = std::atan2(f.y() - b / 2, f.x()), right = std::atan2(f.y() + b / 2, f.x());
    EXPECT_NEAR(symmetryAngle(b, left, right), std::atan2(f.y(), f.x()), 1e-9) << f.transpose();
  }
  EXPECT_NEAR(symmetryAngle(b, 0.2, 0.2), 0.2, 1e-12) << "parallel rays: their direction";
  EXPECT_NEAR(symmetryAngle(b, 0.3, 0.1), 0.2, 1e-12) << "diverging rays: their mean";
}

// From a lopsided start (pan 0.25 rad off the face, the vergence joints unequal) the image servo
// centres the face in both cameras and straightens the head: the pan points at the face and the
// two vergence angles become equal and opposite (gamma 0), which a servo whose vergence speeds
// always sum to zero would never do.
TEST(HeadServo, ImageServoCentresTheFaceAndMakesTheHeadSymmetric) {
  const ActiveHeadConfig hc = defaultHead();
  HeadServo servo(hc);
  const Eigen::Vector3d face(1.55, 0.0, 0.28);
  ActiveHeadState st = startState(hc, face);
  const auto symmetric = st.position;
  st.position[0] += 0.12;  // the neck turned left; the cameras turned right to keep the face
  st.position[2] -= 0.12;
  st.position[3] -= 0.10;
  const ActiveHeadState end = servoImages(servo, hc, st, [&](double) { return face; }, 8.0);
  for (int k : {0, 1}) {
    const auto f = seen(hc, end, k, face);
    ASSERT_TRUE(f);
    std::printf("camera %d: the face %.2f, %.2f px from the centre\n", k, f->pixel.x - f->camera.cx, f->pixel.y - f->camera.cy);
    EXPECT_NEAR(f->pixel.x, f->camera.cx, 1.0);
    EXPECT_NEAR(f->pixel.y, f->camera.cy, 1.0);
  }
  std::printf("pan %.4f (symmetric %.4f), vergence %.4f %.4f, gamma %.5f rad\n", end.position[0], symmetric[0], end.position[2], end.position[3], servo.lastGamma());
  EXPECT_NEAR(end.position[0], symmetric[0], 0.005);
  EXPECT_NEAR(end.position[2], -end.position[3], 0.005);
  EXPECT_NEAR(servo.lastGamma(), 0.0, 0.005);
}

// A face that moves sideways at a steady 0.2 rad/s around the head: the PI law's integral takes
// up the pan's lag, which the P law alone keeps for as long as the face moves.
TEST(HeadServo, TheIntegralTakesUpThePansLagBehindAMovingFace) {
  const ActiveHeadConfig hc = defaultHead();
  auto face = [&](double t) {
    const double a = -0.3 + 0.2 * t, r = 1.2;
    return Eigen::Vector3d(hc.position.x() + r * std::cos(a), hc.position.y() + r * std::sin(a), 0.28);
  };
  double lag[2];
  for (int pi : {0, 1}) {
    HeadServoOptions o;
    o.pan_ki = pi ? 1.5 : 0.0;
    HeadServo servo(hc, o);
    const ActiveHeadState end = servoImages(servo, hc, startState(hc, face(0)), face, 3.0);
    lag[pi] = std::abs(wrapAngle(activeHeadLookAt(hc, face(3.0))[0] - end.position[0]));
    std::printf("%s: the pan %.4f rad behind the face after 3 s\n", pi ? "PI" : "P ", lag[pi]);
  }
  EXPECT_LT(lag[1], 0.5 * lag[0]);
}

// One camera alone sees the face: with its distance the other camera's aim is set from it and
// both end centred; without, that camera centres the face and the other keeps its aim.
TEST(HeadServo, OneCameraOnTheFaceWithAndWithoutItsDistance) {
  const ActiveHeadConfig hc = defaultHead();
  const Eigen::Vector3d face(1.55, 0.12, 0.28);
  for (int which : {0, 1}) {
    HeadServo servo(hc);
    const ActiveHeadState st = startState(hc, face + Eigen::Vector3d(0, 0.08, 0.04));
    const double distance = (face - hc.position).norm();
    const ActiveHeadState end = servoImages(servo, hc, st, [&](double) { return face; }, 5.0, which == 0, which == 1, distance);
    for (int k : {0, 1}) {
      const auto f = seen(hc, end, k, face);
      ASSERT_TRUE(f);
      std::printf("camera %d alone, with its distance: the face in camera %d %.2f px from the centre\n", which, k, f->pixel.x - f->camera.cx);
      EXPECT_NEAR(f->pixel.x, f->camera.cx, k == which ? 1.0 : 4.0);
    }
    HeadServo blind(hc);
    const ActiveHeadState held = servoImages(blind, hc, st, [&](double) { return face; }, 5.0, which == 0, which == 1);
    const auto f = seen(hc, held, which, face);
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->pixel.x, f->camera.cx, 1.0);
  }
}

// §4.3's law from a 3D head position: the vergence meets at alpha/2 = atan((b/2)/x) and pan
// and tilt turn until the head lies on the stereo frame's axis.
TEST(HeadServo, TheTrackersPointSetsTheVergenceAndCentresPanAndTilt) {
  const ActiveHeadConfig hc = defaultHead();
  HeadServo servo(hc);
  const Eigen::Vector3d head(2.1, -0.3, 0.35);
  ActiveHeadState st = startState(hc, Eigen::Vector3d(1.2, 0.5, 0.1));
  const double dt = 1.0 / 30;
  for (int i = 0; i < 90; ++i) {
    const auto v = servo.towardsPoint(st, head);
    for (size_t j = 0; j < 4; ++j) st.position[j] += std::clamp(v[j], -hc.max_velocity, hc.max_velocity) * dt;
  }
  const Eigen::Vector3d s = servo.inStereoFrame(st.position, head);
  std::printf("the head in the stereo frame: %.4f %.4f %.4f m; vergence %.4f %.4f rad\n", s.x(), s.y(), s.z(), st.position[2], st.position[3]);
  EXPECT_NEAR(s.y(), 0.0, 1e-3);
  EXPECT_NEAR(s.z(), 0.0, 1e-3);
  EXPECT_NEAR(st.position[3], std::atan((hc.baseline / 2) / s.x()), 1e-4);
  EXPECT_NEAR(st.position[2], -st.position[3], 1e-4);
}

}  // namespace
}  // namespace gazelab
