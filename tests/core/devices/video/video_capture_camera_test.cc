#include "devices/video/video_capture_camera.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace gazelab {
namespace {

const std::string kData = OPENCV_SAMPLES_DIR;

CameraModel anyModel() { return CameraModel{}; }

// The frame is the photograph: OpenCV's decoders may round a JPEG's pixels one grey level apart.
void expectThePhotograph(const cv::Mat& frame, const std::string& file) {
  const cv::Mat photo = cv::imread(file);
  ASSERT_EQ(frame.size(), photo.size());
  EXPECT_LE(cv::norm(frame, photo, cv::NORM_INF), 1.0) << file;
  EXPECT_LT(cv::norm(frame, photo, cv::NORM_L1) / static_cast<double>(photo.total() * 3), 0.05) << file;
}

// OpenCV's real chessboard photographs (left01.jpg ...) as an image sequence at 10 Hz on the
// session clock: each grab gives the newest frame whose time has come, the ones between dropped,
// each the photograph itself; the sequence ends where its numbers do (left10.jpg is missing).
TEST(VideoCaptureCamera, PlaysARealImageSequenceOnTheSessionClock) {
  if (!std::filesystem::exists(kData + "/left01.jpg")) GTEST_SKIP() << kData << " has no left01.jpg (Debian's opencv-doc)";
  ManualClock clock(fromSeconds(5.0));
  VideoCaptureCamera camera("Head camera left", kData + "/left%02d.jpg", 640, 480, 10.0, clock, anyModel);
  auto first = camera.grab();
  ASSERT_TRUE(first) << camera.status().message;
  EXPECT_EQ(first->stamp, fromSeconds(5.0));
  EXPECT_EQ(first->index, 0);
  expectThePhotograph(first->image, kData + "/left01.jpg");
  clock.set(fromSeconds(5.05));
  EXPECT_FALSE(camera.grab());  // the next is due at 5.1 s
  clock.set(fromSeconds(5.35));
  auto later = camera.grab();
  ASSERT_TRUE(later);
  EXPECT_EQ(later->index, 3);
  EXPECT_EQ(later->stamp, fromSeconds(5.3));
  expectThePhotograph(later->image, kData + "/left04.jpg");
  EXPECT_TRUE(camera.status().connected);
  EXPECT_FALSE(camera.status().fault) << camera.status().message;
  clock.set(fromSeconds(60.0));
  auto last = camera.grab();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->index, 8);
  expectThePhotograph(last->image, kData + "/left09.jpg");
  EXPECT_FALSE(camera.grab());
  EXPECT_FALSE(camera.status().connected);
  EXPECT_NE(camera.status().message.find("end of the recording"), std::string::npos) << camera.status().message;
}

// A real video (OpenCV's Megamind.avi) at its own timestamps; the same video where the lab
// expects another image size is refused, naming both sizes; a damaged copy of it
// (Megamind_bugy.avi) plays what it can and ends without a crash; a missing file is named.
TEST(VideoCaptureCamera, PlaysARealVideoAndRefusesWhatItCannot) {
  if (!std::filesystem::exists(kData + "/Megamind.avi")) GTEST_SKIP() << kData << " has no Megamind.avi (Debian's opencv-doc)";
  ManualClock clock(0);
  VideoCaptureCamera probe("probe", kData + "/Megamind.avi", 1, 1, 30.0, clock, anyModel);
  EXPECT_FALSE(probe.grab());
  const std::string refused = probe.status().message;
  EXPECT_NE(refused.find("the lab's head cameras give 1x1 colour"), std::string::npos) << refused;
  int w = 0, h = 0;
  ASSERT_EQ(std::sscanf(refused.c_str() + refused.find(": a ") + 4, "%dx%d", &w, &h), 2) << refused;

  VideoCaptureCamera camera("Head camera left", kData + "/Megamind.avi", w, h, 30.0, clock, anyModel);
  ASSERT_TRUE(camera.grab()) << camera.status().message;
  clock.set(fromSeconds(1.0));
  auto f = camera.grab();
  ASSERT_TRUE(f);
  std::printf("Megamind.avi: %dx%d, frame %lld at 1 s, stamped %.3f s\n", w, h, static_cast<long long>(f->index), toSeconds(f->stamp));
  EXPECT_GE(f->index, 20);  // about 24 frames a second
  EXPECT_LE(f->index, 31);
  EXPECT_LE(f->stamp, fromSeconds(1.0));
  EXPECT_GT(f->stamp, fromSeconds(0.9));

  VideoCaptureCamera damaged("Head camera right", kData + "/Megamind_bugy.avi", w, h, 30.0, clock, anyModel);
  clock.set(fromSeconds(1000.0));
  int frames = 0;
  while (damaged.grab()) ++frames;
  std::printf("Megamind_bugy.avi: ended after %d grab(s): %s\n", frames, damaged.status().message.c_str());
  EXPECT_FALSE(damaged.status().connected);

  VideoCaptureCamera missing("Head camera left", "/nonexistent/head.avi", w, h, 30.0, clock, anyModel);
  EXPECT_FALSE(missing.grab());
  EXPECT_NE(missing.status().message.find("/nonexistent/head.avi: OpenCV cannot open it"), std::string::npos) << missing.status().message;
}

}  // namespace
}  // namespace gazelab
