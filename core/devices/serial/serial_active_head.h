#pragma once
// The active head on its serial lines (docs/serial-head.md): pan, tilt and the two vergence
// joints as Dynamixel X-series servos in velocity mode on one line (dynamixel_bus.h), and the two
// block cameras' zoom and focus over VISCA on another (visca_protocol.h). A driver thread runs the
// servo cycle at the lab's servo_rate: the goal velocities, limited before anything is written
// (each joint's speed, its acceleration, and its braking distance to the joint range), go out in
// one sync write; present position and velocity, with each servo's millisecond tick for the
// clock fit (device_clock.h), come back in one sync read. The lenses get zoom and focus direct,
// one command of each kind in flight per camera, and position inquiries ten times a second; the
// lab's lens tables map VISCA positions onto the 0..1 zoom and focus of the zoom fit.
//
// Faults: a line that is gone, a servo that stays silent, answers that stay corrupt, a servo in
// a hardware-error state, and a camera that does not answer each show in status(), are a
// device_lost event (device_back when the line answers again), and latch the head: no motion
// command is written until rearm(), which reboots a servo in error and turns the torque on again.
// A line that is gone is reopened by its path every half second. Velocity commands older than
// 0.2 s count as zero (the controller has gone). stop() sends zero velocity on the next cycle,
// then turns the torque off once every joint is at rest.
//
// Takes the lab's [active_head] section and the session clock; the cameras are the lab's (their
// images) and are not owned. Refuses (std::invalid_argument) a configuration whose backend is
// not serial.
#include <array>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "config/lab_config.h"
#include "devices/active_head.h"
#include "devices/rate_meter.h"
#include "util/clock.h"

namespace gazelab {

class SerialActiveHead final : public ActiveHead {
 public:
  SerialActiveHead(const ActiveHeadConfig& config, const Clock& clock, std::array<Camera*, 2> cameras);
  ~SerialActiveHead() override;
  SerialActiveHead(const SerialActiveHead&) = delete;
  SerialActiveHead& operator=(const SerialActiveHead&) = delete;

  DeviceStatus status() const override;
  ActiveHeadState state() const override;
  void commandVelocity(const std::array<double, 4>& velocity) override;
  void setZoomFocus(HeadCamera camera, double zoom, double focus) override;
  void stop() override;
  std::string rearm() override;
  bool latched() const override;
  Camera* camera(HeadCamera which) override { return cameras_[static_cast<int>(which)]; }
  std::vector<DeviceEvent> takeEvents() override;
  std::vector<DeviceClockSample> takeClockSamples() override;

  // What the driver has written to the servos, for tests of the limits: each cycle's goal
  // velocities (rad/s, joint order) at the session time they were sent.
  struct SentCommand {
    TimestampNs stamp = 0;
    std::array<double, 4> velocity{};
  };
  std::vector<SentCommand> takeSentCommands();

 private:
  struct Servos;
  struct Lenses;
  void run();
  void servoCycle(double dt);
  void lensCycle();
  void event(const std::string& kind, const std::string& detail);
  std::array<double, 4> limitedVelocity(double dt);

  ActiveHeadConfig config_;
  const Clock& clock_;
  std::array<Camera*, 2> cameras_;
  std::unique_ptr<Servos> servos_;
  std::unique_ptr<Lenses> lenses_;

  mutable std::mutex mutex_;  // everything below, between the driver thread and the callers
  std::condition_variable rearmed_;
  ActiveHeadState state_;
  std::array<double, 4> command_{};
  TimestampNs command_stamp_ = 0;
  std::array<double, 2> zoom_goal_{0, 0}, focus_goal_{0.5, 0.5};
  bool stopping_ = false;     // stop(): zero velocity, then torque off
  bool latched_ = false;      // after stop() or a fault, until rearm()
  bool servo_line_open_ = false;
  bool rearm_request_ = false;
  std::string rearm_answer_;
  std::string servo_problem_, lens_problem_;
  std::vector<DeviceEvent> events_;
  std::vector<DeviceClockSample> clock_samples_;
  std::vector<SentCommand> sent_;
  RateMeter readings_rate_;  // the servo cycles that read the joints
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace gazelab
