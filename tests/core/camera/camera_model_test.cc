#include "camera/camera_model.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "config/lab_config.h"
#include "geometry/pose.h"

namespace gazelab {
namespace {

double worstAngle(const CameraModel& m) {
  const std::vector<Eigen::Vector3d> rays = m.pixelRays();
  EXPECT_EQ(rays.size(), static_cast<size_t>(m.width) * m.height);
  double worst = 0;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) worst = std::max(worst, angleBetween(rays[static_cast<size_t>(v) * m.width + u], m.pixelRay({u, v})));
  return worst;
}

// Every pixel's ray at once: the active head's zoomed lens (radial distortion, whose table
// serves) at both ends of its zoom, a lens with tangential distortion and one without (pixel by
// pixel), each within 1e-8 rad of the ray of that pixel alone.
TEST(CameraModel, PixelRaysAreEachPixelsRay) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  for (const double zoom : {0.0, 1.0}) {
    const CameraModel m = lab.active_head.lens.at(zoom, 0.5, lab.active_head.width, lab.active_head.height);
    ASSERT_TRUE(m.k1 != 0 && m.p1 == 0 && m.p2 == 0) << "the head's lens is meant to be radial";
    const double worst = worstAngle(m);
    std::printf("active head at zoom %.0f (k1 %.3f): worst %.2e rad\n", zoom, m.k1, worst);
    EXPECT_LT(worst, 1e-8);
  }
  CameraModel tangential;
  tangential.k1 = 0.16;
  tangential.k2 = -0.39;
  tangential.p1 = 0.002;
  tangential.p2 = -0.001;
  EXPECT_LT(worstAngle(tangential), 1e-12);
  EXPECT_LT(worstAngle(CameraModel{}), 1e-12);
}

}  // namespace
}  // namespace gazelab
