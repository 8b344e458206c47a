#include "control/head_face_follower.h"

#include <algorithm>
#include <cmath>

#include "devices/active_head_kinematics.h"

namespace gazelab {

HeadFaceFollower::HeadFaceFollower(const ActiveHeadConfig& head, const FaceFollowerOptions& options) : head_(head), options_(options) {}

double HeadFaceFollower::zoomForFocalLength(double fx) const {
  // fx grows with zoom over the lens's range: bisection.
  double lo = 0, hi = 1;
  if (head_.lens.fx(0, 0.5) >= fx) return 0;
  if (head_.lens.fx(1, 0.5) <= fx) return 1;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (head_.lens.fx(mid, 0.5) < fx ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

HeadCommand HeadFaceFollower::update(const ActiveHeadState& state, const std::optional<Eigen::Vector3d>& face, double dt) const {
  HeadCommand c;
  c.zoom = state.zoom;
  c.focus = state.focus;
  if (!face) return c;  // hold: velocities zero
  const std::array<double, 4> want = activeHeadLookAt(head_, *face);
  for (size_t j = 0; j < 4; ++j)
    c.velocity[j] = limited(options_.gain * wrapAngle(want[j] - state.position[j]));
  const double distance = (*face - head_.position).norm();
  const double zoom = zoomForFocalLength(options_.face_width_px * distance / options_.face_width_m);
  for (size_t k = 0; k < 2; ++k) {
    const double width_px = head_.lens.fx(state.zoom[k], state.focus[k]) * options_.face_width_m / distance;
    if (std::abs(width_px / options_.face_width_px - 1) > options_.zoom_deadband) {
      const double step = options_.zoom_rate * std::max(dt, 0.0);
      c.zoom[k] = std::clamp(zoom, state.zoom[k] - step, state.zoom[k] + step);
    }
    focusAt(state, k, distance, c);
  }
  return c;
}

HeadCommand HeadFaceFollower::updateFromImages(const ActiveHeadState& state, const FaceInImage& left, const FaceInImage& right,
                                               std::optional<double> distance, double dt) const {
  HeadCommand c;
  c.zoom = state.zoom;
  c.focus = state.focus;
  const FaceInImage* faces[2] = {&left, &right};
  double h[2], v[2];
  for (int k = 0; k < 2; ++k) {
    const FaceInImage& f = *faces[k];
    h[k] = std::atan((f.centre.x - f.camera.cx) / f.camera.fx);  // + : the face is right of centre
    v[k] = std::atan((f.centre.y - f.camera.cy) / f.camera.fy);  // + : below
  }
  const double mean_h = 0.5 * (h[0] + h[1]);
  // Turning a camera left (positive pan or vergence) moves what it sees to the right.
  c.velocity[0] = limited(-options_.gain * mean_h);
  c.velocity[1] = limited(-options_.gain * 0.5 * (v[0] + v[1]));
  c.velocity[2] = limited(-options_.gain * (h[0] - mean_h));
  c.velocity[3] = limited(-options_.gain * (h[1] - mean_h));
  for (size_t k = 0; k < 2; ++k) zoomTowards(state, k, *faces[k], distance, dt, c);
  return c;
}

HeadCommand HeadFaceFollower::updateFromImage(const ActiveHeadState& state, int which, const FaceInImage& f, std::optional<double> distance,
                                              double dt) const {
  HeadCommand c;
  c.zoom = state.zoom;
  c.focus = state.focus;
  const double h = std::atan((f.centre.x - f.camera.cx) / f.camera.fx), v = std::atan((f.centre.y - f.camera.cy) / f.camera.fy);
  c.velocity[0] = limited(-options_.gain * h);
  c.velocity[1] = limited(-options_.gain * v);
  if (distance) {
    const double verge = std::atan2(head_.baseline / 2, *distance);
    const double want[2] = {std::clamp(-verge, head_.vergence_limits.x(), head_.vergence_limits.y()),
                            std::clamp(verge, head_.vergence_limits.x(), head_.vergence_limits.y())};
    // The seen camera's vergence change moves its image as pan does: pan takes it back.
    for (size_t k = 0; k < 2; ++k) c.velocity[2 + k] = limited(options_.gain * (want[k] - state.position[2 + k]));
    c.velocity[0] = limited(c.velocity[0] - c.velocity[2 + static_cast<size_t>(which)]);
  }
  for (size_t k = 0; k < 2; ++k) zoomTowards(state, k, f, distance, dt, c);
  return c;
}

double HeadFaceFollower::limited(double velocity) const { return std::clamp(velocity, -options_.max_velocity, options_.max_velocity); }

void HeadFaceFollower::zoomTowards(const ActiveHeadState& state, size_t k, const FaceInImage& face, std::optional<double> distance, double dt,
                                   HeadCommand& c) const {
  if (face.width > 0 && std::abs(face.width / options_.face_width_px - 1) > options_.zoom_deadband) {
    // Zoom scales the width about proportionally to fx: move towards the fx that would give the
    // wanted width.
    const double want = zoomForFocalLength(face.camera.fx * options_.face_width_px / face.width);
    const double step = options_.zoom_rate * std::max(dt, 0.0);
    c.zoom[k] = std::clamp(want, state.zoom[k] - step, state.zoom[k] + step);
  }
  if (distance) focusAt(state, k, *distance, c);
}

void HeadFaceFollower::focusAt(const ActiveHeadState& state, size_t k, double distance, HeadCommand& c) const {
  const Eigen::Vector3d& d = head_.focus_dioptres;  // in focus at 1/distance = a + b focus + c zoom
  const double in_focus = d.x() + d.y() * state.focus[k] + d.z() * c.zoom[k];
  if (std::abs(1.0 / distance - in_focus) > options_.focus_deadband_dioptres) c.focus[k] = head_.focusFor(c.zoom[k], distance);
}

}  // namespace gazelab
