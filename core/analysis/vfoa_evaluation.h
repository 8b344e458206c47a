#pragma once
// The attention models on a tracked session, against the true focus: each frame's head pose (and
// the eyes' direction, where they were read with confidence) and the lab targets where they were
// then, decoded by every head-gaze mapping of vfoa/vfoa_model.h, head only and head plus eyes,
// offline (Viterbi) and online (the forward filter); and the nearest-target rule on the gaze ray
// (Eq. 18 below tau, attention/gaze_target.h) as the floor the models must beat. The frame
// recognition rate is the share of frames with a truth whose focus is the true one (a target,
// or `unfocused` when the truth names none).
#include <optional>
#include <string>
#include <vector>

#include "lab/lab_targets.h"
#include "tracking/gaze_sample.h"
#include "vfoa/vfoa_model.h"

namespace gazelab {

struct VfoaEvaluationOptions {
  int online_lag_frames = 0;
  // The mapping's settings start from Sheikhi & Odobez's Fig. 5 (paperVfoaOptions); these
  // replace theirs for every mapping when set.
  std::optional<double> alpha_pan, alpha_tilt, sigma_deg, dwell_s;
};

struct VfoaModelResult {
  std::string model;  // "baseline", "g1", "g2", "g3", or "nearest" (the gaze ray's target)
  bool eyes = false;
  bool online = false;
  int frames = 0, right = 0;
  double rate() const { return frames ? static_cast<double>(right) / frames : 0.0; }
};

struct VfoaEvaluation {
  int frames = 0;             // with a truth
  int unfocused_truth = 0;    // of them, the truth names no target
  int without_head = 0;       // of them, no head pose was tracked
  std::vector<VfoaModelResult> results;  // nearest first, then each mapping: head, head + eyes; offline, online
};

// `truth[i]`: the true focus at sample i ("" for none), or nothing where there is no truth.
VfoaEvaluation evaluateVfoa(const std::vector<GazeSample>& samples, const std::vector<std::vector<NamedTarget>>& targets,
                            const std::vector<std::optional<std::string>>& truth, const std::vector<std::string>& target_names,
                            const VfoaEvaluationOptions& options = {});

std::string vfoaEvaluationTable(const VfoaEvaluation& e);

}  // namespace gazelab
