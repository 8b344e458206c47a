#include "calibration/active_head_calibration.h"

#include "devices/active_head_kinematics.h"

namespace gazelab {

ActiveHeadCalibration ActiveHeadCalibration::nominal(const ActiveHeadConfig& head) {
  ActiveHeadCalibration c;
  c.lens[0] = c.lens[1] = head.lens;
  return c;
}

CameraModel ActiveHeadCalibration::camera(int which, double zoom, double focus, const ActiveHeadConfig& head) const {
  return lens[which].at(zoom, focus, head.width, head.height);
}

Pose ActiveHeadCalibration::cameraPose(const ActiveHeadConfig& head, const std::array<double, 4>& q, int which) const {
  if (which == 0 || !pair) return activeHeadCameraPose(head, q, which);
  // x_right = rightFromLeft x_left, so right-to-lab = left-to-lab * left-from-right.
  return activeHeadCameraPose(head, q, 0) * pair->rightFromLeft(q[2], q[3]).inverse();
}

}  // namespace gazelab
