#include "calibration/focus_table.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calibration/camera_calibration.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {
namespace {

// Willson's table for an object at 1.2 m on the simulated head's left camera: a board held
// square-on at that distance, the focus swept over 0..1 in steps of 0.05 at five zooms. The
// table's line brings the board into focus at every zoom (the simulator's blur under 0.35 px,
// from its varied focus law), and at high zoom, where the depth of field is shallow, lies within
// 0.03 of the true setting; the wide zooms' sweeps find no peak and leave the line to the others.
TEST(FocusTable, SweepsAtOneDistanceGiveTheFocusPerZoom) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 11);
  sim.setFreeViewing(false);
  sim.headSim().q = {1.45, 0, 0, 0};
  const double d = 1.2;
  std::vector<FocusSweep> sweeps;
  for (double zoom : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    sim.headSim().zoom = {zoom, zoom};
    BoardPlacement b;
    b.square = 0.02;
    b.pose = sim.activeHeadCameraPose(0) * poseFromXyzRpy({0, 0, d}, {0, 0, 0}) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
    sim.setBoard(b);
    FocusSweep sweep;
    sweep.zoom = zoom;
    for (int k = 0; k <= 20; ++k) {
      sim.headSim().focus = {k / 20.0, k / 20.0};
      ImageFrame f;
      sim.renderHeadCamera(0, f);
      sweep.focus.push_back(k / 20.0);
      sweep.sharpness.push_back(imageSharpness(f.image, cv::Rect(107, 80, 107, 80)));
    }
    sweeps.push_back(sweep);
  }
  const FocusTable table = fitFocusTable(d, sweeps);
  std::printf("focus = %.4f %+.4f zoom, RMS %.4f about the line\n", table.a, table.b, table.residual_rms);
  int peaks = 0;
  for (size_t i = 0; i < sweeps.size(); ++i) {
    const double zoom = sweeps[i].zoom, found = table.focusAt(zoom), truth = sim.activeHeadTruth().focusFor(0, zoom, d);
    const double fx = sim.activeHeadTruth().lens[0].fx(zoom, found);
    const double blur = lab.active_head.aperture * fx * std::abs(1.0 / d - sim.activeHeadTruth().inFocusDioptres(0, zoom, found));
    std::printf("zoom %.2f: sweep %s, table %.3f, true %.3f, blur there %.3f px\n", zoom,
                table.sharpest[i] ? std::to_string(*table.sharpest[i]).substr(0, 5).c_str() : "no peak", found, truth, blur);
    peaks += table.sharpest[i].has_value();
    EXPECT_LT(blur, 0.35) << "zoom " << zoom;
    if (zoom >= 0.6) EXPECT_NEAR(found, truth, 0.03) << "zoom " << zoom;
  }
  EXPECT_GE(peaks, 2);
  EXPECT_FALSE(table.sharpest.front().has_value());  // zoom 0: deep depth of field
  // Too few peaks is said so, naming the zooms without one.
  try {
    fitFocusTable(d, {sweeps[0], sweeps[1]});
    ADD_FAILURE() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("no peak at zoom 0.00"), std::string::npos) << e.what();
  }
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
