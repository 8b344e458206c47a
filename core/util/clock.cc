#include "util/clock.h"

#include <chrono>

namespace gazelab {

TimestampNs SteadyClock::now() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace gazelab
