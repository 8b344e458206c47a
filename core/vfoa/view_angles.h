#pragma once
// Directions as pan and tilt, the angles the attention models work in (Sheikhi & Odobez Eq. 1-8,
// Masse et al. Eq. 11-16): pan about a frame's up axis (positive to the left, counter-clockwise
// seen from above), tilt above the horizontal plane. Pan differences are wrapped by geometry/pose.h's wrapAngle.
#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "geometry/pose.h"  // wrapAngle

namespace gazelab {

struct ViewAngles {
  double pan = 0, tilt = 0;  // rad
};

// A direction the models can use: present and finite (a missing or NaN one is a gap).
inline bool finiteAngles(const std::optional<ViewAngles>& a) { return a && std::isfinite(a->pan) && std::isfinite(a->tilt); }

// A fixed right-handed frame given by its up direction: pan is measured from the horizontal axis
// nearest the frame's +x (or +z when up is along x), about up.
class AngleFrame {
 public:
  explicit AngleFrame(const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
  // A direction's angles; nothing usable for a zero or non-finite one (returns false).
  bool angles(const Eigen::Vector3d& direction, ViewAngles& out) const;
  Eigen::Vector3d direction(const ViewAngles& a) const;
  const Eigen::Vector3d& up() const { return up_; }

 private:
  Eigen::Vector3d up_, ahead_, left_;
};

}  // namespace gazelab
