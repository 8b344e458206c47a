#pragma once
// The device side of a daisy chain of Sony VISCA block cameras on one serial line (a
// pseudo-terminal, pty_device.h): what the head's camera driver is tested against with no camera
// attached. The cameras power on without an address; AddressSet (88 30 01 FF) numbers them along
// the chain and IF_Clear (88 01 00 01 FF) comes back round it. Each camera then answers as an
// FCB block camera does:
//   zoom direct (8x 01 04 47 0p 0q 0r 0s FF), focus direct (8x 01 04 48 ...), focus manual and
//   auto (8x 01 04 38 03 / 02 FF): acknowledge on one of its two sockets, completion when the lens
//   has arrived (it travels at the lens's speed); both sockets busy is a buffer-full error;
//   focus direct in auto focus is not executable;
//   zoom and focus position inquiries (8x 09 04 47 / 48 FF): the position now;
//   anything else: a syntax error; a message over 16 bytes: a message-length error.
// Positions are clamped to the lens's range (zoom 0 wide .. 0x4000 tele, focus 0x1000 far ..
// 0xC000 near). Faults for the tests: a silent camera, and the line unplugged and plugged in again.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "devices/serial/pty_device.h"

namespace gazelab {

class ViscaCameraEmulator {
 public:
  static constexpr int kZoomTele = 0x4000, kFocusFar = 0x1000, kFocusNear = 0xC000;
  explicit ViscaCameraEmulator(int cameras, double zoom_travel_s = 2.4, double focus_travel_s = 1.5);

  const std::string& path() const { return line_.path(); }
  // Reads what has arrived, answers it, moves each lens for dt and completes what has arrived.
  void step(double dt);

  int zoomPosition(int address) const { return static_cast<int>(std::lround(at(address).zoom)); }
  int focusPosition(int address) const { return static_cast<int>(std::lround(at(address).focus)); }
  bool addressed() const { return addressed_; }
  int messages() const { return messages_; }

  void setSilent(int address, bool silent) { at(address).silent = silent; }
  void unplug() { line_.unplug(); }
  void plugIn() { line_.plugIn(); }

 private:
  struct Motion {
    bool busy = false;
    bool focus = false;  // which lens group the socket moves
  };
  struct Camera {
    double zoom = 0, focus = kFocusFar;
    double zoom_goal = 0, focus_goal = kFocusFar;
    bool auto_focus = false;
    bool silent = false;
    Motion socket[2];
  };
  Camera& at(int address) { return cameras_.at(static_cast<std::size_t>(address - 1)); }
  const Camera& at(int address) const { return cameras_.at(static_cast<std::size_t>(address - 1)); }
  void handle(const std::vector<std::uint8_t>& m);
  void reply(int address, std::vector<std::uint8_t> body);
  void startMotion(int address, bool focus, int goal);
  PtyDevice line_;
  std::vector<Camera> cameras_;
  std::vector<std::uint8_t> buffer_;
  double zoom_speed_, focus_speed_;  // positions per second
  bool addressed_ = false;
  int messages_ = 0;
};

}  // namespace gazelab
