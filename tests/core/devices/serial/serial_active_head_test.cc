#include "devices/serial/serial_active_head.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "devices/serial/emulator_runner.h"
#include "devices/serial/servo_chain_emulator.h"
#include "devices/serial/visca_camera_emulator.h"
#include "../device_waits.h"

namespace gazelab {
namespace {

constexpr double kRadPerTick = 2 * 3.14159265358979323846 / 4096;

// The default lab's head, wired as a serial head to the emulated servos and cameras. The tilt
// servo is mounted the other way round and off centre, as a real build's are.
struct Bench {
  explicit Bench(const std::string& name)
      : servos(::testing::TempDir() + "/" + name + "_servos", std::vector<std::uint8_t>{11, 12, 13, 14}),
        cameras(::testing::TempDir() + "/" + name + "_cameras", 2, 0.5, 0.4) {
    config = LabConfig::load(defaultLabFilePath()).active_head;
    config.backend.name = "serial";
    config.pan_limits = {-0.4, 0.4};
    SerialHeadConfig& s = config.serial;
    s.servo_port = servos.link();
    s.camera_port = cameras.link();
    s.servo_ids = {11, 12, 13, 14};
    s.servo_sign = {1, -1, 1, 1};
    s.servo_zero = {2048, 1900, 2048, 2048};
  }
  std::vector<DeviceEvent> events;
  void collect(SerialActiveHead& head) {
    for (DeviceEvent& e : head.takeEvents()) events.push_back(std::move(e));
  }
  EmulatorRunner<ServoChainEmulator> servos;
  EmulatorRunner<ViscaCameraEmulator> cameras;
  ActiveHeadConfig config;
  SteadyClock clock;
};

// Velocity commands reach the servos as their goal velocities, with the lab's signs and zeros;
// the readings come back as joint angles on the session clock; the lenses go where the tables
// say; and no command written ever exceeds a limit.
TEST(SerialActiveHead, DrivesTheEmulatedHeadWithinItsLimits) {
  Bench b("drives");
  SerialActiveHead head(b.config, b.clock, {nullptr, nullptr});
  ASSERT_TRUE(waitFor([&] { return head.status().connected && head.state().stamp > 0; }, 3.0)) << head.status().message;
  // At rest where the servos are: the tilt servo at 2048 ticks is 148 ticks from its zero, negated.
  EXPECT_NEAR(head.state().position[1], -(2048 - 1900) * kRadPerTick, 1e-9);
  EXPECT_EQ(b.servos.with([](ServoChainEmulator& e) { return e.torqueOn(12); }), true);

  // Tilt up at 0.5 rad/s for 0.4 s: the tilt servo turns backwards.
  const double tilt0 = head.state().position[1];
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(400)) {
    head.commandVelocity({0, 0.5, 0, 0});
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_LT(b.servos.with([](ServoChainEmulator& e) { return e.goalVelocity(12); }), 0);
  EXPECT_NEAR(head.state().position[1] - tilt0, 0.2, 0.05);
  EXPECT_NEAR(head.state().velocity[1], 0.5, 0.05);
  // Once the commands stop coming, the head stops by itself.
  ASSERT_TRUE(waitFor([&] { return std::abs(head.state().velocity[1]) < 1e-3; }, 1.0));

  // Pan far past its range at three times the speed limit: it brakes to a stop inside the range.
  const auto t1 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t1 < std::chrono::milliseconds(800)) {
    head.commandVelocity({9.0, 0, 0, -9.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const ActiveHeadState s = head.state();
  EXPECT_LE(s.position[0], 0.4 + 1e-3);
  EXPECT_GT(s.position[0], 0.3);
  EXPECT_GE(s.position[3], b.config.vergence_limits.x() - 1e-3);
  // Every command written: within the speed limit, and no step beyond the acceleration limit.
  const auto sent = head.takeSentCommands();
  ASSERT_GT(sent.size(), 50u);
  for (std::size_t k = 0; k < sent.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      EXPECT_LE(std::abs(sent[k].velocity[j]), b.config.max_velocity + 1e-9);
      if (k > 0) EXPECT_LE(std::abs(sent[k].velocity[j] - sent[k - 1].velocity[j]), b.config.max_acceleration / b.config.serial.servo_rate + 1e-9);
    }

  // Zoom and focus through the lens tables: 0.5 zoom is VISCA 0x2000, focus 0.25 is 0x9400.
  head.setZoomFocus(HeadCamera::Right, 0.5, 0.25);
  ASSERT_TRUE(waitFor([&] { return b.cameras.with([](ViscaCameraEmulator& e) { return e.zoomPosition(2); }) == 0x2000; }, 3.0));
  EXPECT_EQ(b.cameras.with([](ViscaCameraEmulator& e) { return e.focusPosition(2); }), 0x9400);
  ASSERT_TRUE(waitFor([&] { return std::abs(head.state().zoom[1] - 0.5) < 1e-3; }, 1.0));
  EXPECT_NEAR(head.state().focus[1], 0.25, 1e-3);
  EXPECT_NEAR(head.state().zoom[0], 0.0, 1e-3);
  // The joint readings' clock fit: one sample a cycle, the servo's milliseconds mapped.
  const auto clock = head.takeClockSamples();
  ASSERT_GT(clock.size(), 100u);
  EXPECT_LT(std::abs(clock.back().residual_ns), 20e6);

  // Stop: zero velocity at once, the torque off at rest, commands ignored until re-armed.
  head.commandVelocity({0, 0.8, 0, 0});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  head.stop();
  EXPECT_TRUE(head.latched());
  ASSERT_TRUE(waitFor([&] { return !b.servos.with([](ServoChainEmulator& e) { return e.torqueOn(12); }); }, 1.0));
  head.commandVelocity({0, 0.5, 0, 0});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(b.servos.with([](ServoChainEmulator& e) { return e.goalVelocity(12); }), 0);
  EXPECT_NE(head.status().message.find("re-arm"), std::string::npos);
  EXPECT_EQ(head.rearm(), "");
  EXPECT_TRUE(b.servos.with([](ServoChainEmulator& e) { return e.torqueOn(12); }));
}

// The servo line unplugged mid-run: the status says so, the readings stop (their stamps stand
// still), the head refuses to re-arm while the line is gone, reopens the line by its path when
// it is back, and moves again only once re-armed. A servo in a hardware-error state, and a
// camera that stops answering, are each named.
TEST(SerialActiveHead, SurvivesItsFaultsAndWaitsForTheOperator) {
  Bench b("faults");
  SerialActiveHead head(b.config, b.clock, {nullptr, nullptr});
  ASSERT_TRUE(waitFor([&] { return head.status().connected && head.state().stamp > 0; }, 3.0)) << head.status().message;

  b.servos.unplug();
  ASSERT_TRUE(waitFor([&] { return !head.status().connected; }, 1.0));
  EXPECT_TRUE(head.status().fault);
  EXPECT_NE(head.status().message.find("gone"), std::string::npos) << head.status().message;
  EXPECT_TRUE(head.latched());
  const TimestampNs last = head.state().stamp;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(head.state().stamp, last);
  EXPECT_NE(head.rearm(), "");
  b.collect(head);
  EXPECT_TRUE(hasEvent(b.events, "device_lost", "servo line")) << (b.events.empty() ? "" : b.events.back().detail);

  b.servos.plugIn();
  ASSERT_TRUE(waitFor([&] { return head.state().stamp > last; }, 2.0)) << head.status().message;
  b.collect(head);
  EXPECT_TRUE(hasEvent(b.events, "device_back", "re-arm"));
  // Back, but held: a command is not written until the operator re-arms.
  head.commandVelocity({0, 0.5, 0, 0});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(b.servos.with([](ServoChainEmulator& e) { return e.goalVelocity(12); }), 0);
  EXPECT_FALSE(b.servos.with([](ServoChainEmulator& e) { return e.torqueOn(12); }));
  EXPECT_EQ(head.rearm(), "");
  head.commandVelocity({0, 0.5, 0, 0});
  ASSERT_TRUE(waitFor([&] { return b.servos.with([](ServoChainEmulator& e) { return e.goalVelocity(12); }) < 0; }, 1.0));

  // The tilt servo overheats: named, held; the re-arm reboots it.
  b.servos.with([](ServoChainEmulator& e) { e.setHardwareError(12, 0x04); return 0; });
  ASSERT_TRUE(waitFor([&] { return head.latched(); }, 1.0));
  b.collect(head);
  EXPECT_TRUE(hasEvent(b.events, "device_fault", "tilt")) << (b.events.empty() ? "" : b.events.back().detail);
  EXPECT_NE(head.status().message.find("hardware error"), std::string::npos) << head.status().message;
  EXPECT_EQ(head.rearm(), "");
  EXPECT_TRUE(b.servos.with([](ServoChainEmulator& e) { return e.torqueOn(12); }));
  EXPECT_FALSE(head.status().fault) << head.status().message;

  // The left camera goes silent: named in the status; it answers again and the status clears.
  b.cameras.with([](ViscaCameraEmulator& e) { e.setSilent(1, true); return 0; });
  ASSERT_TRUE(waitFor([&] { return head.status().message.find("left camera") != std::string::npos; }, 3.0)) << head.status().message;
  b.cameras.with([](ViscaCameraEmulator& e) { e.setSilent(1, false); return 0; });
  ASSERT_TRUE(waitFor([&] { return !head.status().fault; }, 3.0)) << head.status().message;
  // The cameras' line unplugged and back: the handshake again, and the lens obeys.
  b.cameras.unplug();
  ASSERT_TRUE(waitFor([&] { return head.status().message.find("cameras' line") != std::string::npos; }, 2.0)) << head.status().message;
  b.cameras.plugIn();
  head.setZoomFocus(HeadCamera::Left, 1.0, 1.0);
  ASSERT_TRUE(waitFor([&] { return b.cameras.with([](ViscaCameraEmulator& e) { return e.zoomPosition(1); }) == 0x4000; }, 4.0)) << head.status().message;
  b.collect(head);
  EXPECT_TRUE(hasEvent(b.events, "device_back", "cameras"));
}

}  // namespace
}  // namespace gazelab
