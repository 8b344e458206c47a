#include "devices/serial/visca_protocol.h"

#include <algorithm>
#include <stdexcept>

namespace gazelab::visca {

namespace {

std::uint8_t header(int address) {
  if (address < 1 || address > 7) throw std::invalid_argument("a VISCA camera's address is 1..7");
  return static_cast<std::uint8_t>(0x80 | address);
}

std::vector<std::uint8_t> withPosition(int address, std::uint8_t category, std::uint8_t command, int position) {
  if (position < 0 || position > 0xFFFF) throw std::invalid_argument("a VISCA position is 0..0xFFFF");
  return {header(address),
          0x01,
          category,
          command,
          static_cast<std::uint8_t>((position >> 12) & 0xF),
          static_cast<std::uint8_t>((position >> 8) & 0xF),
          static_cast<std::uint8_t>((position >> 4) & 0xF),
          static_cast<std::uint8_t>(position & 0xF),
          0xFF};
}

}  // namespace

std::vector<std::uint8_t> zoomDirect(int address, int position) { return withPosition(address, 0x04, 0x47, position); }
std::vector<std::uint8_t> focusDirect(int address, int position) { return withPosition(address, 0x04, 0x48, position); }
std::vector<std::uint8_t> focusManual(int address) { return {header(address), 0x01, 0x04, 0x38, 0x03, 0xFF}; }
std::vector<std::uint8_t> focusAuto(int address) { return {header(address), 0x01, 0x04, 0x38, 0x02, 0xFF}; }
std::vector<std::uint8_t> zoomPositionInquiry(int address) { return {header(address), 0x09, 0x04, 0x47, 0xFF}; }
std::vector<std::uint8_t> focusPositionInquiry(int address) { return {header(address), 0x09, 0x04, 0x48, 0xFF}; }
std::vector<std::uint8_t> interfaceClear() { return {0x88, 0x01, 0x00, 0x01, 0xFF}; }
std::vector<std::uint8_t> addressSet() { return {0x88, 0x30, 0x01, 0xFF}; }

std::string errorText(std::uint8_t code) {
  switch (static_cast<ErrorCode>(code)) {
    case ErrorCode::MessageLength: return "a message too long";
    case ErrorCode::Syntax: return "a syntax error (a command the camera does not know, or a parameter out of range)";
    case ErrorCode::BufferFull: return "the command buffer is full (two commands under way)";
    case ErrorCode::Canceled: return "the command was canceled";
    case ErrorCode::NoSocket: return "no command in that socket";
    case ErrorCode::NotExecutable: return "the command cannot be executed now (such as a manual focus during auto focus)";
  }
  return "error code " + std::to_string(code);
}

std::optional<int> positionOf(const std::vector<std::uint8_t>& data) {
  if (data.size() != 4 || std::any_of(data.begin(), data.end(), [](std::uint8_t b) { return b > 0x0F; })) return std::nullopt;
  return data[0] << 12 | data[1] << 8 | data[2] << 4 | data[3];
}

void ReplyParser::feed(const std::uint8_t* data, std::size_t n) { buffer_.insert(buffer_.end(), data, data + n); }

std::optional<Reply> ReplyParser::next() {
  while (true) {
    const auto end = std::find(buffer_.begin(), buffer_.end(), 0xFF);
    if (end == buffer_.end()) {
      if (buffer_.size() >= kMaxMessageBytes) {
        ++corrupt_;
        problem_ = "16 bytes without a terminator";
        buffer_.clear();
      }
      return std::nullopt;
    }
    const std::vector<std::uint8_t> m(buffer_.begin(), end);
    buffer_.erase(buffer_.begin(), end + 1);
    auto bad = [&](const std::string& why) {
      ++corrupt_;
      problem_ = why;
    };
    if (m.size() < 2 || m.size() + 1 > kMaxMessageBytes) {
      bad("a reply of " + std::to_string(m.size() + 1) + " bytes");
      continue;
    }
    Reply r;
    if (m[0] == 0x88 && m.size() == 3 && m[1] == 0x30) {  // AddressSet's answer: the next free address
      r.kind = ReplyKind::Address;
      r.address = m[2] - 1;
      return r;
    }
    if (m == std::vector<std::uint8_t>{0x88, 0x01, 0x00, 0x01}) {  // IF_Clear's broadcast, back round the chain
      r.kind = ReplyKind::InterfaceCleared;
      return r;
    }
    const int from = (m[0] >> 4) - 8;
    if ((m[0] & 0x0F) != 0 || from < 1 || from > 7) {
      bad("a header byte that no camera sends");
      continue;
    }
    r.address = from;
    const std::uint8_t kind = m[1] & 0xF0;
    r.socket = m[1] & 0x0F;
    if (m[1] == 0x38 && m.size() == 2) {
      r.kind = ReplyKind::NetworkChange;
    } else if (kind == 0x40 && m.size() == 2) {
      r.kind = ReplyKind::Acknowledge;
    } else if (kind == 0x50) {
      r.kind = ReplyKind::Completion;
      r.data.assign(m.begin() + 2, m.end());
    } else if (kind == 0x60 && m.size() == 3) {
      r.kind = ReplyKind::Error;
      r.error = m[2];
    } else {
      bad("a reply of an unknown kind");
      continue;
    }
    return r;
  }
}

}  // namespace gazelab::visca
