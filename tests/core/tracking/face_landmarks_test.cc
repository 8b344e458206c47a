#include "tracking/face_landmarks.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "config/key_value_file.h"
#include "real_face_photo.h"
#include "tracking/chroma_chart.h"
#include "tracking/skin_face_detector.h"

namespace gazelab {
namespace {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  return inter / (a.area() + b.area() - inter);
}

// A real frontal photograph: dlib finds one face, its landmarks in their places (the eyes above
// the nose above the mouth above the chin, the right eye on the image's left), and the skin-
// colour detector finds the face where dlib does (IoU >= 0.5, issue 4).
TEST(FaceLandmarks, FindsTheFaceAndItsLandmarksInARealPhotograph) {
  REQUIRE_DLIB_AND_PHOTO();
  const cv::Mat image = cv::imread(kRealFacePhoto);
  const auto faces = sharedLandmarkDetector()->detect(image);
  ASSERT_EQ(faces.size(), 1u);
  const FaceLandmarks& f = faces[0];
  std::printf("dlib: face %d %d %d %d, score %.2f\n", f.box.x, f.box.y, f.box.width, f.box.height, f.score);
  const auto& p = f.points;
  EXPECT_LT(p[landmark::kRightEyeOuter].x, p[landmark::kRightEyeInner].x);
  EXPECT_LT(p[landmark::kRightEyeInner].x, p[landmark::kLeftEyeInner].x);
  EXPECT_LT(p[landmark::kLeftEyeInner].x, p[landmark::kLeftEyeOuter].x);
  EXPECT_LT(p[landmark::kLeftEyeInner].y, p[landmark::kNoseTip].y);
  EXPECT_LT(p[landmark::kNoseTip].y, p[landmark::kMouthLeft].y);
  EXPECT_LT(p[landmark::kMouthLeft].y, p[landmark::kChin].y);
  const double eyes = cv::norm(p[landmark::kLeftEyeOuter] - p[landmark::kRightEyeOuter]);
  EXPECT_GT(eyes, 0.4 * f.box.width);
  EXPECT_LT(eyes, 0.8 * f.box.width);

  const auto skin = SkinFaceDetector(ChromaChart::defaultChart()).detect(image);
  ASSERT_TRUE(skin.has_value());
  const double overlap = iou(cv::Rect2d(skin->box), cv::Rect2d(f.box));
  std::printf("skin colour: face %d %d %d %d, IoU %.2f with dlib's\n", skin->box.x, skin->box.y, skin->box.width, skin->box.height, overlap);
  EXPECT_GE(overlap, 0.5);

  // The tracker's way on from the last frame's box gives the same landmarks.
  const FaceLandmarks again = sharedLandmarkDetector()->fit(image, f.box);
  for (size_t i = 0; i < 68; ++i) EXPECT_LT(cv::norm(again.points[i] - f.points[i]), 1.0) << "point " << i;
}

// The photograph's subject winks: her right eye (the image's left) is shut, the left open.
// The closed eye is told apart by its lack of sclera, though dlib draws it as open as the other
// (its lids 23 px apart against 30), and the open eye's pupil is found within 4 px of where
// a magnified view puts it, (639, 377).
TEST(FaceLandmarks, TellsTheWinkingEyeAndFindsTheOpenEyesPupil) {
  REQUIRE_DLIB_AND_PHOTO();
  const cv::Mat image = cv::imread(kRealFacePhoto);
  const auto faces = sharedLandmarkDetector()->detect(image);
  ASSERT_EQ(faces.size(), 1u);
  const FaceFeatures features = featuresFromLandmarks(image, faces[0]);
  ASSERT_TRUE(features.found) << features.reason;
  const EyeFeature &shut = features.eye[0], &open = features.eye[1];
  std::printf("eyes: right contrast %.2f (h/w %.2f), left contrast %.2f (h/w %.2f), left pupil %.1f %.1f\n", shut.contrast, shut.height / shut.width,
              open.contrast, open.height / open.width, open.iris.x, open.iris.y);
  EXPECT_EQ(shut.contrast, 0.0);
  EXPECT_GT(open.contrast, 0.3);
  EXPECT_LE(std::hypot(open.iris.x - 639, open.iris.y - 377), 4.0);
  EXPECT_GT(open.pixels.size(), 1000u);
  EXPECT_TRUE(features.has_mouth);
}

// No face in the picture (OpenCV's real chessboard sample): nothing, and no crash; a model file
// that is not there, or not a model, is refused by name.
TEST(FaceLandmarks, NoFaceAndBadModelFiles) {
  if (!sharedLandmarkDetector()) GTEST_SKIP() << "built without dlib or its model: not run";
  const std::string board = std::string(OPENCV_SAMPLES_DIR) + "/left01.jpg";
  if (std::filesystem::exists(board)) EXPECT_TRUE(sharedLandmarkDetector()->detect(cv::imread(board)).empty());
  EXPECT_TRUE(sharedLandmarkDetector()->detect(cv::Mat(120, 160, CV_8UC3, cv::Scalar(90, 120, 160))).empty());
  EXPECT_THROW(sharedLandmarkDetector()->detect(cv::Mat(120, 160, CV_16UC1)), std::invalid_argument);
  try {
    FaceLandmarkDetector missing("/nonexistent/landmarks.dat");
    ADD_FAILURE() << "a missing model loaded";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/landmarks.dat"), std::string::npos) << e.what();
  }
  const std::string junk = (std::filesystem::temp_directory_path() / "gazelab_not_a_model.dat").string();
  cv::imwrite(junk + ".png", cv::Mat(4, 4, CV_8U, cv::Scalar(1)));
  std::filesystem::rename(junk + ".png", junk);
  EXPECT_THROW(FaceLandmarkDetector bad(junk), FileError);
}

}  // namespace
}  // namespace gazelab
