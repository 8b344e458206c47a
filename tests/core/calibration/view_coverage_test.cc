#include "calibration/view_coverage.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "calibration_test_data.h"

namespace gazelab {
namespace {

// Corners of a 9x6 board seen by a 640x480 pinhole camera at a pose.
std::vector<cv::Point2f> seen(const BoardSpec& b, double x, double y, double z, double tilt_deg) {
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 500, 0, 320, 0, 500, 240, 0, 0, 1);
  const cv::Mat rvec = (cv::Mat_<double>(3, 1) << deg2rad(tilt_deg), 0, 0);
  const double w = (b.cols - 1) * b.square, h = (b.rows - 1) * b.square;
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << x - w / 2, y - h / 2, z);
  std::vector<cv::Point2f> out;
  cv::projectPoints(b.objectPoints(), rvec, tvec, K, cv::noArray(), out);
  return out;
}

// A square-on board in the image centre: x, y at the middle, no skew; a tilted one skews, a near
// one is larger, and a set spread over the image and tilts fills every bar.
TEST(ViewCoverage, MeasuresPlaceSizeAndSkewAndFillsWithASpreadSet) {
  const BoardSpec b = BoardSpec::parse("9x6", 0.04);
  const cv::Size image(640, 480);
  const ViewPlace centre = viewPlace(seen(b, 0, 0, 0.8, 0), b, image);
  EXPECT_NEAR(centre.x, 0.5, 0.01);
  EXPECT_NEAR(centre.y, 0.5, 0.01);
  EXPECT_LT(centre.skew, 0.01);
  EXPECT_GT(viewPlace(seen(b, 0, 0, 0.8, 40), b, image).skew, 0.1);
  EXPECT_GT(viewPlace(seen(b, 0, 0, 0.4, 0), b, image).size, 1.8 * centre.size);

  std::vector<ViewPlace> places;
  std::vector<std::vector<cv::Point2f>> corners;
  EXPECT_FALSE(coverage(places, corners, image).enough);
  for (double x : {-0.25, 0.0, 0.25})
    for (double y : {-0.18, 0.0, 0.18})
      for (double z : {0.35, 1.2}) {
        corners.push_back(seen(b, x * z / 0.6, y * z / 0.6, z, (x + y) * 120));
        places.push_back(viewPlace(corners.back(), b, image));
      }
  const Coverage c = coverage(places, corners, image);
  for (double p : c.progress) EXPECT_DOUBLE_EQ(p, 1.0) << c.progress[0] << " " << c.progress[1] << " " << c.progress[2] << " " << c.progress[3];
  EXPECT_TRUE(c.enough);
  for (int n : c.cells) EXPECT_GT(n, 0);
  // Only the first view: nothing spanned yet.
  const Coverage one = coverage({places[0]}, {corners[0]}, image);
  for (double p : one.progress) EXPECT_DOUBLE_EQ(p, 0.0);
  EXPECT_FALSE(one.enough);
  EXPECT_FALSE(isNovel(centre, {centre}));
  EXPECT_TRUE(isNovel(viewPlace(seen(b, 0.15, 0, 0.5, 0), b, image), {centre}));
}

}  // namespace
}  // namespace gazelab
