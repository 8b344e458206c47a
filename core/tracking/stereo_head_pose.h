#pragma once
// The head pose from the active head's two cameras (issue 4: "from the active head's stereo pair
// when that is the camera"), for when the Kinect has no pose of its own (no depth on the face,
// or its 10-pixel eyes lost). The eye corners and the mouth found in both images are each
// triangulated from the two cameras' rays: the midpoint of the rays' closest approach, which is
// the two-view answer when the rays' pixel errors are alike. The head frame: origin between the
// eyes' corners, y from the right eye to the left, x forward: the normal of the plane through the
// four corners and the mouth, turned towards the cameras; a face's mouth sits in front of its
// eye corners, which pitches that normal by a constant for each face (as the Kinect's face plane
// is), which the participant's calibration removes.
#include <optional>

#include "camera/camera_model.h"
#include "geometry/pose.h"
#include "tracking/face_features.h"

namespace gazelab {

struct StereoHeadPoseOptions {
  // Two rays of one point passing farther apart: a wrong match. Generous, because the head's
  // nominal lens and kinematics (what the tracker has without a stereo calibration) leave the
  // rays of a right match 10 mm apart on the simulated head.
  double max_ray_gap_m = 0.03;
  // A face's proportions (adults): the eyes' centres 45-85 mm apart, the mouth 40-110 mm below
  // the line between them. Points outside them are a wrong feature in one image.
  double min_eye_distance_m = 0.045, max_eye_distance_m = 0.085;
  double min_mouth_below_m = 0.04, max_mouth_below_m = 0.11;
};

struct StereoHeadPose {
  Pose head = Pose::Identity();  // lab frame (the cameras' poses' frame)
  int points = 0;                // triangulated: the four corners and the mouth
  double ray_gap_m = 0;          // the largest gap between a point's two rays
};

// `left`, `right`: the features in each camera's image; each camera's lens and pose (camera to
// lab). Nothing when either image lacks the eyes or the mouth (the four corners lie near one
// line, about which the mouth tilts the plane), or a point's rays miss each other or meet
// behind a camera, or they do not have a face's proportions.
std::optional<StereoHeadPose> stereoHeadPose(const FaceFeatures& left, const CameraModel& left_camera, const Pose& left_pose,
                                             const FaceFeatures& right, const CameraModel& right_camera, const Pose& right_pose,
                                             const StereoHeadPoseOptions& options = {});

}  // namespace gazelab
