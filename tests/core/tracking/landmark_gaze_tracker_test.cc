#include "tracking/landmark_gaze_tracker.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "real_face_photo.h"

namespace gazelab {
namespace {

// The whole real-image pipeline on a real photograph of a frontal face (a winking subject): the
// head pose from the landmarks faces the camera (within 15 deg; no truth is known closer), the
// gaze comes from the one open eye (confidence at most 0.7 of an eye's), and the next frame,
// followed from this one's box without the detector, gives the same sample.
TEST(LandmarkGazeTracker, HeadPoseAndGazeInARealPhotograph) {
  REQUIRE_DLIB_AND_PHOTO();
  const FaceLandmarkDetector& detector = *sharedLandmarkDetector();
  const cv::Mat image = cv::imread(kRealFacePhoto);
  const CameraModel camera = nominalPhotoCamera(image.cols, image.rows);
  LandmarkGazeTracker tracker(detector, camera);
  const GazeSample s = tracker.process(image, 1);
  ASSERT_TRUE(s.has_head_pose) << s.reason;
  const Eigen::Vector3d forward = s.head_pose.linear().col(0), to_camera = -s.head_pose.translation().normalized();
  const double facing = rad2deg(angleBetween(forward, to_camera));
  std::printf("photograph: head %.1f deg from facing the camera, %.2f m, landmarks %.1f px off the model; gaze %s, confidence %.2f, %.1f deg from the camera\n",
              facing, s.head_pose.translation().norm(), tracker.headPose().rms_px, gazeSourceName(s.source), s.confidence,
              rad2deg(angleBetween(s.gaze.direction, -s.gaze.origin)));
  EXPECT_LT(facing, 15.0);
  EXPECT_EQ(s.landmarks.size(), 68u);
  EXPECT_EQ(s.iris[0].x, -1);  // the shut eye has no pupil
  EXPECT_GT(s.iris[1].x, 0);
  EXPECT_EQ(s.source, GazeSource::Eyes);
  EXPECT_GT(s.confidence, 0.3);
  EXPECT_LE(s.confidence, 0.7);

  const GazeSample next = tracker.process(image, 2);
  ASSERT_TRUE(next.has_head_pose) << next.reason;
  EXPECT_LT(rad2deg(angleBetween(next.gaze.direction, s.gaze.direction)), 0.5);
  EXPECT_LT((next.head_pose.translation() - s.head_pose.translation()).norm(), 0.005);
}

// No face, half a face at the image's edge, and no image: samples without gaze that say why.
TEST(LandmarkGazeTracker, NoFaceOrAFaceCutByTheEdge) {
  REQUIRE_DLIB_AND_PHOTO();
  const FaceLandmarkDetector& detector = *sharedLandmarkDetector();
  const cv::Mat image = cv::imread(kRealFacePhoto);
  LandmarkGazeTracker tracker(detector, nominalPhotoCamera(image.cols, image.rows));
  const GazeSample blank = tracker.process(cv::Mat(480, 640, CV_8UC3, cv::Scalar(60, 90, 120)));
  EXPECT_FALSE(blank.hasGaze());
  EXPECT_NE(blank.reason.find("no face"), std::string::npos) << blank.reason;
  EXPECT_EQ(tracker.process(cv::Mat()).reason, "no colour image");
  // The image cut through the left eye: the face may still be found, but not posed.
  const cv::Mat cut = image(cv::Rect(0, 0, 620, 1024)).clone();
  LandmarkGazeTracker edge(detector, nominalPhotoCamera(cut.cols, cut.rows));
  const GazeSample s = edge.process(cut);
  EXPECT_FALSE(s.hasGaze());
  std::printf("cut photograph: %s\n", s.reason.c_str());
  EXPECT_TRUE(s.reason.find("edge") != std::string::npos || s.reason.find("no face") != std::string::npos) << s.reason;
}

}  // namespace
}  // namespace gazelab
