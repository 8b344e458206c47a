#include "control/lens_control.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

ActiveHeadConfig defaultHead() { return LabConfig::load(defaultLabFilePath()).active_head; }

// A calibration whose left lens is 12% longer than the lab file's and whose right one is 8%
// shorter, as a zoom fit of two real cameras might find.
ActiveHeadCalibration calibrated(const ActiveHeadConfig& hc) {
  ActiveHeadCalibration c = ActiveHeadCalibration::nominal(hc);
  const double scale[2] = {1.12, 0.92};
  for (int k = 0; k < 2; ++k) {
    c.lens[k].fx.k *= scale[k];
    c.lens[k].fy.k *= scale[k];
  }
  return c;
}

ActiveHeadState at(double zoom, double focus) {
  ActiveHeadState st;
  st.zoom = {zoom, zoom};
  st.focus = {focus, focus};
  return st;
}

// The zoom gives the face the set width on each camera's own calibrated lens, not the lab
// file's: at every distance where the lens can, within 0.5%.
TEST(LensControl, ZoomKeepsTheFaceAtTheSetWidthOnTheCalibratedLens) {
  const ActiveHeadConfig hc = defaultHead();
  const ActiveHeadCalibration cal = calibrated(hc);
  const LensControl lens(hc, cal);
  const LensControl nominal(hc, ActiveHeadCalibration::nominal(hc));
  for (double d : {0.5, 0.7, 0.9, 1.1}) {
    for (int k : {0, 1}) {
      const double z = lens.zoomFor(k, d);
      const double width = lens.faceWidth(k, z, 0.5, d), nominal_width = lens.faceWidth(k, nominal.zoomFor(k, d), 0.5, d);
      std::printf("%.1f m, camera %d: zoom %.3f, face %.1f px (the lab file's lens's zoom would give %.1f px)\n", d, k, z, width, nominal_width);
      if (z > 0 && z < 1) EXPECT_NEAR(width, 150.0, 0.75);
      EXPECT_GT(std::abs(nominal_width / 150.0 - 1), 0.05) << "the calibration makes a difference";
    }
  }
  EXPECT_EQ(lens.zoomFor(0, 3.0), 1.0) << "beyond the lens's reach: all the way";
  EXPECT_EQ(lens.zoomFor(0, 0.2), 0.0);
}

// Table mode: the zoom takes the one of the five positions whose width comes nearest the set
// width, goes there at the zoom rate, and stays: a face hovering at the border between two
// positions does not make it hunt.
TEST(LensControl, TableModeTakesTheNearestOfFivePositionsWithoutHunting) {
  const ActiveHeadConfig hc = defaultHead();
  LensControlOptions o;
  o.mode = ZoomMode::Table;
  const LensControl lens(hc, calibrated(hc), o);
  for (double d = 0.4; d < 3.0; d += 0.1) {
    const double z = lens.zoomFor(0, d);
    EXPECT_TRUE(std::count(o.table_zooms.begin(), o.table_zooms.end(), z)) << z;
    for (double other : o.table_zooms)
      EXPECT_LE(std::abs(std::log(lens.faceWidth(0, z, 0.5, d) / 150)), std::abs(std::log(lens.faceWidth(0, other, 0.5, d) / 150)) + 1e-12);
  }
  // Where the nearest position changes from 0.25 to 0.5 (the widths' geometric mean is 150 px).
  double border = 0;
  for (double d = 0.4; d < 1.5; d += 0.001)
    if (lens.zoomFor(0, d) == 0.5) {
      border = d;
      break;
    }
  ASSERT_GT(border, 0);
  ActiveHeadState st = at(0.25, 0.5);
  std::set<double> settled;
  int changes = 0;
  double last = st.zoom[0];
  for (int i = 0; i < 300; ++i) {
    const double d = border * (1 + 0.01 * std::sin(0.7 * i));  // 1% of jitter about the border
    std::array<double, 2> zoom, focus;
    lens.update(st, {d, d}, 1.0 / 30, zoom, focus);
    st.zoom = zoom;
    st.focus = focus;
    if (zoom[0] != last) ++changes;
    last = zoom[0];
    if (i > 200) settled.insert(zoom[0]);
  }
  std::printf("at the border %.3f m, 1%% of jitter: the zoom moved on %d of 300 cycles and settled at %.2f\n", border, changes, *settled.begin());
  EXPECT_EQ(settled.size(), 1u);
  EXPECT_TRUE(std::count(o.table_zooms.begin(), o.table_zooms.end(), *settled.begin()));
  // 10% past the border the next position is taken, all the way.
  for (int i = 0; i < 30; ++i) {
    std::array<double, 2> zoom, focus;
    lens.update(st, {border * 1.1, border * 1.1}, 1.0 / 30, zoom, focus);
    st.zoom = zoom;
  }
  EXPECT_EQ(st.zoom[0], 0.5);
}

// The focus brings the face's distance into focus at the zoom commanded: at the focus table's
// own distance exactly the table's setting, elsewhere the focus law moved onto it.
TEST(LensControl, FocusFollowsTheFocusTable) {
  const ActiveHeadConfig hc = defaultHead();
  ActiveHeadCalibration cal = calibrated(hc);
  FocusTable table;
  table.distance = 1.2;
  table.a = 0.62;
  table.b = 0.05;
  cal.focus_table[1] = table;
  const LensControl lens(hc, cal);
  ActiveHeadState st = at(0.5, 0.1);
  std::array<double, 2> zoom, focus;
  lens.update(st, {1.2, 1.2}, 10.0, zoom, focus);
  EXPECT_NEAR(focus[1], table.focusAt(zoom[1]), 1e-9) << "the table's camera";
  EXPECT_NEAR(focus[0], hc.focusFor(zoom[0], 1.2), 1e-9) << "the other, on the lab file's law";
  lens.update(st, {2.0, 2.0}, 10.0, zoom, focus);
  const double shift = table.focusAt(zoom[1]) - focusForDistance(hc.focus_dioptres, zoom[1], 1.2);
  EXPECT_NEAR(focus[1], focusForDistance(hc.focus_dioptres, zoom[1], 2.0) + shift, 1e-9);
}

// The zoom and the focus hold within their dead bands and move outside them.
TEST(LensControl, ZoomAndFocusHoldWithinTheirDeadBands) {
  const ActiveHeadConfig hc = defaultHead();
  const LensControl lens(hc, ActiveHeadCalibration::nominal(hc));
  ActiveHeadState st = at(0.5, 0.5);
  const Eigen::Vector3d& k = hc.focus_dioptres;
  const double sharp = 1.0 / (k.x() + k.y() * 0.5 + k.z() * 0.5);  // m, in focus now
  const double width_distance = lens.faceWidth(0, 0.5, 0.5, 1.0) / 150.0;  // m, where the face is 150 px now
  std::array<double, 2> zoom, focus;
  // 3% too narrow, 0.01 D off: nothing moves (each frame's width and distance carry that much noise).
  lens.update(st, {width_distance * 1.03, width_distance * 1.03}, 1.0 / 15, zoom, focus);
  EXPECT_EQ(zoom, st.zoom);
  lens.update(st, {1.0 / (1.0 / sharp + 0.01), 1.0 / (1.0 / sharp + 0.01)}, 1.0 / 15, zoom, focus);
  EXPECT_EQ(focus, st.focus);
  // 20% too narrow: the zoom moves in, by the zoom rate; 0.1 D nearer: the focus follows.
  lens.update(st, {width_distance * 1.2, width_distance * 1.2}, 1.0 / 15, zoom, focus);
  EXPECT_NEAR(zoom[0], 0.5 + 0.5 / 15, 1e-12);
  lens.update(st, {1.0 / (1.0 / sharp + 0.1), 1.0 / (1.0 / sharp + 0.1)}, 1.0 / 15, zoom, focus);
  EXPECT_NE(focus[0], st.focus[0]);
}

}  // namespace
}  // namespace gazelab
