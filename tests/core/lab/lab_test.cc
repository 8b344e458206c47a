#include "lab/lab.h"

#include <filesystem>
#include <fstream>
#include <regex>

#include <unistd.h>
#include <gtest/gtest.h>

#include "config/key_value_file.h"
#include "devices/backends.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "lab/lab_calibrations.h"
#include "recording/session_reader.h"
#include "recording/session_recorder.h"
#include "../mutations.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::string labText(const std::string& section, const std::string& added) {
  const std::string text = testing::fileText(defaultLabFilePath());
  return std::regex_replace(text, std::regex("\\[" + section + "\\]\n"), "[" + section + "]\n" + added + "\n", std::regex_constants::format_first_only);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return pos == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

FileIssue onlyIssue(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    EXPECT_EQ(e.issues().size(), 1u) << e.what();
    if (!e.issues().empty()) return e.issues()[0];
  }
  ADD_FAILURE() << "accepted";
  return {};
}

// Which backends refuse depends on the build: `ros` needs roscpp at build time.
TEST(Lab, RefusesABackendThisBuildLacksOrDoesNotKnowWithLineAndKey) {
  const std::string ros = labText("robot", "backend = ros");
  const auto built = builtBackends("robot");
  if (std::find(built.begin(), built.end(), "ros") == built.end()) {
    const FileIssue i = onlyIssue([&] { LabConfig::parse(ros, "lab.lab"); });
    EXPECT_EQ(i.line, lineOf(ros, "backend = ros"));
    EXPECT_EQ(i.field, "[robot] backend");
    EXPECT_NE(i.message.find("no 'ros' robot backend (it needs roscpp at build time)"), std::string::npos) << i.message;
    EXPECT_NE(i.message.find("it has: sim, none"), std::string::npos) << i.message;
  } else {
    EXPECT_EQ(LabConfig::parse(ros, "lab.lab").robot_backend.name, "ros");
    EXPECT_EQ(backendProblem("robot", "ros"), "");
  }

  const std::string unknown = labText("kinect", "backend = kinect2");
  FileIssue i = onlyIssue([&] { LabConfig::parse(unknown, "lab.lab"); });
  EXPECT_EQ(i.line, lineOf(unknown, "backend = kinect2"));
  EXPECT_NE(i.message.find("'kinect2' is not a kinect backend"), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("this build has: sim"), std::string::npos) << i.message;
}

TEST(Lab, RefusesACalibrationFileThatDoesNotLoadWithTheLoadersMessage) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-lab-calibrations-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "rgbd.yaml") << "%YAML:1.0\n---\ncolor_fx: 525\n";
  const std::string text = labText("robot", "") + "\n[calibrations]\nrgbd = rgbd.yaml\nstereo = missing.yaml\n";
  const LabConfig lab = LabConfig::parse(text, (dir / "lab.lab").string());
  EXPECT_EQ(lab.calibrations.rgbd.path, (dir / "rgbd.yaml").string());  // relative to the lab file
  const std::vector<FileIssue> issues = labCalibrationProblems(lab);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].field, "calibrations.rgbd");
  EXPECT_EQ(issues[0].line, lineOf(text, "rgbd = rgbd.yaml"));
  EXPECT_NE(issues[0].message.find((dir / "rgbd.yaml").string()), std::string::npos);
  EXPECT_EQ(issues[1].field, "calibrations.stereo");
  EXPECT_NE(issues[1].message.find("missing.yaml"), std::string::npos) << issues[1].message;
  // The lab itself does not open with them.
  EXPECT_THROW(Lab(lab, 1), FileError);
  fs::remove_all(dir);
}

TEST(Lab, AnAllSimulatedLabRunsOnTheSimulatorsClock) {
  Lab lab(LabConfig::load(defaultLabFilePath()), 4);
  EXPECT_FALSE(lab.realtime());
  ASSERT_NE(lab.sim(), nullptr);
  ASSERT_NE(lab.kinect(), nullptr);
  const auto devices = lab.devices();
  ASSERT_EQ(devices.size(), 3u);
  for (const LabDevice& d : devices) EXPECT_EQ(d.backend, "sim") << d.name;
  for (int i = 0; i < 30; ++i) lab.advance(1.0 / 30);
  EXPECT_NEAR(toSeconds(lab.now()), 1.0, 0.011);
}

TEST(Lab, ALabWithoutAKinectRecordsItsOtherDevices) {
  LabConfig config = LabConfig::load(defaultLabFilePath());
  config.kinect.backend.name = "none";
  Lab lab(config, 2);
  EXPECT_EQ(lab.kinect(), nullptr);
  const fs::path dir = fs::temp_directory_path() / ("gazelab-lab-no-kinect-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RecordOptions o;
  o.seconds = 0.5;
  o.out_dir = dir.string();
  const RecordSummary s = recordSession(lab, o);
  EXPECT_EQ(s.status, "complete");
  EXPECT_EQ(s.kinect_frames, 0);
  EXPECT_FALSE(fs::exists(dir / "truth"));  // no simulated Kinect, so no truth of its images
  EXPECT_EQ(readCsv((dir / "streams/robot_state.csv").string()).rows.size(), 15u);
  fs::remove_all(dir);
}

#ifdef GAZELAB_HAVE_FREENECT
// With no Kinect plugged in (or no USB at all), the libfreenect backend says so and the rest of
// the lab records on, in real time.
TEST(Lab, AMissingKinectIsAStatusAndTheRestRecords) {
  LabConfig config = LabConfig::load(defaultLabFilePath());
  config.kinect.backend.name = "freenect";
  Lab lab(config, 2);
  EXPECT_TRUE(lab.realtime());
  const fs::path dir = fs::temp_directory_path() / ("gazelab-lab-missing-kinect-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RecordOptions o;
  o.seconds = 1.0;
  o.out_dir = dir.string();
  o.head_cameras = false;
  const RecordSummary s = recordSession(lab, o);
  EXPECT_EQ(s.status, "complete");
  EXPECT_EQ(s.kinect_frames, 0);
  const DeviceStatus k = lab.kinect()->status();
  EXPECT_FALSE(k.connected);
  EXPECT_TRUE(k.fault);
  EXPECT_TRUE(k.message == "no Kinect found" || k.message.find("libfreenect cannot start") == 0) << k.message;
  EXPECT_EQ(readCsv((dir / "streams/robot_state.csv").string()).rows.size(), 30u);
  EXPECT_NEAR(s.wall_seconds, 1.0, 0.5);
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace gazelab
