#include "control/behaviour_arbiter.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace gazelab {

const char* headControllerName(HeadController c) {
  switch (c) {
    case HeadController::Tracker: return "tracker";
    case HeadController::SkinFollower: return "skin follower";
    case HeadController::None: break;
  }
  return "none";
}

BehaviourArbiter::BehaviourArbiter(const ArbiterOptions& options) : options_(options) {
  if (!(options.handover_s > 0) || !(options.skin_fresh_s > 0)) throw std::invalid_argument("BehaviourArbiter: its times must be positive");
}

void BehaviourArbiter::trackerOutput(TimestampNs t) { tracker_ = t; }

void BehaviourArbiter::skinOutput(TimestampNs t) { skin_ = t; }

HeadController BehaviourArbiter::decide(TimestampNs now) {
  auto ms = [now](TimestampNs t) { return std::to_string(static_cast<long long>(std::llround(toSeconds(now - t) * 1000))); };
  const bool tracking = tracker_ && toSeconds(now - *tracker_) <= options_.handover_s;
  const bool skin = skin_ && toSeconds(now - *skin_) <= options_.skin_fresh_s;
  const HeadController next = tracking ? HeadController::Tracker : skin ? HeadController::SkinFollower : HeadController::None;
  if (next != current_) {
    std::string why;
    if (next == HeadController::Tracker) why = "the tracker's output";
    else if (tracker_) why = "no tracker output for " + ms(*tracker_) + " ms";
    else why = "no tracker output yet";
    if (next == HeadController::None) why += skin_ ? "; no skin-colour face for " + ms(*skin_) + " ms" : "; no skin-colour face yet";
    handovers_.push_back({now, current_, next, why});
    current_ = next;
  }
  return current_;
}

std::vector<Handover> BehaviourArbiter::takeHandovers() { return std::exchange(handovers_, {}); }

}  // namespace gazelab
