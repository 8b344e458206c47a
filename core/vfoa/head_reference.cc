#include "vfoa/head_reference.h"

#include "vfoa/vfoa_model.h"  // VfoaOptions

#include <cmath>
#include <deque>

namespace gazelab {

namespace {

// Means of directions: the pan as the mean of unit vectors (it wraps), the tilt plainly.
struct AngleSum {
  double s = 0, c = 0, tilt = 0;
  int n = 0;
  void add(const ViewAngles& a, int sign = 1) {
    s += sign * std::sin(a.pan);
    c += sign * std::cos(a.pan);
    tilt += sign * a.tilt;
    n += sign;
  }
  ViewAngles mean() const { return {std::atan2(s, c), tilt / n}; }
};

}  // namespace

// The head's references, causal: R_t over [t - W_R, t] (Eq. 3), H_pr over
// [t - Delta_p - W_p, t - Delta_p] (Eq. 5), and the baseline's R_0 (given, or the mean so far).
class HeadReferenceTracker::Impl {
 public:
  explicit Impl(const VfoaOptions& o) : o_(o) {}

  HeadReference push(double t, std::optional<ViewAngles> head) {
    if (!finiteAngles(head)) head.reset();
    if (head) {
      window_samples_.push_back({t, *head});
      window_.add(*head);
      all_.add(*head);
    }
    while (!window_samples_.empty() && window_samples_.front().t < t - o_.reference_window_s - 1e-9) popWindow();
    // Samples older than Delta_p move into the prior window; those older than its start leave.
    while (!pending_.empty() && pending_.front().t <= t - o_.prior_shift_s + 1e-9) {
      prior_.push_back(pending_.front());
      prior_sum_.add(pending_.front().a);
      pending_.pop_front();
    }
    if (head) pending_.push_back({t, *head});
    while (!prior_.empty() && prior_.front().t < t - o_.prior_shift_s - o_.prior_window_s - 1e-9) {
      prior_sum_.add(prior_.front().a, -1);
      prior_.pop_front();
    }
    HeadReference r;
    if (o_.mapping == VfoaMapping::Baseline) {
      if (o_.fixed_reference) r.r = *o_.fixed_reference, r.valid = true;
      else if (all_.n > 0) r.r = all_.mean(), r.valid = true;
    } else if (window_.n > 0) {
      r.r = window_.mean();
      r.valid = true;
    }
    r.prior = prior_sum_.n > 0 ? prior_sum_.mean() : r.r;
    return r;
  }

 private:
  struct Sample {
    double t;
    ViewAngles a;
  };
  void popWindow() {
    window_.add(window_samples_.front().a, -1);
    window_samples_.pop_front();
  }

  VfoaOptions o_;
  std::deque<Sample> window_samples_, pending_, prior_;
  AngleSum window_, prior_sum_, all_;
};

HeadReferenceTracker::HeadReferenceTracker(const VfoaOptions& options) : impl_(std::make_unique<Impl>(options)) {}
HeadReferenceTracker::HeadReferenceTracker(HeadReferenceTracker&&) noexcept = default;
HeadReferenceTracker& HeadReferenceTracker::operator=(HeadReferenceTracker&&) noexcept = default;
HeadReferenceTracker::~HeadReferenceTracker() = default;

HeadReference HeadReferenceTracker::push(double t, const std::optional<ViewAngles>& head) { return impl_->push(t, head); }

}  // namespace gazelab
