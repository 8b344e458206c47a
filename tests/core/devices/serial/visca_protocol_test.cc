#include "devices/serial/visca_protocol.h"

#include <gtest/gtest.h>

namespace gazelab::visca {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The commands as Sony's block cameras' manuals list them.
TEST(ViscaProtocol, CommandsAndInquiriesAsTheManualsListThem) {
  EXPECT_EQ(zoomDirect(1, 0x4000), (Bytes{0x81, 0x01, 0x04, 0x47, 0x04, 0x00, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(focusDirect(2, 0x1A2B), (Bytes{0x82, 0x01, 0x04, 0x48, 0x01, 0x0A, 0x02, 0x0B, 0xFF}));
  EXPECT_EQ(focusManual(1), (Bytes{0x81, 0x01, 0x04, 0x38, 0x03, 0xFF}));
  EXPECT_EQ(focusAuto(1), (Bytes{0x81, 0x01, 0x04, 0x38, 0x02, 0xFF}));
  EXPECT_EQ(zoomPositionInquiry(1), (Bytes{0x81, 0x09, 0x04, 0x47, 0xFF}));
  EXPECT_EQ(focusPositionInquiry(1), (Bytes{0x81, 0x09, 0x04, 0x48, 0xFF}));
  EXPECT_EQ(interfaceClear(), (Bytes{0x88, 0x01, 0x00, 0x01, 0xFF}));
  EXPECT_THROW(zoomDirect(0, 0), std::invalid_argument);
  EXPECT_THROW(zoomDirect(8, 0), std::invalid_argument);
  EXPECT_THROW(focusDirect(1, 0x10000), std::invalid_argument);
}

// A command's acknowledge and completion, an inquiry's answer, the errors, noise and a message
// that never ends, in one stream split anywhere.
TEST(ViscaProtocol, RepliesOutOfAStream) {
  const Bytes stream{0x90, 0x41, 0xFF,                                // camera 1 accepted, socket 1
                     0x90, 0x51, 0xFF,                                // and completed
                     0x90, 0x50, 0x02, 0x0A, 0x0B, 0x0C, 0xFF,        // a position: 0x2ABC
                     0x90, 0x60, 0x02, 0xFF,                          // syntax error
                     0xA0, 0x61, 0x41, 0xFF,                          // camera 2: not executable
                     0x12, 0x34, 0xFF,                                // noise
                     0x88, 0x30, 0x03, 0xFF,                          // AddressSet: two cameras answered
                     0x90, 0x38, 0xFF,                                // camera 1 powered on
                     0x88, 0x01, 0x00, 0x01, 0xFF};                   // IF_Clear, back round the chain
  ReplyParser parser;
  for (std::size_t k = 0; k < stream.size(); k += 5) parser.feed(stream.data() + k, std::min<std::size_t>(5, stream.size() - k));
  std::vector<Reply> replies;
  while (auto r = parser.next()) replies.push_back(*r);
  ASSERT_EQ(replies.size(), 8u);
  EXPECT_EQ(replies[0].kind, ReplyKind::Acknowledge);
  EXPECT_EQ(replies[0].socket, 1);
  EXPECT_EQ(replies[0].address, 1);
  EXPECT_EQ(replies[1].kind, ReplyKind::Completion);
  EXPECT_EQ(positionOf(replies[2].data), 0x2ABC);
  EXPECT_EQ(replies[3].kind, ReplyKind::Error);
  EXPECT_EQ(replies[3].error, static_cast<std::uint8_t>(ErrorCode::Syntax));
  EXPECT_NE(errorText(replies[3].error).find("syntax"), std::string::npos);
  EXPECT_EQ(replies[4].address, 2);
  EXPECT_EQ(replies[4].error, static_cast<std::uint8_t>(ErrorCode::NotExecutable));
  EXPECT_EQ(replies[5].kind, ReplyKind::Address);
  EXPECT_EQ(replies[5].address, 2);
  EXPECT_EQ(replies[6].kind, ReplyKind::NetworkChange);
  EXPECT_EQ(replies[7].kind, ReplyKind::InterfaceCleared);
  EXPECT_EQ(parser.corrupt(), 1);
  // Sixteen bytes and no terminator: dropped, and the next reply is read.
  const Bytes runaway(16, 0x01);
  parser.feed(runaway.data(), runaway.size());
  EXPECT_FALSE(parser.next());
  EXPECT_EQ(parser.corrupt(), 2);
  const Bytes ack{0x90, 0x42, 0xFF};
  parser.feed(ack.data(), ack.size());
  const auto r = parser.next();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->socket, 2);
  EXPECT_FALSE(positionOf({0x01, 0x10, 0x00, 0x00}));  // not nibbles
}

}  // namespace
}  // namespace gazelab::visca
