#pragma once
// Who drives the active head (Atienza & Zelinsky §5, their Fig. 6): the gaze and head-pose
// tracker always has priority; the skin-colour face follower takes control only when the tracker
// has given no output for `handover_s` (about 60 ms there), and gives it back at the tracker's
// next output. With neither seeing the face (the follower's last face older than `skin_fresh_s`)
// nobody drives, and the head holds. Takes each behaviour's output times on the session clock;
// gives, at each control cycle, who controls the head, and each change of control as a Handover
// for the session's `control_handover` events. Refuses (std::invalid_argument) times that are
// not positive.
#include <optional>
#include <string>
#include <vector>

#include "util/clock.h"

namespace gazelab {

enum class HeadController { None, Tracker, SkinFollower };
const char* headControllerName(HeadController c);  // "none", "tracker", "skin follower"

struct ArbiterOptions {
  double handover_s = 0.060;   // the tracker silent this long: the skin follower takes over
  double skin_fresh_s = 0.5;   // the skin follower's face older than this: nobody drives
};

struct Handover {
  TimestampNs stamp = 0;
  HeadController from = HeadController::None, to = HeadController::None;
  std::string why;
};

class BehaviourArbiter {
 public:
  explicit BehaviourArbiter(const ArbiterOptions& options = {});
  void trackerOutput(TimestampNs t);  // the tracker placed the head at t
  void skinOutput(TimestampNs t);     // the skin-colour follower found the face at t
  HeadController decide(TimestampNs now);
  HeadController current() const { return current_; }
  std::vector<Handover> takeHandovers();

 private:
  ArbiterOptions options_;
  std::optional<TimestampNs> tracker_, skin_;
  HeadController current_ = HeadController::None;
  std::vector<Handover> handovers_;
};

}  // namespace gazelab
