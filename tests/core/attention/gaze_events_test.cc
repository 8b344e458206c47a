#include "attention/gaze_events.h"

#include <gtest/gtest.h>

#include "util/random.h"

namespace gazelab {
namespace {

// A 30 Hz gaze track with a known script: fixation, a 20-degree saccade, fixation, a blink
// (no eyes for 5 frames), pursuit at 25 deg/s, fixation; each sample with 0.7 deg of noise.
TEST(GazeEvents, ClassifiesAScriptedTrack) {
  Random rng(4);
  std::vector<GazeSample> s;
  std::vector<GazeEvent> truth;
  double pan = 0;
  auto add = [&](GazeEvent e, bool eyes) {
    GazeSample g;
    g.stamp = fromSeconds(s.size() / 30.0);
    g.source = eyes ? GazeSource::Eyes : GazeSource::None;
    g.lids_closed = !eyes;
    g.gaze.direction = directionFromPanTilt(deg2rad(pan + rng.normal(0, 0.7)), deg2rad(rng.normal(0, 0.7)));
    s.push_back(g);
    truth.push_back(e);
  };
  for (int i = 0; i < 30; ++i) add(GazeEvent::Fixation, true);
  pan += 10;
  add(GazeEvent::Saccade, true);
  pan += 10;
  add(GazeEvent::Saccade, true);
  for (int i = 0; i < 30; ++i) add(GazeEvent::Fixation, true);
  for (int i = 0; i < 5; ++i) add(GazeEvent::Blink, false);
  for (int i = 0; i < 30; ++i) add(GazeEvent::Fixation, true);
  for (int i = 0; i < 45; ++i) {
    pan += 25.0 / 30;
    add(GazeEvent::Pursuit, true);
  }
  for (int i = 0; i < 30; ++i) add(GazeEvent::Fixation, true);
  const std::vector<GazeEvent> ev = classifyGazeEvents(s);
  ASSERT_EQ(ev.size(), truth.size());
  int agree = 0, saccades = 0, blinks = 0, pursuit = 0;
  for (size_t i = 0; i < ev.size(); ++i) {
    agree += ev[i] == truth[i];
    saccades += ev[i] == GazeEvent::Saccade && truth[i] == GazeEvent::Saccade;
    blinks += ev[i] == GazeEvent::Blink && truth[i] == GazeEvent::Blink;
    pursuit += ev[i] == GazeEvent::Pursuit && truth[i] == GazeEvent::Pursuit;
  }
  EXPECT_GE(agree, 0.9 * ev.size()) << agree << " of " << ev.size();
  EXPECT_EQ(saccades, 2);
  EXPECT_EQ(blinks, 5);
  EXPECT_GE(pursuit, 35);
}

// Lost for a second: not a blink.
TEST(GazeEvents, ALongGapIsNoBlink) {
  std::vector<GazeSample> s(90);
  for (size_t i = 0; i < s.size(); ++i) {
    s[i].stamp = fromSeconds(i / 30.0);
    s[i].source = i >= 30 && i < 60 ? GazeSource::None : GazeSource::Eyes;
    s[i].lids_closed = s[i].source == GazeSource::None;
  }
  for (GazeEvent e : classifyGazeEvents(s)) EXPECT_NE(e, GazeEvent::Blink);
}

// A short gap where the face's features were lost (not its lids seen closed): not a blink either.
TEST(GazeEvents, ALostTrackIsNoBlink) {
  std::vector<GazeSample> s(60);
  for (size_t i = 0; i < s.size(); ++i) {
    s[i].stamp = fromSeconds(i / 30.0);
    s[i].source = i >= 30 && i < 34 ? GazeSource::None : GazeSource::Eyes;
  }
  for (GazeEvent e : classifyGazeEvents(s)) EXPECT_NE(e, GazeEvent::Blink);
}

// The active head's cameras at 15 Hz under a 30 Hz Kinect: every other sample's eyes are the last
// ones held. A fixation with 2.5 deg of noise per measurement gives (almost) no saccade, where
// velocities between consecutive samples (a held one, then a new one 33 ms later) would take
// its noise for saccades; a 20-deg saccade between two measurements is found, the held sample
// between them and a frame either side with it.
TEST(GazeEvents, HeldEyesAreNoMeasurement) {
  Random rng(9);
  std::vector<GazeSample> s(300);
  Eigen::Vector3d last = Eigen::Vector3d::UnitX();
  for (size_t i = 0; i < s.size(); ++i) {
    s[i].stamp = fromSeconds(i / 30.0);
    s[i].source = GazeSource::Eyes;
    s[i].eyes_held = i % 2 == 1;
    const double pan = i >= 151 ? 20.0 : 0.0;
    if (!s[i].eyes_held) last = directionFromPanTilt(deg2rad(pan + rng.normal(0, 2.5)), deg2rad(rng.normal(0, 2.5)));
    s[i].gaze.direction = last;
  }
  const std::vector<GazeEvent> ev = classifyGazeEvents(s);
  int false_saccades = 0;
  for (size_t i = 0; i < ev.size(); ++i)
    if (i < 148 || i > 153) false_saccades += ev[i] == GazeEvent::Saccade;
  EXPECT_LE(false_saccades, 3);
  for (size_t i = 150; i <= 153; ++i) EXPECT_EQ(ev[i], GazeEvent::Saccade) << "sample " << i;
}

// One sample without eyes, even with the lids taken for closed, is a dropout (the Kinect's
// 10-pixel eyes missed); three are a blink.
TEST(GazeEvents, ABlinkNeedsTheLidsClosedOnTwoSamples) {
  std::vector<GazeSample> s(90);
  for (size_t i = 0; i < s.size(); ++i) {
    s[i].stamp = fromSeconds(i / 30.0);
    const bool gap = i == 30 || (i >= 60 && i < 63);
    s[i].source = gap ? GazeSource::None : GazeSource::Eyes;
    s[i].lids_closed = gap;
  }
  const std::vector<GazeEvent> ev = classifyGazeEvents(s);
  EXPECT_NE(ev[30], GazeEvent::Blink);
  for (size_t i = 60; i < 63; ++i) EXPECT_EQ(ev[i], GazeEvent::Blink);
}

// Two cameras of different noise in one track: the Kinect's 10-pixel eyes (4 deg per sample)
// and the zoomed head camera's (0.7 deg). A fixed 220 deg/s threshold takes the Kinect's noise
// for saccades; each camera's adaptive threshold does not, and still finds a 30-degree saccade
// in the Kinect's stretch and a 10-degree one in the head camera's.
TEST(GazeEvents, TheSaccadeThresholdAdaptsToEachCamerasNoise) {
  Random rng(11);
  std::vector<GazeSample> s;
  std::vector<GazeEvent> truth;
  double pan = 0;
  auto add = [&](GazeEvent e, const char* camera, double noise_deg) {
    GazeSample g;
    g.stamp = fromSeconds(s.size() / 30.0);
    g.source = GazeSource::Eyes;
    g.eyes_camera = camera;
    g.gaze.direction = directionFromPanTilt(deg2rad(pan + rng.normal(0, noise_deg)), deg2rad(rng.normal(0, noise_deg)));
    s.push_back(g);
    truth.push_back(e);
  };
  for (int i = 0; i < 150; ++i) add(GazeEvent::Fixation, "kinect", 4.0);
  pan += 30;
  add(GazeEvent::Saccade, "kinect", 4.0);
  for (int i = 0; i < 150; ++i) add(GazeEvent::Fixation, "kinect", 4.0);
  for (int i = 0; i < 150; ++i) add(GazeEvent::Fixation, "head", 0.7);
  pan += 10;
  add(GazeEvent::Saccade, "head", 0.7);
  for (int i = 0; i < 150; ++i) add(GazeEvent::Fixation, "head", 0.7);
  auto count = [&](const std::vector<GazeEvent>& ev, const char* camera) {
    int false_saccades = 0, saccades = 0;
    for (size_t i = 0; i < ev.size(); ++i) {
      if (s[i].eyes_camera != camera) continue;
      saccades += truth[i] == GazeEvent::Saccade && ev[i] == GazeEvent::Saccade;
      // A fixation sample counts as a false saccade unless it is next to the true saccade.
      const bool near_saccade = (i > 0 && truth[i - 1] == GazeEvent::Saccade) || (i + 1 < ev.size() && truth[i + 1] == GazeEvent::Saccade);
      false_saccades += truth[i] == GazeEvent::Fixation && ev[i] == GazeEvent::Saccade && !near_saccade;
    }
    return std::pair<int, int>(saccades, false_saccades);
  };
  GazeEventOptions fixed;
  fixed.saccade_noise_sd = 0;
  const auto [kinect_fixed, kinect_fixed_false] = count(classifyGazeEvents(s, fixed), "kinect");
  const std::vector<GazeEvent> ev = classifyGazeEvents(s);
  const auto [kinect_saccades, kinect_false] = count(ev, "kinect");
  const auto [head_saccades, head_false] = count(ev, "head");
  std::printf("Kinect: %d false saccade samples of 300 with the fixed threshold, %d with the adaptive one; head camera: %d\n", kinect_fixed_false,
              kinect_false, head_false);
  EXPECT_GE(kinect_fixed_false, 20) << "the Kinect's noise should reach past the fixed threshold";
  EXPECT_LE(kinect_false, 6);
  EXPECT_EQ(kinect_saccades, 1);
  EXPECT_EQ(head_saccades, 1);
  EXPECT_LE(head_false, 3);
}

// The lids lower before the eyes are lost and rise after they are found again: the sample
// either side of a blink's gap is the blink's, the one beyond is not.
TEST(GazeEvents, TheSamplesEitherSideOfABlinksGapAreTheBlinks) {
  std::vector<GazeSample> s(40);
  for (size_t i = 0; i < s.size(); ++i) {
    s[i].stamp = fromSeconds(i / 30.0);
    s[i].source = i >= 20 && i < 24 ? GazeSource::None : GazeSource::Eyes;
    s[i].lids_closed = s[i].source == GazeSource::None;
    s[i].gaze.direction = Eigen::Vector3d::UnitX();
  }
  const std::vector<GazeEvent> ev = classifyGazeEvents(s);
  for (size_t i = 19; i <= 24; ++i) EXPECT_EQ(ev[i], GazeEvent::Blink) << i;
  EXPECT_EQ(ev[18], GazeEvent::Fixation);
  EXPECT_EQ(ev[25], GazeEvent::Fixation);
}

}  // namespace
}  // namespace gazelab
