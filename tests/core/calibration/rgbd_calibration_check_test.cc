#include "calibration/rgbd_calibration_check.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "calibration/capture_folder.h"
#include "config/lab_config.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

RgbdCalibration kinectLike() {
  RgbdCalibration r;
  r.depth.width = 640;
  r.depth.height = 480;
  r.depth.fx = r.depth.fy = 580;
  r.depth.cx = 320;
  r.depth.cy = 240;
  r.depth_to_color = poseFromXyzRpy({-0.025, 0, 0}, {0.01, -0.005, 0.002});
  r.views = 30;
  r.nearest_board_m = 0.6;
  r.farthest_board_m = 1.6;
  return r;
}

TEST(RgbdCalibrationCheck, NamesWhatAKinectCannotHaveWithItsLikelyCauses) {
  EXPECT_TRUE(rgbdSuspicions(kinectLike()).empty());

  RgbdCalibration r = kinectLike();
  r.depth.fy = 1.039 * r.depth.fx;  // the figure of the unregularised fit on Herrera's data
  r.views = 12;
  r.nearest_board_m = 0.9;
  r.farthest_board_m = 1.0;
  const auto s = rgbdSuspicions(r);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NE(s[0].find("fy/fx = 1.0390"), std::string::npos) << s[0];
  EXPECT_NE(s[0].find("12 views, too few"), std::string::npos) << s[0];
  EXPECT_NE(s[0].find("boards at one distance"), std::string::npos) << s[0];
  EXPECT_NE(s[0].find("no IR corners"), std::string::npos) << s[0];

  r = kinectLike();
  r.depth.cx = 338.0;
  r.depth.cy = 217.7;  // 29 px off: plausible
  EXPECT_TRUE(rgbdSuspicions(r).empty());
  r.depth.cy = 190.0;
  ASSERT_EQ(rgbdSuspicions(r).size(), 1u);
  EXPECT_NE(rgbdSuspicions(r)[0].find("principal point"), std::string::npos);

  r = kinectLike();
  r.depth_to_color = poseFromXyzRpy({-0.025, 0, 0}, {0.1, 0, 0});  // 5.7 deg
  ASSERT_EQ(rgbdSuspicions(r).size(), 1u);
  EXPECT_NE(rgbdSuspicions(r)[0].find("rotation 5.73 deg"), std::string::npos) << rgbdSuspicions(r)[0];

  r = kinectLike();
  r.depth.fy = std::nan("");
  EXPECT_EQ(rgbdSuspicions(r).size(), 1u) << "a NaN must not pass as plausible";
}

TEST(RgbdCalibrationCheck, SplitHalfRowsAgreeWithinThreeDeviationsOfTheirDifference) {
  SplitHalfRow row{"depth fx", "px", 580.0, 1.0, 583.0, 1.0};
  EXPECT_NEAR(row.sigmas(), 3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(row.agrees());
  row.even = 585.0;
  EXPECT_FALSE(row.agrees());
  row.odd_sd = row.even_sd = 0;  // no deviation to judge by: values that differ do not agree
  EXPECT_FALSE(row.agrees());
  SplitHalfCheck none;
  EXPECT_FALSE(none.agree());
}

// Herrera's own sample (a real Kinect v1, ../shared/data/kinect-herrera): 54 colour images at
// 1280x1024 and 55 raw disparity images, of an 8x6 board with 40 mm squares. Read in place
// through a capture folder of links (colour NNNN-c1.jpg as color/NNNN.jpg, NNNN-d.pgm as
// disparity/NNNN.pgm, the frames that have both). The calibration must be one a Kinect can
// have, its halves must agree within their deviations, and the corrected disparity's residual
// must stay under one disparity unit; every round lowers the joint cost.
TEST(RgbdCalibrationCheck, HerrerasRealKinectIsPlausibleAndItsHalvesAgree) {
  const fs::path data = fs::path(GAZELAB_SHARED_DATA_DIR) / "kinect-herrera";
  if (!fs::is_directory(data)) GTEST_SKIP() << data << " is absent: the real-Kinect test needs ../shared/data (its README)";
  const fs::path dir = fs::temp_directory_path() / "gazelab_herrera_capture";
  fs::remove_all(dir);
  fs::create_directories(dir / "color");
  fs::create_directories(dir / "disparity");
  for (const auto& e : fs::directory_iterator(data)) {
    const std::string name = e.path().filename().string();
    if (name.size() != 11 || name.substr(4) != "-c1.jpg") continue;
    const std::string n = name.substr(0, 4);
    if (!fs::exists(data / (n + "-d.pgm"))) continue;
    fs::create_symlink(e.path(), dir / "color" / (n + ".jpg"));
    fs::create_symlink(data / (n + "-d.pgm"), dir / "disparity" / (n + ".pgm"));
  }
  const BoardSpec board = BoardSpec::parse("8x6", 0.04);
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const RgbdFolderViews folder = loadRgbdViews(dir.string(), board, {640, 480});
  EXPECT_EQ(folder.color_size, cv::Size(1280, 1024));
  ASSERT_GE(folder.views.size(), 36u);

  RgbdCalibrationOptions o;
  o.depth_start = lab.kinect.depth;
  o.depth_to_color_start = poseFromXyzRpy(lab.kinect.depth_to_color_translation, {0, 0, 0});
  o.disparity_start = lab.kinect.disparity;
  const RgbdCalibration r = calibrateRgbd(folder.views, folder.color_size, o);
  const double deg = rad2deg(Eigen::AngleAxisd(r.depth_to_color.linear()).angle());
  std::printf("Herrera's Kinect, %zu views: depth fx %.2f +- %.2f fy %.2f +- %.2f cx %.2f +- %.2f cy %.2f +- %.2f; rotation %.3f deg;"
              " c0 %.5f c1 %.8f; residual %.3f (%.3f without Ddelta); correlation inflation %.2f; %s\n",
              folder.views.size(), r.depth.fx, r.stddev.depth_intrinsics[0], r.depth.fy, r.stddev.depth_intrinsics[1], r.depth.cx,
              r.stddev.depth_intrinsics[2], r.depth.cy, r.stddev.depth_intrinsics[3], deg, r.disparity.c0, r.disparity.c1, r.disparity_rms,
              r.disparity_rms_before, r.disparity_correlation, r.stop_reason.c_str());
  const auto suspicions = rgbdSuspicions(r);
  for (const auto& s : suspicions) ADD_FAILURE() << s;
  EXPECT_LT(r.disparity_rms, 1.0);
  EXPECT_LT(r.disparity_rms, r.disparity_rms_before);
  for (size_t k = 1; k < r.round_costs.size(); ++k) EXPECT_LE(r.round_costs[k], r.round_costs[k - 1]) << "round " << k;
  EXPECT_EQ(r.best_round + 1, static_cast<int>(r.round_costs.size()));
  for (double sd : r.stddev.depth_intrinsics) EXPECT_GT(sd, 0.0);
  EXPECT_GT(r.disparity_correlation, 2.0) << "a real Kinect's disparity errors are correlated over tens of pixels";

  const SplitHalfCheck halves = splitHalfCheck(folder.views, folder.color_size, o);
  for (const auto& row : halves.rows) {
    std::printf("  %-14s odd %.8g +- %.3g  even %.8g +- %.3g  %.2f sigmas\n", row.name.c_str(), row.odd, row.odd_sd, row.even, row.even_sd, row.sigmas());
    EXPECT_TRUE(row.agrees()) << row.name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
