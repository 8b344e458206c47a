#include "calibration/camera_calibration.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "calibration_test_data.h"
#include "util/random.h"

namespace gazelab {
namespace {

using testing::openCvSampleFolder;
using testing::planarViews;

// OpenCV's published calibration of its own sample images (left_intrinsics.yml).
constexpr double kPublishedF = 535.91573396163199, kPublishedCx = 342.28315473308373, kPublishedCy = 235.57082909788173;

// On OpenCV's real images with FIX_ASPECT_RATIO, GazeLab's solver reaches an RMS no worse than
// OpenCV 4.6's calibrateCamera on the same corners, and the published intrinsics within 1 px.
// The corners are refined with the 11 px half window of OpenCV's calibration sample, which
// wrote the published file.
TEST(CameraCalibration, RealOpenCvSamplesMatchOpenCv) {
  const std::string dir = openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample images are missing (Debian package opencv-doc): " << OPENCV_SAMPLES_DIR;
  const BoardSpec board = BoardSpec::parse("9x6", 0.025);
  const FolderViews folder = loadBoardViews(dir, board, "left[0-9][0-9].jpg", 11);
  ASSERT_EQ(folder.views.size(), 13u) << "left01..left14 without left10, all with the board";
  const std::vector<PlanarView> views = planarViews(folder.views, board);

  CameraCalibrationOptions options;
  options.fix_aspect_ratio = true;
  const CameraCalibration ours = calibrateCamera(views, folder.image_size, options);

  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) {
    object.push_back(v.board);
    image.push_back(v.image);
  }
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
  std::vector<cv::Mat> rvecs, tvecs;
  const double opencv_rms = cv::calibrateCamera(object, image, folder.image_size, K, D, rvecs, tvecs, cv::CALIB_FIX_ASPECT_RATIO);

  std::printf("GazeLab: rms %.5f fx %.3f fy %.3f cx %.3f cy %.3f k1 %.5f (closed-form start fx %.1f)\n", ours.rms, ours.camera.fx,
              ours.camera.fy, ours.camera.cx, ours.camera.cy, ours.camera.k1, ours.initial.fx);
  std::printf("OpenCV:  rms %.5f fx %.3f fy %.3f cx %.3f cy %.3f k1 %.5f\n", opencv_rms, K.at<double>(0, 0), K.at<double>(1, 1),
              K.at<double>(0, 2), K.at<double>(1, 2), D.at<double>(0));
  EXPECT_LE(ours.rms, opencv_rms + 1e-6);
  EXPECT_NEAR(ours.camera.fx, kPublishedF, 1.0);
  EXPECT_NEAR(ours.camera.cx, kPublishedCx, 1.0);
  EXPECT_NEAR(ours.camera.cy, kPublishedCy, 1.0);
  EXPECT_DOUBLE_EQ(ours.camera.fx, ours.camera.fy);
  ASSERT_EQ(ours.per_view_rms.size(), 13u);
  // left02 is the one view OpenCV's own file flags (1.18 px); it stays the worst here too.
  const auto worst = std::max_element(ours.per_view_rms.begin(), ours.per_view_rms.end()) - ours.per_view_rms.begin();
  EXPECT_NE(folder.views[static_cast<size_t>(worst)].source.find("left02"), std::string::npos);
  // Standard deviations are reported and small (tenths of a pixel for cx, cy on 13 views).
  EXPECT_GT(ours.stddev[0], 0.05);
  EXPECT_LT(ours.stddev[0], 5.0);
  EXPECT_GT(ours.stddev[2], 0.05);
  EXPECT_LT(ours.stddev[2], 5.0);
}

// Exact corners of a known camera with 0.2 px noise: intrinsics within 0.5%, each within four
// of its reported standard deviations, and the RMS, fitted and held out, at the injected noise.
TEST(CameraCalibration, RecoversAKnownCameraFromNoisyCorners) {
  CameraModel truth;
  truth.fx = 612.3; truth.fy = 608.9; truth.cx = 331.7; truth.cy = 244.2;
  truth.k1 = -0.21; truth.k2 = 0.09; truth.p1 = 0.0012; truth.p2 = -0.0008; truth.k3 = -0.02;
  const BoardSpec board;
  Random rng(11);
  std::vector<PlanarView> views;
  while (views.size() < 20) {
    // Board centre anywhere in the image, tilted up to 40 degrees each way.
    const double z = rng.uniform(0.45, 0.8);
    const Pose pose = poseFromXyzRpy({rng.uniform(-0.4, 0.4) * z, rng.uniform(-0.3, 0.3) * z, z},
                                     {deg2rad(rng.uniform(-40, 40)), deg2rad(rng.uniform(-40, 40)), deg2rad(rng.uniform(-25, 25))}) *
                      poseFromXyzRpy({-0.1, -0.0625, 0}, {0, 0, 0});
    PlanarView v;
    v.board = board.objectPoints();
    bool inside = true;
    for (const auto& X : v.board) {
      const auto px = truth.project(pose * Eigen::Vector3d(X.x, X.y, 0));
      inside = inside && px && px->x() > 5 && px->x() < 635 && px->y() > 5 && px->y() < 475;
      if (px) v.image.emplace_back(static_cast<float>(px->x() + rng.normal(0, 0.2)), static_cast<float>(px->y() + rng.normal(0, 0.2)));
    }
    if (inside) views.push_back(v);
  }
  const std::vector<PlanarView> held_out(views.begin() + 15, views.end());
  views.resize(15);
  const CameraCalibration c = calibrateCamera(views, {640, 480});
  // Views left out of the fit reproject at the noise too: the intrinsics carry over.
  EXPECT_NEAR(heldOutRms(c.camera, held_out), 0.2 * std::sqrt(2.0), 0.04);
  const double est[4] = {c.camera.fx, c.camera.fy, c.camera.cx, c.camera.cy};
  const double tru[4] = {truth.fx, truth.fy, truth.cx, truth.cy};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(std::abs(est[i] - tru[i]) / tru[i], 0.005) << "parameter " << i;
    EXPECT_LT(std::abs(est[i] - tru[i]), 4 * c.stddev[static_cast<size_t>(i)]) << "parameter " << i << " sd " << c.stddev[static_cast<size_t>(i)];
  }
  EXPECT_NEAR(c.camera.k1, truth.k1, 0.02);
  EXPECT_NEAR(c.rms, 0.2 * std::sqrt(2.0), 0.04);  // 2D error of 0.2 px per axis, less the fitted share
}

// Boards posed in the simulated lab and found by OpenCV in the Kinect's rendered colour
// images, then given 0.2 px of extra corner noise: the true intrinsics within 0.5%.
TEST(CameraCalibration, RecoversTheSimulatedKinectFromItsImages) {
  testing::SimBoardViews sim = testing::simulatedKinectBoardViews(21, 25);
  ASSERT_GE(sim.views.size(), 20u);
  Random rng(5);
  for (auto& v : sim.views)
    for (auto& p : v.image) p += cv::Point2f(static_cast<float>(rng.normal(0, 0.2)), static_cast<float>(rng.normal(0, 0.2)));
  const CameraCalibration c = calibrateCamera(sim.views, sim.size);
  std::printf("sim Kinect: true fx %.2f fy %.2f cx %.2f cy %.2f, estimated %.2f %.2f %.2f %.2f, rms %.3f\n", sim.truth.fx, sim.truth.fy,
              sim.truth.cx, sim.truth.cy, c.camera.fx, c.camera.fy, c.camera.cx, c.camera.cy, c.rms);
  std::printf("  true k %.4f %.4f %.5f %.5f %.4f, estimated %.4f %.4f %.5f %.5f %.4f; sd cx %.2f cy %.2f; %zu views\n", sim.truth.k1,
              sim.truth.k2, sim.truth.p1, sim.truth.p2, sim.truth.k3, c.camera.k1, c.camera.k2, c.camera.p1, c.camera.p2, c.camera.k3,
              c.stddev[2], c.stddev[3], sim.views.size());
  EXPECT_LT(std::abs(c.camera.fx / sim.truth.fx - 1), 0.005);
  EXPECT_LT(std::abs(c.camera.fy / sim.truth.fy - 1), 0.005);
  EXPECT_LT(std::abs(c.camera.cx / sim.truth.cx - 1), 0.005);
  EXPECT_LT(std::abs(c.camera.cy / sim.truth.cy - 1), 0.005);
  // The lens as a whole: over the part of the image the boards covered, the estimated and the
  // true model put a ray within 2 px of each other (of which the principal point's own
  // uncertainty, about 0.9 px here, is most).
  double worst = 0;
  for (double x = -0.45; x <= 0.451; x += 0.05)
    for (double y = -0.33; y <= 0.331; y += 0.05)
      worst = std::max(worst, (c.camera.distortNormalized({x, y}) - sim.truth.distortNormalized({x, y})).norm());
  std::printf("worst pixel difference %.2f\n", worst);
  EXPECT_LT(worst, 2.0) << "pixels";
}

TEST(CameraCalibration, RefusesTooFewAndParallelViews) {
  const BoardSpec board;
  CameraModel cam;
  auto view = [&](const Pose& pose) {
    PlanarView v{board.objectPoints(), {}};
    for (const auto& X : v.board) {
      const Eigen::Vector2d px = *cam.project(pose * Eigen::Vector3d(X.x, X.y, 0));
      v.image.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
    }
    return v;
  };
  const Pose tilted = poseFromXyzRpy({-0.1, -0.06, 0.6}, {0.3, 0.2, 0});
  std::vector<PlanarView> two = {view(tilted), view(tilted * poseFromXyzRpy({0.01, 0, 0}, {0, 0.3, 0}))};
  try {
    calibrateCamera(two, {640, 480});
    ADD_FAILURE() << "two views were accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 views"), std::string::npos) << e.what();
  }
  // The board moved and turned within its own plane only: every view parallel (§5's remark).
  std::vector<PlanarView> parallel;
  for (int i = 0; i < 6; ++i)
    parallel.push_back(view(poseFromXyzRpy({-0.1 + 0.02 * i, -0.06, 0.5 + 0.05 * i}, {0.25, 0.1, 0}) * poseFromXyzRpy({0, 0, 0}, {0, 0, 0.1 * i})));
  try {
    calibrateCamera(parallel, {640, 480});
    ADD_FAILURE() << "parallel views were accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("same orientation"), std::string::npos) << e.what();
  }
}

TEST(CameraCalibration, ProgressIsReportedAndCanStopTheSolve) {
  testing::SimBoardViews sim = testing::simulatedKinectBoardViews(3, 6);
  ASSERT_GE(sim.views.size(), 4u);
  int calls = 0;
  CameraCalibrationOptions options;
  options.progress = [&](int, double) { return ++calls < 2; };
  EXPECT_THROW(calibrateCamera(sim.views, sim.size, options), CalibrationError);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace gazelab
