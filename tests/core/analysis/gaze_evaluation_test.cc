#include "analysis/gaze_evaluation.h"

#include <cstdio>
#include <filesystem>

#include <unistd.h>
#include <gtest/gtest.h>

#include "lab/lab.h"
#include "recording/session_recorder.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

const GazeMethodResult* method(const GazeEvaluation& e, const std::string& name) {
  for (const GazeMethodResult& m : e.methods)
    if (m.method == name) return &m;
  return nullptr;
}

// The speaker-based calibration (Siegfried, Yu & Odobez; seed 001 Fig. 12's Spk rows): a robot
// that remarks every 4-6 s, a participant who turns to it after most remarks, and frames picked
// in the windows after each onset with no annotation. On this participant, who turned after each
// remark of the calibration part, the median of those frames corrects about as well as LMedS
// on annotated frames.
TEST(GazeEvaluation, SpeakerBasedCalibrationNeedsNoAnnotation) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-speaker-calibration-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  LabConfig config = LabConfig::load(defaultLabFilePath());
  config.robot_remarks_every_s = Eigen::Vector2d(4, 6);
  Lab lab(config, 3);
  RecordOptions r;
  r.seconds = 40;
  r.out_dir = dir.string();
  ASSERT_EQ(recordSession(lab, r).status, "complete");
  const GazeEvaluation e = evaluateGazeSession(dir.string());
  const GazeMethodResult *lmeds = method(e, "lmeds"), *spk_mean = method(e, "spk-mean"), *spk_median = method(e, "spk-median");
  ASSERT_TRUE(lmeds && spk_mean && spk_median);
  std::printf("%d speech onsets, %d speaker frames: lmeds %.2f deg, spk-mean %.2f, spk-median %.2f\n", e.speech_onsets, e.speaker_frames,
              lmeds->test.mean_deg, spk_mean->test.mean_deg, spk_median->test.mean_deg);
  EXPECT_GE(e.speech_onsets, 2);
  EXPECT_GE(e.speaker_frames, 30);
  EXPECT_LT(e.speaker_frames, e.calibration_frames);
  EXPECT_LT(spk_median->test.mean_deg, lmeds->test.mean_deg + 1.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
