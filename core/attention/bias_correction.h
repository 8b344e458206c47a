#pragma once
// Per-participant gaze bias correction (seed 001 §3-4, Eq. 19 and 54-59). The calibration
// function is G(g, w) = g + w on the gaze angles g = (pan, tilt), taken in the head frame, where a
// personal bias (the eye's kappa angle, an appearance model's person-specific error) stays
// constant while the head moves. w is fitted on frames whose target is known:
//  - mean   (L2, Eq. 54-56): w = mean(u - g);
//  - median (L1, Eq. 57-58): w = the median of u - g, per angle;
//  - LMedS  (Eq. 59): the w whose squared residuals have the smallest median, refined by least
//    squares over the frames within 2.5 robust sigmas of it (Rousseeuw's reweighting), so up to
//    half of the frames may be outliers (looking elsewhere, tracking errors).
// (Eq. 56 and 58 print g - u: with G = g + w the minimiser is u - g.)
//  - affine: G(g, a, w) = a g + w per angle, a gain and an offset, fitted as LMedS is (pairs of
//    frames at least 10 deg apart fix both). Seed 001 §7.4's remark: a constant bias suits one fixed target; over
//    targets spread across the room a tracker's error also grows with the eye's rotation (an
//    eyeball model a little off turns a pupil's offset into too large an angle). An angle whose
//    targets span too little to measure a gain (under 10 deg from the 10th to the 90th percentile)
//    keeps gain 1; and the gains are kept only if they predict held-out stretches of the
//    calibration frames (five, each left out once) better than LMedS's constant bias does,
//    which is returned otherwise.
// The head pose standing in for the eyes (seed 000 §6) is corrected by a head-to-gaze model fitted
// on the same frames (seed 001 Eq. 2): the head covers a fraction alpha of a gaze shift away
// from the body's reference direction (for a seated participant the robot's face, seed 001 §1's
// results), so the eyes are turned by (1/alpha - 1) times the head's turn from that reference,
// per angle. Alone, the head's axis reads a look at the table 20-30 deg too high.
// Supervised frames come from annotations (the target looked at); the speaker-based variant
// takes the frames from about 1 s after the robot starts to speak, before the listener's gaze
// aversion, as looking at the robot's face.
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace gazelab {

enum class BiasMethod { Mean, Median, LMedS, Affine };
inline constexpr BiasMethod kBiasMethods[] = {BiasMethod::Mean, BiasMethod::Median, BiasMethod::LMedS, BiasMethod::Affine};
const char* biasMethodName(BiasMethod m);
std::optional<BiasMethod> biasMethodFromName(const std::string& name);

// The eyes in the head while the head pose stands in for them: gain * (the head's turn from the
// reference, pan and tilt in the head frame) + offset per angle. The gain is 1/alpha - 1 of
// Eq. 2; the offset takes up the head pose's own error. Fitted as affine is, on the frames with
// a reference; frames = 0: not fitted, and the head's forward axis stands in as it is.
struct HeadGazeModel {
  double gain_pan = 0, gain_tilt = 0;
  double pan = 0, tilt = 0;  // rad
  int frames = 0, inliers = 0;
  bool fitted() const { return frames > 0; }
  // Eq. 2's alpha per angle (pan, tilt): the share of a gaze shift the head covers.
  Eigen::Vector2d alpha() const { return {1 / (1 + gain_pan), 1 / (1 + gain_tilt)}; }
};

struct GazeBias {
  double pan = 0, tilt = 0;  // rad, added to the measured head-frame gaze angles
  int frames = 0;            // calibration frames it was fitted on
  int inliers = 0;           // of them, the ones the fit kept (all for mean and median)
  double gain_pan = 1, gain_tilt = 1;  // what the measured angles are multiplied by first (affine only)
  HeadGazeModel head;                  // for the samples whose gaze is the head pose's
};

// One calibration frame: the measured gaze and the direction to the known target from the
// measured eye position, both as unit vectors in the head frame; and, when it is known, the
// direction from the head to the body's reference (the head-to-gaze model's).
struct BiasFrame {
  Eigen::Vector3d measured;
  Eigen::Vector3d target;
  std::optional<Eigen::Vector3d> reference;
};

// The frame of a gaze sample (head pose and gaze ray, lab frame) whose target is at `target`;
// `reference`: the body's reference point (lab frame), when known.
BiasFrame biasFrame(const Pose& head_pose, const Ray& gaze, const Eigen::Vector3d& target,
                    const std::optional<Eigen::Vector3d>& reference = std::nullopt);

// Throws std::invalid_argument for no frames.
GazeBias estimateGazeBias(const std::vector<BiasFrame>& frames, BiasMethod method);
// The corrected head-frame direction.
Eigen::Vector3d correctGaze(const Eigen::Vector3d& measured_in_head, const GazeBias& bias);
// The corrected lab-frame direction of a gaze measured with the head at `head_pose`.
Eigen::Vector3d correctGaze(const Pose& head_pose, const Eigen::Vector3d& measured_lab, const GazeBias& bias);
// The gaze (lab frame) the head pose stands in for, by the head-to-gaze model, the body's
// reference at `reference` (lab frame); the head's forward axis when the model is not fitted.
// The eyes turn at most 40 deg in the head.
Eigen::Vector3d standInGaze(const Pose& head_pose, const Eigen::Vector3d& reference, const HeadGazeModel& model);
// Mean angle (deg) between each frame's gaze, corrected when a bias is given, and its target;
// 0 for no frames.
double meanGazeErrorDeg(const std::vector<BiasFrame>& frames, const std::optional<GazeBias>& bias);
// The median of the same angles: for frames of which some are not on their target (a listener
// who did not turn to the speaker).
double medianGazeErrorDeg(const std::vector<BiasFrame>& frames, const std::optional<GazeBias>& bias);

// Speaker-based frame selection: the time windows [onset + start, onset + end] (seconds) after
// each speech onset (nanoseconds), in which a listener looks at the speaker.
struct SpeakerWindowOptions {
  double start_s = 1.0;
  double end_s = 2.2;
};
std::vector<std::pair<std::int64_t, std::int64_t>> speakerWindows(const std::vector<std::int64_t>& speech_onsets_ns,
                                                                  const SpeakerWindowOptions& options = {});

// A participant's calibration profile, saved as key = value lines (the lab's other files' form).
struct GazeProfile {
  std::string participant;
  std::string method;
  GazeBias bias;
};
void saveGazeProfile(const std::string& path, const GazeProfile& profile);
GazeProfile loadGazeProfile(const std::string& path);  // throws FileError naming the field

}  // namespace gazelab
