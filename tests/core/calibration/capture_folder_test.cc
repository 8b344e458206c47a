#include "calibration/capture_folder.h"

#include <filesystem>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "../mutations.h"
#include "calibration_test_data.h"
#include "config/key_value_file.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_capture_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

cv::Mat rampDisparity(cv::Size size) {
  cv::Mat d(size, CV_16UC1);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) d.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>((u * 7 + v * 3) % 2048);
  return d;
}

// A PGM as fakenect writes it (maxval 65535, little-endian samples) or as the standard says (big-endian).
void writePgm(const fs::path& p, const cv::Mat& d, bool little_endian, size_t drop_bytes = 0) {
  std::ofstream out(p, std::ios::binary);
  out << "P5 " << d.cols << " " << d.rows << " 65535\n";
  std::string bytes;
  for (size_t i = 0; i < d.total(); ++i) {
    const std::uint16_t v = d.ptr<std::uint16_t>()[i];
    const char lo = static_cast<char>(v & 0xff), hi = static_cast<char>(v >> 8);
    bytes += little_endian ? std::string{lo, hi} : std::string{hi, lo};
  }
  out << bytes.substr(0, bytes.size() - drop_bytes);
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Raw disparity reads the same from 16-bit PNG, fakenect's little-endian PGM and standard PGM.
TEST(CaptureFolder, ReadsDisparityAsPngAndAsEitherPgmByteOrder) {
  const fs::path dir = freshFolder("disparity");
  const cv::Mat d = rampDisparity({64, 48});
  writeImageFile((dir / "a.png").string(), d);
  writePgm(dir / "fakenect.pgm", d, true);
  writePgm(dir / "standard.pgm", d, false);
  for (const char* name : {"a.png", "fakenect.pgm", "standard.pgm"}) {
    const cv::Mat r = readDisparityImage((dir / name).string(), {64, 48});
    ASSERT_EQ(r.type(), CV_16UC1) << name;
    EXPECT_EQ(cv::norm(r, d, cv::NORM_INF), 0.0) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "a.part.png"));
}

// Disparity of the wrong size or depth, beyond 11 bits, truncated or not an image: each refused
// with the file named and the reason.
TEST(CaptureFolder, RefusesDisparityOfTheWrongSizeOrDepth) {
  const fs::path dir = freshFolder("bad_disparity");
  const cv::Mat d = rampDisparity({64, 48});
  writeImageFile((dir / "small.png").string(), d);
  cv::Mat eight;
  d.convertTo(eight, CV_8U, 0.1);
  writeImageFile((dir / "eight.png").string(), eight);
  writeImageFile((dir / "wide.png").string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(4000)));
  writePgm(dir / "cut.pgm", d, true, 100);
  std::ofstream(dir / "text.png") << "not an image";
  const std::string wrong_size = refusal([&] { readDisparityImage((dir / "small.png").string(), {640, 480}); });
  EXPECT_NE(wrong_size.find("small.png"), std::string::npos) << wrong_size;
  EXPECT_NE(wrong_size.find("64x48"), std::string::npos) << wrong_size;
  EXPECT_NE(refusal([&] { readDisparityImage((dir / "eight.png").string()); }).find("8-bit"), std::string::npos);
  EXPECT_NE(refusal([&] { readDisparityImage((dir / "wide.png").string()); }).find("not raw 11-bit"), std::string::npos);
  EXPECT_NE(refusal([&] { readDisparityImage((dir / "cut.pgm").string()); }).find("truncated"), std::string::npos);
  EXPECT_NE(refusal([&] { readDisparityImage((dir / "text.png").string()); }).find("text.png"), std::string::npos);
  EXPECT_NE(refusal([&] { readDisparityImage((dir / "absent.png").string()); }).find("cannot be opened"), std::string::npos);
}

// OpenCV's real stereo samples (left01.jpg .. right14.jpg in one folder) pair by their numbers;
// a pair whose right image lacks the board is named.
TEST(CaptureFolder, PairsOpenCvsStereoSamplesByNumber) {
  const std::string dir = testing::openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample data is missing (Debian package opencv-doc)";
  const StereoFolderViews p = loadStereoViews(dir, "left[0-9]*.jpg", dir, "right[0-9]*.jpg", BoardSpec::parse("9x6", 0.025));
  ASSERT_GE(p.left.size(), 10u);
  ASSERT_EQ(p.left.size(), p.right.size());
  for (size_t i = 0; i < p.names.size(); ++i) EXPECT_EQ(p.names[i].substr(0, 4), "left");
  EXPECT_EQ(p.image_size, cv::Size(640, 480));
}

// poses.csv: a missing column, a value that is not a number, a rotation that is not a unit
// quaternion and an image not in the folder are each named with their line.
TEST(CaptureFolder, RefusesBadRobotPosesNamingLineAndColumn) {
  const fs::path dir = freshFolder("poses");
  cv::imwrite((dir / "view_000.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(200, 200, 200)));
  std::ofstream(dir / "poses.csv") << "image,x,y,z,qw,qx,qy\nview_000.png,0,0,0,1,0,0\n";
  const std::string missing = refusal([&] { loadRobotMarkerCapture(dir.string(), BoardSpec::parse("3x3", 0.015, true)); });
  EXPECT_NE(missing.find("poses.csv:1: qz"), std::string::npos) << missing;
  std::ofstream(dir / "poses.csv") << robotMarkerPosesHeader() << "\n"
                                   << "view_000.png,0.1,0.2,abc,1,0,0,0\n"
                                   << "view_000.png,0.1,0.2,0.3,2,0,0,0\n"
                                   << "view_009.png,0.1,0.2,0.3,1,0,0,0\n";
  const std::string bad = refusal([&] { loadRobotMarkerCapture(dir.string(), BoardSpec::parse("3x3", 0.015, true)); });
  EXPECT_NE(bad.find("poses.csv:2: z: 'abc' is not a number"), std::string::npos) << bad;
  EXPECT_NE(bad.find("poses.csv:3: qw,qx,qy,qz: is not a unit quaternion"), std::string::npos) << bad;
  EXPECT_NE(bad.find("poses.csv:4: image: 'view_009.png' is not in"), std::string::npos) << bad;
}

TEST(CaptureFolder, RefusesZoomSettingsOutOfRange) {
  const fs::path dir = freshFolder("zoom");
  fs::create_directories(dir / "zoom_0");
  std::ofstream(dir / "settings.csv") << "zoom,focus,folder\n0.5,0.4,zoom_0\n1.5,0.4,zoom_0\n0.2,0.3,nowhere\n";
  const std::string bad = refusal([&] { loadZoomSettings(dir.string()); });
  EXPECT_NE(bad.find("settings.csv:3: zoom: must lie in 0..1"), std::string::npos) << bad;
  EXPECT_NE(bad.find("settings.csv:4: folder: 'nowhere' is not a folder"), std::string::npos) << bad;
  std::ofstream(dir / "settings.csv") << "zoom,focus,folder\n0.5,0.4,zoom_0\n";
  const auto ok = loadZoomSettings(dir.string());
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_DOUBLE_EQ(ok[0].zoom, 0.5);
}

// focus_sweeps.csv: absent is no table; rows out of order, a second distance or a short sweep
// are named by line and column; good rows group into one sweep per zoom.
TEST(CaptureFolder, ReadsFocusSweepsAndRefusesBadRows) {
  const fs::path dir = freshFolder("sweeps");
  EXPECT_FALSE(loadFocusSweeps(dir.string()).has_value());
  std::ofstream(dir / "focus_sweeps.csv") << "distance,zoom,focus,sharpness\n"
                                             "1.2,0.5,0.0,10\n1.2,0.5,0.5,40\n1.2,0.5,0.4,30\n"
                                             "1.3,1.0,0.0,10\n1.2,1.0,0.5,-1\n";
  const std::string bad = refusal([&] { loadFocusSweeps(dir.string()); });
  EXPECT_NE(bad.find("focus_sweeps.csv:4: focus: not above the row before's"), std::string::npos) << bad;
  EXPECT_NE(bad.find("focus_sweeps.csv:5: distance: differs from the first row's"), std::string::npos) << bad;
  EXPECT_NE(bad.find("focus_sweeps.csv:6: sharpness: must not be negative"), std::string::npos) << bad;
  EXPECT_NE(bad.find("focus_sweeps.csv:5: focus: the sweep at zoom 1.000000 has fewer than 3 rows"), std::string::npos) << bad;
  std::ofstream(dir / "focus_sweeps.csv") << "distance,zoom,focus,sharpness\n"
                                             "1.2,0.5,0.0,10\n1.2,0.5,0.5,40\n1.2,0.5,1.0,30\n"
                                             "1.2,1.0,0.0,10\n1.2,1.0,0.5,20\n1.2,1.0,1.0,90\n";
  const auto ok = loadFocusSweeps(dir.string());
  ASSERT_TRUE(ok.has_value());
  EXPECT_DOUBLE_EQ(ok->distance, 1.2);
  ASSERT_EQ(ok->sweeps.size(), 2u);
  EXPECT_EQ(ok->sweeps[1].sharpness, (std::vector<double>{10, 20, 90}));
}

// A thousand seeded mutations each of a capture's poses.csv, settings.csv and
// focus_sweeps.csv: read or refused naming the file, none crashes or hangs.
TEST(CaptureFolder, SurvivesAThousandMutationsOfEachCsvNamingIt) {
  const fs::path dir = freshFolder("mutants");
  cv::imwrite((dir / "view_000.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(200, 200, 200)));
  cv::imwrite((dir / "view_001.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(200, 200, 200)));
  fs::create_directories(dir / "zoom_0");
  fs::create_directories(dir / "zoom_1");
  const std::string poses = robotMarkerPosesHeader() + "\nview_000.png,0.1,0.2,0.3,1,0,0,0\nview_001.png,0.15,-0.2,0.35,0.7071068,0,0.7071068,0\n";
  const std::string settings = "zoom,focus,folder\n0.5,0.4,zoom_0\n0.9,0.7,zoom_1\n";
  const std::string sweeps = "distance,zoom,focus,sharpness\n1.2,0.5,0.0,10\n1.2,0.5,0.5,40\n1.2,0.5,1.0,30\n1.2,1.0,0.0,10\n1.2,1.0,0.5,20\n1.2,1.0,1.0,90\n";
  const BoardSpec marker = BoardSpec::parse("3x3", 0.015, true);
  const auto p = testing::runMutations(poses, dir / "poses.csv", 1000, 51, [&](const std::string&) { loadRobotMarkerCapture(dir.string(), marker); });
  const auto z = testing::runMutations(settings, dir / "settings.csv", 1000, 52, [&](const std::string&) { loadZoomSettings(dir.string()); });
  const auto f = testing::runMutations(sweeps, dir / "focus_sweeps.csv", 1000, 53, [&](const std::string&) { loadFocusSweeps(dir.string()); });
  std::printf("poses.csv mutations: %d tried, %d refused naming the file, %d accepted\n", p.tried, p.refused, p.accepted);
  std::printf("settings.csv mutations: %d tried, %d refused naming the file, %d accepted\n", z.tried, z.refused, z.accepted);
  std::printf("focus_sweeps.csv mutations: %d tried, %d refused naming the file, %d accepted\n", f.tried, f.refused, f.accepted);
  EXPECT_GT(p.refused, 300);
  EXPECT_GT(z.refused, 300);
  EXPECT_GT(f.refused, 300);
}

}  // namespace
}  // namespace gazelab
