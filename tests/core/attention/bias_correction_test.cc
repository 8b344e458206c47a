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
