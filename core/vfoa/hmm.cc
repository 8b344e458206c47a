#include "vfoa/hmm.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace gazelab {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
}

std::vector<int> viterbiPath(size_t frames, int n, const std::function<void(size_t, std::vector<double>&)>& step) {
  if (n < 1 || n > 255) throw std::invalid_argument("an HMM here takes 1..255 states");
  std::vector<int> path(frames, n - 1);
  if (frames == 0) return path;
  const auto N = static_cast<size_t>(n);
  std::vector<double> m, delta(N), next(N);
  std::vector<std::uint8_t> back(frames * N, 0);
  for (size_t t = 0; t < frames; ++t) {
    step(t, m);
    if (t == 0) {
      for (size_t f = 0; f < N; ++f) delta[f] = m[f * N + f];
      continue;
    }
    for (size_t f = 0; f < N; ++f) {
      double best = kNegInf;
      size_t arg = N - 1;
      for (size_t p = 0; p < N; ++p) {
        const double v = delta[p] + m[p * N + f];
        if (v > best) best = v, arg = p;
      }
      next[f] = best;
      back[t * N + f] = static_cast<std::uint8_t>(arg);
    }
    delta.swap(next);
  }
  size_t s = static_cast<size_t>(std::max_element(delta.begin(), delta.end()) - delta.begin());
  for (size_t t = frames; t-- > 0;) {
    path[t] = static_cast<int>(s);
    s = back[t * N + s];
  }
  return path;
}

LaggedForward::LaggedForward(int states, int lag_frames) : n_(states), lag_(std::max(lag_frames, 0)) {
  if (n_ < 1 || n_ > 255) throw std::invalid_argument("an HMM here takes 1..255 states");
}

const std::vector<double>& LaggedForward::push(const std::vector<double>& log_m) {
  const auto N = static_cast<size_t>(n_);
  // Scaled to the largest entry before exp: the scale cancels in every normalisation.
  double top = kNegInf;
  for (double v : log_m) top = std::max(top, v);
  std::vector<double> m(N * N);
  for (size_t i = 0; i < m.size(); ++i) m[i] = std::isfinite(top) ? std::exp(log_m[i] - top) : 0.0;
  std::vector<double> alpha(N, 0.0);
  double sum = 0;
  if (!started_) {
    for (size_t f = 0; f < N; ++f) sum += (alpha[f] = m[f * N + f]);
  } else {
    for (size_t p = 0; p < N; ++p) {
      const double a = last_alpha_[p];
      if (a == 0) continue;
      for (size_t f = 0; f < N; ++f) alpha[f] += a * m[p * N + f];
    }
    for (double v : alpha) sum += v;
    if (lag_ > 0) matrices_.push_back(std::move(m));
  }
  if (!(sum > 0) || !std::isfinite(sum)) {
    std::fill(alpha.begin(), alpha.end(), 1.0 / n_);
  } else {
    for (double& v : alpha) v /= sum;
  }
  last_alpha_ = alpha;
  alphas_.push_back(std::move(alpha));
  started_ = true;
  if (static_cast<int>(alphas_.size()) <= lag_) {
    out_.clear();
    return out_;
  }
  out_ = lag_ == 0 ? alphas_.back() : smoothed(0);
  alphas_.pop_front();
  if (!matrices_.empty()) matrices_.pop_front();
  return out_;
}

std::vector<double> LaggedForward::smoothed(size_t k) const {
  const auto N = static_cast<size_t>(n_);
  std::vector<double> beta(N, 1.0), prev(N);
  for (size_t s = matrices_.size(); s-- > k;) {  // matrices_[s] leads from alphas_[s] to alphas_[s + 1]
    double sum = 0;
    for (size_t p = 0; p < N; ++p) {
      double v = 0;
      for (size_t f = 0; f < N; ++f) v += matrices_[s][p * N + f] * beta[f];
      sum += (prev[p] = v);
    }
    for (size_t p = 0; p < N; ++p) beta[p] = sum > 0 ? prev[p] / sum : 1.0;
  }
  std::vector<double> post(N);
  double sum = 0;
  for (size_t f = 0; f < N; ++f) sum += (post[f] = alphas_[k][f] * beta[f]);
  for (double& v : post) v = sum > 0 ? v / sum : 1.0 / n_;
  return post;
}

std::vector<std::vector<double>> LaggedForward::finish() {
  std::vector<std::vector<double>> rest;
  if (lag_ == 0) return rest;
  for (size_t k = 0; k < alphas_.size(); ++k) rest.push_back(smoothed(k));
  alphas_.clear();
  matrices_.clear();
  return rest;
}

}  // namespace gazelab
