#include "sim/board_holder.h"

#include <algorithm>
#include <cmath>

#include "util/random.h"

namespace gazelab {

BoardHolder::BoardHolder(const BoardHolderOptions& options, std::uint64_t seed) : options_(options), seed_(seed) {}

Pose BoardHolder::place(int k) const {
  if (k < 0) k = 0;
  if (places_.empty() || static_cast<int>(places_.size()) <= k) {
    Random rng(seed_ * 2654435761u + 17);
    places_.clear();
    const BoardHolderOptions& o = options_;
    for (int i = 0; i <= k + 32; ++i) {
      const double z = rng.uniform(o.near, o.far);
      const double x = rng.uniform(-o.spread_x, o.spread_x) * z;
      const double y = (o.offset_y + rng.uniform(-o.spread_y, o.spread_y)) * z;
      const Vector3d tilt(deg2rad(rng.uniform(-o.max_tilt_deg, o.max_tilt_deg)), deg2rad(rng.uniform(-o.max_tilt_deg, o.max_tilt_deg)),
                          deg2rad(rng.uniform(-o.max_roll_deg, o.max_roll_deg)));
      // The board's z axis (its pattern side's normal) faces the camera.
      places_.push_back(poseFromXyzRpy({x, y, z}, tilt) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0}));
    }
  }
  return places_[static_cast<size_t>(k)];
}

bool BoardHolder::still(double seconds) const {
  const double period = options_.hold_s + options_.move_s;
  return std::fmod(std::max(0.0, seconds), period) < options_.hold_s;
}

Pose BoardHolder::at(double seconds) const {
  const double period = options_.hold_s + options_.move_s;
  seconds = std::max(0.0, seconds);
  const int k = static_cast<int>(seconds / period);
  const double into = seconds - k * period;
  const Pose a = place(k);
  if (into < options_.hold_s) return a;
  const Pose b = place(k + 1);
  // Smooth step (zero speed at both ends), translation linear and rotation by slerp.
  const double s = (into - options_.hold_s) / options_.move_s, w = s * s * (3 - 2 * s);
  Pose p = Pose::Identity();
  p.translation() = (1 - w) * a.translation() + w * b.translation();
  p.linear() = Eigen::Quaterniond(a.linear()).slerp(w, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return p;
}

BoardPlacement BoardHolder::placement(const Pose& camera_in_lab, double seconds) const {
  BoardPlacement b = options_.board;
  b.pose = camera_in_lab * at(seconds);
  return b;
}

BoardHolderOptions zoomViewHolder(const ActiveHeadConfig& head, double zoom, double focus) {
  BoardHolderOptions h;
  h.board.cols = 10;
  h.board.rows = 7;
  h.board.square = 0.02;
  const double nominal_fx = head.lens.fx(zoom, focus);
  const double d = std::max(0.5, 0.0011 * nominal_fx);
  h.near = 0.9 * d;
  h.far = 1.15 * d;
  h.spread_x = h.spread_y = 0.08 * 320.0 / nominal_fx;  // offsets that keep the board in view
  h.max_tilt_deg = 35;
  h.max_roll_deg = 15;
  return h;
}

}  // namespace gazelab
