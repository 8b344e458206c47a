#include "sim/board_holder.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

// The assistant's places lie in the asked span, face the camera within the asked tilt, do not
// change when asked again, and the board moves continuously between them.
TEST(BoardHolder, HoldsTheBoardInTheAskedSpanAndMovesSmoothly) {
  BoardHolderOptions o;
  BoardHolder holder(o, 5);
  for (int k = 0; k < 40; ++k) {
    const Pose p = holder.place(k);
    const double z = p.translation().z();
    EXPECT_GE(z, o.near);
    EXPECT_LE(z, o.far);
    EXPECT_LE(std::abs(p.translation().x()), o.spread_x * z + 1e-9);
    // The pattern's normal (board z) points back at the camera (optical z ahead).
    const double facing = -p.linear().col(2).z();
    EXPECT_GT(facing, std::cos(deg2rad(std::sqrt(2.0) * o.max_tilt_deg)) - 1e-9) << k;
  }
  EXPECT_TRUE(holder.place(3).isApprox(BoardHolder(o, 5).place(3)));
  EXPECT_FALSE(holder.place(3).isApprox(BoardHolder(o, 6).place(3)));
  const double period = o.hold_s + o.move_s;
  EXPECT_TRUE(holder.still(0.1));
  EXPECT_FALSE(holder.still(o.hold_s + 0.1));
  EXPECT_TRUE(holder.at(0.5).isApprox(holder.place(0)));
  EXPECT_TRUE(holder.at(period - 1e-9).isApprox(holder.place(1), 1e-6));
  double largest_step = 0;
  for (double t = 0; t < 4 * period; t += 0.01)
    largest_step = std::max(largest_step, (holder.at(t + 0.01).translation() - holder.at(t).translation()).norm());
  EXPECT_LT(largest_step, 0.02);  // m per 10 ms: no jumps
}

}  // namespace
}  // namespace gazelab
