#include "calibration/calibration_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "calibration/camera_calibration.h"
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
    EXPECT_NE(m.find("bad.yaml: image_width: must be a positive whole number"), std::string::npos) << m;
    EXPECT_NE(m.find("image_height: missing required field"), std::string::npos) << m;
    EXPECT_NE(m.find("camera_matrix: must be 3x3, is 2x2"), std::string::npos) << m;
    EXPECT_NE(m.find("distortion_coefficients: must hold 4 or 5 values"), std::string::npos) << m;
    EXPECT_NE(m.find("avg_reprojection_error: must not be negative"), std::string::npos) << m;
  }
  std::ofstream(tempPath("garbage.yaml")) << "%YAML:1.0\n---\ncamera_matrix: [1, 2\n";
  EXPECT_THROW(loadCameraCalibration(tempPath("garbage.yaml")), FileError);
  EXPECT_THROW(loadCameraCalibration(tempPath("absent.yaml")), FileError);
}

}  // namespace
}  // namespace gazelab
