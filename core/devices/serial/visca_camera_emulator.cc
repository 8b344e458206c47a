#include "devices/serial/visca_camera_emulator.h"

#include <algorithm>
#include <cmath>

#include "devices/serial/visca_protocol.h"

namespace gazelab {

namespace {

constexpr std::uint8_t kTerminator = 0xFF;

int positionIn(const std::vector<std::uint8_t>& m, std::size_t at) {
  return (m[at] & 0x0F) << 12 | (m[at + 1] & 0x0F) << 8 | (m[at + 2] & 0x0F) << 4 | (m[at + 3] & 0x0F);
}

std::vector<std::uint8_t> nibbles(int p) {
  return {static_cast<std::uint8_t>(p >> 12 & 0x0F), static_cast<std::uint8_t>(p >> 8 & 0x0F), static_cast<std::uint8_t>(p >> 4 & 0x0F),
          static_cast<std::uint8_t>(p & 0x0F)};
}

}  // namespace

ViscaCameraEmulator::ViscaCameraEmulator(int cameras, double zoom_travel_s, double focus_travel_s)
    : cameras_(static_cast<std::size_t>(std::clamp(cameras, 1, 7))),
      zoom_speed_(kZoomTele / zoom_travel_s),
      focus_speed_((kFocusNear - kFocusFar) / focus_travel_s) {}

void ViscaCameraEmulator::reply(int address, std::vector<std::uint8_t> body) {
  if (at(address).silent) return;
  body.insert(body.begin(), static_cast<std::uint8_t>(0x80 + (address << 4)));
  body.push_back(kTerminator);
  line_.write(body);
}

void ViscaCameraEmulator::startMotion(int address, bool focus, int goal) {
  Camera& c = at(address);
  int free = -1;
  for (int s = 0; s < 2 && free < 0; ++s)
    if (!c.socket[s].busy) free = s;
  if (free < 0) return reply(address, {0x60, static_cast<std::uint8_t>(visca::ErrorCode::BufferFull)});
  c.socket[free] = {true, focus};
  if (focus) c.focus_goal = std::clamp(goal, static_cast<int>(kFocusFar), static_cast<int>(kFocusNear));
  else c.zoom_goal = std::clamp(goal, 0, static_cast<int>(kZoomTele));
  reply(address, {static_cast<std::uint8_t>(0x41 + free)});
}

void ViscaCameraEmulator::handle(const std::vector<std::uint8_t>& m) {
  ++messages_;
  const int n = static_cast<int>(cameras_.size());
  if (m.size() < 3) return;
  if (m[0] == 0x88) {  // broadcasts travel the whole chain and come back
    if (m.size() == 4 && m[1] == 0x30) {
      addressed_ = true;
      return line_.write({0x88, 0x30, static_cast<std::uint8_t>(m[2] + n), kTerminator});
    }
    if (m == std::vector<std::uint8_t>{0x88, 0x01, 0x00, 0x01, kTerminator}) {
      for (Camera& c : cameras_) c.socket[0].busy = c.socket[1].busy = false;
      return line_.write(m);
    }
    return;
  }
  const int address = (m[0] >> 4) == 8 ? (m[0] & 0x0F) : 0;
  if (!addressed_ || address < 1 || address > n) return;  // no camera has that address
  Camera& c = at(address);
  auto is = [&](std::initializer_list<std::uint8_t> head, std::size_t size) {
    return m.size() == size && std::equal(head.begin(), head.end(), m.begin() + 1);
  };
  if (is({0x01, 0x04, 0x47}, 9)) return startMotion(address, false, positionIn(m, 4));
  if (is({0x01, 0x04, 0x48}, 9)) {
    if (c.auto_focus) return reply(address, {0x61, static_cast<std::uint8_t>(visca::ErrorCode::NotExecutable)});
    return startMotion(address, true, positionIn(m, 4));
  }
  if (is({0x01, 0x04, 0x38, 0x02}, 6) || is({0x01, 0x04, 0x38, 0x03}, 6)) {
    c.auto_focus = m[4] == 0x02;
    reply(address, {0x41});
    return reply(address, {0x51});
  }
  if (is({0x09, 0x04, 0x47}, 5) || is({0x09, 0x04, 0x48}, 5)) {
    std::vector<std::uint8_t> body{0x50};
    const auto p = nibbles(static_cast<int>(std::lround(m[3] == 0x47 ? c.zoom : c.focus)));
    body.insert(body.end(), p.begin(), p.end());
    return reply(address, body);
  }
  reply(address, {0x60, static_cast<std::uint8_t>(visca::ErrorCode::Syntax)});
}

void ViscaCameraEmulator::step(double dt) {
  for (std::uint8_t b : line_.readAvailable()) {
    buffer_.push_back(b);
    if (b == kTerminator) {
      handle(buffer_);
      buffer_.clear();
    } else if (buffer_.size() >= visca::kMaxMessageBytes) {
      const int address = (buffer_[0] >> 4) == 8 ? (buffer_[0] & 0x0F) : 0;
      if (addressed_ && address >= 1 && address <= static_cast<int>(cameras_.size()))
        reply(address, {0x60, static_cast<std::uint8_t>(visca::ErrorCode::MessageLength)});
      buffer_.clear();
    }
  }
  for (std::size_t k = 0; k < cameras_.size(); ++k) {
    Camera& c = cameras_[k];
    auto travel = [dt](double& at, double goal, double speed) {
      at += std::clamp(goal - at, -speed * dt, speed * dt);
      return std::abs(goal - at) < 0.5;
    };
    const bool zoom_there = travel(c.zoom, c.zoom_goal, zoom_speed_);
    const bool focus_there = travel(c.focus, c.focus_goal, focus_speed_);
    for (int s = 0; s < 2; ++s)
      if (c.socket[s].busy && (c.socket[s].focus ? focus_there : zoom_there)) {
        c.socket[s].busy = false;
        reply(static_cast<int>(k) + 1, {static_cast<std::uint8_t>(0x51 + s)});
      }
  }
}

}  // namespace gazelab
