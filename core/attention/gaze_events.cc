#include "attention/gaze_events.h"

#include <cmath>

namespace gazelab {

std::vector<GazeEvent> classifyGazeEvents(const std::vector<GazeSample>& s, const GazeEventOptions& o) {
  const size_t n = s.size();
  std::vector<GazeEvent> ev(n, GazeEvent::Fixation);
  auto eyes = [&](size_t i) { return s[i].source == GazeSource::Eyes; };
  auto seconds = [&](size_t a, size_t b) { return toSeconds(s[b].stamp - s[a].stamp); };

  // Blinks: short gaps between eye samples.
  for (size_t i = 0; i < n;) {
    if (eyes(i)) {
      ++i;
      continue;
    }
    size_t j = i;
    bool closed = false;
    while (j < n && !eyes(j)) closed |= s[j++].lids_closed;
    const bool bounded = i > 0 && j < n;
    if (bounded && closed && seconds(i - 1, j) <= o.max_blink_s)
      for (size_t k = i; k < j; ++k) ev[k] = GazeEvent::Blink;
    i = j;
  }

  // Saccades: the velocity from the previous eye sample.
  std::vector<bool> saccade(n, false);
  size_t prev = n;
  for (size_t i = 0; i < n; ++i) {
    if (!eyes(i)) continue;
    if (prev < n) {
      const double dt = seconds(prev, i);
      if (dt > 0 && dt <= o.max_gap_s && rad2deg(angleBetween(s[prev].gaze.direction, s[i].gaze.direction)) / dt > o.saccade_deg_s) {
        saccade[i] = true;
        ev[i] = GazeEvent::Saccade;
      }
    }
    prev = i;
  }

  // Pursuit: the windowed velocity, from the mean direction of the window's first half to its
  // second, over eye samples that are no saccade.
  const double half = 0.5 * o.pursuit_window_s;
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!eyes(i) || saccade[i]) continue;
    while (lo < i && seconds(lo, i) > half) ++lo;
    while (hi + 1 < n && seconds(i, hi + 1) <= half) ++hi;
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    double ta = 0, tb = 0;
    int na = 0, nb = 0;
    bool broken = false;
    for (size_t k = lo; k <= hi && k < n; ++k) {
      if (saccade[k]) broken = true;  // a saccade inside the window: not steady motion
      if (!eyes(k) || saccade[k]) continue;
      const double t = toSeconds(s[k].stamp);
      if (k <= i) {
        a += s[k].gaze.direction;
        ta += t;
        ++na;
      }
      if (k >= i) {
        b += s[k].gaze.direction;
        tb += t;
        ++nb;
      }
    }
    if (broken || na < 3 || nb < 3) continue;
    const double dt = tb / nb - ta / na;
    if (dt <= 0) continue;
    const double speed = rad2deg(angleBetween(a.normalized(), b.normalized())) / dt;
    if (speed >= o.pursuit_min_deg_s && speed <= o.pursuit_max_deg_s) ev[i] = GazeEvent::Pursuit;
  }
  return ev;
}

void smoothFixations(std::vector<GazeSample>& s, const std::vector<GazeEvent>& ev, double half_window_s) {
  if (half_window_s <= 0 || ev.size() != s.size()) return;
  const std::vector<GazeSample> raw = s;
  const TimestampNs half = fromSeconds(half_window_s);
  for (size_t i = 0; i < s.size(); ++i) {
    if (ev[i] != GazeEvent::Fixation || raw[i].source != GazeSource::Eyes) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t k = i; k < s.size() && ev[k] == GazeEvent::Fixation && raw[k].stamp - raw[i].stamp <= half; ++k)
      if (raw[k].source == GazeSource::Eyes) sum += raw[k].gaze.direction;
    for (size_t k = i; k-- > 0 && ev[k] == GazeEvent::Fixation && raw[i].stamp - raw[k].stamp <= half;)
      if (raw[k].source == GazeSource::Eyes) sum += raw[k].gaze.direction;
    s[i].gaze.direction = sum.normalized();
  }
}

}  // namespace gazelab
