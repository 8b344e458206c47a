#pragma once
// Whether the live gaze has held a target: fixation samples on it, without a break, for at
// least `min_s`. The sequencer's wait_fixation ends on it, and the operator's panel shows it
// live for every fixation it asks for.
#include <string>

#include "tracking/gaze_sample.h"

namespace gazelab {

class FixationAcceptance {
 public:
  void reset(const std::string& target, double min_s);
  void add(const GazeSample& sample);
  const std::string& target() const { return target_; }
  // How long the gaze has been on the target now (0 when it is not).
  double heldSeconds() const;
  bool accepted() const { return accepted_at_ >= 0; }
  TimestampNs acceptedAt() const { return accepted_at_; }  // the first sample that completed the hold

 private:
  std::string target_;
  double min_s_ = 1.0;
  TimestampNs since_ = -1, last_ = -1, accepted_at_ = -1;
};

}  // namespace gazelab
