#pragma once
// The head pose from a face's landmarks in one image (seed 000 §6 on cameras without depth):
// a generic face's 3D points (the eyes' corners, the nose, and the mouth's corners and the chin
// while the mouth is closed; human averages) are posed by perspective-n-point (OpenCV's SQPnP, then Levenberg-Marquardt on the reprojection error) to
// where the image has them. The model's size sets the distance: a face 10% larger than average
// is placed 10% too near.
#include <vector>

#include "camera/camera_model.h"
#include "geometry/pose.h"
#include "tracking/face_landmarks.h"

namespace gazelab {

// A landmark of the generic face: its 300-W index and its place in the head frame (x forward,
// y to the face's left, z up; origin midway between the eyes' four corners), metres.
struct FaceModelPoint {
  int index = 0;
  Eigen::Vector3d head = Eigen::Vector3d::Zero();
  bool rigid = true;  // false: moves with the mouth (used only while it is closed)
};
const std::vector<FaceModelPoint>& genericFaceModel();

struct LandmarkHeadPose {
  bool ok = false;
  Pose head_to_camera = Pose::Identity();  // the head frame in the camera's (OpenCV) frame
  double rms_px = 0;                       // the model's reprojection error
};

LandmarkHeadPose headPoseFromLandmarks(const FaceLandmarks& landmarks, const CameraModel& camera);

// A camera for a photograph whose lens is not known: the principal point at the centre and a
// focal length of the image's width (a 53-degree horizontal field, a common phone or webcam's).
CameraModel nominalPhotoCamera(int width, int height);

}  // namespace gazelab
