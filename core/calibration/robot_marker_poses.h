#pragma once
// The hand poses a robot–marker capture visits: joint angles within the arm's limits that put
// the marker (at its nominal mount on the hand) in front of the camera's nominal placement,
// facing it, at varied places in the image, distances and orientations. The nominal values
// are what the operator measured roughly (the lab file); the calibration then finds the true ones.
#include <cstdint>
#include <vector>

#include <opencv2/core/types.hpp>

#include "camera/camera_model.h"
#include "devices/baxter_kinematics.h"

namespace gazelab {

struct MarkerPosePlanOptions {
  int count = 24;
  double near = 0.35, far = 0.9;   // marker distance along the camera's axis, m
  double max_facing_deg = 55;      // largest angle between the marker's normal and the line to the camera
  double image_margin = 0.12;      // of the image size, kept clear at the borders
  std::uint64_t seed = 1;
};

struct MarkerHandPose {
  Arm arm = Arm::Right;
  ArmJoints joints{};
  cv::Point2d predicted;  // the marker centre's expected pixel, from the nominal values
};

// Alternates the arms. Fewer than `count` poses when the camera's view holds too few.
std::vector<MarkerHandPose> planMarkerPoses(const BaxterKinematics& kinematics, const CameraModel& camera, const Pose& camera_in_base,
                                            const Pose& marker_in_hand, const MarkerPosePlanOptions& options = {});

// Where to look for the marker around a predicted pixel (the nominal values are centimetres
// off): a square of `half` pixels each way, inside the image.
cv::Rect markerSearchRegion(const cv::Point2d& predicted, cv::Size image, int half = 80);

}  // namespace gazelab
