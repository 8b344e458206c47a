#include "analysis/vfoa_evaluation.h"

#include "vfoa/gaze_observation.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace gazelab {

double speakingSeconds(const std::string& sentence) { return std::max(0.5, 0.08 * static_cast<double>(sentence.size())); }

VfoaSessionData vfoaSessionData(const std::vector<GazeSample>& samples, const std::vector<std::vector<NamedTarget>>& targets,
                                const std::vector<std::optional<std::string>>& truth, const std::vector<std::string>& names,
                                const std::vector<std::pair<std::int64_t, std::int64_t>>& speaking) {
  VfoaSessionData d;
  d.names = names;
  std::map<std::string, int> index;
  for (size_t k = 0; k < names.size(); ++k) index[names[k]] = static_cast<int>(k);
  const int unfocused = static_cast<int>(names.size());
  d.truth.assign(samples.size(), -1);
  d.nearest.assign(samples.size(), unfocused);
  for (size_t i = 0; i < samples.size(); ++i) {
    const GazeSample& s = samples[i];
    VfoaObservation o = vfoaObservation(s, i < targets.size() ? targets[i] : std::vector<NamedTarget>{}, names);
    o.context = std::any_of(speaking.begin(), speaking.end(), [&](const auto& w) { return s.stamp >= w.first && s.stamp <= w.second; }) ? 1 : 0;
    d.track.push_back(std::move(o));
    if (i < truth.size() && truth[i]) {
      const auto it = index.find(*truth[i]);
      d.truth[i] = truth[i]->empty() || it == index.end() ? unfocused : it->second;
    }
    if (const auto it = index.find(s.target); !s.target.empty() && it != index.end()) d.nearest[i] = it->second;
  }
  return d;
}

VfoaContextTable learnSpeakingContext(const std::vector<const VfoaSessionData*>& training) {
  std::vector<std::pair<int, int>> pairs;
  int states = 1;
  for (const VfoaSessionData* d : training) {
    states = static_cast<int>(d->names.size()) + 1;
    for (size_t i = 0; i < d->track.size(); ++i)
      if (d->truth[i] >= 0) pairs.emplace_back(d->track[i].context, d->truth[i]);
  }
  return VfoaContextTable::learn(pairs, 2, states);
}

VfoaEvaluation evaluateVfoa(const VfoaSessionData& d, const VfoaEvaluationOptions& options, const VfoaContextTable* context) {
  VfoaEvaluation ev;
  const int unfocused = static_cast<int>(d.names.size());
  for (size_t i = 0; i < d.track.size(); ++i)
    if (d.truth[i] >= 0) {
      ++ev.frames;
      ev.unfocused_truth += d.truth[i] == unfocused;
      ev.without_head += !d.track[i].head;
    }
  auto score = [&](VfoaModelResult r, const std::vector<int>& labels) {
    for (size_t i = 0; i < d.track.size(); ++i)
      if (d.truth[i] >= 0) {
        ++r.frames;
        r.right += labels[i] == d.truth[i];
      }
    ev.results.push_back(r);
  };
  score({"nearest", false, false}, d.nearest);
  std::optional<VfoaContextTable> table;
  if (context) table = *context;
  for (VfoaMapping m : {VfoaMapping::Baseline, VfoaMapping::G1, VfoaMapping::G2, VfoaMapping::G3})
    for (bool eyes : {false, true}) {
      VfoaOptions o = paperVfoaOptions(m);
      o.use_eyes = eyes;
      if (options.alpha_pan) o.alpha_pan = *options.alpha_pan;
      if (options.alpha_tilt) o.alpha_tilt = *options.alpha_tilt;
      if (options.sigma_deg) o.sigma_pan_deg = o.sigma_tilt_deg = *options.sigma_deg;
      if (options.dwell_s) o.mean_dwell_s = *options.dwell_s;
      const VfoaModel model(d.names, o, table);
      score({vfoaMappingName(m), eyes, false}, model.decode(d.track));
      score({vfoaMappingName(m), eyes, true}, model.filterTrack(d.track, options.online_lag_frames));
    }
  return ev;
}

std::string vfoaEvaluationTable(const VfoaEvaluation& e) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "vfoa         %d frames with a true focus (%d of them on no target), %d without a tracked head pose\n", e.frames,
                e.unfocused_truth, e.without_head);
  out += buf;
  out += "vfoa model   head offline  head online  head+eyes offline  head+eyes online   (frame recognition rate, %)\n";
  for (size_t k = 0; k < e.results.size(); ++k) {
    const VfoaModelResult& r = e.results[k];
    if (r.model == "nearest") {
      std::snprintf(buf, sizeof buf, "  %-9s  %12s  %11s  %17.1f  %16s   (the gaze ray's target below tau: the floor)\n", "nearest", "-", "-", 100 * r.rate(), "-");
      out += buf;
      continue;
    }
    if (r.eyes || r.online) continue;
    // This mapping's four results follow one another: head offline, online, eyes offline, online.
    if (k + 3 >= e.results.size()) break;
    std::snprintf(buf, sizeof buf, "  %-9s  %12.1f  %11.1f  %17.1f  %16.1f\n", r.model.c_str(), 100 * r.rate(), 100 * e.results[k + 1].rate(),
                  100 * e.results[k + 2].rate(), 100 * e.results[k + 3].rate());
    out += buf;
  }
  return out;
}

}  // namespace gazelab
