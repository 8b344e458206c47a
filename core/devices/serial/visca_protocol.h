#pragma once
// Sony VISCA, the serial protocol of the active head's block zoom cameras (docs/serial-head.md):
// a message is a header byte, up to 14 bytes and the terminator FF.
//   command    8x 01 ... FF  (x: the camera's address, 1-7; 88 broadcasts)
//   inquiry    8x 09 ... FF
//   replies    z0 4y FF acknowledge, z0 5y FF completion (an inquiry's with its data),
//              z0 6y EE FF an error (z: the camera's address + 8, y: the socket)
// Positions travel as four nibbles, 0p 0q 0r 0s.
//
// Encodes the commands and inquiries the head uses (zoom and focus direct, manual and auto focus,
// the zoom and focus position inquiries, IF_Clear, AddressSet) and splits a byte stream into
// replies: what each is, from which camera, and its data. A message over 16 bytes without its
// terminator, or a header that is not a reply's, is counted as corrupt and dropped. Refuses
// (std::invalid_argument) an address outside 1..7 and a position over 0xFFFF.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gazelab::visca {

constexpr std::size_t kMaxMessageBytes = 16;

std::vector<std::uint8_t> zoomDirect(int address, int position);
std::vector<std::uint8_t> focusDirect(int address, int position);
std::vector<std::uint8_t> focusManual(int address);
std::vector<std::uint8_t> focusAuto(int address);
std::vector<std::uint8_t> zoomPositionInquiry(int address);
std::vector<std::uint8_t> focusPositionInquiry(int address);
std::vector<std::uint8_t> interfaceClear();  // broadcast
std::vector<std::uint8_t> addressSet();      // broadcast: the first camera takes address 1

// The error codes of z0 6y EE FF.
enum class ErrorCode : std::uint8_t { MessageLength = 0x01, Syntax = 0x02, BufferFull = 0x03, Canceled = 0x04, NoSocket = 0x05, NotExecutable = 0x41 };
std::string errorText(std::uint8_t code);

enum class ReplyKind { Acknowledge, Completion, Error, NetworkChange, Address, InterfaceCleared };

struct Reply {
  ReplyKind kind = ReplyKind::Completion;
  int address = 0;  // the camera's (1-7)
  int socket = 0;
  std::uint8_t error = 0;          // ReplyKind::Error
  std::vector<std::uint8_t> data;  // a completion's data (an inquiry's answer), between the kind byte and FF
};

// The four nibbles 0p 0q 0r 0s of a position, from an inquiry's data; nothing if malformed.
std::optional<int> positionOf(const std::vector<std::uint8_t>& data);

// Replies out of a byte stream, as they arrive.
class ReplyParser {
 public:
  void feed(const std::uint8_t* data, std::size_t n);
  std::optional<Reply> next();
  int corrupt() const { return corrupt_; }
  std::string lastProblem() const { return problem_; }

 private:
  std::vector<std::uint8_t> buffer_;
  int corrupt_ = 0;
  std::string problem_;
};

}  // namespace gazelab::visca
