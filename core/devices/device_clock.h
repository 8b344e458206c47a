#pragma once
// Maps a device's own timestamps onto the session clock. It takes, for each sample, the
// device's tick counter (unsigned, wrapping at 2^bits, running at a nominal rate) and the
// session time at which the sample arrived; it gives the sample's session time. Arrival =
// true time + a latency that is never negative, so the fit follows the lower envelope of the
// arrivals: the offset is the smallest arrival minus model over the recent samples. The drift
// (the device clock's rate against the session's) is fitted by least squares over the whole
// stream once it spans a minute: over less, millisecond jitter hides the tens of parts per
// million a quartz clock drifts by, and until then the device's spacing is kept exactly.
// Mapped times never go backwards: a stamp at or before the last one is moved just after it.
#include <cstdint>
#include <deque>

#include "util/clock.h"

namespace gazelab {

struct DeviceClockSample {
  std::int64_t ticks = 0;        // unwrapped
  TimestampNs arrival = 0;       // session clock when the host received it
  TimestampNs mapped = 0;        // the sample's session time
  double offset_ns = 0;          // the fit's offset: mapped = offset + ticks / rate
  double drift_ppm = 0;          // the device clock's rate against nominal, parts per million
  double residual_ns = 0;        // arrival - mapped: the latency seen (>= 0 once the fit settles)
};

class DeviceClock {
 public:
  // `rate_hz`: nominal ticks per second (a Kinect v1: 60 MHz); `bits`: where the counter wraps.
  DeviceClock(double rate_hz, int bits = 32, double window_s = 30.0);
  DeviceClockSample map(std::uint64_t raw_ticks, TimestampNs arrival);
  // Forgets the fit (the device was unplugged; its counter restarted).
  void reset();
  std::int64_t samples() const { return n_; }

 private:
  double rate_hz_;
  std::uint64_t modulus_;
  double window_s_;
  bool started_ = false;
  std::uint64_t last_raw_ = 0;
  std::int64_t wraps_ = 0;
  std::int64_t n_ = 0;
  // Least squares of arrival on ticks, centred on the first sample for precision.
  std::int64_t tick0_ = 0;
  TimestampNs arrival0_ = 0;
  double mean_t_ = 0, mean_a_ = 0, c_tt_ = 0, c_ta_ = 0;  // Welford's running moments
  std::deque<std::pair<double, double>> recent_;  // (ticks since tick0, arrival since arrival0)
  TimestampNs last_mapped_ = 0;
};

}  // namespace gazelab
