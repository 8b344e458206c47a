#include "calibration/calibration_file.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "../mutations.h"

#include "calibration/camera_calibration.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/robot_marker.h"
#include "calibration/stereo_calibration.h"
#include "calibration/zoom_lens_fit.h"
#include "calibration_test_data.h"
#include "config/key_value_file.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) { return (fs::temp_directory_path() / ("gazelab_calfile_" + name)).string(); }

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The file OpenCV's own calibration sample wrote reads back with its numbers.
TEST(CalibrationFile, ReadsOpenCvsOwnCalibrationFile) {
  const std::string dir = testing::openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample data is missing (Debian package opencv-doc)";
  const CameraFile f = loadCameraCalibration(dir + "/left_intrinsics.yml");
  EXPECT_EQ(f.camera.width, 640);
  EXPECT_EQ(f.camera.height, 480);
  EXPECT_DOUBLE_EQ(f.camera.fx, 5.3591573396163199e+02);
  EXPECT_DOUBLE_EQ(f.camera.cy, 2.3557082909788173e+02);
  EXPECT_DOUBLE_EQ(f.camera.k3, 2.3839153080878486e-01);
  EXPECT_NEAR(f.avg_reprojection_error, 0.3926, 1e-4);
  EXPECT_EQ(f.per_view_reprojection_errors.size(), 13u);
}

TEST(CalibrationFile, SavesWhatItLoadsAndExportsRosCameraInfo) {
  CameraCalibration c;
  c.camera.width = 640;
  c.camera.height = 480;
  c.camera.fx = 530.5; c.camera.fy = 531.25; c.camera.cx = 320.125; c.camera.cy = 241.5;
  c.camera.k1 = -0.25; c.camera.k2 = 0.1; c.camera.p1 = 0.001; c.camera.p2 = -0.002; c.camera.k3 = 0.05;
  c.rms = 0.31;
  c.per_view_rms = {0.3, 0.25, 0.4};
  const std::string path = tempPath("roundtrip.yaml");
  saveCameraCalibration(path, c, {"9x6, 0.025 m", "fix_aspect_ratio", {"a.png", "b.png", "c.png"}});
  EXPECT_FALSE(fs::exists(path + ".part"));
  const CameraFile back = loadCameraCalibration(path);
  EXPECT_DOUBLE_EQ(back.camera.fx, c.camera.fx);
  EXPECT_DOUBLE_EQ(back.camera.fy, c.camera.fy);
  EXPECT_DOUBLE_EQ(back.camera.cx, c.camera.cx);
  EXPECT_DOUBLE_EQ(back.camera.p2, c.camera.p2);
  EXPECT_DOUBLE_EQ(back.camera.k3, c.camera.k3);
  EXPECT_DOUBLE_EQ(back.avg_reprojection_error, 0.31);
  EXPECT_EQ(back.per_view_reprojection_errors.size(), 3u);
  const std::string text = readAll(path);
  for (const char* key : {"image_width", "image_height", "camera_matrix", "distortion_coefficients", "avg_reprojection_error",
                          "per_view_reprojection_errors"})
    EXPECT_NE(text.find(key), std::string::npos) << key;

  const std::string ros = tempPath("camera_info.yaml");
  exportRosCameraInfo(ros, c.camera, "kinect_rgb");
  const std::string r = readAll(ros);
  EXPECT_NE(r.find("camera_name: kinect_rgb"), std::string::npos);
  EXPECT_NE(r.find("distortion_model: plumb_bob"), std::string::npos);
  EXPECT_NE(r.find("data: [530.5, 0, 320.125, 0, 531.25, 241.5, 0, 0, 1]"), std::string::npos) << r;
  EXPECT_NE(r.find("projection_matrix"), std::string::npos);
}

// Every bad field is named, all at once; nothing half-read is returned.
TEST(CalibrationFile, RefusesBadFilesNamingTheField) {
  const std::string path = tempPath("bad.yaml");
  std::ofstream(path) << "%YAML:1.0\n---\nimage_width: -640\n"
                         "camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 1., 0., 0., 1. ]\n"
                         "distortion_coefficients: !!opencv-matrix\n   rows: 8\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0., 0., 0., 0., 0., 0. ]\n"
                         "avg_reprojection_error: -1.0\n";
  try {
    loadCameraCalibration(path);
    ADD_FAILURE() << "a bad file was accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml: image_width: must be a whole number of pixels, 1..16384"), std::string::npos) << m;
    EXPECT_NE(m.find("image_height: missing required field"), std::string::npos) << m;
    EXPECT_NE(m.find("camera_matrix: must be 3x3, is 2x2"), std::string::npos) << m;
    EXPECT_NE(m.find("distortion_coefficients: must hold 4 or 5 values"), std::string::npos) << m;
    EXPECT_NE(m.find("avg_reprojection_error: must not be negative"), std::string::npos) << m;
  }
  // Found by the fuzzer: a cut "cols:" made OpenCV allocate 48 GB for the matrix.
  std::ofstream(tempPath("cut_cols.yaml")) << "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: ;\n"
                                              "   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n";
  try {
    loadCameraCalibration(tempPath("cut_cols.yaml"));
    ADD_FAILURE() << "a matrix without its cols was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cut_cols.yaml: camera_matrix: must be an opencv-matrix"), std::string::npos) << e.what();
  }
  std::ofstream(tempPath("huge.yaml")) << "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n"
                                          "   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n";
  EXPECT_THROW(loadCameraCalibration(tempPath("huge.yaml")), FileError);
  std::ofstream(tempPath("garbage.yaml")) << "%YAML:1.0\n---\ncamera_matrix: [1, 2\n";
  EXPECT_THROW(loadCameraCalibration(tempPath("garbage.yaml")), FileError);
  EXPECT_THROW(loadCameraCalibration(tempPath("absent.yaml")), FileError);
}

CameraModel someCamera(int width, int height, double f) {
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = f;
  c.fy = 1.01 * f;
  c.cx = width / 2.0 + 3.5;
  c.cy = height / 2.0 - 2.25;
  c.k1 = 0.11;
  c.k2 = -0.2;
  c.p1 = 0.001;
  c.p2 = -0.002;
  c.k3 = 0.05;
  return c;
}

void expectSameCamera(const CameraModel& a, const CameraModel& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  for (auto [x, y] : {std::pair{a.fx, b.fx}, {a.fy, b.fy}, {a.cx, b.cx}, {a.cy, b.cy}, {a.k1, b.k1}, {a.k2, b.k2}, {a.p1, b.p1}, {a.p2, b.p2}, {a.k3, b.k3}})
    EXPECT_DOUBLE_EQ(x, y);
}

void expectSamePose(const Pose& a, const Pose& b) { EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-12); }

StereoCalibration exampleStereo() {
  StereoCalibration st;
  st.left_camera = someCamera(320, 240, 400);
  st.right_camera = someCamera(320, 240, 410);
  st.right_from_left = poseFromXyzRpy({-0.3, 0.01, 0.02}, {0.01, -0.24, 0.005});
  st.rms = 0.3;
  st.per_view_rms = {0.2, 0.4};
  st.rotation_sd_deg = 0.1;
  st.translation_sd_m = 0.0007;
  return st;
}

ZoomLensFit exampleZoomFit() {
  ZoomLensFit zf;
  zf.lens.fx.k << 300, 900, 20, 300, -10, 15;
  zf.lens.k1.k << -0.25, 0.2, 0.01, -0.05, 0, 0;
  zf.leave_one_out_fx = {0.01};
  return zf;
}

FocusTable exampleFocusTable() {
  FocusTable table;
  table.distance = 1.2;
  table.a = 0.73;
  table.b = -0.05;
  table.zoom = {0, 1};
  table.sharpest = {std::nullopt, 0.68};
  return table;
}

RobotMarkerCalibration exampleRobotMarker() {
  RobotMarkerCalibration rm;
  rm.camera_from_base = poseFromXyzRpy({0.1, 0.4, -0.1}, {2.1, -0.1, 1.5});
  rm.hand_from_marker = poseFromXyzRpy({-0.015, 0.105, 0}, {0, 0, -1.57});
  rm.marker_centre_in_hand = {0.0, 0.12, 0.01};
  rm.rms = 0.15;
  rm.per_sample_rms = {0.1, 0.2, 0.15};
  return rm;
}

// The stereo, RGB-D, zoom-lens and robot–marker files read back with every value they were
// saved with.
TEST(CalibrationFile, EveryResultFileReadsBack) {
  const StereoCalibration st = exampleStereo();
  saveStereoCalibration(tempPath("stereo.yaml"), st, {});
  const StereoCalibration st2 = loadStereoCalibration(tempPath("stereo.yaml"));
  expectSameCamera(st2.left_camera, st.left_camera);
  expectSameCamera(st2.right_camera, st.right_camera);
  expectSamePose(st2.right_from_left, st.right_from_left);
  EXPECT_EQ(st2.per_view_rms, st.per_view_rms);
  EXPECT_DOUBLE_EQ(st2.translation_sd_m, 0.0007);

  RgbdCalibration rg;
  rg.color = someCamera(640, 480, 525);
  rg.depth = someCamera(64, 48, 58);
  rg.depth_to_color = poseFromXyzRpy({0.025, 0.001, -0.002}, {0.002, 0.003, -0.001});
  rg.disparity.c0 = 3.1;
  rg.disparity.c1 = -0.0029;
  rg.disparity.alpha0 = 1.2;
  rg.disparity.alpha1 = 0.0031;
  rg.disparity.distortion = cv::Mat(48, 64, CV_32F, cv::Scalar(0.5f));
  rg.disparity.distortion.at<float>(7, 9) = -1.25f;
  rg.color_rms = 0.1;
  saveRgbdCalibration(tempPath("rgbd.yaml"), rg, {});
  const RgbdCalibration rg2 = loadRgbdCalibration(tempPath("rgbd.yaml"));
  expectSameCamera(rg2.color, rg.color);
  expectSameCamera(rg2.depth, rg.depth);
  expectSamePose(rg2.depth_to_color, rg.depth_to_color);
  EXPECT_DOUBLE_EQ(rg2.disparity.c1, -0.0029);
  EXPECT_DOUBLE_EQ(rg2.disparity.alpha1, 0.0031);
  EXPECT_FLOAT_EQ(rg2.disparity.spatial(9, 7), -1.25f);
  EXPECT_FLOAT_EQ(rg2.disparity.spatial(0, 0), 0.5f);
  expectSameCamera(loadCameraCalibration(tempPath("rgbd.yaml")).camera, rg.color);

  const ZoomLensFit zf = exampleZoomFit();
  const FocusTable table = exampleFocusTable();
  saveZoomLensFit(tempPath("zoom.yaml"), zf, {{0.5, 0.7, someCamera(320, 240, 800)}}, table);
  const ZoomLensFile zf2 = loadZoomLensFit(tempPath("zoom.yaml"));
  EXPECT_EQ(zf2.lens.fx.k, zf.lens.fx.k);
  EXPECT_EQ(zf2.lens.k1.k, zf.lens.k1.k);
  ASSERT_TRUE(zf2.focus_table.has_value());
  EXPECT_DOUBLE_EQ(zf2.focus_table->focusAt(0.5), table.focusAt(0.5));
  EXPECT_FALSE(zf2.focus_table->sharpest[0].has_value());
  EXPECT_DOUBLE_EQ(*zf2.focus_table->sharpest[1], 0.68);

  const RobotMarkerCalibration rm = exampleRobotMarker();
  saveRobotMarkerCalibration(tempPath("robot.yaml"), rm, {});
  const RobotMarkerCalibration rm2 = loadRobotMarkerCalibration(tempPath("robot.yaml"));
  expectSamePose(rm2.camera_from_base, rm.camera_from_base);
  expectSamePose(rm2.hand_from_marker, rm.hand_from_marker);
  EXPECT_EQ(rm2.marker_centre_in_hand, rm.marker_centre_in_hand);
  EXPECT_EQ(rm2.per_sample_rms, rm.per_sample_rms);
}

// A rotation that is not one, a translation of two values, a missing field, a disparity model
// that cannot be and a Ddelta of another size: each named with its field.
TEST(CalibrationFile, ResultFilesRefuseBadFieldsNamingThem) {
  const std::string robot = tempPath("bad_robot.yaml");
  std::ofstream(robot) << "%YAML:1.0\n---\n"
                          "R_camera_from_base: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 2., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
                          "T_camera_from_base: !!opencv-matrix\n   rows: 2\n   cols: 1\n   dt: d\n   data: [ 0.1, 0.2 ]\n"
                          "R_hand_from_marker: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ -1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
                          "T_hand_from_marker: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0. ]\n";
  try {
    loadRobotMarkerCalibration(robot);
    ADD_FAILURE() << "a bad file was accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_robot.yaml: R_camera_from_base: is not a rotation matrix"), std::string::npos) << m;
    EXPECT_NE(m.find("T_camera_from_base: must hold 3 values"), std::string::npos) << m;
    EXPECT_NE(m.find("R_hand_from_marker: is not a rotation matrix"), std::string::npos) << m;  // a reflection
    EXPECT_NE(m.find("marker_centre_in_hand: missing required field"), std::string::npos) << m;
  }
  RgbdCalibration rg;
  rg.color = someCamera(640, 480, 525);
  rg.depth = someCamera(64, 48, 58);
  rg.disparity.c1 = 0;
  rg.disparity.distortion = cv::Mat(10, 10, CV_32F, cv::Scalar(0));
  saveRgbdCalibration(tempPath("bad_rgbd.yaml"), rg, {});
  try {
    loadRgbdCalibration(tempPath("bad_rgbd.yaml"));
    ADD_FAILURE() << "a bad file was accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("disparity_c1: must not be 0"), std::string::npos) << m;
    EXPECT_NE(m.find("disparity_distortion: must be the depth image's size, 64x48, is 10x10"), std::string::npos) << m;
  }
  EXPECT_THROW(loadStereoCalibration(tempPath("bad_rgbd.yaml")), FileError);  // no M1 D1 M2 D2
  EXPECT_THROW(loadZoomLensFit(robot), FileError);
}

// A thousand seeded mutations each of a camera, an RGB-D, a stereo, a zoom-lens and a
// robot-marker file: each is loaded or refused naming the file, none crashes or hangs.
TEST(CalibrationFile, SurvivesAThousandMutationsOfEachFileNamingIt) {
  CameraCalibration cc;
  cc.camera = someCamera(640, 480, 525);
  cc.rms = 0.2;
  cc.per_view_rms = {0.1, 0.2, 0.3};
  saveCameraCalibration(tempPath("good_camera.yaml"), cc, {});
  RgbdCalibration rg;
  rg.color = someCamera(640, 480, 525);
  rg.depth = someCamera(32, 24, 29);
  rg.depth_to_color = poseFromXyzRpy({0.025, 0.001, -0.002}, {0.002, 0.003, -0.001});
  rg.disparity.distortion = cv::Mat(24, 32, CV_32F, cv::Scalar(0.5f));
  saveRgbdCalibration(tempPath("good_rgbd.yaml"), rg, {});
  saveStereoCalibration(tempPath("good_stereo.yaml"), exampleStereo(), {});
  saveZoomLensFit(tempPath("good_zoom.yaml"), exampleZoomFit(), {{0.5, 0.7, someCamera(320, 240, 800)}}, exampleFocusTable());
  saveRobotMarkerCalibration(tempPath("good_robot.yaml"), exampleRobotMarker(), {});
  const std::pair<const char*, std::function<void(const std::string&)>> kinds[] = {
      {"camera", [](const std::string& f) { loadCameraCalibration(f); }},
      {"rgbd", [](const std::string& f) { loadRgbdCalibration(f); }},
      {"stereo", [](const std::string& f) { loadStereoCalibration(f); }},
      {"zoom", [](const std::string& f) { loadZoomLensFit(f); }},
      {"robot", [](const std::string& f) { loadRobotMarkerCalibration(f); }}};
  std::uint64_t seed = 31;
  for (const auto& [kind, load] : kinds) {
    const std::string good = testing::fileText(tempPath(std::string("good_") + kind + ".yaml"));
    const auto c = testing::runMutations(good, tempPath(std::string("mutant_") + kind + ".yaml"), 1000, seed++, load);
    std::printf("%s file mutations: %d tried, %d refused naming the file, %d accepted\n", kind, c.tried, c.refused, c.accepted);
    EXPECT_GT(c.refused, 300) << kind;
  }
}

}  // namespace
}  // namespace gazelab
