#pragma once
// The device side of a pseudo-terminal: what an emulated serial device holds, while the driver
// under test opens path() as it would a USB adapter. Reads never block; unplug() closes the
// device side (the driver's next read or write finds the line gone) and plugIn() opens a new
// one, at a new path. Throws std::runtime_error when no pseudo-terminal can be opened.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gazelab {

class PtyDevice {
 public:
  PtyDevice();  // plugged in
  ~PtyDevice();
  PtyDevice(const PtyDevice&) = delete;
  PtyDevice& operator=(const PtyDevice&) = delete;

  const std::string& path() const { return path_; }  // empty while unplugged
  bool pluggedIn() const { return master_ >= 0; }
  // What the driver has written since the last call.
  std::vector<std::uint8_t> readAvailable();
  void write(const std::vector<std::uint8_t>& bytes);  // dropped while unplugged
  void unplug();
  void plugIn();

 private:
  int master_ = -1;
  std::string path_;
};

}  // namespace gazelab
