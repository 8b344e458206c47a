#include "sim/renderer.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace gazelab {
namespace {

TEST(DisjointRowSpans, CoversTheBoxesUnionOncePerPixel) {
  const std::vector<cv::Rect> boxes = {{10, 5, 30, 20}, {25, 10, 40, 5}, {100, 0, 5, 3}, {12, 6, 3, 3}};
  cv::Mat inside(40, 200, CV_8U, cv::Scalar(0)), counted(40, 200, CV_8U, cv::Scalar(0));
  for (const cv::Rect& b : boxes) inside(b).setTo(1);
  for (const cv::Rect& r : disjointRowSpans(boxes)) {
    ASSERT_EQ(r.height, 1);
    counted(r) += cv::Scalar(1);
  }
  EXPECT_EQ(cv::countNonZero(counted != inside), 0) << "every pixel of the union once, nothing else";
  EXPECT_TRUE(disjointRowSpans({}).empty());
}

// Every pixel whose ray meets a slanting box lies in the box's row spans, and the spans are no
// wider than the box (for an arm link they are far narrower), under a distorting lens.
TEST(ViewRenderer, RowSpansHoldEveryPixelThatSeesTheBox) {
  CameraModel m;
  m.k1 = 0.2;
  m.k2 = -0.1;
  ViewRenderer view(m);
  view.setPose(Pose::Identity());  // looking along +z
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-3.1, 3.1), off(-0.4, 0.4);
  long long in_box = 0, in_spans = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Primitive link = Primitive::make(Primitive::Kind::Box, poseFromXyzRpy({off(rng), off(rng), 1.5 + off(rng)}, {ang(rng), ang(rng), ang(rng)}),
                                           {0.25, 0.04, 0.04}, Rgb{200, 30, 30});
    const cv::Rect box = view.projectBox(link.pose, link.half);
    std::vector<std::pair<int, int>> spans;
    view.projectBoxSpans(link.pose, link.half, box, spans);
    ASSERT_EQ(static_cast<int>(spans.size()), box.height);
    for (int v = 0; v < m.height; ++v)
      for (int u = 0; u < m.width; ++u) {
        Hit hit;
        if (!intersect(link, Ray{Eigen::Vector3d::Zero(), m.pixelRay({u, v})}, hit)) continue;
        ASSERT_TRUE(box.contains({u, v})) << trial;
        const auto [u0, u1] = spans[static_cast<size_t>(v - box.y)];
        EXPECT_TRUE(u >= u0 && u <= u1) << "trial " << trial << " pixel " << u << "," << v;
      }
    in_box += box.area();
    for (const auto& [u0, u1] : spans) in_spans += std::max(0, u1 - u0 + 1);
  }
  EXPECT_LT(in_spans, 0.8 * in_box) << in_spans << " of " << in_box;
}

}  // namespace
}  // namespace gazelab
