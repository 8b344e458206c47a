#pragma once
// The tracking pipeline on one camera without depth, for real images (a webcam, a photograph,
// one of the active head's cameras): dlib's face and 68 landmarks, the head pose from them and
// a generic face (landmark_head_pose.h), the eyes from the landmarks (face_landmarks.h) with
// their pupils found by image gradients, and each eye's axis from its eyeball's centre, placed
// behind the eye's corners of the posed face, through the pupil (eye_axes.h). Between detections the landmarks are followed from the last frame's box; the
// detector runs again when they are lost. Samples are those of GazeTracker.
#include <memory>
#include <optional>

#include "camera/camera_model.h"
#include "geometry/pose.h"
#include "tracking/face_landmarks.h"
#include "tracking/gaze_sample.h"
#include "tracking/gaze_tracker.h"
#include "tracking/landmark_head_pose.h"

namespace gazelab {

struct LandmarkGazeOptions {
  GazeTrackerOptions gaze;    // eyeball, eye model, confidence threshold
  LandmarkFeatureOptions features;
  int upsample = 0;           // the detector's (1 finds faces half as large, at four times the cost)
  double max_rms_share = 0.08;  // the pose's reprojection error over the eyes' span above which the landmarks are lost
  int redetect_every = 15;    // frames between detections while following
};

class LandmarkGazeTracker {
 public:
  // `detector` must outlive the tracker; `camera_to_lab`: the camera's pose (identity: samples in
  // the camera's frame).
  LandmarkGazeTracker(const FaceLandmarkDetector& detector, const CameraModel& camera, const Pose& camera_to_lab = Pose::Identity(),
                      const LandmarkGazeOptions& options = {});

  // `bgr`: the camera's 8-bit colour image.
  GazeSample process(const cv::Mat& bgr, TimestampNs stamp = 0);
  // The last frame's landmarks and head pose (camera frame), when a face was found.
  const std::optional<FaceLandmarks>& landmarks() const { return landmarks_; }
  const LandmarkHeadPose& headPose() const { return pose_; }

 private:
  const FaceLandmarkDetector& detector_;
  CameraModel camera_;
  Pose camera_to_lab_;
  LandmarkGazeOptions options_;
  std::optional<FaceLandmarks> landmarks_;
  LandmarkHeadPose pose_;
  int since_detection_ = 0;
};

}  // namespace gazelab
