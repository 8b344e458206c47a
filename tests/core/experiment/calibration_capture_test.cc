#include "experiment/calibration_capture.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "calibration/capture_folder.h"
#include "calibration/robot_marker.h"
#include "calibration/stereo_calibration.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::string freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_sim_capture_" + name);
  fs::remove_all(dir);
  return dir.string();
}

Pose truthPose(const cv::FileStorage& fs, const char* key) {
  cv::Mat m;
  fs[key] >> m;
  Pose p = Pose::Identity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.matrix()(i, j) = m.at<double>(i, j);
  return p;
}

CameraModel truthCamera(const cv::FileStorage& fs, const std::string& prefix, int width, int height) {
  cv::Mat K, D;
  fs[prefix + "camera_matrix"] >> K;
  fs[prefix + "distortion_coefficients"] >> D;
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = K.at<double>(0, 0);
  c.fy = K.at<double>(1, 1);
  c.cx = K.at<double>(0, 2);
  c.cy = K.at<double>(1, 2);
  c.k1 = D.at<double>(0);
  c.k2 = D.at<double>(1);
  c.p1 = D.at<double>(2);
  c.p2 = D.at<double>(3);
  c.k3 = D.at<double>(4);
  return c;
}

double angleDeg(const Pose& a, const Pose& b) { return rad2deg(Eigen::AngleAxisd((a * b.inverse()).linear()).angle()); }

// The active head's pair captured on disk as an operator would, read back as a capture folder
// and calibrated: the pair's pose within 0.1 degree and 2 mm of the simulator's (as from views
// taken in memory, stereo_calibration_test).
TEST(CalibrationCapture, StereoCaptureCalibratesThePair) {
  SimCaptureOptions o;
  o.kind = CaptureKind::Stereo;
  o.out_dir = freshFolder("stereo");
  o.views = 20;
  o.seed = 4;
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const SimCaptureSummary s = captureSimulated(lab, o);
  EXPECT_EQ(s.views, 20);
  EXPECT_THROW(captureSimulated(lab, o), std::runtime_error);  // never over a capture
  const BoardSpec board = BoardSpec::parse("9x6", 0.04);
  const StereoFolderViews p = loadStereoViews(o.out_dir + "/left", "*", o.out_dir + "/right", "*", board);
  ASSERT_EQ(p.left.size(), 20u);
  const CameraModel l = calibrateCamera(p.left, p.image_size).camera, r = calibrateCamera(p.right, p.image_size).camera;
  const StereoCalibration st = calibrateStereo(p.left, p.right, l, r);
  cv::FileStorage truth(o.out_dir + "/truth.yaml", cv::FileStorage::READ);
  const Pose t = truthPose(truth, "right_from_left");
  const double deg = angleDeg(st.right_from_left, t), mm = 1e3 * (st.right_from_left.translation() - t.translation()).norm();
  std::printf("stereo capture: %zu pairs, rms %.3f px, %.4f deg %.3f mm from the truth\n", p.left.size(), st.rms, deg, mm);
  EXPECT_LT(deg, 0.1);
  EXPECT_LT(mm, 2.0);
}

// Baxter driven through the planned pose set with the marker in the Kinect's view: most poses
// show the marker, and the calibration from the folder comes within 2 mm and 0.2 degree.
TEST(CalibrationCapture, RobotMarkerCaptureDrivesBaxterAndCalibrates) {
  SimCaptureOptions o;
  o.kind = CaptureKind::RobotMarker;
  o.out_dir = freshFolder("robot_marker");
  o.views = 20;
  o.seed = 3;
  const SimCaptureSummary s = captureSimulated(LabConfig::load(defaultLabFilePath()), o);
  EXPECT_EQ(s.views, 20);
  EXPECT_LE(s.attempts, 40) << "the planned poses mostly show the marker";
  // Read back as `calibrate robot-marker` reads it (the whole image searched; a small marker is
  // sometimes missed there, and found in a second look where the first fit predicts it).
  const RobotMarkerFolder f = loadRobotMarkerCapture(o.out_dir, BoardSpec::parse("3x3", 0.015, true));
  ASSERT_GE(f.samples.size(), 15u);
  cv::FileStorage truth(o.out_dir + "/truth.yaml", cv::FileStorage::READ);
  const CameraModel camera = truthCamera(truth, "", 640, 480);  // as the intrinsics wizard gives it
  const RobotMarkerCalibration r = calibrateRobotMarker(camera, BoardSpec::parse("3x3", 0.015, true), f.samples);
  const Pose t = truthPose(truth, "camera_from_base");
  const double deg = angleDeg(r.camera_from_base, t), mm = 1e3 * (r.camera_from_base.translation() - t.translation()).norm();
  std::printf("robot-marker capture: %zu poses of %d tried, rms %.3f px, %.4f deg %.3f mm from the truth\n", f.samples.size(), s.attempts,
              r.rms, deg, mm);
  EXPECT_LT(deg, 0.2);
  EXPECT_LT(mm, 2.0);
}

}  // namespace
}  // namespace gazelab
