#include "devices/serial/dynamixel_bus.h"

#include <chrono>

namespace gazelab {

using namespace dynamixel;

DynamixelBus::DynamixelBus(SerialPort port, double timeout_s, int retries) : port_(std::move(port)), timeout_s_(timeout_s), retries_(retries) {
  if (!(timeout_s > 0) || retries < 0) throw std::invalid_argument("a Dynamixel bus needs a positive timeout and no negative retries");
}

std::vector<Packet> DynamixelBus::exchange(const std::vector<std::uint8_t>& packet, const std::vector<std::uint8_t>& from, std::size_t data_bytes) {
  std::string last;
  DynamixelError::Kind kind = DynamixelError::Kind::Silent;
  std::uint8_t culprit = from.empty() ? 0 : from.front();
  for (int attempt = 0; attempt <= retries_; ++attempt) {
    if (attempt > 0) ++retries_used_;
    port_.discardInput();
    parser_.clear();
    const int corrupt_before = parser_.corrupt();
    port_.write(packet.data(), packet.size());
    std::vector<Packet> answers;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s_ * static_cast<double>(std::max<std::size_t>(from.size(), 1)));
    std::uint8_t buf[256];
    while (answers.size() < from.size()) {
      while (auto p = parser_.next()) {
        if (answers.size() < from.size() && p->id == from[answers.size()]) answers.push_back(std::move(*p));
      }
      if (answers.size() == from.size()) break;
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) break;
      parser_.feed(buf, port_.read(buf, sizeof buf, left));
    }
    if (answers.size() == from.size()) {
      for (const Packet& a : answers) {
        if (a.error != 0)
          throw DynamixelError(DynamixelError::Kind::Servo, a.id, a.error, "Dynamixel servo " + std::to_string(a.id) + " on " + port_.path() + ": " + errorText(a.error));
        if (data_bytes > 0 && a.params.size() != data_bytes) {
          kind = DynamixelError::Kind::Corrupt;
          culprit = a.id;
          last = std::to_string(a.params.size()) + " bytes where " + std::to_string(data_bytes) + " were asked for";
          answers.clear();
          break;
        }
      }
      if (!answers.empty() || from.empty()) return answers;
      continue;
    }
    culprit = from[answers.size()];
    if (parser_.corrupt() > corrupt_before) {
      kind = DynamixelError::Kind::Corrupt;
      last = parser_.lastProblem();
    } else {
      kind = DynamixelError::Kind::Silent;
      last = "no answer within " + std::to_string(static_cast<int>(timeout_s_ * 1000)) + " ms";
    }
  }
  throw DynamixelError(kind, culprit, 0,
                       "Dynamixel servo " + std::to_string(culprit) + " on " + port_.path() + ": " + last + " (" + std::to_string(retries_ + 1) + " tries)");
}

std::uint16_t DynamixelBus::ping(std::uint8_t id) {
  const auto a = exchange(encodeInstruction(id, kPing, {}), {id}, 3);
  return static_cast<std::uint16_t>(a[0].params[0] | a[0].params[1] << 8);
}

std::vector<std::uint8_t> DynamixelBus::read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  return exchange(encodeInstruction(id, kRead, readParams(address, length)), {id}, length)[0].params;
}

void DynamixelBus::write(std::uint8_t id, std::uint16_t address, const std::vector<std::uint8_t>& data) {
  exchange(encodeInstruction(id, kWrite, writeParams(address, data)), {id}, 0);
}

void DynamixelBus::reboot(std::uint8_t id) { exchange(encodeInstruction(id, kReboot, {}), {id}, 0); }

void DynamixelBus::syncWrite(std::uint16_t address, std::uint16_t length, const std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>>& data) {
  const auto packet = encodeInstruction(kBroadcastId, kSyncWrite, syncWriteParams(address, length, data));
  port_.write(packet.data(), packet.size());
}

std::vector<std::vector<std::uint8_t>> DynamixelBus::syncRead(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids) {
  std::vector<std::vector<std::uint8_t>> out;
  for (Packet& p : exchange(encodeInstruction(kBroadcastId, kSyncRead, syncReadParams(address, length, ids)), ids, length)) out.push_back(std::move(p.params));
  return out;
}

}  // namespace gazelab
