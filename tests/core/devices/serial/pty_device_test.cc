#include "devices/serial/pty_device.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "devices/serial/serial_port.h"

namespace gazelab {
namespace {

// Bytes both ways; unplugged, the driver's side finds the line gone; plugged in again, a new
// line at a new path works.
TEST(PtyDevice, CarriesBytesAndUnplugs) {
  PtyDevice device;
  ASSERT_TRUE(device.pluggedIn());
  SerialPort port(device.path(), 115200);
  const std::uint8_t out[3] = {1, 2, 3};
  port.write(out, 3);
  std::vector<std::uint8_t> got;
  for (int k = 0; k < 100 && got.size() < 3; ++k) {
    const auto more = device.readAvailable();
    got.insert(got.end(), more.begin(), more.end());
    if (got.size() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(got, (std::vector<std::uint8_t>{1, 2, 3}));
  device.write({9, 8});
  std::uint8_t in[4] = {};
  EXPECT_EQ(port.read(in, 4, 0.2), 2u);
  EXPECT_EQ(in[0], 9);
  device.unplug();
  EXPECT_FALSE(device.pluggedIn());
  EXPECT_TRUE(device.path().empty());
  device.write({1});  // dropped, no crash
  EXPECT_THROW(port.read(in, 4, 0.2), SerialLineError);
  device.plugIn();
  ASSERT_TRUE(device.pluggedIn());
  SerialPort again(device.path(), 115200);
  device.write({7});
  EXPECT_EQ(again.read(in, 4, 0.2), 1u);
  EXPECT_EQ(in[0], 7);
}

}  // namespace
}  // namespace gazelab
