#include "recording/image_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "../mutations.h"
#include "config/key_value_file.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) { return fs::temp_directory_path() / ("gazelab-image-" + std::to_string(::getpid()) + "-" + name); }

std::string refusal(const fs::path& path) {
  try {
    readImageFile(path.string(), cv::IMREAD_COLOR);
  } catch (const FileError& e) {
    return e.what();
  }
  return {};
}

TEST(ImageFile, ReadsTheSizeEveryHeaderDeclares) {
  const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* ext : {".png", ".jpg", ".bmp", ".ppm"}) {
    std::vector<unsigned char> bytes;
    ASSERT_TRUE(cv::imencode(ext, image, bytes)) << ext;
    const auto size = declaredImageSize(std::string(bytes.begin(), bytes.end()));
    ASSERT_TRUE(size.has_value()) << ext;
    EXPECT_EQ(*size, cv::Size(53, 37)) << ext;
  }
  EXPECT_FALSE(declaredImageSize("not an image").has_value());
}

// Three 8000x8000 images kept `calibrate camera` busy for minutes, and a 1x1 image ended in
// OpenCV's adaptiveThreshold assertion. The header's size is judged before decoding.
TEST(ImageFile, RefusesImagesTooLargeOrTooSmallBeforeDecodingThem) {
  // A PNG whose header declares 60000x60000 and holds no pixels: decoding it would take GBs.
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(20, 20, CV_8UC1, cv::Scalar(9)), png));
  for (int i = 0; i < 4; ++i) png[16 + static_cast<size_t>(i)] = png[20 + static_cast<size_t>(i)] = static_cast<unsigned char>((60000u >> (24 - 8 * i)) & 0xFF);
  const fs::path huge = tempFile("huge.png");
  std::ofstream(huge, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  EXPECT_NE(refusal(huge).find("huge.png: is 60000x60000 px; GazeLab reads images of 16 to 4096 px a side"), std::string::npos) << refusal(huge);

  const fs::path tiny = tempFile("tiny.png");
  cv::imwrite(tiny.string(), cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_NE(refusal(tiny).find("tiny.png: is 1x1 px"), std::string::npos) << refusal(tiny);

  const fs::path good = tempFile("good.jpg");
  cv::imwrite(good.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(readImageFile(good.string(), cv::IMREAD_COLOR).size(), cv::Size(640, 480));

  const fs::path empty = tempFile("empty.jpg");
  std::ofstream(empty, std::ios::binary).close();
  EXPECT_NE(refusal(empty).find("empty.jpg: is empty"), std::string::npos) << refusal(empty);
  for (const auto& p : {huge, tiny, good, empty}) fs::remove(p);
}

// A thousand seeded mutations each of a PNG and a JPEG (cut, garbage inside, lines moved):
// decoded or refused naming the file, none crashes or hangs.
TEST(ImageFile, SurvivesAThousandMutationsOfEachFormatNamingTheFile) {
  cv::Mat image(60, 80, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
  for (const char* ext : {".png", ".jpg"}) {
    std::vector<unsigned char> bytes;
    ASSERT_TRUE(cv::imencode(ext, image, bytes));
    const auto c = testing::runMutations(std::string(bytes.begin(), bytes.end()), tempFile(std::string("mutant") + ext), 1000, 61,
                                         [](const std::string& f) { readImageFile(f, cv::IMREAD_COLOR); });
    std::printf("%s mutations: %d tried, %d refused naming the file, %d accepted\n", ext, c.tried, c.refused, c.accepted);
    EXPECT_GT(c.refused, 200) << ext;
    fs::remove(tempFile(std::string("mutant") + ext));
  }
}

}  // namespace
}  // namespace gazelab
