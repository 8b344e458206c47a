#include "attention/bias_correction.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/key_value_file.h"
#include "util/random.h"

namespace gazelab {
namespace {

// Frames looking at targets spread over +-30 deg (pan) and -25..10 deg (tilt), times `spread`,
// measured with a constant bias and noise, and a tracker's gain (the measured angle is the true
// one over `gain`, less the bias); a share of them looking somewhere else entirely (outliers).
std::vector<BiasFrame> framesWithBias(const Eigen::Vector2d& bias, double noise_deg, double outliers, std::uint64_t seed,
                                      const Eigen::Vector2d& gain = {1, 1}, double spread = 1.0) {
  Random rng(seed);
  std::vector<BiasFrame> f;
  for (int i = 0; i < 200; ++i) {
    const double pan = deg2rad(spread * rng.uniform(-30, 30)), tilt = deg2rad(spread * rng.uniform(-25, 10));
    Eigen::Vector2d measured((pan - bias.x()) / gain.x() + deg2rad(rng.normal(0, noise_deg)),
                             (tilt - bias.y()) / gain.y() + deg2rad(rng.normal(0, noise_deg)));
    if (rng.bernoulli(outliers)) measured = Eigen::Vector2d(deg2rad(rng.uniform(-60, 60)), deg2rad(rng.uniform(-40, 30)));
    f.push_back({directionFromPanTilt(measured.x(), measured.y()), directionFromPanTilt(pan, tilt)});
  }
  return f;
}

TEST(GazeBias, MeanMedianAndLMedSRecoverAConstantBias) {
  const Eigen::Vector2d bias(deg2rad(7.0), deg2rad(-4.0));
  for (BiasMethod m : {BiasMethod::Mean, BiasMethod::Median, BiasMethod::LMedS}) {
    const GazeBias b = estimateGazeBias(framesWithBias(bias, 2.0, 0.0, 3), m);
    EXPECT_NEAR(rad2deg(b.pan), 7.0, 0.6) << biasMethodName(m);
    EXPECT_NEAR(rad2deg(b.tilt), -4.0, 0.6) << biasMethodName(m);
  }
}

// With 40% of the frames looking elsewhere the mean is dragged off; LMedS still finds the bias.
TEST(GazeBias, LMedSIgnoresFortyPercentOutliers) {
  const Eigen::Vector2d bias(deg2rad(7.0), deg2rad(-4.0));
  const auto frames = framesWithBias(bias, 2.0, 0.4, 5);
  const GazeBias mean = estimateGazeBias(frames, BiasMethod::Mean), lmeds = estimateGazeBias(frames, BiasMethod::LMedS);
  std::printf("40%% outliers: mean %.2f %.2f, LMedS %.2f %.2f deg (true 7, -4), LMedS kept %d of %d\n", rad2deg(mean.pan), rad2deg(mean.tilt),
              rad2deg(lmeds.pan), rad2deg(lmeds.tilt), lmeds.inliers, lmeds.frames);
  EXPECT_NEAR(rad2deg(lmeds.pan), 7.0, 0.8);
  EXPECT_NEAR(rad2deg(lmeds.tilt), -4.0, 0.8);
  EXPECT_GT(std::hypot(rad2deg(mean.pan) - 7.0, rad2deg(mean.tilt) + 4.0), 1.5);
  EXPECT_LT(lmeds.inliers, 160);
  // Corrected frames land on their targets again.
  const BiasFrame& f = frames.front();
  EXPECT_LT(rad2deg(angleBetween(correctGaze(f.measured, lmeds), f.target)), 8.0);
}

// A tracker that turns 30 deg of eye rotation into 40 (gain 0.75 undoes it) and a bias: the
// constant bias leaves the gain's error, the affine fit removes both, with 40% outliers too.
TEST(GazeBias, AffineRecoversAGainAndABias) {
  const Eigen::Vector2d bias(deg2rad(5.0), deg2rad(-6.0)), gain(0.75, 0.8);
  for (double outliers : {0.0, 0.4}) {
    const auto frames = framesWithBias(bias, 1.5, outliers, 11, gain);
    const GazeBias affine = estimateGazeBias(frames, BiasMethod::Affine), lmeds = estimateGazeBias(frames, BiasMethod::LMedS);
    std::printf("%.0f%% outliers: affine gain %.3f %.3f bias %.2f %.2f deg (true 0.75 0.8, 5 -6), kept %d of %d\n", 100 * outliers, affine.gain_pan,
                affine.gain_tilt, rad2deg(affine.pan), rad2deg(affine.tilt), affine.inliers, affine.frames);
    EXPECT_NEAR(affine.gain_pan, 0.75, 0.04);
    EXPECT_NEAR(affine.gain_tilt, 0.8, 0.05);
    EXPECT_NEAR(rad2deg(affine.pan), 5.0, 0.8);
    EXPECT_NEAR(rad2deg(affine.tilt), -6.0, 0.8);
    EXPECT_EQ(lmeds.gain_pan, 1.0);
    // On the frames that look where they are meant to, affine lands near the noise; LMedS does not.
    std::vector<BiasFrame> clean;
    for (const BiasFrame& f : framesWithBias(bias, 1.5, 0.0, 12, gain)) clean.push_back(f);
    const double e_affine = meanGazeErrorDeg(clean, affine), e_lmeds = meanGazeErrorDeg(clean, lmeds);
    std::printf("   mean error: none %.2f, LMedS %.2f, affine %.2f deg\n", meanGazeErrorDeg(clean, std::nullopt), e_lmeds, e_affine);
    EXPECT_LT(e_affine, 2.6);
    EXPECT_GT(e_lmeds, e_affine + 1.5);
  }
}

// Targets all within a few degrees (one target, as in a conversation) cannot show a gain: the
// affine fit keeps gain 1 and is the constant bias.
TEST(GazeBias, AffineKeepsGainOneWhenTheTargetsSpanTooLittle) {
  const auto frames = framesWithBias({deg2rad(5.0), deg2rad(-6.0)}, 1.0, 0.0, 13, {0.75, 0.8}, 0.1);
  const GazeBias affine = estimateGazeBias(frames, BiasMethod::Affine);
  EXPECT_EQ(affine.gain_pan, 1.0);
  EXPECT_EQ(affine.gain_tilt, 1.0);
}

// Most frames on one target and a few on five others whose errors follow no line (each its own
// offset, as a tracker's error varies from target to target): gains fitted to them do not
// predict the stretch of frames left out, so affine gives LMedS's constant bias.
TEST(GazeBias, AffineFallsBackToTheConstantBiasWhenItsGainsDoNotHold) {
  Random rng(17);
  std::vector<BiasFrame> frames;
  const double others[5][2] = {{-20, -25}, {15, -30}, {-25, -5}, {20, -15}, {5, -35}};
  for (int stretch = 0; stretch < 5; ++stretch) {
    const double off_pan = rng.uniform(-7, 7), off_tilt = rng.uniform(-7, 7);
    for (int i = 0; i < 36; ++i) {
      const bool face = i < 30;
      const double pan = deg2rad(face ? 0.0 : others[stretch][0]), tilt = deg2rad(face ? 0.0 : others[stretch][1]);
      const double mp = pan - deg2rad(5.0 + (face ? 0.0 : off_pan) + rng.normal(0, 1.0));
      const double mt = tilt + deg2rad(6.0 - (face ? 0.0 : off_tilt) + rng.normal(0, 1.0));
      frames.push_back({directionFromPanTilt(mp, mt), directionFromPanTilt(pan, tilt)});
    }
  }
  const GazeBias affine = estimateGazeBias(frames, BiasMethod::Affine), lmeds = estimateGazeBias(frames, BiasMethod::LMedS);
  std::printf("affine: gain %.3f %.3f bias %.2f %.2f; LMedS bias %.2f %.2f deg\n", affine.gain_pan, affine.gain_tilt, rad2deg(affine.pan),
              rad2deg(affine.tilt), rad2deg(lmeds.pan), rad2deg(lmeds.tilt));
  EXPECT_EQ(affine.gain_pan, 1.0);
  EXPECT_EQ(affine.gain_tilt, 1.0);
  EXPECT_DOUBLE_EQ(affine.pan, lmeds.pan);
  EXPECT_DOUBLE_EQ(affine.tilt, lmeds.tilt);
}

// A participant whose head covers alpha = (0.55, 0.33) of each gaze shift from the body's
// reference (seed 001 Eq. 2), with a head pose read 3 deg too low and 0.7 deg of noise, and a
// third of the frames looking elsewhere: the head-to-gaze model finds 1/alpha - 1 per angle.
// (More noise in the head's turn lowers the least-squares gain, as it should for predicting from
// equally noisy head poses: 1.5 deg gives 1.80 for 2.03.)
struct HeadTurns {
  std::vector<BiasFrame> frames;
  std::vector<Eigen::Vector2d> shifts;  // each frame's true gaze shift from the reference (pan, tilt)
};
HeadTurns framesOfAHeadThatTurnsPartWay(const Eigen::Vector2d& alpha, std::uint64_t seed, double outliers) {
  Random rng(seed);
  HeadTurns out;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d shift(deg2rad(rng.uniform(-30, 30)), deg2rad(rng.uniform(-40, 5)));
    const Eigen::Vector2d turn = alpha.cwiseProduct(shift);
    const Eigen::Vector2d measured_turn = turn + Eigen::Vector2d(deg2rad(rng.normal(0, 0.7)), deg2rad(rng.normal(-3.0, 0.7)));
    Eigen::Vector2d eyes = shift - turn;
    if (rng.bernoulli(outliers)) eyes = Eigen::Vector2d(deg2rad(rng.uniform(-35, 35)), deg2rad(rng.uniform(-35, 20)));
    BiasFrame f;
    f.measured = directionFromPanTilt(eyes.x() + deg2rad(4), eyes.y());  // the eyes' own reading: unused by the head model
    f.target = directionFromPanTilt(eyes.x(), eyes.y());
    f.reference = directionFromPanTilt(-measured_turn.x(), -measured_turn.y());
    out.frames.push_back(f);
    out.shifts.push_back(shift);
  }
  return out;
}

TEST(GazeBias, HeadGazeModelFindsTheShareOfTheGazeTheHeadCovers) {
  const Eigen::Vector2d alpha(0.55, 0.33);
  const HeadTurns turns = framesOfAHeadThatTurnsPartWay(alpha, 11, 0.3);
  for (BiasMethod m : kBiasMethods) {
    const HeadGazeModel h = estimateGazeBias(turns.frames, m).head;
    ASSERT_TRUE(h.fitted()) << biasMethodName(m);
    EXPECT_NEAR(h.gain_pan, 1 / alpha.x() - 1, 0.1) << biasMethodName(m);
    EXPECT_NEAR(h.gain_tilt, 1 / alpha.y() - 1, 0.15) << biasMethodName(m);
    EXPECT_NEAR(rad2deg(h.tilt), 3.0 * (1 / alpha.y() - 1), 1.0) << biasMethodName(m);  // the head read low: the eyes look higher
    EXPECT_LT(h.inliers, 260);
  }
  // Without a reference there is no model, and the head's axis stands in as it is.
  std::vector<BiasFrame> without = turns.frames;
  for (BiasFrame& f : without) f.reference.reset();
  EXPECT_FALSE(estimateGazeBias(without, BiasMethod::LMedS).head.fitted());
}

// In the lab: the participant at (1.5, 0, 1.2) faces the robot's face at the origin and looks at
// the table, 30 deg down and 10 deg to the side; the head turns a third of the tilt and half
// the pan. The head's axis is 18 deg off; the model's stand-in, fitted on other frames, a fifth of that.
TEST(GazeBias, StandInGazeTurnsTheHeadAxisToWhereTheEyesLook) {
  const Eigen::Vector2d alpha(0.5, 0.33);
  const HeadGazeModel model = estimateGazeBias(framesOfAHeadThatTurnsPartWay(alpha, 12, 0.0).frames, BiasMethod::LMedS).head;
  const Eigen::Vector3d head_at(1.5, 0, 1.2), face(0, 0, 1.2);
  const Eigen::Vector2d reference = panTiltFromDirection(face - head_at);
  const Eigen::Vector2d shift(deg2rad(10), deg2rad(-30));
  const Eigen::Vector3d truth = directionFromPanTilt(reference.x() + shift.x(), reference.y() + shift.y());
  Pose head = Pose::Identity();
  head.translation() = head_at;
  // The head pose as the tracker reads it: 3 deg low, as the frames the model was fitted on.
  head.linear() = (Eigen::AngleAxisd(reference.x() + alpha.x() * shift.x(), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-(alpha.y() * shift.y() - deg2rad(3.0)), Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  const double axis_error = rad2deg(angleBetween(head.linear().col(0), truth));
  const double stand_in_error = rad2deg(angleBetween(standInGaze(head, face, model), truth));
  std::printf("looking at the table: the head's axis %.1f deg off, the head-to-gaze model's %.1f\n", axis_error, stand_in_error);
  EXPECT_GT(axis_error, 15.0);
  EXPECT_LT(stand_in_error, 0.2 * axis_error);  // 2.7: the model's angles add in the head frame, the shift's in the lab's
  EXPECT_LT(rad2deg(angleBetween(standInGaze(head, face, HeadGazeModel{}), head.linear().col(0))), 1e-9);
}

TEST(GazeBias, NoFramesIsRefused) { EXPECT_THROW(estimateGazeBias({}, BiasMethod::Mean), std::invalid_argument); }

TEST(GazeBias, SpeakerWindowsFollowEachOnset) {
  const auto w = speakerWindows({2'000'000'000, 9'500'000'000});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].first, 3'000'000'000);
  EXPECT_EQ(w[0].second, 4'200'000'000);
  EXPECT_EQ(w[1].first, 10'500'000'000);
}

TEST(GazeBias, ProfileRoundTripAndBadFieldsNamed) {
  const std::string path = (std::filesystem::temp_directory_path() / "gazelab_profile_test.txt").string();
  GazeProfile p{"P07", "affine", {deg2rad(6.5), deg2rad(-3.25), 120, 90, 0.8, 1.1}};
  saveGazeProfile(path, p);
  const GazeProfile q = loadGazeProfile(path);
  EXPECT_EQ(q.participant, "P07");
  EXPECT_EQ(q.method, "affine");
  EXPECT_NEAR(q.bias.gain_pan, 0.8, 1e-6);
  EXPECT_NEAR(q.bias.gain_tilt, 1.1, 1e-6);
  EXPECT_NEAR(rad2deg(q.bias.pan), 6.5, 1e-6);
  EXPECT_NEAR(rad2deg(q.bias.tilt), -3.25, 1e-6);
  EXPECT_EQ(q.bias.inliers, 90);
  EXPECT_FALSE(q.bias.head.fitted());
  p.bias.head = {0.9, 1.8, deg2rad(1.5), deg2rad(5.25), 80, 70};
  saveGazeProfile(path, p);
  const HeadGazeModel h = loadGazeProfile(path).bias.head;
  EXPECT_NEAR(h.gain_pan, 0.9, 1e-6);
  EXPECT_NEAR(h.gain_tilt, 1.8, 1e-6);
  EXPECT_NEAR(rad2deg(h.pan), 1.5, 1e-6);
  EXPECT_NEAR(rad2deg(h.tilt), 5.25, 1e-6);
  EXPECT_EQ(h.frames, 80);
  EXPECT_EQ(h.inliers, 70);
  // Half a head-to-gaze model: the missing key is named.
  std::ofstream(path) << "[gaze_profile]\nparticipant = P07\nmethod = lmeds\nbias_pan_deg = 6.5\nbias_tilt_deg = 2\nframes = 10\ninliers = 5\n"
                         "head_gain_pan = 0.8\nhead_gain_tilt = 1.5\nhead_pan_deg = 0\nhead_tilt_deg = 4\nhead_inliers = 9\n";
  try {
    loadGazeProfile(path);
    FAIL() << "a profile with half a head model was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("head_frames"), std::string::npos) << e.what();
  }
  // A profile from before the gains: gain 1.
  std::ofstream(path) << "[gaze_profile]\nparticipant = P07\nmethod = lmeds\nbias_pan_deg = 6.5\nbias_tilt_deg = 2\nframes = 10\ninliers = 5\n";
  EXPECT_EQ(loadGazeProfile(path).bias.gain_pan, 1.0);
  std::ofstream(path) << "[gaze_profile]\nparticipant = P07\nmethod = guess\nbias_pan_deg = 6.5\nbias_tilt_deg = x\nframes = 10\ninliers = 5\n";
  try {
    loadGazeProfile(path);
    FAIL() << "a bad profile was accepted";
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("method"), std::string::npos) << what;
    EXPECT_NE(what.find("bias_tilt_deg"), std::string::npos) << what;
    EXPECT_NE(what.find(":5: [gaze_profile] bias_tilt_deg"), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gazelab
