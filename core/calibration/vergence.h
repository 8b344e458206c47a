#pragma once
// Real-time recalibration of a verging stereo pair (seed 000 §4.1, Eq. 3-5): the pair is
// calibrated once at reference vergence angles, and its extrinsics at any other angles follow
// from the joint angles. Eq. 3-5 take each camera to turn about its own Y axis through its
// centre; a real camera's centre sits in front of the axis and its axes are tilted against
// the joint's, so each axis can also be fitted from a static board seen at several angles.
#include <vector>

#include "calibration/camera_calibration.h"

namespace gazelab {

// A vergence joint's axis in its camera's frame at the reference angle. The default is Eq.
// 3-5's: the camera's "up" (-Y in OpenCV's frame, so that a positive angle turns the camera
// to its left) through the centre of projection.
struct VergenceAxis {
  Eigen::Vector3d direction{0, -1, 0};  // unit
  Eigen::Vector3d point{0, 0, 0};
};

// Camera-at-reference coordinates -> camera coordinates after the joint turned by `delta` rad.
Pose cameraFromReference(const VergenceAxis& axis, double delta);

struct VergenceModel {
  double reference_angle[2] = {0, 0};         // joint angles of the calibration, rad (left, right)
  VergenceAxis axis[2];                        // left, right
  Pose right_from_left_reference = Pose::Identity();  // the stereo calibration at the reference

  Pose rightFromLeft(double left_angle, double right_angle) const;
};

struct VergenceAxisFit {
  VergenceAxis axis;
  double rms = 0;  // pixels
};

// Fits one camera's axis from views of a board that stays still while only this camera's joint
// turns: views[k] taken at joint angle angles[k]; the reference is angles[reference]. Needs at
// least 3 distinct angles spanning 0.1 rad; throws CalibrationError otherwise.
VergenceAxisFit fitVergenceAxis(const CameraModel& camera, const std::vector<PlanarView>& views, const std::vector<double>& angles,
                                size_t reference);

}  // namespace gazelab
