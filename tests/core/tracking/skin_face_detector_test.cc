#include "tracking/skin_face_detector.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "config/lab_config.h"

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

// Two face-shaped patches of skin: the larger is the face, unless the other is the face being
// followed (a poster cannot take a face the tracker follows); a followed box with no patch on it
// is ignored.
TEST(SkinFaceDetector, AFollowedFaceKeepsItsPlace) {
  const SkinFaceDetector detector(ChromaChart::defaultChart());
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
  const cv::Scalar skin(170, 181, 211);  // the chart's own skin (BGR)
  cv::ellipse(image, cv::Point(230, 120), cv::Size(22, 30), 0, 0, 360, skin, cv::FILLED);  // the face
  cv::ellipse(image, cv::Point(80, 110), cv::Size(40, 50), 0, 0, 360, skin, cv::FILLED);   // larger, elsewhere
  const auto largest = detector.detect(image);
  ASSERT_TRUE(largest);
  EXPECT_NEAR(largest->centre.x, 80, 6);
  EXPECT_FALSE(largest->followed);
  const auto followed = detector.detect(image, cv::Rect(205, 88, 50, 64));
  ASSERT_TRUE(followed);
  EXPECT_NEAR(followed->centre.x, 230, 6);
  EXPECT_TRUE(followed->followed);
  const auto nothing_there = detector.detect(image, cv::Rect(150, 200, 20, 20));
  ASSERT_TRUE(nothing_there);
  EXPECT_NEAR(nothing_there->centre.x, 80, 6);
}

// The followed face, frame to frame: a patch whose eyes were not seen is not followed; once they
// are, that face keeps its place against the larger patch while each frame's patch overlaps it,
// and when it is gone for longer than the hold, the larger patch is taken.
TEST(FollowedFace, KeepsTheFaceWhoseEyesWereSeenUntilItIsGoneForTheHold) {
  const SkinFaceDetector detector(ChromaChart::defaultChart());
  const cv::Scalar skin(170, 181, 211);
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::ellipse(image, cv::Point(80, 110), cv::Size(40, 50), 0, 0, 360, skin, cv::FILLED);  // a larger patch: a poster's face
  auto withFaceAt = [&](int x) {
    cv::Mat m = image.clone();
    cv::ellipse(m, cv::Point(x, 120), cv::Size(22, 30), 0, 0, 360, skin, cv::FILLED);
    return m;
  };
  FollowedFace followed(1.0);
  const TimestampNs dt = fromSeconds(1.0 / 30);
  TimestampNs t = dt;
  EXPECT_TRUE(followed.box(t).empty());
  // Eyes unseen: nothing is followed, the larger patch stays the face.
  auto face = detector.detect(withFaceAt(230), followed.box(t));
  ASSERT_TRUE(face);
  followed.update(*face, false, t);
  EXPECT_NEAR(face->centre.x, 80, 6);
  // The participant's eyes are seen on the smaller patch (the tracker looked for them there).
  const auto own = detector.detect(withFaceAt(230), cv::Rect(205, 88, 50, 64));
  ASSERT_TRUE(own);
  followed.update(*own, true, t);
  // Then the face moves 4 px a frame with no eyes seen: it is followed all the way.
  for (int i = 1; i <= 10; ++i) {
    t += dt;
    face = detector.detect(withFaceAt(230 - 4 * i), followed.box(t));
    ASSERT_TRUE(face);
    followed.update(*face, false, t);
    EXPECT_NEAR(face->centre.x, 230 - 4 * i, 6) << "frame " << i;
  }
  // The face leaves; within the hold its box is still followed, after it the larger patch is the face.
  t += fromSeconds(0.9);
  EXPECT_FALSE(followed.box(t).empty());
  face = detector.detect(image, followed.box(t));
  ASSERT_TRUE(face);
  followed.update(*face, false, t);
  t += fromSeconds(0.2);
  EXPECT_TRUE(followed.box(t).empty());
  face = detector.detect(withFaceAt(230), followed.box(t));
  ASSERT_TRUE(face);
  EXPECT_NEAR(face->centre.x, 80, 6);
}

// A face joined by its neck to a skin-coloured shirt: the face's box ends at the neck, as wide as
// the face; a face with its neck alone keeps its neck.
TEST(SkinFaceDetector, AShirtOfSkinColourIsCutAtTheNeck) {
  const SkinFaceDetector detector(ChromaChart::defaultChart());
  const cv::Scalar skin(170, 181, 211);
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::ellipse(image, cv::Point(160, 70), cv::Size(24, 32), 0, 0, 360, skin, cv::FILLED);  // face: rows 38-102
  cv::rectangle(image, cv::Rect(145, 95, 30, 30), skin, cv::FILLED);                       // neck: rows 95-125
  const auto neck_only = detector.detect(image);
  ASSERT_TRUE(neck_only);
  std::printf("face with neck: %d %d %d %d\n", neck_only->box.x, neck_only->box.y, neck_only->box.width, neck_only->box.height);
  EXPECT_GE(neck_only->box.br().y, 120);
  cv::rectangle(image, cv::Rect(100, 125, 120, 110), skin, cv::FILLED);  // the shirt, rows 125-235
  cv::circle(image, cv::Point(160, 180), 20, cv::Scalar(120, 120, 120), cv::FILLED);  // a print on it
  const auto face = detector.detect(image);
  ASSERT_TRUE(face);
  std::printf("face with shirt: %d %d %d %d\n", face->box.x, face->box.y, face->box.width, face->box.height);
  EXPECT_NEAR(face->box.y, 38, 5);
  EXPECT_LE(face->box.br().y, 130);
  EXPECT_GE(face->box.br().y, 100);
  EXPECT_NEAR(face->box.width, 48, 8);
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
  // The chart is the whole array's blur (finish blurs only around the samples).
  cv::Mat counts = cv::Mat::zeros(256, 256, CV_64F), whole;
  counts.at<double>(p[1], p[2]) = 400;
  cv::GaussianBlur(counts, whole, cv::Size(0, 0), 2.0, 2.0, cv::BORDER_CONSTANT);
  double peak = 0;
  cv::minMaxLoc(whole, nullptr, &peak);
  for (int da = -12; da <= 12; da += 3)
    for (int db = -12; db <= 12; db += 4)
      EXPECT_NEAR(chart.probability(p[1] + da, p[2] + db), whole.at<double>(p[1] + da, p[2] + db) / peak, 1e-6) << da << " " << db;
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

// Published skin colours as samples: at full exposure they read back as the measurement's a*, b*
// (OpenCV's 8-bit Lab: +128); dimmer light keeps their hue and draws them towards neutral; a
// chart of them peaks there, the union of two charts holds both, and a bad row is refused with
// its line and field.
TEST(ChromaChart, PublishedSkinColoursAsSamples) {
  const SkinColourMeasurement m{"test", 60, 12, 18, 0, 0, 0};
  const cv::Mat bgr = skinColourSamples(m, {1.0, 0.3}, 50, 1);
  ASSERT_EQ(bgr.size(), cv::Size(50, 2));
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  const cv::Vec3b full = lab.at<cv::Vec3b>(0, 0), dim = lab.at<cv::Vec3b>(1, 0);
  EXPECT_NEAR(full[1], 128 + 12, 1.5);
  EXPECT_NEAR(full[2], 128 + 18, 1.5);
  EXPECT_NEAR(full[0], 60 * 2.55, 2.0);
  EXPECT_LT(dim[0], full[0]);
  EXPECT_NEAR(std::atan2(dim[2] - 128.0, dim[1] - 128.0), std::atan2(18.0, 12.0), 0.15);  // the same hue

  ChromaChart published;
  published.accumulate(skinColourSamples({"spread", 60, 12, 18, 5, 2.5, 2.5}, {1.0}, 2000, 2));
  published.finish();
  EXPECT_GT(published.probability(140, 146), 0.7);
  EXPECT_LT(published.probability(128, 128), 0.01);
  ChromaChart other;
  other.accumulate(cv::Mat(10, 10, CV_8UC3, cv::Scalar(110, 142, 200)));
  other.finish();
  const ChromaChart both = ChromaChart::unite({published, other});
  EXPECT_FLOAT_EQ(both.probability(140, 146), published.probability(140, 146));
  cv::Mat o;
  cv::cvtColor(cv::Mat(1, 1, CV_8UC3, cv::Scalar(110, 142, 200)), o, cv::COLOR_BGR2Lab);
  EXPECT_FLOAT_EQ(both.probability(o.at<cv::Vec3b>(0, 0)[1], o.at<cv::Vec3b>(0, 0)[2]), 1.0f);

  const std::string bad = (std::filesystem::temp_directory_path() / "gazelab_bad_skin.csv").string();
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("source,L,a,b,sd_L,sd_a,sd_b\nok,60,12,18,5,2.5,2.5\nbad,60,twelve,18,5,2.5,2.5\n", f);
    std::fclose(f);
  }
  try {
    loadSkinColourMeasurements(bad);
    ADD_FAILURE() << "a bad row was taken";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("gazelab_bad_skin.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("twelve"), std::string::npos) << e.what();
  }
  EXPECT_EQ(loadSkinColourMeasurements(resourceDirectory() + "/tracking/skin_colours.csv").size(), 7u);
}

// Random images (every sum a block can have, ties at a half included) of the Kinect's and the
// head cameras' sizes, in steps of 2 to 5; and one that is not a whole number of blocks.
TEST(BlockMeans, AreOpenCVsAreaResizeToTheBit) {
  cv::RNG rng(7);
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(320, 240), cv::Size(642, 481)})
    for (int step = 2; step <= 5; ++step) {
      cv::Mat image(size, CV_8UC3);
      rng.fill(image, cv::RNG::UNIFORM, 0, 256);
      cv::Mat expected;
      cv::resize(image, expected, cv::Size(size.width / step, size.height / step), 0, 0, cv::INTER_AREA);
      const cv::Mat got = blockMeans(image, step);
      ASSERT_EQ(got.size(), expected.size()) << size << " step " << step;
      EXPECT_EQ(cv::norm(got, expected, cv::NORM_INF), 0.0) << size << " step " << step;
    }
}

}  // namespace
}  // namespace gazelab
