#include "tracking/stereo_head_pose.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "devices/active_head_kinematics.h"
#include "sim/sim_lab.h"
#include "tracking/gaze_tracker.h"

namespace gazelab {
namespace {

struct PoseErrors {
  int poses = 0, tries = 0;
  double forward = 0, eye_line = 0, origin_mm = 0, worst = 0;  // means (worst: of the forward axis), deg and mm
};

// The participant fixating targets about the room, the active head aimed at the face and zoomed
// in (as the follower holds it): the head pose from the two images' eye corners and mouth against
// the truth. The cameras are taken as the tracker takes them (the lens table's nominal values,
// the head's nominal kinematics), or as a perfect stereo calibration would give them (the sim's
// own, which it varies from the nominal ones as a real head differs from its drawings).
PoseErrors stereoPoses(std::uint64_t seed, bool calibrated) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, seed);
  lab.setFreeViewing(false);
  PoseErrors e;
  for (const std::string target : {"robot_face", "marker:m1", "marker:m2", "object:mug", "object:ball", "screen"}) {
    lab.setGazeGoal(target);
    lab.step(1.2);
    for (int k = 0; k < 4; ++k) {
      lab.step(0.1);
      if (lab.groundTruth().eyelid < 1.0) continue;
      const ParticipantState& st = lab.participantState();
      Pose truth = st.headPose();
      truth.translation() = st.cyclopeanEye(lab.participantTraits());
      lab.aimActiveHead(truth.translation(), 0.7);
      const ActiveHeadState state = lab.activeHead().state();
      FaceFeatures f[2];
      CameraModel model[2];
      Pose pose[2];
      for (int c = 0; c < 2; ++c) {
        ImageFrame img;
        lab.renderHeadCamera(c, img);
        model[c] = calibrated ? lab.activeHeadCameraModel(c)
                              : cfg.active_head.lens.at(state.zoom[static_cast<size_t>(c)], state.focus[static_cast<size_t>(c)], cfg.active_head.width,
                                                        cfg.active_head.height);
        pose[c] = calibrated ? lab.activeHeadCameraPose(c) : activeHeadCameraPose(cfg.active_head, state.position, c);
        f[c] = findFaceFeatures(img.image, projectedFaceRegion(model[c], pose[c], truth));
      }
      ++e.tries;
      const auto p = stereoHeadPose(f[0], model[0], pose[0], f[1], model[1], pose[1]);
      if (!p) continue;
      ++e.poses;
      const double forward = rad2deg(angleBetween(p->head.linear().col(0), truth.linear().col(0)));
      e.forward += forward;
      e.worst = std::max(e.worst, forward);
      e.eye_line += rad2deg(angleBetween(p->head.linear().col(1), truth.linear().col(1)));
      e.origin_mm += 1000 * (p->head.translation() - truth.translation()).norm();
    }
  }
  if (e.poses) {
    e.forward /= e.poses;
    e.eye_line /= e.poses;
    e.origin_mm /= e.poses;
  }
  return e;
}

// With a perfect calibration the pose is the features' own: its origin is the eye corners'
// midpoint, about a centimetre in front of the eyeballs'. With the nominal cameras the turn holds
// and the place does not (the rays' scale is off by centimetres).
TEST(StereoHeadPose, FromTheActiveHeadsTwoImages) {
  for (bool calibrated : {true, false})
    for (std::uint64_t seed : {1, 2, 3}) {
      const PoseErrors e = stereoPoses(seed, calibrated);
      std::printf("seed %d, %s cameras: a pose in %d of %d frames; forward axis %.2f deg from the truth (mean, worst %.2f), eye line %.2f deg, "
                  "origin %.1f mm from the eyeballs' midpoint\n",
                  int(seed), calibrated ? "calibrated" : "nominal", e.poses, e.tries, e.forward, e.worst, e.eye_line, e.origin_mm);
      EXPECT_GE(e.poses, 0.6 * e.tries) << seed;
      EXPECT_LT(e.forward, calibrated ? 3.5 : 4.5) << seed;
      EXPECT_LT(e.eye_line, calibrated ? 2.5 : 3.5) << seed;
      if (calibrated) EXPECT_LT(e.origin_mm, 12.0) << seed;
    }
}

// No eyes or no mouth in one image, or images whose points do not match: no pose.
TEST(StereoHeadPose, NothingWithoutBothImagesFeatures) {
  CameraModel cam;
  cam.fx = cam.fy = 500;
  cam.cx = 160;
  cam.cy = 120;
  cam.width = 320;
  cam.height = 240;
  Pose left = cameraLookAt({0, 0.1, 0}, {2, 0, 0}), right = cameraLookAt({0, -0.1, 0}, {2, 0, 0});
  FaceFeatures none;
  EXPECT_FALSE(stereoHeadPose(none, cam, left, none, cam, right));
  FaceFeatures a;
  a.found = true;
  a.has_mouth = true;
  a.eye[0].corners[0] = {100, 100};
  a.eye[0].corners[1] = {120, 100};
  a.eye[1].corners[0] = {180, 100};
  a.eye[1].corners[1] = {200, 100};
  a.mouth = {150, 150};
  FaceFeatures b = a;
  b.has_mouth = false;
  EXPECT_FALSE(stereoHeadPose(a, cam, left, b, cam, right));
  // The same pixels in two cameras looking the same way from 0.2 m apart: rays that never meet
  // (parallel) or meet behind the cameras.
  EXPECT_FALSE(stereoHeadPose(a, cam, left, a, cam, left));
}

}  // namespace
}  // namespace gazelab
