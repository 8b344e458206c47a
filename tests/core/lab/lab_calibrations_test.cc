#include "lab/lab_calibrations.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <gtest/gtest.h>

#include "analysis/session_tracking.h"
#include "calibration/zoom_lens_fit.h"
#include "lab/lab.h"
#include "recording/session_recorder.h"
#include "../mutations.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

TEST(LabCalibrations, WithoutFilesEveryValueIsTheLabFiles) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const LabCalibrations none;
  EXPECT_TRUE(none.kinectPose(lab.kinect).isApprox(cameraLookAt(lab.kinect.position, lab.kinect.look_at)));
  EXPECT_DOUBLE_EQ(none.kinectModels(lab.kinect).color.fx, lab.kinect.color.fx);
  const CameraModel c = none.activeHead(lab.active_head).camera(1, 0.4, 0.6, lab.active_head);
  EXPECT_DOUBLE_EQ(c.fx, lab.active_head.lens.fx(0.4, 0.6));
  EXPECT_EQ(c.width, lab.active_head.width);
}

// The lab's robot-marker and left zoom files replace the Kinect's pose and the left lens when the
// lab records, and the session keeps them: its tracking takes them from its calibration/ copies.
TEST(LabCalibrations, TheLabsFilesReplaceItsNominalValuesAndStayWithTheSession) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-lab-calibrations-used-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const LabConfig nominal = LabConfig::load(defaultLabFilePath());

  RobotMarkerCalibration rm;
  const Pose kinect_in_lab = poseFromXyzRpy(nominal.kinect.position + Eigen::Vector3d(0.02, -0.01, 0.015), {0.01, -0.02, 0.03}) *
                             cameraLookAt(Eigen::Vector3d::Zero(), nominal.kinect.look_at - nominal.kinect.position);
  rm.camera_from_base = kinect_in_lab.inverse();
  rm.per_sample_rms = {0.2};
  saveRobotMarkerCalibration((dir / "robot.yaml").string(), rm, {});
  ZoomLensFit zoom;
  zoom.lens = nominal.active_head.lens;
  zoom.lens.fx.k(0) += 12.0;
  zoom.lens.fy.k(0) += 11.0;
  saveZoomLensFit((dir / "zoom.yaml").string(), zoom, {{0.5, 0.5, zoom.lens.at(0.5, 0.5, 320, 240)}});

  const std::string text = testing::fileText(defaultLabFilePath()) + "\n[calibrations]\nrobot_marker = robot.yaml\nzoom_left = zoom.yaml\n";
  std::ofstream(dir / "lab.lab") << text;
  const LabConfig config = LabConfig::load((dir / "lab.lab").string());
  Lab lab(config, 5);
  EXPECT_TRUE(lab.calibrations().kinectPose(config.kinect).isApprox(kinect_in_lab, 1e-9));
  const ActiveHeadCalibration head = lab.calibrations().activeHead(config.active_head);
  EXPECT_DOUBLE_EQ(head.camera(0, 0.3, 0.5, config.active_head).fx, zoom.lens.fx(0.3, 0.5));
  EXPECT_DOUBLE_EQ(head.camera(1, 0.3, 0.5, config.active_head).fx, config.active_head.lens.fx(0.3, 0.5));
  EXPECT_FALSE(head.pair);  // no stereo file

  RecordOptions o;
  o.seconds = 0.2;
  o.out_dir = (dir / "session").string();
  ASSERT_EQ(recordSession(lab, o).status, "complete");
  EXPECT_EQ(testing::fileText(dir / "session/calibration/robot_marker.yaml"), testing::fileText(dir / "robot.yaml"));
  EXPECT_TRUE(fs::exists(dir / "session/calibration/zoom_left.yaml"));
  EXPECT_FALSE(fs::exists(dir / "session/calibration/rgbd.yaml"));

  const SessionTrackingSetup setup = sessionTrackingSetup(o.out_dir, "", "");
  EXPECT_TRUE(setup.camera_to_lab.isApprox(kinect_in_lab, 1e-9));
  EXPECT_DOUBLE_EQ(setup.head.lens[0].fx(0.2, 0.8), zoom.lens.fx(0.2, 0.8));
  EXPECT_DOUBLE_EQ(setup.head.lens[1].fx(0.2, 0.8), config.active_head.lens.fx(0.2, 0.8));
  EXPECT_DOUBLE_EQ(setup.kinect.color.fx, config.kinect.color.fx);  // no RGB-D file: the lab file's
  ASSERT_EQ(setup.calibrations.size(), 2u);
  EXPECT_EQ(setup.calibrations[0].rfind("robot_marker ", 0), 0u) << setup.calibrations[0];

  // A copy that no longer loads is refused, naming the session and the file.
  std::ofstream(dir / "session/calibration/zoom_left.yaml") << "%YAML:1.0\n---\nlens: 3\n";
  try {
    sessionTrackingSetup(o.out_dir, "", "");
    ADD_FAILURE() << "a damaged calibration copy was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("zoom_left.yaml"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A wizard's Save into the lab file: the key set (again, replacing itself), every other line as it
// was, a file that does not load refused with the lab file untouched, a shipped lab copied.
TEST(LabCalibrations, PuttingACalibrationIntoALabFileKeepsTheRestAndRefusesABadFile) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-lab-calibrations-put-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "files");
  const LabConfig nominal = LabConfig::load(defaultLabFilePath());
  RobotMarkerCalibration rm;
  rm.camera_from_base = poseFromXyzRpy({0.1, 0.2, 1.5}, {0.1, -0.2, 0.3});
  rm.per_sample_rms = {0.2};
  saveRobotMarkerCalibration((dir / "files/robot.yaml").string(), rm, {});
  rm.camera_from_base = poseFromXyzRpy({0.2, 0.2, 1.5}, {0.1, -0.2, 0.3});
  saveRobotMarkerCalibration((dir / "files/robot2.yaml").string(), rm, {});
  std::ofstream(dir / "files/bad.yaml") << "%YAML:1.0\n---\nR: 3\n";

  // The shipped lab is copied, not written.
  const std::string shipped = testing::fileText(defaultLabFilePath());
  const std::string lab_file = (dir / "lab.lab").string();
  putLabCalibration(defaultLabFilePath(), "robot_marker", (dir / "files/robot.yaml").string(), lab_file);
  EXPECT_EQ(testing::fileText(defaultLabFilePath()), shipped);
  std::string text = testing::fileText(lab_file);
  EXPECT_EQ(text.rfind(shipped, 0), 0u) << "the lab's own lines come first, unchanged";
  EXPECT_NE(text.find("\n[calibrations]\nrobot_marker = files/robot.yaml\n"), std::string::npos) << text;
  EXPECT_TRUE(loadLabCalibrations(LabConfig::load(lab_file)).kinectPose(nominal.kinect).isApprox(poseFromXyzRpy({0.1, 0.2, 1.5}, {0.1, -0.2, 0.3}).inverse()));

  // Again, with another file: one robot_marker line, the new one.
  putLabCalibration(lab_file, "robot_marker", (dir / "files/robot2.yaml").string(), lab_file);
  text = testing::fileText(lab_file);
  EXPECT_EQ(text.find("robot_marker"), text.rfind("robot_marker"));
  EXPECT_NE(text.find("robot_marker = files/robot2.yaml"), std::string::npos);

  // A file that does not load: refused with its key and the loader's words; the lab file as it was.
  try {
    putLabCalibration(lab_file, "robot_marker", (dir / "files/bad.yaml").string(), lab_file);
    ADD_FAILURE() << "a bad calibration was put into the lab file";
  } catch (const FileError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, lab_file);
    EXPECT_EQ(e.issues()[0].field, "calibrations.robot_marker");
    EXPECT_NE(e.issues()[0].message.find("bad.yaml"), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::fileText(lab_file), text);
  EXPECT_THROW(putLabCalibration(lab_file, "kinect", (dir / "files/robot.yaml").string(), lab_file), FileError);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u) << "only the lab file: no check or part file is left behind";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
