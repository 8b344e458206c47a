#include "calibration/focus_table.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calibration/camera_calibration.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {
namespace {

// A board held square-on at the simulated head's left camera at the distance it works at for
// each zoom; the focus swept over 0..1 in steps of 0.05: at the sharpest setting the board lies
// within the depth of field (the simulator's blur under 0.35 px, from its varied focus law), and
// at high zoom, where the depth of field is shallow, within 0.03 of the true setting.
TEST(FocusTable, FocusSweepFindsTheSettingThatBringsTheBoardIntoFocus) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 11);
  sim.setFreeViewing(false);
  sim.headSim().q = {1.45, 0, 0, 0};
  FocusTable table;
  for (double zoom : {0.0, 0.3, 0.6, 1.0}) {
    sim.headSim().zoom = {zoom, zoom};
    const double d = std::max(0.5, 0.0011 * lab.active_head.lens.fx(zoom, 0.5));
    BoardPlacement b;
    b.square = 0.02;
    b.pose = sim.activeHeadCameraPose(0) * poseFromXyzRpy({0, 0, d}, {0, 0, 0}) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
    sim.setBoard(b);
    std::vector<double> focus, sharpness;
    for (int k = 0; k <= 20; ++k) {
      sim.headSim().focus = {k / 20.0, k / 20.0};
      ImageFrame f;
      sim.renderHeadCamera(0, f);
      focus.push_back(k / 20.0);
      sharpness.push_back(imageSharpness(f.image, cv::Rect(107, 80, 107, 80)));
    }
    const double found = sharpestFocus(focus, sharpness).value_or(lab.active_head.focusFor(zoom, d)), truth = sim.activeHeadTruth().focusFor(0, zoom, d);
    std::printf("zoom %.1f, board at %.3f m: sharpest focus %.3f, true %.3f (sharpness %.0f at best, %.0f at 0, %.0f at 1)\n", zoom, d,
                found, truth, *std::max_element(sharpness.begin(), sharpness.end()), sharpness.front(), sharpness.back());
    const double fx = sim.activeHeadTruth().lens[0].fx(zoom, found);
    const double blur = lab.active_head.aperture * fx * std::abs(1.0 / d - sim.activeHeadTruth().inFocusDioptres(0, zoom, found));
    std::printf("  blur at the found focus %.3f px\n", blur);
    EXPECT_LT(blur, 0.35) << "zoom " << zoom;
    if (zoom >= 0.6) EXPECT_NEAR(found, truth, 0.03) << "zoom " << zoom;
    table.entries.push_back({zoom, d, found});
  }
  EXPECT_NEAR(table.focusAt(0.15), 0.5 * (table.entries[0].focus + table.entries[1].focus), 1e-12);
  EXPECT_DOUBLE_EQ(table.focusAt(-1), table.entries.front().focus);
  EXPECT_DOUBLE_EQ(table.focusAt(2), table.entries.back().focus);
}

// The centre of the half-peak span: between samples for a symmetric peak, at the middle of a
// flat top whatever its noise; nothing for a sweep that only rises or stays flat.
TEST(FocusTable, SharpestFocusIsTheCentreOfTheHalfPeakSpan) {
  std::vector<double> f, s, plateau;
  for (int k = 0; k <= 20; ++k) {
    const double x = k / 20.0;
    f.push_back(x);
    s.push_back(std::max(0.0, 100 - 2000 * std::abs(x - 0.43)));
    plateau.push_back(std::abs(x - 0.6) <= 0.1 ? 1000.0 + (k % 3) * 40 : 60.0);
  }
  EXPECT_NEAR(*sharpestFocus(f, s), 0.43, 0.005);
  EXPECT_NEAR(*sharpestFocus(f, plateau), 0.6, 0.026);
  std::vector<double> flat(f.size(), 500.0);
  flat[7] = 640;
  EXPECT_FALSE(sharpestFocus(f, flat).has_value());
  std::vector<double> rising(s.size());
  for (size_t i = 0; i < f.size(); ++i) rising[i] = 10 + 100 * f[i] * f[i];
  EXPECT_FALSE(sharpestFocus(f, rising).has_value());
  EXPECT_THROW(sharpestFocus({0.1, 0.2}, {1, 2}), CalibrationError);
}

}  // namespace
}  // namespace gazelab
