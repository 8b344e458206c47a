#include "calibration/zoom_lens_fit.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calibration/board.h"
#include "calibration/camera_calibration.h"
#include "devices/samples.h"
#include "sim/sim_lab_internal.h"
#include "util/random.h"

namespace gazelab {
namespace {

double focusFor(double zoom, int k) { return 0.2 + 0.6 * zoom + (k % 2 ? 0.1 : -0.1); }  // focus follows zoom, not exactly

// The active head's left camera calibrated from board images at 10 lens settings over the zoom
// range (the head turned to the lab's open side, the board farther at higher zoom), Eq. 1
// fitted: its fx within 1% of the simulator's true lens at 21 settings across the range.
TEST(ZoomLensFit, PredictsTheSimulatedZoomLensFromImageCalibrations) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, 9);
  sim.setFreeViewing(false);
  BoardSpec spec;
  spec.square = 0.02;
  Random rng(17);
  std::vector<ZoomCalibrationSample> samples;
  for (int k = 0; k < 10; ++k) {
    const double zoom = k / 9.0, focus = focusFor(zoom, k);
    sim.headSim().q = {1.45, 0.0, 0.0, 0.0};  // turned to its left, where the lab is open
    sim.headSim().zoom = {zoom, zoom};
    sim.headSim().focus = {focus, focus};
    const Pose cam = sim.activeHeadCameraPose(0);
    const double nominal_fx = lab.active_head.lens.fx(zoom, focus);
    const double distance = std::max(0.5, 0.0011 * nominal_fx);
    std::vector<PlanarView> views;
    for (int attempt = 0; views.size() < 12 && attempt < 60; ++attempt) {
      const double d = distance * rng.uniform(0.9, 1.15);
      const double spread = 0.08 * 320.0 / nominal_fx;  // offsets that keep the board in view
      BoardPlacement board;
      board.square = spec.square;
      board.pose = cam * poseFromXyzRpy({rng.uniform(-spread, spread) * d, rng.uniform(-spread, spread) * d, d},
                                        {deg2rad(rng.uniform(-35, 35)), deg2rad(rng.uniform(-35, 35)), deg2rad(rng.uniform(-15, 15))}) *
                   poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
      sim.setBoard(board);
      ImageFrame f;
      sim.renderHeadCamera(0, f);
      if (auto corners = detectBoard(f.image, spec)) views.push_back({spec.objectPoints(), *corners});
    }
    ASSERT_GE(views.size(), 8u) << "zoom " << zoom;
    const CameraCalibration c = calibrateCamera(views, {lab.active_head.width, lab.active_head.height});
    samples.push_back({zoom, focus, c.camera});
    std::printf("zoom %.2f focus %.2f: %zu views, rms %.3f, fx %.1f (true %.1f)\n", zoom, focus, views.size(), c.rms, c.camera.fx,
                sim.activeHeadTruth().lens[0].fx(zoom, focus));
  }
  const ZoomLensFit fit = fitZoomLens(samples);
  double worst = 0;
  for (int i = 0; i <= 20; ++i) {
    const double zoom = i / 20.0, focus = 0.2 + 0.6 * zoom;
    const double truth = sim.activeHeadTruth().lens[0].fx(zoom, focus);
    worst = std::max(worst, std::abs(fit.lens.fx(zoom, focus) - truth) / truth);
  }
  std::printf("Eq. 1 fit: rank %d, fx residual %.2f px, leave-one-out fx worst %.2f%%, against the true lens worst %.2f%%\n", fit.rank,
              fit.residual_rms[0], 100 * fit.leave_one_out_fx_max, 100 * worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(fit.leave_one_out_fx_max, 0.02);
}

// On samples of an exact Eq. 1 lens the fit is exact; with focus a linear function of zoom the
// terms lose rank but the minimum-norm fit still predicts along the sampled settings.
TEST(ZoomLensFit, ExactOnEquationOneAndStableWhenFocusFollowsZoom) {
  ZoomLens truth;
  truth.fx.k << 300, 900, 20, 300, -10, 15;
  truth.ox.k << 160, 2, -1, -1.5, 0.5, 0.3;
  std::vector<ZoomCalibrationSample> free, tied;
  for (int k = 0; k < 12; ++k) {
    const double z = k / 11.0, f = 0.5 + 0.4 * std::sin(2.3 * k);
    free.push_back({z, f, truth.at(z, f, 320, 240)});
    tied.push_back({z, 0.2 + 0.6 * z, truth.at(z, 0.2 + 0.6 * z, 320, 240)});
  }
  const ZoomLensFit a = fitZoomLens(free);
  EXPECT_EQ(a.rank, 6);
  EXPECT_LT(a.residual_rms[0], 1e-8);
  EXPECT_LT(a.leave_one_out_fx_max, 1e-10);
  EXPECT_LT((a.lens.fx.k - truth.fx.k).norm(), 1e-6);
  const ZoomLensFit b = fitZoomLens(tied);
  EXPECT_LT(b.rank, 6);
  for (double z : {0.05, 0.5, 0.95}) EXPECT_NEAR(b.lens.fx(z, 0.2 + 0.6 * z), truth.fx(z, 0.2 + 0.6 * z), 1e-6);
  EXPECT_THROW(fitZoomLens(std::vector<ZoomCalibrationSample>(free.begin(), free.begin() + 6)), CalibrationError);
}

}  // namespace
}  // namespace gazelab
