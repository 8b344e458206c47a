#pragma once
// The active head's kinematic chain (seed 000 §2): the base (lab file position and yaw), pan
// about z, tilt about y (positive up), each camera's vergence joint on the baseline (left on +y),
// vergence about z, then the camera's optical frame in its joint's frame. Nominally the optical
// centre sits on the vergence axis looking along the joint's x; a real camera sits millimetres
// off it, which the stereo calibration measures.
#include <array>

#include "config/lab_config.h"
#include "geometry/pose.h"

namespace gazelab {

// `q`: pan, tilt, left vergence, right vergence (rad); `which`: 0 left, 1 right.
Pose activeHeadCameraPose(const ActiveHeadConfig& head, const std::array<double, 4>& q, int which,
                          const Pose& camera_in_joint = bodyFromOptical());

// Joint angles that point both cameras' optical axes at a lab point (pan and tilt at the
// baseline's middle, vergence from the half baseline, alpha/2 = atan((b/2)/z)), within the limits.
std::array<double, 4> activeHeadLookAt(const ActiveHeadConfig& head, const Eigen::Vector3d& point);

}  // namespace gazelab
