#include "attention/gaze_target.h"

#include <algorithm>
#include <cmath>

namespace gazelab {

std::optional<NearestTarget> nearestTarget(const Ray& gaze, const std::vector<NamedTarget>& targets) {
  std::optional<NearestTarget> best;
  for (const NamedTarget& t : targets) {
    const double a = angleBetween(gaze.direction, (t.point - gaze.origin).normalized());
    if (!best || a < best->angle) best = NearestTarget{t.name, a, t.point};
  }
  return best;
}

std::optional<Eigen::Vector3d> gazePoint(const Ray& gaze, const LabConfig& lab) {
  std::optional<Eigen::Vector3d> hit;
  double nearest = 1e30;
  // The table top: horizontal at its centre's height.
  const double tt = intersectPlane(gaze, Eigen::Vector3d::UnitZ(), lab.table_center.z());
  if (tt >= 0) {
    const Eigen::Vector3d p = gaze.origin + tt * gaze.direction;
    if (std::abs(p.x() - lab.table_center.x()) <= 0.5 * lab.table_size.x() && std::abs(p.y() - lab.table_center.y()) <= 0.5 * lab.table_size.y()) {
      nearest = tt;
      hit = p;
    }
  }
  // The screen: vertical, facing along its yaw.
  const Eigen::Vector3d n(std::cos(lab.screen_yaw), std::sin(lab.screen_yaw), 0.0);
  const double ts = intersectPlane(gaze, n, n.dot(lab.screen_center));
  if (ts >= 0 && ts < nearest) {
    const Eigen::Vector3d p = gaze.origin + ts * gaze.direction;
    const Eigen::Vector3d d = p - lab.screen_center;
    const Eigen::Vector3d across(-n.y(), n.x(), 0.0);
    if (std::abs(d.dot(across)) <= 0.5 * lab.screen_size.x() && std::abs(d.z()) <= 0.5 * lab.screen_size.y()) hit = p;
  }
  return hit;
}

void reaimFromBetweenTheEyes(GazeSample& s, const std::vector<NamedTarget>& targets, const LabConfig& lab, double tau) {
  if (!s.hasGaze() || !s.between_eyes) return;
  // A ray that meets nothing looks far away, where the eyes' directions agree.
  std::optional<Eigen::Vector3d> on;
  if (const auto t = nearestTarget(s.gaze, targets); t && t->angle < tau)
    on = s.gaze.origin + std::max(0.0, (t->point - s.gaze.origin).dot(s.gaze.direction)) * s.gaze.direction;
  if (!on) on = gazePoint(s.gaze, lab);
  if (on && (*on - *s.between_eyes).norm() > 0.05)  // a point at the eyes gives no direction
    s.gaze = {*s.between_eyes, (*on - *s.between_eyes).normalized()};
  else
    s.gaze.origin = *s.between_eyes;
  s.between_eyes.reset();
}

void placeGaze(GazeSample& s, const std::vector<NamedTarget>& targets, const LabConfig& lab, double tau) {
  if (!s.hasGaze()) return;
  reaimFromBetweenTheEyes(s, targets, lab, tau);
  s.point = gazePoint(s.gaze, lab);
  const auto t = nearestTarget(s.gaze, targets);
  s.target = t && t->angle < tau ? t->name : std::string();
}

}  // namespace gazelab
