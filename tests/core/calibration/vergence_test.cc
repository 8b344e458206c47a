#include "calibration/vergence.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calibration/stereo_calibration.h"
#include "calibration_test_data.h"
#include "devices/samples.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {
namespace {

constexpr std::uint64_t kSeed = 4;
constexpr double kReference = -0.12;  // left joint; the right one's is +0.12

double rotationDeg(const Pose& a, const Pose& b) { return rad2deg(Eigen::AngleAxisd((a * b.inverse()).linear()).angle()); }
double shiftMm(const Pose& a, const Pose& b) { return 1e3 * (a.translation() - b.translation()).norm(); }

// A board held still 0.9 m in front of the head (before the seated participant) while one
// camera's joint sweeps `angles`.
std::vector<PlanarView> sweep(int camera, const std::vector<double>& angles) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, kSeed);
  sim.setFreeViewing(false);
  sim.headSim().zoom = {0.1, 0.1};
  const double focus = lab.active_head.focusFor(0.1, 0.9);  // focused on the board
  sim.headSim().focus = {focus, focus};
  const ActiveHeadConfig& hc = lab.active_head;
  const Pose ahead = poseFromXyzRpy(hc.position, {0, 0, hc.yaw});
  BoardPlacement board;
  board.square = 0.04;
  board.pose = ahead * bodyFromOptical() * poseFromXyzRpy({0, -0.08, 0.9}, {0.25, 0.2, 0.05}) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
  sim.setBoard(board);
  BoardSpec spec;
  spec.square = 0.04;
  std::vector<PlanarView> views;
  for (double a : angles) {
    sim.headSim().q = {0, 0, camera == 0 ? a : -kReference, camera == 1 ? a : kReference};
    ImageFrame f;
    sim.renderHeadCamera(camera, f);
    auto corners = detectBoard(f.image, spec);
    if (!corners) ADD_FAILURE() << "camera " << camera << " lost the board at " << a << " rad";
    else views.push_back({spec.objectPoints(), *corners});
  }
  return views;
}

// The pair calibrated once at the reference vergence, each axis fitted from a still board,
// then the extrinsics at 20 other vergence angles follow from the joint angles alone: within
// 0.1 degree and 2 mm of the simulator's true extrinsics. Eq. 3-5's axis (Y through the
// camera's centre) is measured beside it.
TEST(Vergence, RecalibratesTheActiveHeadPairAtTwentyAngles) {
  const testing::SimStereoViews pair = testing::simulatedHeadStereoViews(kSeed, 20, kReference);
  ASSERT_GE(pair.left.size(), 15u);
  const CameraCalibration left = calibrateCamera(pair.left, pair.size), right = calibrateCamera(pair.right, pair.size);
  const StereoCalibration stereo = calibrateStereo(pair.left, pair.right, left.camera, right.camera);

  VergenceModel fitted, seed;
  for (VergenceModel* m : {&fitted, &seed}) {
    m->reference_angle[0] = kReference;
    m->reference_angle[1] = -kReference;
    m->right_from_left_reference = stereo.right_from_left;
  }
  const std::vector<double> offsets = {-0.15, -0.08, 0.0, 0.08, 0.15};
  for (int c = 0; c < 2; ++c) {
    const double ref = c == 0 ? kReference : -kReference;
    std::vector<double> angles;
    for (double o : offsets) angles.push_back(ref + o);
    const std::vector<PlanarView> views = sweep(c, angles);
    ASSERT_EQ(views.size(), angles.size());
    const VergenceAxisFit fit = fitVergenceAxis(c == 0 ? stereo.left_camera : stereo.right_camera, views, angles, 2);
    fitted.axis[c] = fit.axis;
    std::printf("camera %d axis (%.4f %.4f %.4f) through (%.1f %.1f %.1f) mm, rms %.3f px\n", c, fit.axis.direction.x(), fit.axis.direction.y(),
                fit.axis.direction.z(), 1e3 * fit.axis.point.x(), 1e3 * fit.axis.point.y(), 1e3 * fit.axis.point.z(), fit.rms);
    EXPECT_LT(fit.rms, 0.3);
    // The simulator's joint axis (its z through its origin) in the camera's frame.
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    const Pose joint_in_camera = SimLab(lab, kSeed).activeHeadTruth().camera_in_joint[c].inverse();
    const Eigen::Vector3d true_dir = joint_in_camera.linear() * Eigen::Vector3d::UnitZ(), true_point = joint_in_camera.translation();
    EXPECT_LT(rad2deg(angleBetween(fit.axis.direction, true_dir)), 0.3);
    const Eigen::Vector3d d = fit.axis.point - true_point;
    // Within 4 mm: one board at 0.9 m fixes the axis's place along the line of sight weakly,
    // and the head's images are slightly out of focus at the board (2.9 mm measured).
    EXPECT_LT((d - d.dot(true_dir) * true_dir).norm(), 0.004) << "m from the true axis";
  }

  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, kSeed);
  double worst_rot = 0, worst_mm = 0, seed_rot = 0, seed_mm = 0;
  for (int k = 0; k < 20; ++k) {
    const double l = kReference - 0.14 + 0.28 * k / 19.0, r = -kReference + 0.1 * std::sin(1.7 * k);
    sim.headSim().q = {0, 0, l, r};
    const Pose truth = sim.activeHeadCameraPose(1).inverse() * sim.activeHeadCameraPose(0);
    worst_rot = std::max(worst_rot, rotationDeg(fitted.rightFromLeft(l, r), truth));
    worst_mm = std::max(worst_mm, shiftMm(fitted.rightFromLeft(l, r), truth));
    seed_rot = std::max(seed_rot, rotationDeg(seed.rightFromLeft(l, r), truth));
    seed_mm = std::max(seed_mm, shiftMm(seed.rightFromLeft(l, r), truth));
  }
  std::printf("vergence recalibration over 20 angle pairs: fitted axes worst %.4f deg, %.2f mm; Eq. 3-5 axes worst %.4f deg, %.2f mm\n",
              worst_rot, worst_mm, seed_rot, seed_mm);
  EXPECT_LT(worst_rot, 0.1);
  EXPECT_LT(worst_mm, 2.0);
  EXPECT_LT(worst_mm, seed_mm);  // the cameras sit off their axes: Eq. 3-5 cannot follow that
}

// With the default (Eq. 3-5) axis, turning a camera by delta turns its view by delta about
// its Y axis and leaves its centre in place; a turn there and back is the identity.
TEST(Vergence, DefaultAxisIsEquationFive) {
  const VergenceAxis axis;
  const Pose p = cameraFromReference(axis, 0.2);
  EXPECT_NEAR(rad2deg(Eigen::AngleAxisd(p.linear()).angle()), rad2deg(0.2), 1e-9);
  EXPECT_NEAR(p.translation().norm(), 0.0, 1e-12);
  // A point straight ahead moves to the camera's right (+x) when the camera turns left.
  EXPECT_GT((p * Eigen::Vector3d(0, 0, 1)).x(), 0.0);
  VergenceAxis off;
  off.point = {0, 0, -0.015};
  EXPECT_TRUE((cameraFromReference(off, 0.2) * cameraFromReference(off, -0.2)).isApprox(Pose::Identity(), 1e-12));
  EXPECT_NEAR(cameraFromReference(off, 0.2).translation().norm(), 2 * 0.015 * std::sin(0.1), 1e-12);
}

TEST(Vergence, RefusesTooFewOrTooCloseAngles) {
  const BoardSpec board;
  const PlanarView v{board.objectPoints(), std::vector<cv::Point2f>(board.objectPoints().size())};
  EXPECT_THROW(fitVergenceAxis(CameraModel(), {v, v}, {0.0, 0.2}, 0), CalibrationError);
  EXPECT_THROW(fitVergenceAxis(CameraModel(), {v, v, v}, {0.0, 0.02, 0.04}, 0), CalibrationError);
  EXPECT_THROW(fitVergenceAxis(CameraModel(), {v, v, v}, {0.0, 0.1, 0.2}, 5), CalibrationError);
}

}  // namespace
}  // namespace gazelab
