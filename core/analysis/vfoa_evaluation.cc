#include "analysis/vfoa_evaluation.h"

#include "vfoa/gaze_observation.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace gazelab {

double speakingSeconds(const std::string& sentence) { return std::max(0.5, 0.08 * static_cast<double>(sentence.size())); }

VfoaSessionData vfoaSessionData(const std::vector<GazeSample>& samples, const std::vector<std::vector<NamedTarget>>& targets,
                                const std::vector<std::optional<std::string>>& truth, const std::vector<std::string>& names,
                                const std::vector<std::pair<std::int64_t, std::int64_t>>& speaking, const std::vector<AskedInterval>& asked) {
  VfoaSessionData d;
  d.names = names;
  std::map<std::string, int> index;
  for (size_t k = 0; k < names.size(); ++k) index[names[k]] = static_cast<int>(k);
  const int unfocused = static_cast<int>(names.size());
  d.truth.assign(samples.size(), -1);
  d.asked.assign(samples.size(), -1);
  d.nearest.assign(samples.size(), unfocused);
  for (size_t i = 0; i < samples.size(); ++i) {
    const GazeSample& s = samples[i];
    VfoaObservation o = vfoaObservation(s, i < targets.size() ? targets[i] : std::vector<NamedTarget>{}, names);
    o.context = std::any_of(speaking.begin(), speaking.end(), [&](const auto& w) { return s.stamp >= w.first && s.stamp <= w.second; }) ? 1 : 0;
    d.track.push_back(std::move(o));
    for (const AskedInterval& a : asked)
      if (s.stamp >= a.start && s.stamp <= a.end)
        if (const auto it = index.find(a.target); it != index.end()) d.asked[i] = it->second;
    if (i < truth.size() && truth[i]) {
      const auto it = index.find(*truth[i]);
      d.truth[i] = truth[i]->empty() || it == index.end() ? unfocused : it->second;
    }
    if (const auto it = index.find(s.target); !s.target.empty() && it != index.end()) d.nearest[i] = it->second;
  }
  return d;
}

const char* vfoaContextName(VfoaContextKind k) {
  switch (k) {
    case VfoaContextKind::Speaking: return "speaking";
    case VfoaContextKind::Asked: return "asked";
    case VfoaContextKind::Both: return "both";
  }
  return "?";
}

VfoaLearnedContext learnVfoaContext(const std::vector<const VfoaSessionData*>& training) {
  VfoaLearnedContext l;
  std::map<std::string, size_t> column;
  l.speaking_counts.assign(2, {});
  long hits = 0;
  for (const VfoaSessionData* d : training) {
    std::vector<std::string> states = d->names;
    states.push_back("unfocused");
    for (size_t i = 0; i < d->track.size(); ++i) {
      const int f = d->truth[i];
      if (f < 0 || f >= static_cast<int>(states.size())) continue;
      auto [it, fresh] = column.try_emplace(states[static_cast<size_t>(f)], l.states.size());
      if (fresh) {
        l.states.push_back(states[static_cast<size_t>(f)]);
        for (auto& row : l.speaking_counts) row.push_back(0);
      }
      l.speaking_counts[d->track[i].context == 1 ? 1 : 0][it->second] += 1;
      ++l.frames;
      if (i < d->asked.size() && d->asked[i] >= 0) {
        ++l.asked_frames;
        hits += f == d->asked[i];
      }
    }
  }
  // A tenth of the asked frames as virtual ones, spread over the states (here taken as the
  // largest session's), at least one.
  size_t k = 2;
  for (const VfoaSessionData* d : training) k = std::max(k, d->names.size() + 1);
  const double alpha = std::max(0.1 * static_cast<double>(l.asked_frames), 1.0) / static_cast<double>(k);
  l.asked_share = (static_cast<double>(hits) + alpha) / (static_cast<double>(l.asked_frames) + static_cast<double>(k) * alpha);
  return l;
}

std::pair<VfoaSessionData, VfoaContextTable> withVfoaContext(const VfoaSessionData& data, const VfoaLearnedContext& learned, VfoaContextKind kind) {
  const size_t K = data.names.size() + 1;
  const bool speaking = kind != VfoaContextKind::Asked, asked = kind != VfoaContextKind::Speaking;
  // The speaking table over this session's states by name (a name the training never saw has no
  // counts), Dirichlet MAP with alpha = 0.1 N / (K N_C).
  std::map<std::string, size_t> column;
  for (size_t c = 0; c < learned.states.size(); ++c) column[learned.states[c]] = c;
  const double alpha = std::max(0.1 * static_cast<double>(learned.frames), 1.0) / (static_cast<double>(K) * 2);
  std::vector<std::vector<double>> b_speaking(2, std::vector<double>(K, 1.0));
  for (size_t c = 0; c < 2; ++c) {
    double sum = 0;
    for (size_t f = 0; f < K; ++f) {
      const std::string name = f + 1 == K ? "unfocused" : data.names[f];
      const auto it = column.find(name);
      b_speaking[c][f] = (it == column.end() ? 0.0 : learned.speaking_counts[c][it->second]) + alpha;
      sum += b_speaking[c][f];
    }
    for (double& v : b_speaking[c]) v /= sum;
  }
  VfoaContextTable table;
  for (int c = 0; c < static_cast<int>(2 * (K + 1)); ++c) {
    const int speak = c % 2, ask = c / 2 - 1;
    std::vector<double> row(K, 1.0);
    for (size_t f = 0; f < K; ++f) {
      if (speaking) row[f] *= b_speaking[static_cast<size_t>(speak)][f];
      if (asked && ask >= 0) row[f] *= static_cast<int>(f) == ask ? learned.asked_share : (1 - learned.asked_share) / static_cast<double>(K - 1);
    }
    table.b.push_back(row);
  }
  VfoaSessionData out = data;
  for (size_t i = 0; i < out.track.size(); ++i) {
    const int ask = i < out.asked.size() ? out.asked[i] : -1;
    out.track[i].context = (out.track[i].context == 1 ? 1 : 0) + 2 * (ask + 1);
  }
  return {std::move(out), std::move(table)};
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
