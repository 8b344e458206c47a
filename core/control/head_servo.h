#pragma once
// The active head's visual servo (Atienza & Zelinsky §2 and §4.3): joint velocities that keep
// both cameras on the participant's face, from one of two kinds of input.
//  - A 3D point (the tracker's head position, or the Kinect's skin-colour face), expressed in the
//    stereo frame (the head's base turned by pan and tilt: x forward, y left, z up, origin between
//    the vergence axes): the vergence joints go to alpha/2 = atan((b/2)/x) by a position loop, and
//    pan and tilt by P speed control, v = K_P atan(y/x) and v = K_P atan(z/x) (§4.3), plus the
//    point's own angular speed when its velocity is known (a walking person's bob and a sitting
//    down are faster than a P law alone follows).
//  - Where each camera sees the face in its image: each camera's angle error theta =
//    atan((p - o)/f) (Eq. 2) turns its vergence joint (and the tilt, from the mean vertical
//    error) at v = V_max theta / 90 deg, zero beyond 90 deg; the pan turns by PI control of the
//    symmetry angle gamma, the direction from the baseline's middle to where the two cameras' rays
//    to the face meet (§2.2), so that the head stays symmetric and each camera keeps room to turn.
//    The pan's own turn is taken off both vergence joints, so that the cameras keep their aim as
//    the neck turns under them, and how fast the face moves across the head's base (from the
//    last frame's) is fed forward to each camera and the tilt.
// Gives velocities only; the limits are the caller's (devices/head_limits.h). The integral of
// gamma is the servo's state: reset() clears it, as a hand-over of control does.
#include <array>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "camera/camera_model.h"
#include "config/lab_config.h"
#include "devices/active_head.h"

namespace gazelab {

struct HeadServoOptions {
  double v_max = 3.0;              // rad/s: Eq. 2's V_max, a joint's speed at a 90 deg error
  double pan_ki = 1.5;             // 1/s^2: the integral gain on gamma
  double pan_integral_max = 0.6;   // rad/s: the integral term's bound (no wind-up while the pan is held)
  double tracker_kp = 10.0;        // 1/s: K_P of pan and tilt from the head's position (§4.3)
  double vergence_kp = 8.0;        // 1/s: the vergence joints' position loop towards alpha/2
};

// Eq. 2: the angle (rad) between a camera's axis and the ray through pixel coordinate p, for
// principal point o and focal length f (px); positive right of (or below) the centre.
double imageAngle(double p, double o, double f);
// Eq. 2's P law: v_max * theta / 90 deg within +-90 deg, zero beyond.
double eq2Speed(double theta, double v_max);
// §2.2's symmetry angle: the direction (rad, positive left) from the baseline's middle to where
// the rays of the left camera (on +y at b/2, aimed at `left_angle` from the forward axis, positive
// left) and the right camera (on -y) meet; their mean where the rays do not meet ahead.
double symmetryAngle(double baseline, double left_angle, double right_angle);

class HeadServo {
 public:
  explicit HeadServo(const ActiveHeadConfig& head, const HeadServoOptions& options = {});

  // A lab point (§4.3) at the head's present joints; `velocity_lab` (m/s): how it moves.
  std::array<double, 4> towardsPoint(const ActiveHeadState& state, const Eigen::Vector3d& point_lab,
                                     const Eigen::Vector3d& velocity_lab = Eigen::Vector3d::Zero()) const;
  // The point in the stereo frame at joints `q`.
  Eigen::Vector3d inStereoFrame(const std::array<double, 4>& q, const Eigen::Vector3d& point_lab) const;

  // Where one camera sees the face: the pixel aimed at and that camera's model at its present
  // zoom and focus.
  struct FaceInImage {
    cv::Point2d pixel;
    CameraModel camera;
  };
  // The image servo (§2); `dt`: seconds since the last frames it was given. With one camera alone on the face, `distance` (m, when
  // known) places the face on its ray, for the other camera's aim and gamma; without it the
  // other camera keeps its aim and gamma is the seen camera's direction.
  std::array<double, 4> fromImages(const ActiveHeadState& state, const std::optional<FaceInImage> faces[2], std::optional<double> distance,
                                   double dt);
  void reset() {
    integral_ = 0;
    seen_ = {false, false, false};
  }
  double lastGamma() const { return gamma_; }

 private:
  ActiveHeadConfig head_;
  HeadServoOptions options_;
  double integral_ = 0;  // of gamma over time, rad s
  double gamma_ = 0;
  // The face's aim from each camera and the tilt's at the last frame (rad), whether it was seen,
  // and how fast each moves (rad/s), fed forward.
  std::array<double, 3> last_aim_{}, rate_{};
  std::array<bool, 3> seen_{};
};

}  // namespace gazelab
