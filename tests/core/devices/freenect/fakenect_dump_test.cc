#include "devices/freenect/fakenect_dump.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include <unistd.h>
#include <gtest/gtest.h>

#include "../../mutations.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

RgbdFrame frameAt(double seconds, int seed) {
  RgbdFrame f;
  f.stamp = fromSeconds(seconds);
  f.color = cv::Mat(480, 640, CV_8UC3);
  f.disparity = cv::Mat(480, 640, CV_16UC1);
  cv::randu(f.color, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::theRNG().state = static_cast<std::uint64_t>(seed);
  cv::randu(f.disparity, cv::Scalar(0), cv::Scalar(2048));
  return f;
}

TEST(FakenectDump, WritesLibfreenectsRecordFormat) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-fakenect-dump-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const RgbdFrame f0 = frameAt(0.033, 1), f1 = frameAt(0.066, 2);
  TiltState tilt;
  tilt.tilt_deg = -4.5;
  tilt.accelerometer = Eigen::Vector3d(0.0, 9.80665, -0.5);
  {
    FakenectDumpWriter w(dir.string());
    w.write(f0, tilt);
    w.write(f1, tilt);
    EXPECT_EQ(w.frames(), 2);
  }
  // INDEX.txt: a, d, r per frame, named TYPE-WALL-TICKS.EXT with the Kinect's 60 MHz ticks.
  std::istringstream index(testing::fileText(dir / "INDEX.txt"));
  std::vector<std::string> names;
  for (std::string line; std::getline(index, line);) names.push_back(line);
  ASSERT_EQ(names.size(), 6u);
  const std::uint32_t t0 = fakenectTicks(f0.stamp), t1 = fakenectTicks(f1.stamp);
  EXPECT_EQ(static_cast<std::uint32_t>(t1 - t0), 1'980'000u);  // 33 ms at 60 MHz, across the wrap if any
  char expected[64];
  std::snprintf(expected, sizeof expected, "d-%f-%u.pgm", 1000.033, t0);
  EXPECT_EQ(names[1], expected);
  EXPECT_EQ(names[0].substr(0, 2), "a-");
  EXPECT_EQ(names[2].substr(0, 2), "r-");

  // Depth: a binary-PGM header, then little-endian 16-bit values.
  const std::string d = testing::fileText(dir / names[1]);
  const std::string dh = "P5 640 480 65535\n";
  ASSERT_EQ(d.size(), dh.size() + 640 * 480 * 2);
  EXPECT_EQ(d.substr(0, dh.size()), dh);
  for (int i : {0, 1, 12345, 640 * 480 - 1}) {
    const auto v = static_cast<std::uint16_t>(static_cast<unsigned char>(d[dh.size() + 2 * i]) |
                                              static_cast<unsigned char>(d[dh.size() + 2 * i + 1]) << 8);
    EXPECT_EQ(v, f0.disparity.at<std::uint16_t>(i / 640, i % 640)) << i;
  }
  // Colour: binary PPM in RGB order.
  const std::string r = testing::fileText(dir / names[2]);
  const std::string rh = "P6 640 480 255\n";
  ASSERT_EQ(r.size(), rh.size() + 640 * 480 * 3);
  const cv::Vec3b bgr = f0.color.at<cv::Vec3b>(100, 200);
  const std::size_t at = rh.size() + 3 * (100 * 640 + 200);
  EXPECT_EQ(static_cast<unsigned char>(r[at]), bgr[2]);
  EXPECT_EQ(static_cast<unsigned char>(r[at + 2]), bgr[0]);
  // The tilt state: freenect_raw_tilt_state's 12 bytes, 819 counts per g, half degrees.
  const std::string a = testing::fileText(dir / names[0]);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(static_cast<std::int16_t>(static_cast<unsigned char>(a[2]) | static_cast<unsigned char>(a[3]) << 8), 819);
  EXPECT_EQ(static_cast<std::int8_t>(a[6]), -9);

  // A folder that holds a dump already is refused; a frame fakenect cannot replay is refused.
  EXPECT_THROW(FakenectDumpWriter(dir.string()), std::runtime_error);
  fs::remove_all(dir);
  FakenectDumpWriter w(dir.string());
  RgbdFrame big = f0;
  big.color = cv::Mat(1024, 1280, CV_8UC3, cv::Scalar::all(0));
  try {
    w.write(big, tilt);
    ADD_FAILURE() << "a 1280x1024 frame was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1280x1024"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
