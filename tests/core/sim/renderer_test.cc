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

// The cached static lab and the moving parts cast region by region give, pixel for pixel, what
// casting every ray against every primitive gives: the nearest surface's distance and shade.
TEST(ViewRenderer, RendersWhatCastingEveryRayAgainstEveryPrimitiveSees) {
  CameraModel m;
  m.k1 = 0.15;
  m.k2 = -0.2;
  m.p1 = 0.001;
  ViewRenderer view(m);
  // Looking along the lab's +x from 1.5 m up, tilted down: camera z = lab x, camera x = -lab y.
  Pose cam = Pose::Identity();
  cam.linear() << 0, -0.2, 0.98, -1, 0, 0, 0, -0.98, -0.2;
  cam.linear() = Eigen::Quaterniond(cam.linear()).normalized().toRotationMatrix();
  cam.translation() = Eigen::Vector3d(-1.0, 0.0, 1.5);
  view.setPose(cam);
  using K = Primitive::Kind;
  const std::vector<Primitive> lab = {
      Primitive::make(K::Box, poseFromXyzRpy({1, 0, -0.05}, {0, 0, 0}), {4, 4, 0.05}, Rgb{90, 110, 80}),
      Primitive::make(K::Box, poseFromXyzRpy({3, 0, 1.5}, {0, 0, 0}), {0.05, 4, 1.5}, Rgb{200, 190, 170}),
      Primitive::make(K::Cylinder, poseFromXyzRpy({1.2, 0.4, 0.4}, {0, 0, 0}), {0.2, 0.2, 0.4}, Rgb{40, 40, 160}),
      Primitive::make(K::Ellipsoid, poseFromXyzRpy({1.0, -0.5, 0.3}, {0.3, 0, 0.5}), {0.25, 0.15, 0.3}, Rgb{220, 200, 40}),
  };
  DynamicScene moving;
  moving.parts = {
      Primitive::make(K::Box, poseFromXyzRpy({0.9, 0.1, 0.9}, {0.4, -0.3, 0.8}), {0.11, 0.2, 0.3}, Rgb{30, 120, 200}),  // a torso
      Primitive::make(K::Cylinder, poseFromXyzRpy({0.7, -0.2, 1.0}, {1.2, 0.3, 0}), {0.05, 0.05, 0.25}, Rgb{128, 26, 26}),  // a link
      Primitive::make(K::Rect, poseFromXyzRpy({1.6, -0.1, 0.8}, {0, 1.2, 0.2}), {0.2, 0.15, 0}, Rgb{240, 240, 240}),
  };
  Lighting light;
  cv::Mat color, depth;
  view.render(lab, moving, light, &color, &depth);
  cv::Mat depth_only;
  view.render(lab, moving, light, nullptr, &depth_only);
  EXPECT_EQ(cv::norm(depth, depth_only, cv::NORM_INF), 0.0) << "the depth pass without colours casts the same";

  std::vector<Primitive> all = lab;
  all.insert(all.end(), moving.parts.begin(), moving.parts.end());
  int depth_off = 0, color_off = 0, seen = 0;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      const Eigen::Vector3d ray_cam = m.pixelRay({u, v});
      const Ray ray{cam.translation(), cam.linear() * ray_cam};
      Hit hit;
      for (const Primitive& p : all) intersect(p, ray, hit);
      const bool any = hit.t < 1e29;
      seen += any;
      const float want_z = any ? static_cast<float>(hit.t * ray_cam.z()) : 0.f;
      if (std::abs(depth.at<float>(v, u) - want_z) > 1e-4f) ++depth_off;
      cv::Vec3b want(0, 0, 0);
      if (any) {
        const double shade = light.shade(hit.normal);
        for (int c = 0; c < 3; ++c) want[c] = cv::saturate_cast<uchar>(255.0 * hit.color(c) * shade * light.tint(c));
      }
      if (cv::norm(cv::Vec3i(color.at<cv::Vec3b>(v, u)) - cv::Vec3i(want), cv::NORM_INF) > 1) ++color_off;
    }
  EXPECT_GT(seen, m.width * m.height * 9 / 10);
  // Only rays that graze an outline may fall either way (the renderer composes its transforms
  // once per region, the reference once per ray).
  EXPECT_LE(depth_off, 20) << depth_off << " pixels' depth differs";
  EXPECT_LE(color_off, 20) << color_off << " pixels' colour differs";
}

}  // namespace
}  // namespace gazelab
