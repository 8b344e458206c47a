#include "calibration/rgbd_calibration.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "calibration/rgbd_calibration_check.h"
#include "calibration_test_data.h"
#include "util/random.h"

namespace gazelab {
namespace {

RgbdCalibrationOptions factoryStart(const LabConfig& lab) {
  RgbdCalibrationOptions o;
  o.depth_start = lab.kinect.depth;
  o.depth_to_color_start = poseFromXyzRpy(lab.kinect.depth_to_color_translation, {0, 0, 0});
  o.disparity_start = lab.kinect.disparity;
  return o;
}

// Herrera's calibration from the simulated Kinect's colour images and raw disparity: c0, c1
// within 0.5%, and the corrected disparity's residual within 1.1x of what the simulator injects
// (its noise and the rounding to whole units), lower than without Ddelta. The depth-to-colour
// pose comes within 0.3 degree and 2 mm here (0.19 deg, 1.3 mm), not yet the 0.1 degree and
// 1 mm issue 3 asks: planes alone hold the depth camera's principal point weakly (1.7 px off
// here); the IR corners of the next test hold it.
TEST(RgbdCalibration, RecoversTheSimulatedKinect) {
  const testing::SimBoardViews sim = testing::simulatedKinectBoardViews(12, 30);
  ASSERT_GE(sim.views.size(), 25u);
  std::vector<RgbdView> views;
  for (size_t i = 0; i < sim.views.size(); ++i) views.push_back({sim.views[i], sim.disparity[i], {}});
  const RgbdCalibration r = calibrateRgbd(views, {640, 480}, factoryStart(sim.lab));
  const KinectTruth& t = sim.kinect;
  const Pose err = r.depth_to_color * t.depth_to_color.inverse();
  const double deg = rad2deg(Eigen::AngleAxisd(err.linear()).angle());
  const double mm = 1e3 * (r.depth_to_color.translation() - t.depth_to_color.translation()).norm();
  const double start_mm = 1e3 * (r.depth_to_color_start.translation() - t.depth_to_color.translation()).norm();
  const double injected = std::sqrt(t.noise_disparity * t.noise_disparity + 1.0 / 12.0);
  std::printf("RGB-D over %zu views, %zu disparity samples:\n", views.size(), r.disparity_samples);
  std::printf("  c0 %.5f (true %.5f)  c1 %.7f (true %.7f)  alpha1 %.5f (true %.5f)\n", r.disparity.c0, t.disparity.c0, r.disparity.c1,
              t.disparity.c1, r.disparity.alpha1, t.disparity.alpha1);
  std::printf("  depth fx %.2f (true %.2f) cx %.2f (true %.2f); colour fx %.2f (true %.2f), rms %.3f px\n", r.depth.fx, t.depth.fx, r.depth.cx,
              t.depth.cx, r.color.fx, t.color.fx, r.color_rms);
  std::printf("  colour cx %.2f (true %.2f) cy %.2f (true %.2f) k1 %.4f (true %.4f)\n", r.color.cx, t.color.cx, r.color.cy, t.color.cy, r.color.k1, t.color.k1);
  std::printf("  depth-to-colour %.4f deg %.3f mm (plane start %.3f mm)\n", deg, mm, start_mm);
  std::printf("  disparity residual %.3f kdu before Ddelta, %.3f after; injected %.3f; correlation f %.2f\n", r.disparity_rms_before, r.disparity_rms,
              injected, r.disparity_correlation);
  EXPECT_LT(std::abs(r.disparity.c0 / t.disparity.c0 - 1), 0.005);
  EXPECT_LT(std::abs(r.disparity.c1 / t.disparity.c1 - 1), 0.005);
  EXPECT_LT(deg, 0.3);
  EXPECT_LT(mm, 2.0);
  EXPECT_LT(mm, start_mm);
  EXPECT_LT(r.disparity_rms, 1.1 * injected);
  EXPECT_LT(r.disparity_rms, r.disparity_rms_before);
}

// The Kinect's high-resolution colour mode (1280x1024) with a real Kinect's disparity noise,
// correlated across and along the columns, and 3% of readings missing in clumps
// (resources/labs/kinect-high-res.lab): the correlation is measured (f 3.94 here; the same
// views with white noise give 1.00), the result is plausible, and c0, c1 and the pose come
// within the figures above.
TEST(RgbdCalibration, TheHighResolutionKinectWithARealKinectsNoise) {
  const testing::SimBoardViews sim = testing::simulatedKinectBoardViews(5, 16, false, resourceDirectory() + "/labs/kinect-high-res.lab");
  ASSERT_EQ(sim.size, cv::Size(1280, 1024));
  ASSERT_GE(sim.views.size(), 14u);
  size_t missing = 0;
  for (const cv::Mat& d : sim.disparity) missing += static_cast<size_t>(cv::countNonZero(d == KinectDisparityModel::kInvalid));
  std::vector<RgbdView> views;
  for (size_t i = 0; i < sim.views.size(); ++i) views.push_back({sim.views[i], sim.disparity[i], {}});
  const RgbdCalibration r = calibrateRgbd(views, sim.size, factoryStart(sim.lab));
  const KinectTruth& t = sim.kinect;
  const double deg = rad2deg(Eigen::AngleAxisd((r.depth_to_color * t.depth_to_color.inverse()).linear()).angle());
  const double mm = 1e3 * (r.depth_to_color.translation() - t.depth_to_color.translation()).norm();
  std::printf("high resolution, %zu views: c0 %.5f (true %.5f) c1 %.7f (true %.7f); pose %.3f deg %.3f mm; residual %.3f; correlation f %.2f;"
              " %.1f%% of the disparity pixels without a reading\n",
              views.size(), r.disparity.c0, t.disparity.c0, r.disparity.c1, t.disparity.c1, deg, mm, r.disparity_rms, r.disparity_correlation,
              100.0 * static_cast<double>(missing) / static_cast<double>(sim.disparity.size() * 640 * 480));
  EXPECT_GT(r.disparity_correlation, 2.0);
  EXPECT_TRUE(rgbdSuspicions(r).empty());
  EXPECT_LT(std::abs(r.disparity.c0 / t.disparity.c0 - 1), 0.005);
  EXPECT_LT(std::abs(r.disparity.c1 / t.disparity.c1 - 1), 0.005);
  EXPECT_LT(deg, 0.3);
  EXPECT_LT(mm, 2.0);
}

// With the board's corners also found in the IR image (the depth camera's own view, in the
// views where the IR image shows the whole board), the depth camera's intrinsics and its pose
// come from the corners of both cameras, and the disparity model is fitted on them. With 0.2 px
// of noise on every corner: c0 and c1 within 0.5%, the depth-to-colour pose within 0.1 degree and
// 1 mm (issue 3's figures; 0.062 deg and 0.19 mm here), the residual within 1.1x the injected noise.
TEST(RgbdCalibration, WithIrCornersMeetsThePoseAccuracy) {
  const testing::SimBoardViews sim = testing::simulatedKinectBoardViews(12, 30, true);
  Random rng(8);
  auto noisy = [&](PlanarView v) {
    for (auto& p : v.image) p += cv::Point2f(static_cast<float>(rng.normal(0, 0.2)), static_cast<float>(rng.normal(0, 0.2)));
    return v;
  };
  std::vector<RgbdView> views;
  for (size_t i = 0; i < sim.views.size(); ++i)
    views.push_back({noisy(sim.views[i]), sim.disparity[i], sim.ir[i].board.empty() ? PlanarView{} : noisy(sim.ir[i])});
  ASSERT_GE(views.size(), 20u);
  const RgbdCalibration r = calibrateRgbd(views, {640, 480}, factoryStart(sim.lab));
  const KinectTruth& t = sim.kinect;
  const Pose err = r.depth_to_color * t.depth_to_color.inverse();
  const double deg = rad2deg(Eigen::AngleAxisd(err.linear()).angle());
  const double mm = 1e3 * (r.depth_to_color.translation() - t.depth_to_color.translation()).norm();
  std::printf("RGB-D with IR corners, %zu views: c0 %.5f (true %.5f) c1 %.7f (true %.7f); depth fx %.2f (true %.2f) cx %.2f (true %.2f);"
              " IR rms %.3f px; pose %.4f deg %.3f mm; disparity residual %.3f\n",
              views.size(), r.disparity.c0, t.disparity.c0, r.disparity.c1, t.disparity.c1, r.depth.fx, t.depth.fx, r.depth.cx, t.depth.cx,
              r.ir_rms, deg, mm, r.disparity_rms);
  EXPECT_LT(std::abs(r.disparity.c0 / t.disparity.c0 - 1), 0.005);
  EXPECT_LT(std::abs(r.disparity.c1 / t.disparity.c1 - 1), 0.005);
  EXPECT_LT(deg, 0.1);
  EXPECT_LT(mm, 1.0);
  EXPECT_LT(r.disparity_rms, 1.1 * std::sqrt(t.noise_disparity * t.noise_disparity + 1.0 / 12.0));
}

TEST(RgbdCalibration, RefusesFewViewsAndWrongDisparityImages) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const BoardSpec b;
  RgbdView v{{b.objectPoints(), std::vector<cv::Point2f>(b.objectPoints().size())}, cv::Mat(480, 640, CV_16UC1, cv::Scalar(2047))};
  EXPECT_THROW(calibrateRgbd({v, v, v}, {640, 480}, factoryStart(lab)), CalibrationError);
  RgbdView wrong = v;
  wrong.disparity = cv::Mat(240, 320, CV_16UC1);
  try {
    calibrateRgbd({v, v, v, wrong}, {640, 480}, factoryStart(lab));
    ADD_FAILURE() << "a 320x240 disparity image was accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("view 4"), std::string::npos) << e.what();
  }
  wrong.disparity = cv::Mat(480, 640, CV_8UC1);
  EXPECT_THROW(calibrateRgbd({v, v, v, wrong}, {640, 480}, factoryStart(lab)), CalibrationError);
}

}  // namespace
}  // namespace gazelab
