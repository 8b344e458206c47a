#include "tracking/skin_face_detector.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"

namespace gazelab {
namespace {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  return inter / (a.area() + b.area() - inter);
}

// A real photograph (a frontal close-up, 1024x1024) with the default chart, which was made from
// another real photograph's skin: the face found overlaps the face region read off the image by
// eye (brows to chin, cheek to cheek: x 300-740, y 200-900) with IoU >= 0.5.
TEST(SkinFaceDetector, FindsTheFaceInARealPhotograph) {
  const std::string file = std::string(GAZELAB_SHARED_DATA_DIR) + "/faces/facelm_test2.jpg";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is missing: the real-photograph check did not run";
  const cv::Mat image = cv::imread(file);
  ASSERT_FALSE(image.empty());
  const auto face = SkinFaceDetector(ChromaChart::defaultChart()).detect(image);
  ASSERT_TRUE(face.has_value());
  const double overlap = iou(cv::Rect2d(face->box), cv::Rect2d(300, 200, 440, 700));
  std::printf("real photograph: face %d %d %d %d, IoU %.2f with the face read by eye\n", face->box.x, face->box.y, face->box.width, face->box.height,
              overlap);
  EXPECT_GE(overlap, 0.5);
}

// No skin, or skin only in a flat rectangle (a poster, a box): no face.
TEST(SkinFaceDetector, NoFaceWithoutAFaceShapedPatchOfSkin) {
  const SkinFaceDetector detector(ChromaChart::defaultChart());
  cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
  EXPECT_FALSE(detector.detect(grey).has_value());
  cv::Mat poster = grey.clone();
  cv::rectangle(poster, cv::Rect(100, 60, 80, 100), cv::Scalar(170, 181, 211), cv::FILLED);  // the chart's own skin (BGR)
  EXPECT_GT(cv::countNonZero(detector.skinMask(poster)), 300);
  EXPECT_FALSE(detector.detect(poster).has_value());
  EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
}

// A chart built from samples peaks at their chroma, reads back as saved, and a file that is not
// a chart is refused, named.
TEST(ChromaChart, BuildsSavesAndLoads) {
  ChromaChart chart;
  EXPECT_THROW(chart.finish(), std::invalid_argument);
  const cv::Mat skin(20, 20, CV_8UC3, cv::Scalar(110, 142, 200));
  chart.accumulate(skin);
  chart.finish(2.0);
  cv::Mat lab;
  cv::cvtColor(skin, lab, cv::COLOR_BGR2Lab);
  const cv::Vec3b p = lab.at<cv::Vec3b>(0, 0);
  EXPECT_FLOAT_EQ(chart.probability(p[1], p[2]), 1.0f);
  EXPECT_LT(chart.probability(p[1] + 10, p[2]), 0.01f);
  const std::string path = (std::filesystem::temp_directory_path() / "gazelab_chart.png").string();
  chart.save(path);
  const ChromaChart back = ChromaChart::load(path);
  EXPECT_NEAR(back.probability(p[1] + 2, p[2] - 1), chart.probability(p[1] + 2, p[2] - 1), 1e-4);
  const std::string bad = (std::filesystem::temp_directory_path() / "gazelab_not_a_chart.png").string();
  cv::imwrite(bad, cv::Mat(256, 256, CV_8UC1, cv::Scalar(9)));
  try {
    ChromaChart::load(bad);
    ADD_FAILURE() << "an 8-bit image was taken for a chart";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("gazelab_not_a_chart.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gazelab
