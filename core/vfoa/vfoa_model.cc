#include "vfoa/vfoa_model.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>

#include "geometry/pose.h"

namespace gazelab {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

bool finite(const std::optional<ViewAngles>& a) { return a && std::isfinite(a->pan) && std::isfinite(a->tilt); }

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

const char* vfoaMappingName(VfoaMapping m) {
  switch (m) {
    case VfoaMapping::Baseline: return "baseline";
    case VfoaMapping::G1: return "g1";
    case VfoaMapping::G2: return "g2";
    case VfoaMapping::G3: return "g3";
  }
  return "?";
}

VfoaMapping parseVfoaMapping(const std::string& w) {
  for (VfoaMapping m : {VfoaMapping::Baseline, VfoaMapping::G1, VfoaMapping::G2, VfoaMapping::G3})
    if (w == vfoaMappingName(m)) return m;
  throw std::invalid_argument("'" + w + "' is not a VFOA model (baseline, g1, g2, g3)");
}

VfoaOptions paperVfoaOptions(VfoaMapping m) {
  VfoaOptions o;
  o.mapping = m;
  o.alpha_pan = m == VfoaMapping::Baseline || m == VfoaMapping::G3 ? 0.7 : 0.6;
  o.reference_window_s = 20;
  o.prior_window_s = 1;
  o.prior_shift_s = 0.4;
  o.alpha_h = 1;
  o.alpha_1 = 0.22;
  o.alpha_2 = 0.07;
  return o;
}

VfoaContextTable VfoaContextTable::learn(const std::vector<std::pair<int, int>>& pairs, int contexts, int states) {
  if (contexts < 1 || states < 1) throw std::invalid_argument("a context table needs at least one context and one state");
  std::vector<std::vector<double>> n(static_cast<size_t>(contexts), std::vector<double>(static_cast<size_t>(states), 0.0));
  double total = 0;
  for (const auto& [c, f] : pairs) {
    if (c < 0 || c >= contexts || f < 0 || f >= states) continue;
    n[static_cast<size_t>(c)][static_cast<size_t>(f)] += 1;
    total += 1;
  }
  // Virtual observations spread evenly over the table, a tenth of the real ones (at least one
  // in all, so that an empty training set gives a uniform table).
  const double alpha = std::max(0.1 * total, 1.0) / (static_cast<double>(states) * contexts);
  VfoaContextTable t;
  for (auto& row : n) {
    double sum = 0;
    for (double& v : row) sum += (v += alpha);
    for (double& v : row) v /= sum;
    t.b.push_back(row);
  }
  return t;
}

// The head's references, causal: R_t over [t - W_R, t] (Eq. 3), H_pr over
// [t - Delta_p - W_p, t - Delta_p] (Eq. 5), and the baseline's R_0 (given, or the mean so far).
class VfoaModel::ReferenceTracker {
 public:
  explicit ReferenceTracker(const VfoaOptions& o) : o_(o) {}

  Reference push(double t, std::optional<ViewAngles> head) {
    if (!finite(head)) head.reset();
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
    Reference r;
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

VfoaModel::VfoaModel(std::vector<std::string> targets, const VfoaOptions& options, std::optional<VfoaContextTable> context)
    : states_(std::move(targets)), options_(options), context_(std::move(context)) {
  if (states_.size() > 254) throw std::invalid_argument("a VFOA model takes at most 254 targets");
  states_.push_back("unfocused");
  if (!(options_.sigma_pan_deg > 0 && options_.sigma_tilt_deg > 0 && options_.sigma_eyes_deg > 0 && options_.mean_dwell_s > 0 &&
        options_.unfocused_pan_range_deg > 0 && options_.unfocused_tilt_range_deg > 0))
    throw std::invalid_argument("VFOA spreads, ranges and the mean dwell must be positive");
  if (context_)
    for (const auto& row : context_->b)
      if (row.size() != states_.size()) throw std::invalid_argument("the context table's rows must have one entry per state, unfocused last");
}

void VfoaModel::stepLog(const VfoaObservation& frame, double dt, const Reference& ref, std::vector<double>& out) const {
  const int n = static_cast<int>(states_.size()), u = n - 1;
  const auto N = static_cast<size_t>(n);
  out.resize(N * N);
  // Transitions: stay with exp(-dt / dwell), the rest spread evenly; times the context's prior,
  // each row normalised: log a(p, f) = log(stay or other) + log b_f - log norm_p.
  const double stay = n == 1 ? 1.0 : std::clamp(std::exp(-std::max(dt, 0.0) / options_.mean_dwell_s), 1e-9, 1.0);
  const double other = n == 1 ? 0.0 : (1 - stay) / (n - 1);
  const double log_stay = std::log(stay), log_other = other > 0 ? std::log(other) : kNegInf;
  const std::vector<double>* b = nullptr;
  if (context_ && frame.context >= 0 && frame.context < static_cast<int>(context_->b.size())) b = &context_->b[static_cast<size_t>(frame.context)];
  thread_local std::vector<double> log_b, log_norm_row, emission, pan_rel, tilt_term, eyes_term;
  log_b.assign(N, 0.0);
  log_norm_row.assign(N, 0.0);
  if (b) {
    double sum = 0;
    for (double v : *b) sum += v;
    for (size_t f = 0; f < N; ++f) {
      log_b[f] = (*b)[f] > 0 ? std::log((*b)[f]) : kNegInf;
      log_norm_row[f] = std::log(stay * (*b)[f] + other * (sum - (*b)[f]));
    }
  }
  for (size_t p = 0; p < N; ++p)
    for (size_t f = 0; f < N; ++f) out[p * N + f] = (f == p ? log_stay : log_other) + log_b[f] - log_norm_row[p];
  if (!finite(frame.head)) return;  // a gap: no observation

  const double sp = deg2rad(options_.sigma_pan_deg), st = deg2rad(options_.sigma_tilt_deg);
  const double log_norm = -std::log(2 * kPi * sp * st);
  const double log_uniform = -std::log(deg2rad(options_.unfocused_pan_range_deg) * deg2rad(options_.unfocused_tilt_range_deg));
  const ViewAngles h = *frame.head;
  const ViewAngles r = ref.valid ? ref.r : h;
  // Pans about the reference: differences of two of them (and their shares) stay within two
  // turns, so one step wraps them.
  auto wrapNear = [](double x) { return x > kPi ? x - 2 * kPi : x <= -kPi ? x + 2 * kPi : x; };
  const double h_rel = wrapAngle(h.pan - r.pan), prior_rel = wrapAngle(ref.prior.pan - r.pan);
  const bool eyes = options_.use_eyes && finite(frame.eyes) && frame.eyes_confidence >= options_.eyes_min_confidence;
  const double se = deg2rad(options_.sigma_eyes_deg), log_eyes_norm = -std::log(2 * kPi * se * se);

  emission.assign(N, kNegInf);  // as after no shift (f' = f)
  pan_rel.assign(N, 0.0);
  tilt_term.assign(N, 0.0);
  eyes_term.assign(N, 0.0);
  for (int f = 0; f < u; ++f) {
    const auto F = static_cast<size_t>(f);
    if (F >= frame.targets.size() || !finite(frame.targets[F])) continue;
    const ViewAngles mu = *frame.targets[F];
    const double target = wrapAngle(mu.pan - r.pan);
    pan_rel[F] = target;
    // Eq. 2/4: the head part of the way from the reference to the target.
    double m = options_.alpha_pan * target;
    if (options_.mapping == VfoaMapping::G2) {
      // Eq. 6, on the pan about the reference (the midline): a shift towards the midline from
      // beyond the geometric head pose leaves the head near where it was, up to the target.
      const double sign = target >= 0 ? 1.0 : -1.0;
      if (sign * prior_rel >= sign * m) {
        const double moved = options_.alpha_h * prior_rel + (1 - options_.alpha_h) * m;
        m = sign > 0 ? std::min(target, moved) : std::max(target, moved);
      }
    }
    const double dp = wrapNear(h_rel - m) / sp, dtl = (h.tilt - (r.tilt + options_.alpha_tilt * (mu.tilt - r.tilt))) / st;
    tilt_term[F] = dtl * dtl;
    if (eyes) {
      const double ep = wrapAngle(frame.eyes->pan - mu.pan) / se, et = (frame.eyes->tilt - mu.tilt) / se;
      eyes_term[F] = log_eyes_norm - 0.5 * (ep * ep + et * et);
    }
    emission[F] = log_norm - 0.5 * (dp * dp + tilt_term[F]) + eyes_term[F];
  }
  emission[static_cast<size_t>(u)] = log_uniform + (eyes ? log_uniform : 0.0);

  for (size_t p = 0; p < N; ++p)
    for (size_t f = 0; f < N; ++f) out[p * N + f] += emission[f];
  if (options_.mapping != VfoaMapping::G3) return;
  // Eq. 7 on a shift between two targets (the pan; the tilt as G1): the head between the new
  // focus, the previous one and the reference.
  for (int p = 0; p < u; ++p) {
    const auto P = static_cast<size_t>(p);
    if (P >= frame.targets.size() || !finite(frame.targets[P])) continue;
    for (int f = 0; f < u; ++f) {
      const auto F = static_cast<size_t>(f);
      if (f == p || emission[F] == kNegInf) continue;
      const double dp = wrapNear(h_rel - options_.alpha_1 * pan_rel[F] - options_.alpha_2 * pan_rel[P]) / sp;
      out[P * N + F] += log_norm - 0.5 * (dp * dp + tilt_term[F]) + eyes_term[F] - emission[F];
    }
  }
}

std::vector<int> VfoaModel::decode(const std::vector<VfoaObservation>& track) const {
  const int n = static_cast<int>(states_.size());
  std::vector<int> path(track.size(), unfocused());
  if (track.empty()) return path;
  ReferenceTracker refs(options_);
  std::vector<double> step, delta(static_cast<size_t>(n)), next(static_cast<size_t>(n));
  std::vector<std::uint8_t> back(track.size() * static_cast<size_t>(n), 0);
  for (size_t t = 0; t < track.size(); ++t) {
    const Reference ref = refs.push(track[t].t, track[t].head);
    if (t == 0) {
      // The first frame: a uniform prior, and each state as if it had been there before.
      stepLog(track[t], 0, ref, step);
      for (int f = 0; f < n; ++f) delta[static_cast<size_t>(f)] = step[static_cast<size_t>(f * n + f)];
      continue;
    }
    stepLog(track[t], track[t].t - track[t - 1].t, ref, step);
    for (int f = 0; f < n; ++f) {
      double best = kNegInf;
      int arg = unfocused();
      for (int p = 0; p < n; ++p) {
        const double v = delta[static_cast<size_t>(p)] + step[static_cast<size_t>(p * n + f)];
        if (v > best) best = v, arg = p;
      }
      next[static_cast<size_t>(f)] = best;
      back[t * static_cast<size_t>(n) + static_cast<size_t>(f)] = static_cast<std::uint8_t>(arg);
    }
    delta.swap(next);
  }
  int s = static_cast<int>(std::max_element(delta.begin(), delta.end()) - delta.begin());
  for (size_t t = track.size(); t-- > 0;) {
    path[t] = s;
    s = back[t * static_cast<size_t>(n) + static_cast<size_t>(s)];
  }
  for (size_t t = 0; t < track.size(); ++t)
    if (!finite(track[t].head)) path[t] = unfocused();
  return path;
}

struct VfoaModel::Filter::State {
  const VfoaModel* model;
  int lag, n;
  ReferenceTracker refs;
  std::vector<double> step;
  std::deque<std::vector<double>> alphas;    // the forward posteriors of the frames not yet decided
  std::deque<std::vector<double>> matrices;  // matrices[k]: p(f, observation | f') from alphas[k] to alphas[k + 1]
  std::vector<double> out, last_alpha;
  double last_t = 0;
  bool started = false;

  State(const VfoaModel& m, int lag_frames) : model(&m), lag(std::max(lag_frames, 0)), n(static_cast<int>(m.states().size())), refs(m.options()) {}

  // The posterior of alphas[k] given the frames after it.
  std::vector<double> smoothed(size_t k) const {
    std::vector<double> beta(static_cast<size_t>(n), 1.0), prev(static_cast<size_t>(n));
    for (size_t s = matrices.size(); s-- > k;) {  // matrices[s] leads from alphas[s] to alphas[s + 1]
      double sum = 0;
      for (int p = 0; p < n; ++p) {
        double v = 0;
        for (int f = 0; f < n; ++f) v += matrices[s][static_cast<size_t>(p * n + f)] * beta[static_cast<size_t>(f)];
        prev[static_cast<size_t>(p)] = v;
        sum += v;
      }
      for (int p = 0; p < n; ++p) beta[static_cast<size_t>(p)] = sum > 0 ? prev[static_cast<size_t>(p)] / sum : 1.0;
    }
    std::vector<double> post(static_cast<size_t>(n));
    double sum = 0;
    for (int f = 0; f < n; ++f) sum += (post[static_cast<size_t>(f)] = alphas[k][static_cast<size_t>(f)] * beta[static_cast<size_t>(f)]);
    for (double& v : post) v = sum > 0 ? v / sum : 1.0 / n;
    return post;
  }
};

VfoaModel::Filter::Filter(const VfoaModel& model, int lag) : s_(std::make_shared<State>(model, lag)) {}

VfoaModel::Filter VfoaModel::filter(int lag_frames) const { return Filter(*this, lag_frames); }

const std::vector<double>& VfoaModel::Filter::push(const VfoaObservation& frame) {
  State& s = *s_;
  const int n = s.n;
  const Reference ref = s.refs.push(frame.t, frame.head);
  s.model->stepLog(frame, s.started ? frame.t - s.last_t : 0.0, ref, s.step);
  // Scaled to the largest entry before exp: the scale cancels in every normalisation.
  double top = kNegInf;
  for (double v : s.step) top = std::max(top, v);
  std::vector<double> m(s.step.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = std::isfinite(top) ? std::exp(s.step[i] - top) : 0.0;
  std::vector<double> alpha(static_cast<size_t>(n), 0.0);
  double sum = 0;
  if (!s.started) {
    for (int f = 0; f < n; ++f) sum += (alpha[static_cast<size_t>(f)] = m[static_cast<size_t>(f * n + f)]);
  } else {
    for (int p = 0; p < n; ++p) {
      const double a = s.last_alpha[static_cast<size_t>(p)];
      if (a == 0) continue;
      for (int f = 0; f < n; ++f) alpha[static_cast<size_t>(f)] += a * m[static_cast<size_t>(p * n + f)];
    }
    for (double v : alpha) sum += v;
    if (s.lag > 0) s.matrices.push_back(std::move(m));
  }
  if (!(sum > 0) || !std::isfinite(sum)) {
    std::fill(alpha.begin(), alpha.end(), 1.0 / n);  // nothing possible: start again, undecided
  } else {
    for (double& v : alpha) v /= sum;
  }
  s.last_alpha = alpha;
  s.alphas.push_back(std::move(alpha));
  s.started = true;
  s.last_t = frame.t;
  if (static_cast<int>(s.alphas.size()) <= s.lag) {
    s.out.clear();
    return s.out;
  }
  s.out = s.lag == 0 ? s.alphas.back() : s.smoothed(0);
  s.alphas.pop_front();
  if (!s.matrices.empty()) s.matrices.pop_front();
  return s.out;
}

std::vector<std::vector<double>> VfoaModel::Filter::finish() {
  State& s = *s_;
  std::vector<std::vector<double>> rest;
  if (s.lag == 0) return rest;
  for (size_t k = 0; k < s.alphas.size(); ++k) rest.push_back(s.smoothed(k));
  s.alphas.clear();
  s.matrices.clear();
  return rest;
}

std::vector<int> VfoaModel::filterTrack(const std::vector<VfoaObservation>& track, int lag_frames) const {
  Filter f = filter(lag_frames);
  std::vector<int> labels;
  labels.reserve(track.size());
  auto argmax = [](const std::vector<double>& p) { return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin()); };
  for (const VfoaObservation& o : track) {
    const std::vector<double>& p = f.push(o);
    if (!p.empty()) labels.push_back(argmax(p));
  }
  for (const auto& p : f.finish()) labels.push_back(argmax(p));
  for (size_t t = 0; t < track.size() && t < labels.size(); ++t)
    if (!finite(track[t].head)) labels[t] = unfocused();
  return labels;
}

}  // namespace gazelab
