#include "devices/serial/visca_camera_emulator.h"

#include <gtest/gtest.h>

#include "devices/serial/serial_port.h"
#include "devices/serial/visca_protocol.h"

namespace gazelab {
namespace {

using namespace visca;

// Messages to the emulated chain, its replies read back as a driver sees them, the emulator
// stepped a millisecond at a time until `replies` have come or `seconds` have passed.
class Raw {
 public:
  explicit Raw(ViscaCameraEmulator& e) : e_(e), port_(e.path(), 9600) {}
  std::vector<Reply> send(const std::vector<std::uint8_t>& m, std::size_t replies, double seconds = 0.2) {
    port_.write(m.data(), m.size());
    std::vector<Reply> out;
    std::uint8_t buf[64];
    for (int k = 0; k < seconds * 1000 && out.size() < replies; ++k) {
      e_.step(0.001);
      parser_.feed(buf, port_.read(buf, sizeof buf, 0.0));
      while (auto r = parser_.next()) out.push_back(*r);
    }
    return out;
  }

 private:
  ViscaCameraEmulator& e_;
  SerialPort port_;
  ReplyParser parser_;
};

TEST(ViscaCameraEmulator, AnswersAsAChainOfBlockCameras) {
  ViscaCameraEmulator chain(2, 0.4, 0.3);
  Raw raw(chain);
  // Before AddressSet no camera has an address: a command to camera 1 meets silence.
  EXPECT_TRUE(raw.send(zoomPositionInquiry(1), 1).empty());
  auto r = raw.send(addressSet(), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, ReplyKind::Address);
  EXPECT_EQ(r[0].address, 2);  // two cameras numbered
  r = raw.send(interfaceClear(), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, ReplyKind::InterfaceCleared);
  // Zoom direct: acknowledged at once, completed when the lens has travelled (0.4 s for the range).
  r = raw.send(zoomDirect(2, 0x2000), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, ReplyKind::Acknowledge);
  EXPECT_EQ(r[0].address, 2);
  const int socket = r[0].socket;
  EXPECT_TRUE(socket == 1 || socket == 2);
  EXPECT_LT(chain.zoomPosition(2), 0x2000);
  r = raw.send({}, 1, 0.5);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, ReplyKind::Completion);
  EXPECT_EQ(r[0].socket, socket);
  EXPECT_EQ(chain.zoomPosition(2), 0x2000);
  EXPECT_EQ(chain.zoomPosition(1), 0);  // the other camera has not moved
  r = raw.send(zoomPositionInquiry(2), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(positionOf(r[0].data), 0x2000);
  // Three motions at once: the third finds both sockets busy.
  raw.send(zoomDirect(1, 0x4000), 1);
  raw.send(focusDirect(1, 0x8000), 1);
  r = raw.send(zoomDirect(1, 0x1000), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, ReplyKind::Error);
  EXPECT_EQ(r[0].error, static_cast<std::uint8_t>(ErrorCode::BufferFull));
  raw.send({}, 2, 0.6);  // both complete
  EXPECT_EQ(chain.zoomPosition(1), 0x4000);
  EXPECT_EQ(chain.focusPosition(1), 0x8000);
  // Beyond the lens: driven to its end.
  raw.send(focusDirect(1, 0xF000), 2, 0.6);
  EXPECT_EQ(chain.focusPosition(1), ViscaCameraEmulator::kFocusNear);
  // In auto focus, focus direct is not executable; unknown commands are syntax errors.
  EXPECT_EQ(raw.send(focusAuto(1), 2).size(), 2u);
  r = raw.send(focusDirect(1, 0x2000), 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].error, static_cast<std::uint8_t>(ErrorCode::NotExecutable));
  r = raw.send({0x81, 0x01, 0x7E, 0x7E, 0xFF}, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].error, static_cast<std::uint8_t>(ErrorCode::Syntax));
  // A runaway message: a length error.
  std::vector<std::uint8_t> runaway(16, 0x01);
  runaway[0] = 0x81;
  r = raw.send(runaway, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].error, static_cast<std::uint8_t>(ErrorCode::MessageLength));
  // A silent camera says nothing; the other still answers.
  chain.setSilent(1, true);
  EXPECT_TRUE(raw.send(zoomPositionInquiry(1), 1).empty());
  EXPECT_EQ(raw.send(zoomPositionInquiry(2), 1).size(), 1u);
}

}  // namespace
}  // namespace gazelab
