#include "devices/freenect/fakenect_dump.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "util/atomic_file.h"

namespace gazelab {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kTickStart = (std::uint64_t{1} << 32) - static_cast<std::uint64_t>(3 * kKinectTickRate);
constexpr double kWallStart = 1000.0;  // fakenect reads only the differences

void putLe16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}

std::int16_t accelCounts(double metres_per_s2) {
  // libfreenect: 819 counts per g (FREENECT_COUNTS_PER_G), g = 9.80665.
  return static_cast<std::int16_t>(std::lround(std::clamp(metres_per_s2 / 9.80665 * 819.0, -32768.0, 32767.0)));
}

}  // namespace

std::uint32_t fakenectTicks(TimestampNs stamp) {
  const auto ticks = static_cast<std::uint64_t>(std::llround(toSeconds(stamp) * kKinectTickRate));
  return static_cast<std::uint32_t>((kTickStart + ticks) & 0xffffffffu);
}

FakenectDumpWriter::FakenectDumpWriter(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the fakenect dump's folder: " + ec.message());
  if (fs::exists(fs::path(dir) / "INDEX.txt")) throw std::runtime_error(dir + ": already holds a fakenect dump (INDEX.txt)");
  index_.open(fs::path(dir) / "INDEX.txt");
  if (!index_) throw std::runtime_error(dir + "/INDEX.txt: cannot be written");
}

void FakenectDumpWriter::add(const std::string& name, const std::string& bytes) {
  writeTextFile((fs::path(dir_) / name).string(), bytes);
  index_ << name << '\n';
  index_.flush();
  if (!index_) throw std::runtime_error(dir_ + "/INDEX.txt: cannot be written");
}

void FakenectDumpWriter::write(const RgbdFrame& frame, const TiltState& tilt) {
  if (frame.color.size() != cv::Size(640, 480) || frame.color.type() != CV_8UC3)
    throw std::runtime_error(dir_ + ": fakenect replays only 640x480 colour; this frame's is " + std::to_string(frame.color.cols) + "x" +
                             std::to_string(frame.color.rows));
  if (frame.disparity.size() != cv::Size(640, 480) || frame.disparity.type() != CV_16UC1)
    throw std::runtime_error(dir_ + ": fakenect replays only 640x480 11-bit depth");
  char stem[64];
  std::snprintf(stem, sizeof stem, "-%f-%u", kWallStart + toSeconds(frame.stamp), fakenectTicks(frame.stamp));

  std::string a(12, '\0');
  const std::int16_t acc[3] = {accelCounts(tilt.accelerometer.x()), accelCounts(tilt.accelerometer.y()), accelCounts(tilt.accelerometer.z())};
  for (int i = 0; i < 3; ++i) {
    a[2 * i] = static_cast<char>(static_cast<std::uint16_t>(acc[i]) & 0xff);
    a[2 * i + 1] = static_cast<char>(static_cast<std::uint16_t>(acc[i]) >> 8);
  }
  a[6] = static_cast<char>(static_cast<std::int8_t>(std::lround(std::clamp(tilt.tilt_deg, -31.0, 31.0) * 2)));  // half degrees
  a[8] = static_cast<char>(tilt.moving ? 4 : 0);  // TILT_STATUS_MOVING, else stopped
  add(std::string("a") + stem + ".dump", a);

  std::string d = "P5 640 480 65535\n";
  d.reserve(d.size() + 640 * 480 * 2);
  for (int y = 0; y < 480; ++y) {
    const auto* row = frame.disparity.ptr<std::uint16_t>(y);
    for (int x = 0; x < 640; ++x) putLe16(d, row[x]);
  }
  add(std::string("d") + stem + ".pgm", d);

  cv::Mat rgb;
  cv::cvtColor(frame.color, rgb, cv::COLOR_BGR2RGB);
  std::string r = "P6 640 480 255\n";
  r.append(reinterpret_cast<const char*>(rgb.data), rgb.total() * 3);
  add(std::string("r") + stem + ".ppm", r);
  ++frames_;
}

}  // namespace gazelab
