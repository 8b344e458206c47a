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
  Tiff16Writer writer;
  writer.write(path.string(), d);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  ASSERT_EQ(back.size(), d.size());
  EXPECT_EQ(cv::norm(back, d, cv::NORM_INF), 0.0);
  EXPECT_LT(fs::file_size(path), d.total() * 2 / 2) << "compressed to under half";
  fs::remove(path);
}

TEST(TiffImage, OneWriterWritesManyImagesAndViewsOfImages) {
  // The writer keeps its compression context: each file must still hold its own image, also
  // for a view whose rows are not contiguous, and for a height that is not a whole strip.
  const fs::path dir = fs::temp_directory_path() / ("gazelab_tiffs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Tiff16Writer writer;
  const cv::Mat a = disparityLike();
  cv::Mat b = a.clone();
  cv::flip(a, b, 1);
  const cv::Mat view = a(cv::Rect(17, 5, 300, 401));
  const std::vector<cv::Mat> images = {a, b, view, a};
  for (size_t i = 0; i < images.size(); ++i) writer.write((dir / (std::to_string(i) + ".tiff")).string(), images[i]);
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Mat back = cv::imread((dir / (std::to_string(i) + ".tiff")).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.size(), images[i].size()) << i;
    EXPECT_EQ(cv::norm(back, images[i], cv::NORM_INF), 0.0) << i;
  }
  fs::remove_all(dir);
}

TEST(TiffImage, RefusesOtherImagesAndUnwritableFilesNamingThem) {
  const cv::Mat rgb(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  try {
    Tiff16Writer().write("/tmp/x.tiff", rgb);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/x.tiff"), std::string::npos);
  }
  try {
    Tiff16Writer().write("/nonexistent/dir/d.tiff", disparityLike());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/d.tiff"), std::string::npos);
  }
}

}  // namespace
}  // namespace gazelab
