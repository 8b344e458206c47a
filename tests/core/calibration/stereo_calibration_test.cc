#include "calibration/stereo_calibration.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "calibration/capture_folder.h"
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

// OpenCV's real stereo samples (left01..14.jpg, right01..14.jpg): from the same corners and the
// same per-camera starts, GazeLab's joint refinement fits no worse than OpenCV 4.6's
// stereoCalibrate (intrinsics refined too), and the two agree on the pair's pose.
TEST(StereoCalibration, MatchesOpenCvOnItsRealStereoSamples) {
  const std::string dir = testing::openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample data is missing (Debian package opencv-doc)";
  const StereoFolderViews p = loadStereoViews(dir, "left[0-9]*.jpg", dir, "right[0-9]*.jpg", BoardSpec::parse("9x6", 0.025));
  ASSERT_GE(p.left.size(), 10u);
  const CameraModel l = calibrateCamera(p.left, p.image_size).camera, r = calibrateCamera(p.right, p.image_size).camera;
  const StereoCalibration ours = calibrateStereo(p.left, p.right, l, r);

  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> il, ir;
  for (size_t i = 0; i < p.left.size(); ++i) {
    object.push_back(p.left[i].board);
    il.push_back(p.left[i].image);
    ir.push_back(p.right[i].image);
  }
  auto K = [](const CameraModel& c) { return cv::Mat((cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1)); };
  auto D = [](const CameraModel& c) { return cv::Mat((cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3)); };
  cv::Mat K1 = K(l), D1 = D(l), K2 = K(r), D2 = D(r), R, T, E, F;
  const double opencv_rms = cv::stereoCalibrate(object, il, ir, K1, D1, K2, D2, p.image_size, R, T, E, F, cv::CALIB_USE_INTRINSIC_GUESS,
                                                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-10));
  Eigen::Matrix3d Re;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Re(i, j) = R.at<double>(i, j);
  const Eigen::Vector3d Te(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  const double deg = rad2deg(Eigen::AngleAxisd(ours.right_from_left.linear() * Re.transpose()).angle());
  const double mm = 1e3 * (ours.right_from_left.translation() - Te).norm();
  std::printf("OpenCV's stereo samples, %zu pairs: GazeLab RMS %.4f px, OpenCV stereoCalibrate %.4f px; poses differ by %.3f deg, %.3f mm; baseline %.2f mm\n",
              p.left.size(), ours.rms, opencv_rms, deg, mm, 1e3 * Te.norm());
  EXPECT_LE(ours.rms, opencv_rms + 1e-3);
  EXPECT_LT(deg, 0.1);
  EXPECT_LT(mm, 1.0);
}

}  // namespace
}  // namespace gazelab
