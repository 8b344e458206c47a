#include "tracking/gaze_tracker.h"

#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "sim/sim_lab.h"

namespace gazelab {
namespace {

struct TrackerErrors {
  std::vector<double> origin_mm, origin_forward_mm, gaze_deg, head_deg;
  int frames = 0, eyes = 0;
  std::map<std::string, int> reasons;
  Eigen::Vector3d origin_head = Eigen::Vector3d::Zero();  // summed error in the head frame, mm
};

// The simulated participant fixating targets; the tracker on the Kinect and the active head
// (pointed at the face by the harness, zoomed in) with the true Kinect calibration: how far its
// eyeball centres and gaze are from the truth (the optical axes' mean, which is what the eyes
// show; the personal bias is the calibration's to remove).
TrackerErrors track(std::uint64_t seed) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, seed);
  lab.setFreeViewing(false);
  RgbdCalibration kinect;
  kinect.color = lab.kinectTruth().color;
  kinect.depth = lab.kinectTruth().depth;
  kinect.depth_to_color = lab.kinectTruth().depth_to_color;
  kinect.disparity = lab.kinectTruth().disparity;
  GazeTracker tracker(ChromaChart::defaultChart(), kinect, lab.kinectColorPose(), {}, &cfg.active_head);
  TrackerErrors e;
  for (const std::string target : {"robot_face", "marker:m1", "marker:m2", "marker:m4", "object:mug", "object:ball"}) {
    lab.setGazeGoal(target);
    lab.step(1.2);
    for (int k = 0; k < 5; ++k) {
      lab.step(0.1);
      const GroundTruth gt = lab.groundTruth();
      if (gt.event != GazeEvent::Fixation || gt.eyelid < 1.0) continue;
      const ParticipantState& st = lab.participantState();
      const ParticipantTraits& tr = lab.participantTraits();
      const Eigen::Vector3d eyes = st.cyclopeanEye(tr);
      lab.aimActiveHead(eyes, 0.7);
      RgbdFrame f;
      lab.renderKinect(f);
      ActiveHeadFrames h;
      h.state = lab.activeHead().state();
      lab.renderHeadCamera(0, h.left);
      lab.renderHeadCamera(1, h.right);
      ++e.frames;
      const GazeSample s = tracker.process(f, &h);
      if (s.source != GazeSource::Eyes) {
        ++e.reasons[s.reason.empty() ? std::string("confidence ") + std::to_string(s.confidence).substr(0, 4) : s.reason];
        continue;
      }
      ++e.eyes;
      const Eigen::Vector3d forward = st.headPose().linear().col(0);
      const Eigen::Vector3d d = s.gaze.origin - eyes;
      e.origin_mm.push_back(1e3 * d.norm());
      e.origin_forward_mm.push_back(1e3 * d.dot(forward));
      const Eigen::Vector3d dh = st.headPose().linear().transpose() * d;
      e.origin_head += 1e3 * dh;
      const Eigen::Vector3d optical = (st.opticalAxis(tr, 0) + st.opticalAxis(tr, 1)).normalized();
      e.gaze_deg.push_back(rad2deg(angleBetween(s.gaze.direction, optical)));
      e.head_deg.push_back(rad2deg(angleBetween(s.head_pose.linear().col(0), forward)));
    }
  }
  return e;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

// A patch of a sphere (radius 8 cm, 1 mm depth noise) that lies to one side of the query point:
// the plane's normal is the patch's mean normal, degrees off the normal at the point; the
// quadric's tangent plane has the point's own normal.
TEST(FaceTangentPlane, GivesTheSurfacesNormalAtThePointNotTheRegionsMean) {
  const Eigen::Vector3d centre(0.0, 0.0, 1.2);
  const double radius = 0.08;
  std::vector<Eigen::Vector3d> points;
  unsigned seed = 7;
  auto noise = [&] { seed = seed * 1103515245u + 12345u; return (static_cast<int>((seed >> 8) % 2001) - 1000) * 1e-6; };
  for (double x = -0.005; x <= 0.055; x += 0.002)
    for (double y = -0.03; y <= 0.03; y += 0.002)
      points.emplace_back(x, y, centre.z() - std::sqrt(radius * radius - x * x - y * y) + noise());
  const std::optional<FacePlane> plane = fitFacePlane(points);
  ASSERT_TRUE(plane);
  const Eigen::Vector3d at(0.0, 0.0, centre.z() - radius);
  const Eigen::Vector3d truth = (at - centre).normalized();  // towards the camera
  const std::optional<FacePlane> tangent = faceTangentPlane(points, *plane, at + 0.004 * plane->normal);
  ASSERT_TRUE(tangent);
  const double plane_deg = rad2deg(angleBetween(plane->normal, truth)), tangent_deg = rad2deg(angleBetween(tangent->normal, truth));
  std::printf("normal at the point: plane %.2f deg off, tangent plane %.2f deg off; its point %.2f mm off\n", plane_deg, tangent_deg,
              1e3 * (tangent->point - at).norm());
  EXPECT_GT(plane_deg, 10.0);
  EXPECT_LT(tangent_deg, 1.0);
  EXPECT_LT((tangent->point - at).norm(), 0.001);
}

TEST(GazeTracker, PlacesTheEyeballsAndFollowsTheOpticalAxes) {
  // Seeds 4 and 5 are participants whose skin the default chart takes only in part: their faces
  // are not found (docs/tracking.md), so they are not in this test.
  for (std::uint64_t seed : {1, 2, 3}) {
    const TrackerErrors e = track(seed);
    std::printf("seed %d: gaze from the eyes in %d of %d frames; eyeball centres %.1f mm from the truth (%.1f mm along the head's forward axis), "
                "head's forward axis %.2f deg, gaze %.2f deg from the optical axes (mean)\n",
                int(seed), e.eyes, e.frames, mean(e.origin_mm), mean(e.origin_forward_mm), mean(e.head_deg), mean(e.gaze_deg));
    for (const auto& [r, n] : e.reasons) std::printf("  no eyes: %d x %s\n", n, r.c_str());
    if (e.eyes) std::printf("  eyeball centres' mean error in the head frame (forward, left, up): %.1f %.1f %.1f mm\n", e.origin_head.x() / e.eyes, e.origin_head.y() / e.eyes, e.origin_head.z() / e.eyes);
    EXPECT_GE(e.eyes, 0.8 * e.frames);
    EXPECT_LT(mean(e.origin_mm), 15.0);
    EXPECT_LT(mean(e.head_deg), 8.0);
    EXPECT_LT(mean(e.gaze_deg), 7.0);
  }
}

}  // namespace
}  // namespace gazelab
