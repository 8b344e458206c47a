#include "recording/jpeg_image.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::vector<unsigned char> fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A frame with edges, gradients and noise in each channel, so the colour order matters.
cv::Mat colourFrame(int seed) {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 40);
  cv::rectangle(img, {100, 80, 200, 150}, {20, 60, 230}, cv::FILLED);
  cv::circle(img, {420, 300}, 90, {200, 120, 30}, cv::FILLED);
  cv::GaussianBlur(img, img, {5, 5}, 1.2);
  return img;
}

TEST(JpegImage, WritesTheBytesOpenCvWritesFromBgrAndGrey) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_jpeg_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  JpegWriter writer(95);
  cv::Mat grey;
  cv::cvtColor(colourFrame(2), grey, cv::COLOR_BGR2GRAY);
  const std::vector<cv::Mat> images = {colourFrame(1), grey, colourFrame(3)};
  for (size_t i = 0; i < images.size(); ++i) {
    const fs::path ours = dir / (std::to_string(i) + ".jpg"), opencv = dir / (std::to_string(i) + "_cv.jpg");
    writer.write(ours.string(), images[i]);
    ASSERT_TRUE(cv::imwrite(opencv.string(), images[i], {cv::IMWRITE_JPEG_QUALITY, 95}));
    EXPECT_EQ(fileBytes(ours), fileBytes(opencv)) << i;
    const cv::Mat back = cv::imread(ours.string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.size(), images[i].size());
    EXPECT_LT(cv::norm(back, images[i], cv::NORM_L1) / images[i].total() / images[i].channels(), 2.0) << "close to the frame";
  }
  fs::remove_all(dir);
}

TEST(JpegImage, RefusesOtherImagesAndUnwritableFilesNamingThem) {
  JpegWriter writer;
  try {
    writer.write("/tmp/d.jpg", cv::Mat(10, 10, CV_16UC1, cv::Scalar(5)));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/d.jpg"), std::string::npos);
  }
  try {
    writer.write("/nonexistent/dir/c.jpg", colourFrame(1));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/c.jpg"), std::string::npos);
  }
  try {  // beyond JPEG's 65500 pixels: libjpeg's own error, reported and not an exit
    writer.write("/tmp/wide.jpg", cv::Mat(2, 70000, CV_8UC3, cv::Scalar(9, 9, 9)));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/wide.jpg: cannot encode image"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists("/tmp/wide.jpg"));
  // Still usable after a failure.
  const fs::path ok = fs::temp_directory_path() / ("gazelab_jpeg_ok_" + std::to_string(::getpid()) + ".jpg");
  writer.write(ok.string(), colourFrame(4));
  EXPECT_FALSE(cv::imread(ok.string()).empty());
  fs::remove(ok);
}

}  // namespace
}  // namespace gazelab
