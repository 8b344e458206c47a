#include "devices/serial/dynamixel_bus.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "devices/serial/emulator_runner.h"
#include "devices/serial/servo_chain_emulator.h"

namespace gazelab {
namespace {

using namespace dynamixel;

TEST(DynamixelBus, DrivesTheEmulatedChainAndNamesEachFault) {
  EmulatorRunner<ServoChainEmulator> chain(::testing::TempDir() + "/dynamixel_bus_test_servos", std::vector<std::uint8_t>{1, 2, 3, 4});
  DynamixelBus bus(SerialPort(chain.link(), 1000000), 0.1, 2);
  for (std::uint8_t id = 1; id <= 4; ++id) EXPECT_EQ(bus.ping(id), 1020);
  // Torque on, then the four goal velocities in one sync write: the servos move.
  for (std::uint8_t id = 1; id <= 4; ++id) bus.write(id, 64, {1});
  const auto start = bus.syncRead(132, 4, {1, 2, 3, 4});
  bus.syncWrite(104, 4, {{1, le32(50)}, {2, le32(-50)}, {3, le32(0)}, {4, le32(100)}});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto now = bus.syncRead(128, 8, {1, 2, 3, 4});  // present velocity, then position
  ASSERT_EQ(now.size(), 4u);
  EXPECT_EQ(readLe32(now[0].data()), 50);
  EXPECT_EQ(readLe32(now[1].data()), -50);
  EXPECT_GT(readLe32(now[0].data() + 4), readLe32(start[0].data()) + 50);  // 50 x 0.229 rpm: about 780 ticks/s
  EXPECT_LT(readLe32(now[1].data() + 4), readLe32(start[1].data()) - 50);
  EXPECT_EQ(readLe32(now[2].data() + 4), readLe32(start[2].data()));
  // The servo refuses what is beyond its limits, and says so; the bus names it.
  try {
    bus.write(2, 104, le32(5000));
    ADD_FAILURE() << "a goal velocity beyond the limit was taken";
  } catch (const DynamixelError& e) {
    EXPECT_EQ(e.kind, DynamixelError::Kind::Servo);
    EXPECT_EQ(e.id, 2);
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << e.what();
  }
  // One corrupt answer: retried, and read.
  const int retries = bus.retriesUsed();
  chain.with([](ServoChainEmulator& e) { e.corruptNextAnswer(); return 0; });
  EXPECT_EQ(bus.ping(3), 1020);
  EXPECT_EQ(bus.retriesUsed(), retries + 1);
  // A silent servo: a timeout after every try, naming it.
  chain.with([](ServoChainEmulator& e) { e.setSilent(4, true); return 0; });
  try {
    bus.syncRead(132, 4, {1, 2, 3, 4});
    ADD_FAILURE() << "a silent servo's data";
  } catch (const DynamixelError& e) {
    EXPECT_EQ(e.kind, DynamixelError::Kind::Silent);
    EXPECT_EQ(e.id, 4);
    EXPECT_NE(std::string(e.what()).find("no answer"), std::string::npos) << e.what();
  }
  chain.with([](ServoChainEmulator& e) { e.setSilent(4, false); return 0; });
  // A servo in a hardware-error state: its torque dropped, the alert bit on its answers, until
  // it is rebooted.
  chain.with([](ServoChainEmulator& e) { e.setHardwareError(1, 0x20); return 0; });
  try {
    bus.read(1, 132, 4);
    ADD_FAILURE() << "a servo in an error state answered without its alert";
  } catch (const DynamixelError& e) {
    EXPECT_EQ(e.kind, DynamixelError::Kind::Servo);
    EXPECT_TRUE(e.error & kAlertBit);
    EXPECT_NE(std::string(e.what()).find("hardware error"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(chain.with([](ServoChainEmulator& e) { return e.torqueOn(1); }));
  // The line unplugged: the next transaction says the line is gone.
  chain.unplug();
  EXPECT_THROW(bus.ping(2), SerialLineError);
}

}  // namespace
}  // namespace gazelab
