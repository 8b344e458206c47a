#include "experiment/fixation_acceptance.h"

namespace gazelab {

void FixationAcceptance::reset(const std::string& target, double min_s) {
  target_ = target;
  min_s_ = min_s;
  since_ = last_ = accepted_at_ = -1;
}

void FixationAcceptance::add(const GazeSample& s) {
  const bool on = !target_.empty() && s.hasGaze() && s.target == target_ && s.event == GazeEvent::Fixation;
  if (!on) {
    since_ = last_ = -1;
    return;
  }
  if (since_ < 0) since_ = s.stamp;
  last_ = s.stamp;
  if (accepted_at_ < 0 && toSeconds(last_ - since_) >= min_s_) accepted_at_ = s.stamp;
}

double FixationAcceptance::heldSeconds() const { return since_ < 0 ? 0.0 : toSeconds(last_ - since_); }

}  // namespace gazelab
