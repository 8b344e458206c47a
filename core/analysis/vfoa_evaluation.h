#pragma once
// The attention models on a tracked session, against the true focus: each frame's head pose (and
// the eyes' direction, where they were read with confidence) and the lab targets where they were
// then, decoded by every head-gaze mapping of vfoa/vfoa_model.h, head only and head plus eyes,
// offline (Viterbi) and online (the forward filter); and the nearest-target rule on the gaze ray
// (Eq. 18 below tau, attention/gaze_target.h) as the floor the models must beat. The frame
// recognition rate is the share of frames with a truth whose focus is the true one (a target,
// or `unfocused` when the truth names none).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lab/lab_targets.h"
#include "tracking/gaze_sample.h"
#include "vfoa/vfoa_model.h"

namespace gazelab {

// A session's frames as the models see them: each frame's observation (its context: 1 while the
// robot speaks, else 0), the target the protocol asks the participant to look at then (-1: none),
// and its true state (-1: no truth there).
struct VfoaSessionData {
  std::vector<std::string> names;  // the targets; the states are these and `unfocused`
  std::vector<VfoaObservation> track;
  std::vector<int> asked;
  std::vector<int> truth;
  std::vector<int> nearest;        // the gaze ray's own target below tau (the floor)
};

// An interval (ns) in which the protocol asks for a target (its `instruction` events: look TARGET).
struct AskedInterval {
  std::int64_t start = 0, end = 0;
  std::string target;
};

// `truth[i]`: the true focus at sample i ("" for none), or nothing where there is no truth;
// `speaking`: the intervals (ns) in which the robot speaks; `asked`: what the protocol asks for.
VfoaSessionData vfoaSessionData(const std::vector<GazeSample>& samples, const std::vector<std::vector<NamedTarget>>& targets,
                                const std::vector<std::optional<std::string>>& truth, const std::vector<std::string>& target_names,
                                const std::vector<std::pair<std::int64_t, std::int64_t>>& speaking = {}, const std::vector<AskedInterval>& asked = {});

// How long the robot speaks a sentence: 0.08 s a character (about 150 words a minute), at
// least half a second.
double speakingSeconds(const std::string& sentence);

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

// With `context`, each model's transitions carry its prior B_cf (Eq. 8) for the frames' contexts.
VfoaEvaluation evaluateVfoa(const VfoaSessionData& data, const VfoaEvaluationOptions& options = {}, const VfoaContextTable* context = nullptr);

// The contexts of Eq. 8 learned by Dirichlet MAP on other sessions' true focus, to decode a
// session that is not among them:
//   speaking: B_cf for c = the robot speaks or not, f each target by name (and unfocused);
//   asked: the share of the frames on the target the protocol asks for, tied over the targets
//     (B_cf = share for the asked one, the rest spread evenly), since sessions ask for different
//     targets; MAP with alpha = 0.1 N / K as Sheikhi & Odobez's rule gives for one context.
enum class VfoaContextKind { Speaking, Asked, Both };
const char* vfoaContextName(VfoaContextKind kind);  // "speaking", "asked", "both"
struct VfoaLearnedContext {
  std::vector<std::string> states;  // the speaking table's columns, by name
  std::vector<std::vector<double>> speaking_counts;  // [speaking][state]
  double asked_share = 0;
  long asked_frames = 0, frames = 0;
};
VfoaLearnedContext learnVfoaContext(const std::vector<const VfoaSessionData*>& training);
// `data` with each frame's context numbered speaking + 2 (asked + 1), and the table of Eq. 8
// for it from `learned` (kind: which contexts it holds).
std::pair<VfoaSessionData, VfoaContextTable> withVfoaContext(const VfoaSessionData& data, const VfoaLearnedContext& learned, VfoaContextKind kind);

std::string vfoaEvaluationTable(const VfoaEvaluation& e);

}  // namespace gazelab
