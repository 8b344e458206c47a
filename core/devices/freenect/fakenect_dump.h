#pragma once
// A Kinect stream written as a fakenect dump, the format libfreenect 0.5's fakenect-record
// writes and fakenect replays to any libfreenect program: INDEX.txt lists one file per line,
// named TYPE-WALLSECONDS-DEVICETICKS.EXT; `r-*.ppm` is 640x480 RGB24 (binary PPM), `d-*.pgm`
// 640x480 11-bit depth as little-endian uint16 behind a binary-PGM header, `a-*.dump` the
// 12 bytes of freenect_raw_tilt_state. Only the Kinect's 640x480 modes exist in fakenect: a
// frame of another size is refused. Device ticks run at the Kinect's 60 MHz from a start
// chosen so that the 32-bit counter wraps three seconds in, as a real Kinect's does every 71.6 s.
#include <cstdint>
#include <fstream>
#include <string>

#include "devices/samples.h"

namespace gazelab {

constexpr double kKinectTickRate = 60e6;  // the Kinect v1's timestamp clock, ticks per second

// The dump's device timestamp for a session stamp.
std::uint32_t fakenectTicks(TimestampNs stamp);

class FakenectDumpWriter {
 public:
  // Creates `dir` (or uses an empty one); refuses a folder that already holds a dump.
  explicit FakenectDumpWriter(const std::string& dir);
  // Appends the tilt state, the depth and the colour of one frame, all at the frame's stamp.
  // Throws std::runtime_error naming the file that cannot be written.
  void write(const RgbdFrame& frame, const TiltState& tilt);
  std::int64_t frames() const { return frames_; }
  const std::string& dir() const { return dir_; }

 private:
  void add(const std::string& name, const std::string& bytes);
  std::string dir_;
  std::ofstream index_;
  std::int64_t frames_ = 0;
};

}  // namespace gazelab
