#include "devices/device_clock.h"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "util/random.h"

namespace gazelab {
namespace {

constexpr double kRate = 60e6;  // a Kinect's ticks

// A device whose clock runs `drift_ppm` fast, started at `tick0`, seen by a host with a latency
// of 2-6 ms (uniform) on every sample: 30 samples a second for `seconds`.
struct Stream {
  double drift_ppm = 0;
  std::uint64_t tick0 = 0;
  double seconds = 10;
};

double worstError(const Stream& s, DeviceClock& clock, double skip_s, std::int64_t* backwards, DeviceClockSample* last_sample = nullptr) {
  Random rng(3);
  double worst = 0;
  TimestampNs last = -1;
  for (int i = 0; i < static_cast<int>(s.seconds * 30); ++i) {
    const double t = i / 30.0;  // true time, s
    const auto ticks = static_cast<std::uint64_t>(s.tick0 + std::llround(t * kRate * (1 + s.drift_ppm * 1e-6))) & 0xffffffffu;
    const TimestampNs arrival = fromSeconds(1.0 + t + rng.uniform(0.002, 0.006));
    const DeviceClockSample m = clock.map(ticks, arrival);
    if (m.mapped <= last) ++*backwards;
    last = m.mapped;
    EXPECT_LE(m.mapped, arrival);  // a sample never arrives before it was taken
    if (last_sample) *last_sample = m;
    if (t >= skip_s) worst = std::max(worst, std::abs(toSeconds(m.mapped) - (1.0 + t)));
  }
  return worst;
}

TEST(DeviceClock, KeepsTheDevicesSpacingAcrossTheCountersWrap) {
  DeviceClock clock(kRate);
  std::int64_t backwards = 0;
  // The 32-bit counter wraps 2 s in; the latency's lower envelope is 2 ms, so after the first
  // seconds every stamp is within 2 ms (+ the envelope's search) of the truth.
  const double worst = worstError({0, (std::uint64_t{1} << 32) - static_cast<std::uint64_t>(2 * kRate), 10}, clock, 1.0, &backwards);
  EXPECT_EQ(backwards, 0);
  EXPECT_LT(worst, 0.0025);
}

TEST(DeviceClock, FitsAQuartzDriftOverMinutes) {
  DeviceClock clock(kRate);
  std::int64_t backwards = 0;
  // 120 ppm fast over 5 minutes is 36 ms of drift: kept to the latency's 2 ms once fitted.
  DeviceClockSample last;
  const double worst = worstError({120, 12345, 300}, clock, 90.0, &backwards, &last);
  EXPECT_EQ(backwards, 0);
  EXPECT_LT(worst, 0.004);
  EXPECT_NEAR(last.drift_ppm, 120, 15);
}

TEST(DeviceClock, NeverGoesBackwardsWhenTheLatencyDrops) {
  DeviceClock clock(kRate);
  // Ten samples arriving 50 ms late, then one on time: the offset falls, the stamps do not.
  TimestampNs last = 0;
  for (int i = 0; i < 11; ++i) {
    const auto ticks = static_cast<std::uint64_t>(i * 2'000'000);
    const TimestampNs arrival = fromSeconds(i / 30.0 + (i < 10 ? 0.050 : 0.0));
    const DeviceClockSample s = clock.map(ticks, arrival);
    EXPECT_GT(s.mapped, last) << "sample " << i;
    last = s.mapped;
  }
}

}  // namespace
}  // namespace gazelab
