#include "devices/serial/servo_chain_emulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazelab {

using namespace dynamixel;

namespace {
constexpr double kTicksPerRev = 4096, kRpmPerUnit = 0.229, kRevPerMin2PerUnit = 214.577;

void put32(std::vector<std::uint8_t>& t, std::uint16_t address, std::int32_t v) {
  const auto b = le32(v);
  std::copy(b.begin(), b.end(), t.begin() + address);
}
}  // namespace

ServoChainEmulator::ServoChainEmulator(const std::vector<std::uint8_t>& ids, std::uint16_t model) {
  for (std::uint8_t id : ids) {
    Servo s;
    s.table[0] = static_cast<std::uint8_t>(model & 0xFF);
    s.table[1] = static_cast<std::uint8_t>(model >> 8);
    s.table[6] = 46;  // firmware
    s.table[7] = id;
    s.table[11] = 1;  // velocity control
    put32(s.table, 44, 200);
    put32(s.table, 48, 4095);
    put32(s.table, 52, 0);
    put32(s.table, 132, 2048);
    servos_[id] = s;
  }
}


void ServoChainEmulator::setSilent(std::uint8_t id, bool silent) { servos_.at(id).silent = silent; }

void ServoChainEmulator::setHardwareError(std::uint8_t id, std::uint8_t bits) {
  Servo& s = servos_.at(id);
  s.table[70] = bits;
  if (bits) s.table[64] = 0;  // a servo in an error state drops its torque
}

std::int32_t ServoChainEmulator::value(std::uint8_t id, std::uint16_t address) const { return readLe32(&servos_.at(id).table[address]); }

void ServoChainEmulator::answer(std::uint8_t id, std::uint8_t error, const std::vector<std::uint8_t>& params) {
  if (servos_.at(id).silent) return;
  std::vector<std::uint8_t> bytes = encodeStatus(id, static_cast<std::uint8_t>(error | (servos_.at(id).table[70] ? kAlertBit : 0)), params);
  if (corrupt_next_) bytes.back() ^= 0x5A, corrupt_next_ = false;
  line_.write(bytes);
}

std::uint8_t ServoChainEmulator::writeTable(Servo& s, std::uint16_t address, const std::uint8_t* data, std::size_t n) {
  if (address + n > s.table.size()) return static_cast<std::uint8_t>(ErrorNumber::Access);
  if (address < 64 && s.table[64]) return static_cast<std::uint8_t>(ErrorNumber::Access);  // EEPROM with the torque on
  if (address <= 64 && address + n > 64 && s.table[70] && data[64 - address]) return static_cast<std::uint8_t>(ErrorNumber::ResultFail);
  if (address == 104 && n == 4 && std::abs(readLe32(data)) > readLe32(&s.table[44])) return static_cast<std::uint8_t>(ErrorNumber::DataLimit);
  std::copy(data, data + n, s.table.begin() + address);
  return 0;
}

void ServoChainEmulator::handle(const Packet& p) {
  ++packets_;
  auto servo = [&](std::uint8_t id) -> Servo* {
    const auto it = servos_.find(id);
    return it == servos_.end() ? nullptr : &it->second;
  };
  const std::vector<std::uint8_t>& q = p.params;
  switch (p.instruction) {
    case kPing:
      for (auto& [id, s] : servos_)
        if (p.id == id || p.id == kBroadcastId) answer(id, 0, {s.table[0], s.table[1], s.table[6]});
      return;
    case kRead: {
      Servo* s = servo(p.id);
      if (!s) return;
      if (q.size() != 4) return answer(p.id, static_cast<std::uint8_t>(ErrorNumber::DataLength), {});
      const std::size_t address = q[0] | q[1] << 8, length = q[2] | q[3] << 8;
      if (address + length > s->table.size()) return answer(p.id, static_cast<std::uint8_t>(ErrorNumber::Access), {});
      return answer(p.id, 0, std::vector<std::uint8_t>(s->table.begin() + static_cast<long>(address), s->table.begin() + static_cast<long>(address + length)));
    }
    case kWrite: {
      Servo* s = servo(p.id);
      if (!s) return;
      if (q.size() < 3) return answer(p.id, static_cast<std::uint8_t>(ErrorNumber::DataLength), {});
      return answer(p.id, writeTable(*s, static_cast<std::uint16_t>(q[0] | q[1] << 8), q.data() + 2, q.size() - 2), {});
    }
    case kSyncWrite: {
      if (q.size() < 4) return;
      const std::uint16_t address = static_cast<std::uint16_t>(q[0] | q[1] << 8);
      const std::size_t length = q[2] | q[3] << 8;
      for (std::size_t k = 4; k + 1 + length <= q.size(); k += 1 + length)
        if (Servo* s = servo(q[k])) writeTable(*s, address, q.data() + k + 1, length);  // no answer to a broadcast
      return;
    }
    case kSyncRead: {
      if (q.size() < 4) return;
      const std::size_t address = q[0] | q[1] << 8, length = q[2] | q[3] << 8;
      for (std::size_t k = 4; k < q.size(); ++k)
        if (Servo* s = servo(q[k]); s && address + length <= s->table.size())
          answer(q[k], 0, std::vector<std::uint8_t>(s->table.begin() + static_cast<long>(address), s->table.begin() + static_cast<long>(address + length)));
      return;
    }
    case kReboot: {
      Servo* s = servo(p.id);
      if (!s) return;
      s->table[70] = 0;
      s->table[64] = 0;
      return answer(p.id, 0, {});
    }
    default:
      if (servo(p.id)) answer(p.id, static_cast<std::uint8_t>(ErrorNumber::Instruction), {});
  }
}

void ServoChainEmulator::step(double dt) {
  const std::vector<std::uint8_t> in = line_.readAvailable();
  parser_.feed(in.data(), in.size());
  while (auto p = parser_.next()) handle(*p);
  elapsed_s_ += dt;
  const auto tick = static_cast<std::uint16_t>(static_cast<std::int64_t>(elapsed_s_ * 1000.0) % 32768);  // realtime tick, ms
  for (auto& [id, s] : servos_) {
    s.table[120] = static_cast<std::uint8_t>(tick & 0xFF);
    s.table[121] = static_cast<std::uint8_t>(tick >> 8);
    // The velocity profile: the present velocity goes to the goal at the profile acceleration
    // (214.577 rev/min^2 a unit; 0 is unlimited), as an X-series servo's does in velocity mode.
    const double goal = s.table[64] ? readLe32(&s.table[104]) : 0;
    const double accel_units = readLe32(&s.table[108]) * kRevPerMin2PerUnit / kRpmPerUnit / 60.0;  // velocity units per s
    const double dv = goal - s.velocity;
    s.velocity = accel_units <= 0 ? goal : s.velocity + std::clamp(dv, -accel_units * dt, accel_units * dt);
    const double ticks_per_s = s.velocity * kRpmPerUnit * kTicksPerRev / 60.0;
    const double lo = readLe32(&s.table[52]), hi = readLe32(&s.table[48]);
    s.position = std::clamp(s.position + ticks_per_s * dt, lo, hi);
    if (s.position <= lo || s.position >= hi) s.velocity = 0;
    put32(s.table, 128, static_cast<std::int32_t>(std::lround(s.velocity)));
    put32(s.table, 132, static_cast<std::int32_t>(std::lround(s.position)));
  }
}

}  // namespace gazelab
