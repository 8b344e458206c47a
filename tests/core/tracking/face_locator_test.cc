#include "tracking/face_locator.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "config/lab_config.h"
#include "geometry/pose.h"
#include "sim/sim_lab.h"

namespace gazelab {
namespace {

// The simulated lab's skin-coloured poster is larger than the participant's face. Followed, the
// face keeps its place against it when its patch shrinks for a frame (a hand before it, the head
// bowed): on the lab's factory calibration, as the face-follow loop uses it, the face located in
// the lab stays within 0.2 m of the participant's eyes on every frame of 25 s in which it is
// located at all (participant 4 looks about freely). Before the face was followed, the poster,
// 1.3 m away, was taken in 122 of these 750 frames, and the active head swung to it.
TEST(FaceLocator, StaysOnTheParticipantAgainstALargerSkinColouredPoster) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, 4);
  FaceLocator locator(ChromaChart::defaultChart(), nominalRgbdCalibration(cfg.kinect), cameraLookAt(cfg.kinect.position, cfg.kinect.look_at));
  int located = 0, frames = 0, away = 0;
  double worst = 0;
  for (int i = 0; i < 25 * 30; ++i) {
    lab.step(1.0 / 30);
    RgbdFrame f;
    lab.renderKinect(f);
    ++frames;
    const auto face = locator.locate(f);
    if (!face) continue;
    ++located;
    const double off = (*face - lab.participantState().cyclopeanEye(lab.participantTraits())).norm();
    worst = std::max(worst, off);
    away += off > 0.2;
  }
  std::printf("face located in %d of %d frames; %d of them more than 0.2 m from the eyes (worst %.2f m)\n", located, frames, away, worst);
  EXPECT_GE(located, 0.9 * frames);
  EXPECT_EQ(away, 0);
}

}  // namespace
}  // namespace gazelab
