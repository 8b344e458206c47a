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
  TiffWriter writer;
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
  TiffWriter writer;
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

// A head camera's colour image: a face-like blob over a gradient, with sensor noise, each channel
// different (a channel order swapped on the way would show).
cv::Mat colourLike() {
  cv::Mat c(240, 320, CV_8UC3);
  cv::RNG rng(5);
  for (int v = 0; v < c.rows; ++v)
    for (int u = 0; u < c.cols; ++u) {
      const bool face = (u - 160) * (u - 160) + (v - 120) * (v - 120) < 80 * 80;
      const int base[3] = {face ? 110 : 40 + u / 8, face ? 140 : 90, face ? 200 : 30 + v / 4};
      for (int k = 0; k < 3; ++k) c.at<cv::Vec3b>(v, u)[k] = cv::saturate_cast<uchar>(base[k] + rng.gaussian(2.0));
    }
  return c;
}

TEST(TiffImage, WritesEightBitColourAndGreyLosslesslyInTheirChannelOrder) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_tiff8_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  TiffWriter writer;
  const cv::Mat colour = colourLike();
  cv::Mat grey;
  cv::extractChannel(colour, grey, 2);
  writer.write((dir / "c.tiff").string(), colour);
  writer.write((dir / "g.tiff").string(), grey);
  writer.write((dir / "v.tiff").string(), colour(cv::Rect(3, 7, 101, 201)));  // a view: rows not contiguous
  const cv::Mat c = cv::imread((dir / "c.tiff").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(c.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(c, colour, cv::NORM_INF), 0.0) << "imread gives the BGR image back, bit for bit";
  const cv::Mat g = cv::imread((dir / "g.tiff").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(g, grey, cv::NORM_INF), 0.0);
  const cv::Mat v = cv::imread((dir / "v.tiff").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(v.size(), cv::Size(101, 201));
  EXPECT_EQ(cv::norm(v, colour(cv::Rect(3, 7, 101, 201)), cv::NORM_INF), 0.0);
  EXPECT_LT(fs::file_size(dir / "c.tiff"), colour.total() * 3 * 3 / 4) << "compressed";
  fs::remove_all(dir);
}

TEST(TiffImage, RefusesOtherImagesAndUnwritableFilesNamingThem) {
  const cv::Mat floats(10, 10, CV_32FC1, cv::Scalar(1));
  try {
    TiffWriter().write("/tmp/x.tiff", floats);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/x.tiff"), std::string::npos);
  }
  try {
    TiffWriter().write("/nonexistent/dir/d.tiff", disparityLike());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/d.tiff"), std::string::npos);
  }
}

}  // namespace
}  // namespace gazelab
