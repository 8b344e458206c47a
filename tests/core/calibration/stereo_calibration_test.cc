#include "calibration/stereo_calibration.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calibration_test_data.h"

namespace gazelab {
namespace {

// The active head's pair, each camera first calibrated from its own images, then the pair
// with both cameras' intrinsics: the true left-to-right pose within 0.1 degree and 2 mm (over
// a 0.3 m baseline, boards at 0.7-2 m), and within three of the reported standard deviations.
TEST(StereoCalibration, RecoversTheActiveHeadPairFromItsImages) {
  const testing::SimStereoViews sim = testing::simulatedHeadStereoViews(4, 20, -0.12);
  ASSERT_GE(sim.left.size(), 15u);
  const CameraCalibration left = calibrateCamera(sim.left, sim.size), right = calibrateCamera(sim.right, sim.size);
  const StereoCalibration s = calibrateStereo(sim.left, sim.right, left.camera, right.camera);
  const Pose error = s.right_from_left * sim.right_from_left_truth.inverse();
  const double angle = rad2deg(Eigen::AngleAxisd(error.linear()).angle());
  const double shift = (s.right_from_left.translation() - sim.right_from_left_truth.translation()).norm();
  std::printf("stereo: %zu pairs, rms %.3f px, rotation error %.4f deg (sd %.4f), translation error %.2f mm (sd %.2f), baseline %.1f mm\n",
              sim.left.size(), s.rms, angle, s.rotation_sd_deg, 1e3 * shift, 1e3 * s.translation_sd_m,
              1e3 * s.right_from_left.translation().norm());
  EXPECT_LT(angle, 0.1);
  EXPECT_LT(shift, 0.002);
  EXPECT_LT(angle, 3 * s.rotation_sd_deg);
  EXPECT_LT(shift, 3 * std::sqrt(3.0) * s.translation_sd_m);
  EXPECT_LT(s.rms, 0.5);
  EXPECT_GT(s.rotation_sd_deg, 0.0);
}

TEST(StereoCalibration, RefusesMismatchedAndTooFewPairs) {
  const BoardSpec board;
  const PlanarView v{board.objectPoints(), std::vector<cv::Point2f>(board.objectPoints().size())};
  CameraModel cam;
  EXPECT_THROW(calibrateStereo({v, v}, {v, v}, cam, cam), CalibrationError);
  EXPECT_THROW(calibrateStereo({v, v, v}, {v, v}, cam, cam), CalibrationError);
  PlanarView short_view = v;
  short_view.image.pop_back();
  EXPECT_THROW(calibrateStereo({v, v, v}, {v, v, short_view}, cam, cam), CalibrationError);
}

TEST(StereoCalibration, MeanRotationOfRotationsAboutOneAxis) {
  std::vector<Eigen::Matrix3d> r;
  for (double a : {0.1, 0.2, 0.3}) r.push_back(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix());
  const Eigen::Matrix3d m = meanRotation(r);
  EXPECT_NEAR(Eigen::AngleAxisd(m).angle(), 0.2, 1e-3);
  EXPECT_NEAR((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace gazelab
