#pragma once
// One monotonic clock stamps every sample and event (nanoseconds). Real devices use the
// steady clock; the simulated lab and tests inject a manual clock that runs as fast as wanted.
#include <atomic>
#include <cstdint>

namespace gazelab {

using TimestampNs = std::int64_t;

constexpr TimestampNs kNsPerSecond = 1'000'000'000;
constexpr double toSeconds(TimestampNs t) { return static_cast<double>(t) * 1e-9; }
constexpr TimestampNs fromSeconds(double s) { return static_cast<TimestampNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }

class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimestampNs now() const = 0;
};

// std::chrono::steady_clock, for real devices and real-time runs.
class SteadyClock final : public Clock {
 public:
  TimestampNs now() const override;
};

// A clock that only moves when told to: the simulated lab's and the tests' clock.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(TimestampNs start = 0) : now_(start) {}
  TimestampNs now() const override { return now_.load(); }
  void set(TimestampNs t) { now_.store(t); }
  void advance(TimestampNs dt) { now_.fetch_add(dt); }

 private:
  std::atomic<TimestampNs> now_;
};

}  // namespace gazelab
