#pragma once
// For the tests of devices that run on threads of their own (the serial head, the ROS robot):
// waiting on a condition with a deadline, and looking for an event among those taken.
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "devices/samples.h"

namespace gazelab {

// Whether `done` became true within `seconds`, asked every 5 ms.
inline bool waitFor(const std::function<bool()>& done, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// Whether an event of `kind` whose detail holds `words` is among `events`.
inline bool hasEvent(const std::vector<DeviceEvent>& events, const std::string& kind, const std::string& words = "") {
  for (const DeviceEvent& e : events)
    if (e.kind == kind && e.detail.find(words) != std::string::npos) return true;
  return false;
}

}  // namespace gazelab
