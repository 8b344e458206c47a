#include "control/head_servo.h"

#include <algorithm>
#include <cmath>

#include "geometry/pose.h"

namespace gazelab {

namespace {
constexpr double kQuarterTurn = kPi / 2;
}

double imageAngle(double p, double o, double f) { return std::atan((p - o) / f); }

double eq2Speed(double theta, double v_max) { return std::abs(theta) < kQuarterTurn ? v_max * theta / kQuarterTurn : 0.0; }

double symmetryAngle(double baseline, double left_angle, double right_angle) {
  // Left camera at (0, b/2), right at (0, -b/2); their rays meet where L + s dL = R + t dR.
  const double det = std::sin(left_angle - right_angle);
  if (det > -1e-9) return 0.5 * (left_angle + right_angle);  // parallel or diverging
  const double s = baseline * std::cos(right_angle) / -det;
  if (s <= 0) return 0.5 * (left_angle + right_angle);
  const double x = s * std::cos(left_angle), y = baseline / 2 + s * std::sin(left_angle);
  return std::atan2(y, x);
}

HeadServo::HeadServo(const ActiveHeadConfig& head, const HeadServoOptions& options) : head_(head), options_(options) {}

Eigen::Vector3d HeadServo::inStereoFrame(const std::array<double, 4>& q, const Eigen::Vector3d& point_lab) const {
  const Pose stereo = poseFromXyzRpy(head_.position, {0, 0, head_.yaw}) * poseFromXyzRpy({0, 0, 0}, {0, 0, q[0]}) * poseFromXyzRpy({0, 0, 0}, {0, -q[1], 0});
  return stereo.inverse() * point_lab;
}

std::array<double, 4> HeadServo::towardsPoint(const ActiveHeadState& state, const Eigen::Vector3d& point_lab, const Eigen::Vector3d& velocity_lab) const {
  std::array<double, 4> v{};
  const Eigen::Vector3d h = inStereoFrame(state.position, point_lab);
  if (h.x() <= head_.baseline / 2) return v;  // beside or behind the cameras: no aim to take
  // The point's angular speeds in the stereo frame, held where it is now.
  const Eigen::Vector3d hv = inStereoFrame(state.position, point_lab + velocity_lab) - h;
  const double rho2 = h.x() * h.x() + h.y() * h.y();
  const double pan_rate = (h.x() * hv.y() - h.y() * hv.x()) / rho2;
  const double tilt_rate = (h.x() * hv.z() - h.z() * hv.x()) / (h.x() * h.x() + h.z() * h.z());
  v[0] = options_.tracker_kp * std::atan(h.y() / h.x()) + pan_rate;
  v[1] = options_.tracker_kp * std::atan(h.z() / h.x()) + tilt_rate;
  const double half = std::atan((head_.baseline / 2) / h.x());
  const double want[2] = {-half, half};
  for (size_t k = 0; k < 2; ++k)
    v[2 + k] = options_.vergence_kp * (std::clamp(want[k], head_.vergence_limits.x(), head_.vergence_limits.y()) - state.position[2 + k]);
  return v;
}

std::array<double, 4> HeadServo::fromImages(const ActiveHeadState& state, const std::optional<FaceInImage> faces[2], std::optional<double> distance,
                                            double dt) {
  std::array<double, 4> v{};
  double theta_x[2] = {0, 0}, theta_y[2] = {0, 0}, aim[2] = {0, 0};  // aim: the face's direction from each camera, positive left
  int seen = 0;
  for (size_t k = 0; k < 2; ++k) {
    if (!faces[k]) continue;
    const CameraModel& c = faces[k]->camera;
    theta_x[k] = imageAngle(faces[k]->pixel.x, c.cx, c.fx);
    theta_y[k] = imageAngle(faces[k]->pixel.y, c.cy, c.fy);
    aim[k] = state.position[2 + k] - theta_x[k];
    ++seen;
  }
  if (seen == 0) {
    reset();
    return v;
  }
  const double ty = seen == 2 ? 0.5 * (theta_y[0] + theta_y[1]) : theta_y[faces[0] ? 0 : 1];
  // How fast the face moves across the head's base: each camera's aim with the pan, and the
  // tilt's, against the last frame's, half of each new rate taken.
  const std::array<double, 3> aim_now = {state.position[0] + aim[0], state.position[0] + aim[1], state.position[1] - ty};
  const std::array<bool, 3> have = {faces[0].has_value(), faces[1].has_value(), true};
  for (size_t i = 0; i < 3; ++i) {
    if (have[i] && seen_[i] && dt > 0)
      rate_[i] = 0.5 * rate_[i] + 0.5 * (aim_now[i] - last_aim_[i]) / dt;
    else
      rate_[i] = 0;
    seen_[i] = have[i];
    last_aim_[i] = aim_now[i];
  }
  const double b = head_.baseline;
  if (seen == 2) {
    gamma_ = symmetryAngle(b, aim[0], aim[1]);
    for (size_t k = 0; k < 2; ++k) v[2 + k] = -eq2Speed(theta_x[k], options_.v_max) + rate_[k];
  } else {
    const size_t k = faces[0] ? 0 : 1, o = 1 - k;
    v[2 + k] = -eq2Speed(theta_x[k], options_.v_max) + rate_[k];
    gamma_ = aim[k];
    if (distance) {
      // The face on camera k's ray at `distance`: the other camera's aim and gamma from there.
      const double side[2] = {b / 2, -b / 2};
      const double fx = *distance * std::cos(aim[k]), fy = side[k] + *distance * std::sin(aim[k]);
      gamma_ = std::atan2(fy, fx);
      v[2 + o] = eq2Speed(std::atan2(fy - side[o], fx) - state.position[2 + o], options_.v_max) + rate_[k];
    }
  }
  v[1] = -eq2Speed(ty, options_.v_max) + rate_[2];
  // The PI law on gamma, its integral bounded and held beyond a quarter turn.
  if (std::abs(gamma_) < kQuarterTurn && options_.pan_ki > 0) {
    integral_ += gamma_ * std::max(dt, 0.0);
    const double bound = options_.pan_integral_max / options_.pan_ki;
    integral_ = std::clamp(integral_, -bound, bound);
  }
  v[0] = eq2Speed(gamma_, options_.v_max) + (std::abs(gamma_) < kQuarterTurn ? options_.pan_ki * integral_ : 0.0);
  // The neck's turn is taken off the cameras, which keep their aim as it turns under them.
  v[2] -= v[0];
  v[3] -= v[0];
  return v;
}

}  // namespace gazelab
