#include "tracking/face_features.h"

#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "config/lab_config.h"
#include "sim/sim_lab.h"
#include "tracking/gaze_tracker.h"

namespace gazelab {
namespace {

// The eyes in the active head's zoomed image, with and without where a head pose expects them
// (here the true eyes' fronts projected; in the tracker the Kinect's head pose): participant 2 looking at
// the robot's face.
//  - The pair is found either way, each eye within 4 px of its true place.
//  - Expected 0.3 of the face's width lower (a head pose far off), the pair is refused: neither
//    eye is where the eyes should be.
//  - One eye covered (an arm from the image's side), no pair is found without expectations, and
//    with them the other eye is found alone, at its place, its partner's pixels empty.
TEST(FaceFeatures, ExpectedEyesRefuseAPairElsewhereAndTakeALoneEye) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, 2);
  lab.setFreeViewing(false);
  lab.setGazeGoal("robot_face");
  lab.step(1.5);
  const ParticipantState& st = lab.participantState();
  const ParticipantTraits& tr = lab.participantTraits();
  lab.aimActiveHead(st.cyclopeanEye(tr), 0.7);
  ImageFrame img;
  lab.renderHeadCamera(0, img);
  const CameraModel model = lab.activeHeadCameraModel(0);
  const Pose pose = lab.activeHeadCameraPose(0);
  Pose head = st.headPose();
  head.translation() = st.cyclopeanEye(tr);
  const cv::Rect region = projectedFaceRegion(model, pose, head);
  ExpectedEyes expected;
  for (int k = 0; k < 2; ++k) {
    // The eye's front: its centre projects lower, seen from below.
    const auto px = model.project(pose.inverse() * (st.eyeCenter(tr, k) + tr.eyeball_radius * st.headPose().linear().col(0)));
    ASSERT_TRUE(px);
    expected.at[k] = {px->x(), px->y()};
  }
  expected.tolerance_px = 0.12 * region.width;

  const ExpectedEyes* with_and_without[2] = {nullptr, &expected};
  for (const ExpectedEyes* e : with_and_without) {
    const FaceFeatures f = findFaceFeatures(img.image, region, {}, e);
    ASSERT_TRUE(f.found) << f.reason;
    EXPECT_EQ(f.eyes, 2);
    for (int k = 0; k < 2; ++k) {
      std::printf("eye %d at %.1f, %.1f, true %.1f, %.1f\n", k, f.eye[k].opening.x, f.eye[k].opening.y, expected.at[k].x, expected.at[k].y);
      EXPECT_LT(cv::norm(f.eye[k].opening - expected.at[k]), 4.0);
    }
  }

  ExpectedEyes lower = expected;
  for (cv::Point2d& p : lower.at) p.y += 0.3 * region.width;
  const FaceFeatures refused = findFaceFeatures(img.image, region, {}, &lower);
  EXPECT_LT(refused.eyes, 2);

  cv::Mat covered = img.image.clone();
  const double x0 = 0.5 * (expected.at[0].x + expected.at[1].x), y = expected.at[1].y;
  cv::rectangle(covered, cv::Rect(cvRound(x0), cvRound(y - 25), covered.cols, 50), cv::Scalar(35, 30, 150), cv::FILLED);
  const FaceFeatures none = findFaceFeatures(covered, region);
  EXPECT_FALSE(none.found);
  const FaceFeatures lone = findFaceFeatures(covered, region, {}, &expected);
  ASSERT_TRUE(lone.found) << lone.reason;
  EXPECT_EQ(lone.eyes, 1);
  EXPECT_LT(cv::norm(lone.eye[0].opening - expected.at[0]), 4.0);
  EXPECT_TRUE(lone.eye[1].pixels.empty());
}

}  // namespace
}  // namespace gazelab
