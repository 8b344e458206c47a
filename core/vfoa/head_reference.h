#pragma once
// The head's references of Sheikhi & Odobez's head-gaze mappings, causal, from the head poses
// so far: R_t, the mean over [t - W_R, t] (Eq. 3-4; the baseline's fixed R_0, given or the mean
// of the track so far), and H_pr, the mean over [t - Delta_p - W_p, t - Delta_p] before a shift
// (Eq. 5). Pans are averaged as unit vectors (they wrap). A frame without a (finite) head adds
// nothing; until there is a head pose the reference is not valid.
#include <memory>
#include <optional>

#include "vfoa/view_angles.h"

namespace gazelab {

struct VfoaOptions;

struct HeadReference {
  ViewAngles r{}, prior{};
  bool valid = false;
};

class HeadReferenceTracker {
 public:
  explicit HeadReferenceTracker(const VfoaOptions& options);
  HeadReferenceTracker(HeadReferenceTracker&&) noexcept;
  HeadReferenceTracker& operator=(HeadReferenceTracker&&) noexcept;
  ~HeadReferenceTracker();
  HeadReference push(double t, const std::optional<ViewAngles>& head);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazelab
