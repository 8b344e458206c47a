#include "tracking/participant_skin_chart.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "sim/sim_lab.h"

namespace gazelab {
namespace {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  return a.area() > 0 ? inter / (a.area() + b.area() - inter) : 0.0;
}

// A darker participant (seed 5), whom the lab's default chart misses: the published colours find
// the face, its eyes train the participant's chart, which then finds the whole face on its own;
// without eyes for longer than reset_s the search chart is back.
TEST(ParticipantSkinChart, TrainsOnTheFaceItsEyesConfirmAndResets) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, 5);
  ParticipantSkinChart chart(ChromaChart::defaultChart(), SkinFaceOptions());
  const SkinFaceDetector lab_only(ChromaChart::defaultChart());
  EXPECT_FALSE(chart.trained());
  int frames = 0, found = 0, found_lab_only = 0;
  TimestampNs last = 0;
  for (int i = 0; i < 60; ++i) {
    lab.step(1.0 / 15);
    RgbdFrame f;
    lab.renderKinect(f);
    last = f.stamp;
    const cv::Rect2d truth = lab.groundTruth().face_box;
    const auto face = chart.detector(f.stamp).detect(f.color);
    if (face) chart.eyesSeen(f.color, findFaceFeatures(f.color, face->box), f.stamp);
    if (truth.area() <= 0) continue;
    ++frames;
    found += face && iou(cv::Rect2d(face->box), truth) >= 0.5;
    const auto plain = lab_only.detect(f.color);
    found_lab_only += plain && iou(cv::Rect2d(plain->box), truth) >= 0.5;
  }
  std::printf("seed 5: face found (IoU >= 0.5) in %d of %d frames, %d with the lab's chart alone\n", found, frames, found_lab_only);
  EXPECT_TRUE(chart.trained());
  EXPECT_GE(found, 0.95 * frames);
  EXPECT_LT(found_lab_only, 0.5 * frames);
  // Nobody's eyes for 6 s: the next frame is searched with the lab's and the published colours.
  chart.detector(last + fromSeconds(6.0));
  EXPECT_FALSE(chart.trained());
}

// Eyes never seen (features not found): nothing is trained, whatever the face detector says.
TEST(ParticipantSkinChart, NoEyesTrainNothing) {
  ParticipantSkinChart chart(ChromaChart::defaultChart(), SkinFaceOptions());
  cv::Mat skin(240, 320, CV_8UC3, cv::Scalar(120, 150, 200));
  FaceFeatures none;
  none.reason = "no pair of eyes";
  chart.eyesSeen(skin, none, 1000);
  EXPECT_FALSE(chart.trained());
}

}  // namespace
}  // namespace gazelab
