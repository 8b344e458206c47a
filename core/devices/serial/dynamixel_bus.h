#pragma once
// Transactions with a chain of Dynamixel servos on one serial line (Protocol 2.0,
// dynamixel_protocol.h): each instruction sent whole, its answers awaited within the timeout, and
// sent again up to `retries` times when an answer is missing or corrupt. Broadcast instructions
// (sync write) have no answer. Gives the servos' data; refuses with DynamixelError, naming the
// servo, a servo that stays silent, answers that stay corrupt, and a servo's own error byte
// (not retried: the servo has spoken). SerialLineError passes through when the line is gone.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "devices/serial/dynamixel_protocol.h"
#include "devices/serial/serial_port.h"

namespace gazelab {

class DynamixelError : public std::runtime_error {
 public:
  enum class Kind { Silent, Corrupt, Servo };
  DynamixelError(Kind kind, std::uint8_t id, std::uint8_t error, const std::string& what)
      : std::runtime_error(what), kind(kind), id(id), error(error) {}
  Kind kind;
  std::uint8_t id;
  std::uint8_t error;  // the servo's error byte, for Kind::Servo
};

class DynamixelBus {
 public:
  explicit DynamixelBus(SerialPort port, double timeout_s = 0.02, int retries = 2);

  std::uint16_t ping(std::uint8_t id);  // the servo's model number
  std::vector<std::uint8_t> read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
  void write(std::uint8_t id, std::uint16_t address, const std::vector<std::uint8_t>& data);
  void reboot(std::uint8_t id);  // clears a hardware error; the servo's torque is off after it
  void syncWrite(std::uint16_t address, std::uint16_t length, const std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>>& data);
  // Each servo's `length` bytes, in the order of `ids`.
  std::vector<std::vector<std::uint8_t>> syncRead(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids);

  int retriesUsed() const { return retries_used_; }
  const SerialPort& port() const { return port_; }

 private:
  // Sends the packet and gathers one answer from each of `from`, in order.
  std::vector<dynamixel::Packet> exchange(const std::vector<std::uint8_t>& packet, const std::vector<std::uint8_t>& from, std::size_t data_bytes);
  SerialPort port_;
  double timeout_s_;
  int retries_;
  int retries_used_ = 0;
  dynamixel::PacketParser parser_{true};
};

}  // namespace gazelab
