// gazelab-cli vfoa: the visual focus of attention of each person in head-pose tracks from any
// tracker (docs/vfoa.md).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "cli/cli_args.h"
#include "geometry/pose.h"
#include "util/atomic_file.h"
#include "vfoa/vfoa_tracks.h"

namespace gazelab::cli {

namespace {

const char* kVfoaUsage = R"(usage: gazelab-cli vfoa --tracks TRACKS.csv --targets TARGETS.csv [--model baseline|g1|g2|g3] [--eyes]
                       [--online [--lag FRAMES]] [--up X,Y,Z] [--out LABELS.csv] [model settings]
  Each person's visual focus of attention from their head pose (Sheikhi & Odobez's HMMs): the
  targets of TARGETS.csv (name,x,y,z), the other people, or unfocused.
  TRACKS.csv: t_s,person,x,y,z,fx,fy,fz (head centre, m; head forward), optional gx,gy,gz,gaze_conf
  (the eyes' direction) and focus (the true label), one row per person per frame. NaN or empty
  directions are gaps.
  --model     the head-gaze mapping (default g1): baseline (fixed reference), g1 (the mean head
              pose of the last W_R s), g2 (g1 with the midline effect), g3 (g1 with gaze shifts)
  --eyes      the eyes' direction as a second observation where gaze_conf >= --eyes-confidence (0.3)
  --online    the forward filter, each frame decided --lag frames later (default 0), as a live
              display would; without it Viterbi over the whole track
  --up        the frame's up direction (default 0,0,1; a camera frame with y down: 0,-1,0)
  --out       LABELS.csv: t_s,person,focus, one row per row of TRACKS.csv in its order
  settings    --alpha-pan, --alpha-tilt, --reference-window S (W_R), --prior-window S (W_p),
              --prior-shift S (Delta_p), --alpha-h, --alpha-1, --alpha-2, --sigma-pan DEG,
              --sigma-tilt DEG, --sigma-eyes DEG, --dwell S (mean time on one focus); each
              mapping starts from Sheikhi & Odobez's Fig. 5 values
  With a focus column it prints the frame recognition rate per person and overall, and the
  confusion matrix (rows: the true focus; columns: the recognised one).)";

Eigen::Vector3d upOption(const Args& a) {
  if (!a.has("up")) return Eigen::Vector3d::UnitZ();
  double x = 0, y = 0, z = 0;
  char end = 0;
  if (std::sscanf(a.get("up").c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &end) != 3 || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) ||
      Eigen::Vector3d(x, y, z).norm() < 1e-9)
    throw std::runtime_error("--up: X,Y,Z of a non-zero direction is needed, not '" + a.get("up") + "'");
  return Eigen::Vector3d(x, y, z);
}

VfoaOptions modelOptions(const Args& a) {
  VfoaOptions o = paperVfoaOptions(parseVfoaMapping(a.get("model", "g1")));
  o.use_eyes = a.has("eyes");
  auto set = [&](const char* key, double& value, double lo, double hi) {
    value = number(a, key, value);
    if (!(value >= lo && value <= hi)) throw std::runtime_error(std::string("--") + key + " must lie within " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  set("alpha-pan", o.alpha_pan, 0, 1);
  set("alpha-tilt", o.alpha_tilt, 0, 1);
  set("reference-window", o.reference_window_s, 0, 3600);
  set("prior-window", o.prior_window_s, 0, 60);
  set("prior-shift", o.prior_shift_s, 0, 60);
  set("alpha-h", o.alpha_h, 0, 1);
  set("alpha-1", o.alpha_1, 0, 1);
  set("alpha-2", o.alpha_2, 0, 1);
  set("sigma-pan", o.sigma_pan_deg, 0.1, 90);
  set("sigma-tilt", o.sigma_tilt_deg, 0.1, 90);
  set("sigma-eyes", o.sigma_eyes_deg, 0.1, 90);
  set("dwell", o.mean_dwell_s, 0.01, 3600);
  set("eyes-confidence", o.eyes_min_confidence, 0, 1);
  return o;
}

}  // namespace

int cmdVfoa(const Args& a) {
  if (a.has("help")) {
    std::puts(kVfoaUsage);
    return 0;
  }
  if (!a.has("tracks") || !a.has("targets")) throw std::runtime_error("vfoa: --tracks TRACKS.csv and --targets TARGETS.csv are needed (vfoa --help)");
  if (a.has("lag") && !a.has("online")) throw std::runtime_error("vfoa: --lag is for --online");
  const VfoaOptions options = modelOptions(a);
  const double lag = number(a, "lag", 0);
  if (!(lag >= 0 && lag <= 1000 && lag == std::floor(lag))) throw std::runtime_error("--lag: a whole number of frames, 0..1000");
  const VfoaTracks tracks = readVfoaTracks(a.get("tracks"), a.get("targets"));
  if (options.use_eyes && !tracks.has_eyes) throw std::runtime_error("vfoa --eyes: " + a.get("tracks") + " has no gx,gy,gz columns");
  // One model for everyone: the fixed targets and the people (a person is never their own focus:
  // their own direction is absent from their observations).
  std::vector<std::string> targets = tracks.targets;
  targets.insert(targets.end(), tracks.people.begin(), tracks.people.end());
  const VfoaModel people_model(targets, options);
  const std::vector<std::string>& states = people_model.states();

  std::vector<int> labels(tracks.rows.size(), people_model.unfocused());
  long gaps = 0;
  for (const VfoaPersonTrack& p : vfoaPersonTracks(tracks, AngleFrame(upOption(a)))) {
    const std::vector<int> l = a.has("online") ? people_model.filterTrack(p.observations, static_cast<int>(lag)) : people_model.decode(p.observations);
    for (size_t k = 0; k < l.size(); ++k) {
      labels[p.rows[k]] = l[k];
      gaps += !p.observations[k].head;
    }
  }
  std::printf("tracks       %s: %zu rows, %zu people, %zu fixed targets, %ld rows without a head pose\n", a.get("tracks").c_str(), tracks.rows.size(),
              tracks.people.size(), tracks.targets.size(), gaps);
  std::printf("model        %s%s, %s\n", vfoaMappingName(options.mapping), options.use_eyes ? " + eyes" : "",
              a.has("online") ? ("online, lag " + std::to_string(static_cast<int>(lag)) + " frames").c_str() : "offline (Viterbi)");
  if (a.has("out")) {
    AtomicFile out(a.get("out"));
    std::fputs("t_s,person,focus\n", out.stream());
    for (size_t r = 0; r < tracks.rows.size(); ++r)
      std::fprintf(out.stream(), "%.6f,%s,%s\n", tracks.rows[r].t, tracks.people[static_cast<size_t>(tracks.rows[r].person)].c_str(),
                   states[static_cast<size_t>(labels[r])].c_str());
    out.commit();
    std::printf("wrote        %s\n", a.get("out").c_str());
  }
  if (!tracks.has_focus) return 0;
  const VfoaScore score = scoreVfoa(tracks, labels);
  for (size_t p = 0; p < tracks.people.size(); ++p)
    std::printf("FRR          %-12s %6.1f%% of %ld frames\n", tracks.people[p].c_str(), 100 * score.rate(static_cast<int>(p)), score.frames[p]);
  std::printf("FRR          %-12s %6.1f%%\n", "overall", 100 * score.overall());
  std::printf("confusion    true \\ recognised:");
  for (const std::string& s : states) std::printf(" %s", s.c_str());
  std::printf("\n");
  for (size_t t = 0; t < states.size(); ++t) {
    long n = 0;
    for (long v : score.confusion[t]) n += v;
    if (n == 0) continue;
    std::printf("  %-14s", states[t].c_str());
    for (long v : score.confusion[t]) std::printf(" %6ld", v);
    std::printf("\n");
  }
  return 0;
}

}  // namespace gazelab::cli
