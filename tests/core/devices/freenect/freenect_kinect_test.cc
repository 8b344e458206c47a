#include "devices/freenect/freenect_kinect.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <gtest/gtest.h>

#include "calibration/capture_folder.h"
#include "devices/freenect/fakenect_dump.h"

// Run under Debian's fakenect (its libfreenect first on the library path, tests/CMakeLists.txt):
// each test writes its own dump and points FAKENECT_PATH at it before the backend opens the
// device, which is when fakenect reads it.

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// A real Kinect v1's disparity (Herrera's sample, ../shared/data/kinect-herrera: its 55 raw
// 11-bit images, with the real sensor's holes, 2047) replayed through libfreenect: the backend must
// give every frame, in order, each depth image bit for bit with the colour written beside it,
// on a session clock that never goes back, and the dump's end as a lost device.
TEST(FreenectKinect, GivesARealKinectsDisparityBitForBit) {
  const fs::path data = fs::path(GAZELAB_SHARED_DATA_DIR) / "kinect-herrera";
  if (!fs::is_directory(data)) GTEST_SKIP() << data << " is absent: the real-Kinect test needs ../shared/data (its README)";
  std::vector<std::string> numbers;
  for (const auto& e : fs::directory_iterator(data)) {
    const std::string name = e.path().filename().string();
    if (name.size() == 10 && name.substr(4) == "-d.pgm") numbers.push_back(name.substr(0, 4));
  }
  std::sort(numbers.begin(), numbers.end());
  ASSERT_EQ(numbers.size(), 55u);  // the README's count

  const fs::path dump = fs::temp_directory_path() / "gazelab_freenect_herrera";
  fs::remove_all(dump);
  std::vector<RgbdFrame> written;
  {
    FakenectDumpWriter writer(dump.string());
    for (size_t k = 0; k < numbers.size(); ++k) {
      RgbdFrame f;
      f.stamp = fromSeconds(0.5 + static_cast<double>(k) / 30.0);
      f.disparity = readDisparityImage((data / (numbers[k] + "-d.pgm")).string(), {640, 480});
      // The colour of the Kinect's 1280x1024 mode, brought to the 640x480 one fakenect replays
      // (grey for the frames that have none).
      const fs::path color = data / (numbers[k] + "-c1.jpg");
      if (fs::exists(color)) {
        cv::Mat high = cv::imread(color.string(), cv::IMREAD_COLOR), half;
        ASSERT_EQ(high.size(), cv::Size(1280, 1024)) << color;
        cv::resize(high, half, {640, 512}, 0, 0, cv::INTER_AREA);
        f.color = half(cv::Rect(0, 16, 640, 480)).clone();
      } else {
        f.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(128));
      }
      writer.write(f, TiltState{});
      written.push_back(f);
    }
  }
  int holes = 0;
  for (const RgbdFrame& f : written) holes += cv::countNonZero(f.disparity == 2047);
  std::printf("%zu real frames written, %.1f%% of their pixels without a reading (2047)\n", written.size(),
              100.0 * holes / (static_cast<double>(written.size()) * 640 * 480));
  ASSERT_EQ(::setenv("FAKENECT_PATH", dump.c_str(), 1), 0);

  SteadyClock clock;
  FreenectKinect kinect(LabConfig::load(defaultLabFilePath()).kinect, clock);
  std::vector<RgbdFrame> got;
  std::vector<DeviceEvent> events;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  bool lost = false;
  while (!lost && std::chrono::steady_clock::now() < give_up) {
    while (auto f = kinect.grab()) got.push_back(std::move(*f));
    for (DeviceEvent& e : kinect.takeEvents()) {
      lost = lost || e.kind == "device_lost";
      events.push_back(std::move(e));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  while (auto f = kinect.grab()) got.push_back(std::move(*f));
  EXPECT_TRUE(lost) << "the dump's end was not a lost device";
  ASSERT_EQ(got.size(), written.size());
  int differing = 0;
  for (size_t k = 0; k < got.size(); ++k) {
    differing += cv::countNonZero(got[k].disparity != written[k].disparity) > 0;
    cv::Mat diff;
    cv::absdiff(got[k].color, written[k].color, diff);
    differing += cv::countNonZero(diff.reshape(1)) > 0;
    if (k > 0) EXPECT_GT(got[k].stamp, got[k - 1].stamp);
  }
  EXPECT_EQ(differing, 0);
  std::printf("%zu frames replayed through libfreenect, identical; %zu events\n", got.size(), events.size());
  fs::remove_all(dump);
}

}  // namespace
}  // namespace gazelab
