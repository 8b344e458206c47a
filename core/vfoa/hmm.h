#pragma once
// The two HMM recursions the attention models share, over per-frame matrices of S states:
// matrix m_t(p, f) = p(F_t = f | F_{t-1} = p) p(observation_t | F_t = f, F_{t-1} = p), row-major.
//   viterbiPath: the most probable state sequence, given each frame's log matrix (frame 0's
//     diagonal is its start: a uniform prior, each state as if it had been there before);
//   LaggedForward: the forward filter, fed one linear matrix per frame, giving the posterior of
//     the frame `lag` frames back (fixed-lag smoothing), and the rest once the track ends.
// Takes at most 255 states; a frame where nothing is possible restarts the filter undecided
// (uniform) rather than giving a NaN.
#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

namespace gazelab {

// `step(t, out)` fills frame t's log matrix (S x S) into `out`.
std::vector<int> viterbiPath(size_t frames, int states, const std::function<void(size_t, std::vector<double>&)>& step);

class LaggedForward {
 public:
  LaggedForward(int states, int lag_frames);
  // `log_m`: the frame's log matrix (the first frame's diagonal is its start). Returns the lagged
  // posterior, empty until there is one.
  const std::vector<double>& push(const std::vector<double>& log_m);
  // The newest filtered posterior p(F_t | observations up to t).
  const std::vector<double>& latest() const { return last_alpha_; }
  std::vector<std::vector<double>> finish();

 private:
  std::vector<double> smoothed(size_t k) const;
  int n_, lag_;
  bool started_ = false;
  std::deque<std::vector<double>> alphas_, matrices_;
  std::vector<double> out_, last_alpha_;
};

}  // namespace gazelab
