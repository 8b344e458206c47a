#include "attention/gaze_events.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace gazelab {

namespace {

// Nystrom and Holmqvist's (2010) data-driven peak-velocity threshold: start above any fixation's
// noise; the mean plus k standard deviations of the velocities below the threshold is the next
// threshold, until it moves by less than 1 deg/s. Never below the fixed threshold.
double adaptiveThreshold(const std::vector<double>& deg_s, const GazeEventOptions& o) {
  double threshold = std::max(o.saccade_deg_s, 300.0);
  if (o.saccade_noise_sd <= 0) return o.saccade_deg_s;
  for (int iteration = 0; iteration < 50; ++iteration) {
    double sum = 0, sum2 = 0;
    int count = 0;
    for (double v : deg_s)
      if (v < threshold) {
        sum += v;
        sum2 += v * v;
        ++count;
      }
    if (count < 5) break;  // too few to say what the noise is
    const double mean = sum / count, sd = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    const double next = mean + o.saccade_noise_sd * sd;
    const bool settled = std::abs(next - threshold) < 1.0;
    threshold = next;
    if (settled) break;
  }
  return std::max(threshold, o.saccade_deg_s);
}

}  // namespace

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
    int closed = 0;
    while (j < n && !eyes(j)) closed += s[j++].lids_closed;
    const bool bounded = i > 0 && j < n;
    if (bounded && closed >= o.min_blink_closed && seconds(i - 1, j) <= o.max_blink_s) {
      size_t first = i, last = j - 1;
      while (first > 0 && seconds(first - 1, i) <= o.blink_margin_s) --first;
      while (last + 1 < n && seconds(j - 1, last + 1) <= o.blink_margin_s) ++last;
      for (size_t k = first; k <= last; ++k) ev[k] = GazeEvent::Blink;
    }
    i = j;
  }

  // Saccades: the velocity from the previous measured eye sample; the samples between the two,
  // and those within the margin either side, are the saccade's. The threshold is each camera
  // pair's (the same camera, or a change of camera).
  struct Step {
    size_t from, to;
    double deg_s;
    std::string cameras;
  };
  std::vector<Step> steps;
  std::map<std::string, std::vector<double>> speeds;
  size_t prev = n;
  for (size_t i = 0; i < n; ++i) {
    if (!eyes(i) || s[i].eyes_held) continue;
    if (prev < n) {
      const double dt = seconds(prev, i);
      if (dt > 0 && dt <= o.max_gap_s) {
        const std::string cameras = s[prev].eyes_camera == s[i].eyes_camera ? s[i].eyes_camera : s[prev].eyes_camera + ">" + s[i].eyes_camera;
        steps.push_back({prev, i, rad2deg(angleBetween(s[prev].gaze.direction, s[i].gaze.direction)) / dt, cameras});
        speeds[cameras].push_back(steps.back().deg_s);
      }
    }
    prev = i;
  }
  std::map<std::string, double> threshold;
  for (const auto& [cameras, v] : speeds) threshold[cameras] = adaptiveThreshold(v, o);
  std::vector<bool> saccade(n, false);
  for (const Step& st : steps) {
    if (st.deg_s <= threshold[st.cameras]) continue;
    size_t first = st.from + 1, last = st.to;
    while (first > 0 && seconds(first - 1, st.from + 1) <= o.saccade_margin_s) --first;
    while (last + 1 < n && seconds(st.to, last + 1) <= o.saccade_margin_s) ++last;
    for (size_t k = first; k <= last; ++k) saccade[k] = true;
  }
  for (size_t i = 0; i < n; ++i)
    if (saccade[i] && ev[i] != GazeEvent::Blink) ev[i] = GazeEvent::Saccade;

  // Pursuit: steady motion over the window. The window's three thirds' mean directions (the
  // samples' noise averaged) must move from each to the next within the pursuit band and the
  // same way: a head pose's drift or one noisy stretch moves one step, not both alike.
  const double half = 0.5 * o.pursuit_window_s;
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!eyes(i) || saccade[i]) continue;
    while (lo < i && seconds(lo, i) > half) ++lo;
    while (hi + 1 < n && seconds(i, hi + 1) <= half) ++hi;
    Eigen::Vector3d m[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    double t[3] = {0, 0, 0};
    int count[3] = {0, 0, 0};
    bool broken = false;
    for (size_t k = lo; k <= hi && k < n; ++k) {
      if (saccade[k]) broken = true;  // a saccade inside the window: not steady motion
      if (!eyes(k)) continue;
      const double dt = toSeconds(s[k].stamp - s[i].stamp);
      const int part = dt < -half / 3 ? 0 : dt <= half / 3 ? 1 : 2;
      m[part] += s[k].gaze.direction;
      t[part] += dt;
      ++count[part];
    }
    if (broken || count[0] < 2 || count[1] < 2 || count[2] < 2) continue;
    for (int p = 0; p < 3; ++p) {
      m[p].normalize();
      t[p] /= count[p];
    }
    const Eigen::Vector3d step1 = m[1] - m[0], step2 = m[2] - m[1];
    if (t[1] <= t[0] || t[2] <= t[1] || step1.dot(step2) < 0.5 * step1.norm() * step2.norm()) continue;
    bool steady = true;
    for (int p = 0; p < 2; ++p) {
      const double speed = rad2deg(angleBetween(m[p], m[p + 1])) / (t[p + 1] - t[p]);
      steady = steady && speed >= o.pursuit_min_deg_s && speed <= o.pursuit_max_deg_s;
    }
    if (steady) ev[i] = GazeEvent::Pursuit;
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
