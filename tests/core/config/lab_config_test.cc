#include "config/lab_config.h"

#include <fstream>
#include <regex>
#include <sstream>

#include <filesystem>
#include <unistd.h>
#include <cstdio>
#include <gtest/gtest.h>

#include "config/key_value_file.h"
#include "../mutations.h"

namespace gazelab {
namespace {

std::string defaultLabText() {
  std::ifstream in(defaultLabFilePath());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The lab text with the first line matching `pattern` replaced (or removed when empty).
std::string edit(const std::string& text, const std::string& pattern, const std::string& replacement) {
  return std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return pos == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

FileError refuse(const std::string& text) {
  try {
    LabConfig::parse(text, "bad.lab");
  } catch (const FileError& e) {
    return e;
  }
  ADD_FAILURE() << "the lab file was accepted";
  return FileError({});
}

TEST(LabConfig, DefaultLabLoads) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  EXPECT_EQ(lab.markers.size(), 5u);
  EXPECT_EQ(lab.objects.size(), 5u);  // E3 places five objects on the five markers
  EXPECT_EQ(lab.floor_spots.size(), 5u);
  EXPECT_NEAR(lab.kinect.color.fx, 525.0, 1e-9);
  EXPECT_NEAR(lab.active_head.lens.fx(0.0, 0.0), 300.0, 1e-9);
  EXPECT_EQ(lab.participant.mode, "seated");
}

TEST(LabConfig, UnknownKeyIsRefusedWithFileLineAndField) {
  std::string text = edit(defaultLabText(), "size = 0.80 1.00", "size = 0.80 1.00\nlegs = 4");
  const int line = lineOf(text, "legs = 4");
  const FileError e = refuse(text);
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].file, "bad.lab");
  EXPECT_EQ(e.issues()[0].line, line);
  EXPECT_EQ(e.issues()[0].field, "[table] legs");
  EXPECT_NE(std::string(e.what()).find("bad.lab:" + std::to_string(line) + ": [table] legs: unknown key"), std::string::npos) << e.what();
}

TEST(LabConfig, MissingFieldIsRefused) {
  const std::string text = edit(defaultLabText(), "center = 0.85 0.0 -0.18\n", "");
  const FileError e = refuse(text);
  ASSERT_EQ(e.issues().size(), 1u);
  EXPECT_EQ(e.issues()[0].field, "[table] center");
  EXPECT_EQ(e.issues()[0].line, lineOf(text, "[table]"));
  EXPECT_NE(e.issues()[0].message.find("missing"), std::string::npos);
}

TEST(LabConfig, BadValuesAreRefusedEachWithItsLine) {
  std::string text = edit(defaultLabText(), "noise_disparity = 0.5", "noise_disparity = lots");
  text = edit(text, "mode = seated", "mode = lying");
  text = edit(text, "bias_deg = 2.0 6.0", "bias_deg = 6.0 2.0");
  text = edit(text, "color_intrinsics = 525.0 525.0 319.5 239.5", "color_intrinsics = 525.0 525.0 319.5");
  const FileError e = refuse(text);
  ASSERT_EQ(e.issues().size(), 4u) << e.what();
  const std::string all = e.what();
  EXPECT_NE(all.find(":" + std::to_string(lineOf(text, "noise_disparity")) + ": [kinect] noise_disparity: 'lots' is not a number"), std::string::npos) << all;
  EXPECT_NE(all.find("[participant] mode: 'lying' is not one of: seated, walking"), std::string::npos) << all;
  EXPECT_NE(all.find("[participant] bias_deg: range's low end is above its high end"), std::string::npos) << all;
  EXPECT_NE(all.find("[kinect] color_intrinsics: expected 4 numbers, got 3"), std::string::npos) << all;
}

// [head_control]: read into the lab, and each bad value refused with its line.
TEST(LabConfig, HeadControlIsReadAndCheckedByKey) {
  std::string text = edit(defaultLabText(), "handover_ms = 60", "handover_ms = 80");
  text = edit(text, "zoom_mode = continuous", "zoom_mode = table");
  text = edit(text, "zoom_positions = 0 0.25 0.5 0.75 1", "zoom_positions = 0.1 0.3 0.5 0.7 0.9");
  const LabConfig lab = LabConfig::parse(text, "good.lab");
  EXPECT_DOUBLE_EQ(lab.head_control.handover_s, 0.080);
  EXPECT_EQ(lab.head_control.zoom_mode, "table");
  EXPECT_DOUBLE_EQ(lab.head_control.zoom_positions[4], 0.9);
  EXPECT_DOUBLE_EQ(LabConfig::load(defaultLabFilePath()).head_control.watchdog_s, 0.100);
  text = edit(defaultLabText(), "zoom_positions = 0 0.25 0.5 0.75 1", "zoom_positions = 0 0.5 0.25 0.75 1");
  text = edit(text, "zoom_mode = continuous", "zoom_mode = stepped");
  text = edit(text, "watchdog_ms = 100", "watchdog_ms = 5");
  const FileError e = refuse(text);
  const std::string all = e.what();
  EXPECT_EQ(e.issues().size(), 3u) << all;
  EXPECT_NE(all.find(":" + std::to_string(lineOf(text, "zoom_positions = ")) + ": [head_control] zoom_positions: five zoom settings within 0..1, increasing"),
            std::string::npos) << all;
  EXPECT_NE(all.find("[head_control] zoom_mode: 'stepped' is not one of: continuous, table"), std::string::npos) << all;
  EXPECT_NE(all.find("[head_control] watchdog_ms"), std::string::npos) << all;
}

TEST(LabConfig, StructuralProblemsAreRefused) {
  EXPECT_NE(std::string(refuse(defaultLabText() + "\n[teapot]\nspout = 1\n").what()).find("[teapot]: unknown section"), std::string::npos);
  EXPECT_NE(std::string(refuse(edit(defaultLabText(), "\\[marker m5\\]", "[marker m4]")).what()).find("name used twice"), std::string::npos);
  EXPECT_NE(std::string(refuse(edit(defaultLabText(), "\\[marker m5\\]\nposition = 1.15 -0.38 -0.179\n", "")).what()).find("exactly 5 table markers"), std::string::npos);
  EXPECT_NE(std::string(refuse("[lab]\nname = x\nthis line has no equals sign\n").what()).find("bad.lab:3: expected 'key = value'"), std::string::npos);
  EXPECT_NE(std::string(refuse(edit(defaultLabText(), "\\[kinect\\]", "[kinect")).what()).find("closing ']'"), std::string::npos);
}

std::string serialLabText() {
  std::ifstream in(resourceDirectory() + "/labs/serial-head.lab");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The serial head's wiring: read as written, its lens tables mapping both ways; a bad table, a
// servo ID used twice and a missing line each refused with their key.
TEST(LabConfig, SerialHeadWiringIsReadAndCheckedByKey) {
  const LabConfig lab = LabConfig::parse(serialLabText(), "serial-head.lab");
  const SerialHeadConfig& s = lab.active_head.serial;
  EXPECT_EQ(lab.active_head.backend.name, "serial");
  EXPECT_EQ(s.servo_port, "/tmp/gazelab-head/servos");
  EXPECT_EQ(s.servo_ids[3], 4);
  EXPECT_EQ(s.camera_address[1], 2);
  EXPECT_EQ(s.zoom_table.positionOf(0.5), 0x2000);
  EXPECT_EQ(s.focus_table.positionOf(0.25), 0x9400);
  EXPECT_NEAR(s.focus_table.settingOf(0x9400), 0.25, 1e-12);
  EXPECT_EQ(s.zoom_table.positionOf(7.0), 0x4000);  // clamped to the table
  // A three-row table bends where its middle row says.
  const LabConfig bent = LabConfig::parse(edit(serialLabText(), "zoom_table = 0 0 1 16384", "zoom_table = 0 0 0.5 12000 1 16384"), "x.lab");
  EXPECT_EQ(bent.active_head.serial.zoom_table.positionOf(0.25), 6000);
  EXPECT_NEAR(bent.active_head.serial.zoom_table.settingOf(14192), 0.75, 1e-12);

  std::string text = edit(serialLabText(), "zoom_table = 0 0 1 16384", "zoom_table = 0 0 0.5 20000 1 16384");
  text = edit(text, "servo_ids = 1 2 3 4", "servo_ids = 1 2 2 4");
  text = edit(text, "focus_table = 0 49152 1 4096", "focus_table = 0 49152 0.9");
  text = edit(text, "servo_port = /tmp/gazelab-head/servos\n", "");
  const FileError e = refuse(text);
  const std::string all = e.what();
  EXPECT_NE(all.find(":" + std::to_string(lineOf(text, "zoom_table")) + ": [active_head] zoom_table: the positions must be monotonic"), std::string::npos) << all;
  EXPECT_NE(all.find("[active_head] servo_ids: each joint needs its own servo ID"), std::string::npos) << all;
  EXPECT_NE(all.find("[active_head] focus_table: pairs of a setting"), std::string::npos) << all;
  EXPECT_NE(all.find("[active_head] servo_port: a serial head needs the servo chain's line"), std::string::npos) << all;
  // The wiring keys of a head that is not serial are unknown keys, not silently ignored.
  EXPECT_NE(std::string(refuse(edit(serialLabText(), "backend = serial", "backend = sim")).what()).find("[active_head] servo_port: unknown key"), std::string::npos);
}

TEST(LabConfig, MissingFileIsNamed) {
  try {
    LabConfig::load("/nonexistent/lab.lab");
    FAIL() << "accepted a missing file";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lab.lab: cannot be opened"), std::string::npos);
  }
}

// A thousand seeded mutations of the default lab file: each is loaded or refused naming the
// file, none crashes or hangs.
TEST(LabConfig, SurvivesAThousandMutationsNamingTheFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("gazelab-mutant-" + std::to_string(::getpid()) + ".lab");
  const auto c = testing::runMutations(defaultLabText(), path, 1000, 25, [](const std::string& file) { LabConfig::load(file); });
  std::printf("lab file mutations: %d tried, %d refused naming the file, %d accepted\n", c.tried, c.refused, c.accepted);
  EXPECT_GT(c.refused, 500);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gazelab
