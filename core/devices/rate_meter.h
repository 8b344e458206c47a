#pragma once
// A device's measured rate for its status (DeviceStatus::frame_rate): what arrived per second
// over the last two seconds, and 0 once nothing has come for a second. Takes each arrival's
// time on one clock; not thread-safe (its owner's lock guards it).
#include <deque>

#include "util/clock.h"

namespace gazelab {

class RateMeter {
 public:
  void tick(TimestampNs t) {
    times_.push_back(t);
    while (t - times_.front() > 2 * kNsPerSecond) times_.pop_front();
  }
  double hz(TimestampNs now) const {
    if (times_.size() < 2 || now - times_.back() > kNsPerSecond) return 0.0;
    return static_cast<double>(times_.size() - 1) / toSeconds(times_.back() - times_.front());
  }

 private:
  std::deque<TimestampNs> times_;
};

}  // namespace gazelab
