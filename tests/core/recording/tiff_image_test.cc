#include "recording/tiff_image.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// A Kinect-like disparity: smooth walls, a person, 11-bit noise and holes (2047).
cv::Mat disparityLike() {
  cv::Mat d(480, 640, CV_16UC1);
  cv::RNG rng(3);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) {
      int x = 700 + v / 4 + (u > 250 && u < 400 && v > 100 ? 150 : 0) + static_cast<int>(rng.gaussian(1.5));
      if (rng.uniform(0, 50) == 0) x = 2047;
      d.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::clamp(x, 0, 2047));
    }
  return d;
}

TEST(TiffImage, WritesALosslessCompressedSixteenBitImage) {
  const fs::path path = fs::temp_directory_path() / ("gazelab_tiff_" + std::to_string(::getpid()) + ".tiff");
  const cv::Mat d = disparityLike();
  writeTiff16(path.string(), d);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  ASSERT_EQ(back.size(), d.size());
  EXPECT_EQ(cv::norm(back, d, cv::NORM_INF), 0.0);
  EXPECT_LT(fs::file_size(path), d.total() * 2 / 2) << "compressed to under half";
  fs::remove(path);
}

TEST(TiffImage, RefusesOtherImagesAndUnwritableFilesNamingThem) {
  const cv::Mat rgb(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  try {
    writeTiff16("/tmp/x.tiff", rgb);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/x.tiff"), std::string::npos);
  }
  try {
    writeTiff16("/nonexistent/dir/d.tiff", disparityLike());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/d.tiff"), std::string::npos);
  }
}

}  // namespace
}  // namespace gazelab
