#include "devices/device_clock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gazelab {

namespace {
// A quartz clock keeps within 100 ppm of its rate; a fit beyond twice that is latency growing
// (a host falling behind), not drift.
constexpr double kMaxDrift = 200e-6;
constexpr double kDriftSpanNs = 60e9;  // the stream's span before its drift is fitted
}  // namespace

DeviceClock::DeviceClock(double rate_hz, int bits, double window_s)
    : rate_hz_(rate_hz), modulus_(bits >= 64 ? 0 : (std::uint64_t{1} << bits)), window_s_(window_s) {}

void DeviceClock::reset() {
  started_ = false;
  wraps_ = 0;
  n_ = 0;
  mean_t_ = mean_a_ = c_tt_ = c_ta_ = 0;
  recent_.clear();
  // last_mapped_ stays: the session's stamps keep going forwards across a reconnection.
}

DeviceClockSample DeviceClock::map(std::uint64_t raw, TimestampNs arrival) {
  if (modulus_) raw %= modulus_;
  if (!started_) {
    started_ = true;
    tick0_ = static_cast<std::int64_t>(raw);
    arrival0_ = arrival;
  } else if (modulus_ && raw < last_raw_ && last_raw_ - raw > modulus_ / 2) {
    ++wraps_;  // the counter wrapped; a small step back is a reordering, not a wrap
  } else if (modulus_ && raw > last_raw_ && raw - last_raw_ > modulus_ / 2 && wraps_ > 0) {
    --wraps_;  // a late sample from before the last wrap
  }
  last_raw_ = raw;
  const std::int64_t ticks = wraps_ * static_cast<std::int64_t>(modulus_) + static_cast<std::int64_t>(raw);
  const double t = static_cast<double>(ticks - tick0_);
  const double a = static_cast<double>(arrival - arrival0_);

  ++n_;
  const double dt = t - mean_t_;
  mean_t_ += dt / static_cast<double>(n_);
  mean_a_ += (a - mean_a_) / static_cast<double>(n_);
  c_tt_ += dt * (t - mean_t_);
  c_ta_ += dt * (a - mean_a_);

  const double nominal = 1e9 / rate_hz_;  // ns per tick
  double slope = nominal;
  if (n_ >= 3 && t * nominal >= kDriftSpanNs) slope = c_ta_ / c_tt_;
  slope = std::clamp(slope, nominal * (1 - kMaxDrift), nominal * (1 + kMaxDrift));

  recent_.emplace_back(t, a);
  const double window_ticks = window_s_ * rate_hz_;
  while (recent_.size() > 1 && t - recent_.front().first > window_ticks) recent_.pop_front();
  double offset = std::numeric_limits<double>::infinity();
  for (const auto& [ti, ai] : recent_) offset = std::min(offset, ai - slope * ti);

  DeviceClockSample s;
  s.ticks = ticks;
  s.arrival = arrival;
  s.offset_ns = static_cast<double>(arrival0_) + offset - slope * static_cast<double>(tick0_);
  s.drift_ppm = (nominal / slope - 1) * 1e6;  // a fast device clock: more ticks a second, fewer ns a tick
  s.mapped = arrival0_ + static_cast<TimestampNs>(std::llround(offset + slope * t));
  if (last_mapped_ != 0 && s.mapped <= last_mapped_) s.mapped = last_mapped_ + 1;
  last_mapped_ = s.mapped;
  s.residual_ns = static_cast<double>(arrival - s.mapped);
  return s;
}

}  // namespace gazelab
