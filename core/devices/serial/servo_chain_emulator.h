#pragma once
// The device side of a chain of Dynamixel X-series servos in velocity mode, on the master side of
// a pseudo-terminal: what the head's driver is tested against with no servo attached. Each servo
// has the control table's addresses the driver uses (model number 0, ID 7, operating mode 11,
// velocity limit 44, position limits 48 and 52, torque enable 64, hardware error status 70, goal
// velocity 104, profile acceleration 108, realtime tick 120 (ms, wrapping at 32768), present
// velocity 128, present position 132) and
// answers ping, read, write, sync read, sync write and reboot as the servo would: a write to the
// EEPROM area (below 64) with the torque on is an access error, a goal velocity beyond the
// velocity limit a data-limit error (and ignored), any instruction to a servo in a hardware-error
// state gets the alert bit. step() reads what has arrived, answers it, and moves each servo at
// its goal velocity for dt, reached at its profile acceleration and held within its position
// limits.
//
// Faults for the tests: a servo that never answers, an answer sent with a wrong CRC, a servo in
// a hardware-error state (its torque off until a reboot), and the line closed (as if unplugged).
// Throws std::runtime_error when no pseudo-terminal can be opened.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "devices/serial/dynamixel_protocol.h"
#include "devices/serial/pty_device.h"

namespace gazelab {

class ServoChainEmulator {
 public:
  explicit ServoChainEmulator(const std::vector<std::uint8_t>& ids, std::uint16_t model = 1020);
  ServoChainEmulator(const ServoChainEmulator&) = delete;
  ServoChainEmulator& operator=(const ServoChainEmulator&) = delete;

  const std::string& path() const { return line_.path(); }  // the line the driver opens; empty while unplugged
  void step(double dt);

  void setSilent(std::uint8_t id, bool silent);
  void corruptNextAnswer() { corrupt_next_ = true; }
  void setHardwareError(std::uint8_t id, std::uint8_t bits);
  void unplug() { line_.unplug(); }
  void plugIn() { line_.plugIn(); }  // a new line, at a new path

  std::int32_t presentPosition(std::uint8_t id) const { return value(id, 132); }
  std::int32_t goalVelocity(std::uint8_t id) const { return value(id, 104); }
  bool torqueOn(std::uint8_t id) const { return servos_.at(id).table[64] != 0; }
  int packets() const { return packets_; }
  int corruptPackets() const { return parser_.corrupt(); }

 private:
  struct Servo {
    std::vector<std::uint8_t> table = std::vector<std::uint8_t>(256, 0);
    bool silent = false;
    double position = 2048;  // ticks, between reads
    double velocity = 0;     // velocity units (0.229 rpm), on its profile
  };
  std::int32_t value(std::uint8_t id, std::uint16_t address) const;
  void answer(std::uint8_t id, std::uint8_t error, const std::vector<std::uint8_t>& params);
  void handle(const dynamixel::Packet& p);
  std::uint8_t writeTable(Servo& s, std::uint16_t address, const std::uint8_t* data, std::size_t n);
  PtyDevice line_;
  std::map<std::uint8_t, Servo> servos_;
  dynamixel::PacketParser parser_{false};
  bool corrupt_next_ = false;
  double elapsed_s_ = 0;
  int packets_ = 0;
};

}  // namespace gazelab
