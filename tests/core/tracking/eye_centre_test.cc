#include "tracking/eye_centre.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "util/random.h"

namespace gazelab {
namespace {

// A real close-up of an open eye (../shared/data/faces/iris_test2.jpg): the pupil's centre,
// read off a magnified view by eye, is (255, 253) +- 3 px.
TEST(EyeCentre, FindsThePupilInARealCloseUp) {
  const std::string file = std::string(GAZELAB_SHARED_DATA_DIR) + "/faces/iris_test2.jpg";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is missing: the real-eye check did not run";
  const cv::Mat grey = cv::imread(file, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  const EyeCentre c = locateEyeCentre(grey, cv::Rect(0, 0, grey.cols, grey.rows));
  ASSERT_TRUE(c.ok);
  std::printf("real eye: centre %.1f %.1f (read by eye: 255 253)\n", c.centre.x, c.centre.y);
  EXPECT_LE(std::hypot(c.centre.x - 255, c.centre.y - 253), 3.0);
}

// A drawn eye (an iris with a darker pupil in a light sclera between skin-coloured lids, blurred
// and noisy) at sub-pixel places: found within half a pixel; and only where the mask allows.
TEST(EyeCentre, FindsADrawnIrisToHalfAPixel) {
  Random rng(5);
  double worst = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const double cx = 30 + rng.uniform(-6, 6), cy = 20 + rng.uniform(-2, 2);
    cv::Mat big(40 * 8, 60 * 8, CV_8U, cv::Scalar(170));  // skin
    cv::ellipse(big, cv::Point(30 * 8, 20 * 8), cv::Size(26 * 8, 11 * 8), 0, 0, 360, cv::Scalar(225), cv::FILLED);  // sclera
    cv::circle(big, cv::Point(cvRound(cx * 8), cvRound(cy * 8)), 9 * 8, cv::Scalar(90), cv::FILLED);
    cv::circle(big, cv::Point(cvRound(cx * 8), cvRound(cy * 8)), 4 * 8, cv::Scalar(25), cv::FILLED);
    cv::Mat eye;
    cv::resize(big, eye, cv::Size(60, 40), 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(eye, eye, cv::Size(3, 3), 0.8);
    cv::Mat noise(eye.size(), CV_16S);
    cv::RNG(static_cast<uint64_t>(trial + 1)).fill(noise, cv::RNG::NORMAL, 0, 4);
    cv::Mat noisy;
    eye.convertTo(noisy, CV_16S);
    noisy += noise;
    noisy.convertTo(eye, CV_8U);
    const EyeCentre c = locateEyeCentre(eye, cv::Rect(0, 0, eye.cols, eye.rows));
    ASSERT_TRUE(c.ok);
    // The drawn disc's centre, in the resampled image's pixel coordinates.
    const double tx = (cvRound(cx * 8) + 0.5) / 8 - 0.5, ty = (cvRound(cy * 8) + 0.5) / 8 - 0.5;
    worst = std::max(worst, std::hypot(c.centre.x - tx, c.centre.y - ty));
  }
  std::printf("drawn eyes: worst %.2f px\n", worst);
  EXPECT_LT(worst, 0.5);

  cv::Mat two(40, 100, CV_8U, cv::Scalar(220));
  cv::circle(two, cv::Point(20, 20), 8, cv::Scalar(30), cv::FILLED);
  cv::circle(two, cv::Point(75, 20), 8, cv::Scalar(30), cv::FILLED);
  cv::Mat right_only = cv::Mat::zeros(two.size(), CV_8U);
  right_only(cv::Rect(50, 0, 50, 40)).setTo(255);
  const EyeCentre c = locateEyeCentre(two, cv::Rect(0, 0, 100, 40), right_only);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.centre.x, 75, 1.0);
  EXPECT_NEAR(c.centre.y, 20, 1.0);
}

// Nothing to find, or the wrong input: no centre, or a clear error; never a crash.
TEST(EyeCentre, FlatOrTinyOrWrongInput) {
  const cv::Mat flat(30, 40, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(locateEyeCentre(flat, cv::Rect(0, 0, 40, 30)).ok);
  EXPECT_FALSE(locateEyeCentre(flat, cv::Rect(38, 28, 10, 10)).ok);  // mostly outside the image
  EXPECT_THROW(locateEyeCentre(cv::Mat(30, 40, CV_8UC3), cv::Rect(0, 0, 40, 30)), std::invalid_argument);
  EXPECT_THROW(locateEyeCentre(flat, cv::Rect(0, 0, 40, 30), cv::Mat(5, 5, CV_8U)), std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
