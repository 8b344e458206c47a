#include "calibration/active_head_calibration.h"

#include <algorithm>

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

double ActiveHeadCalibration::focusFor(int which, double zoom, double distance, const ActiveHeadConfig& head) const {
  double focus = focusForDistance(head.focus_dioptres, zoom, distance);
  if (const auto& table = focus_table[which]) focus += table->focusAt(zoom) - focusForDistance(head.focus_dioptres, zoom, table->distance);
  return std::clamp(focus, 0.0, 1.0);
}

Pose ActiveHeadCalibration::cameraPose(const ActiveHeadConfig& head, const std::array<double, 4>& q, int which) const {
  if (which == 0 || !pair) return activeHeadCameraPose(head, q, which);
  // x_right = rightFromLeft x_left, so right-to-lab = left-to-lab * left-from-right.
  return activeHeadCameraPose(head, q, 0) * pair->rightFromLeft(q[2], q[3]).inverse();
}

}  // namespace gazelab
