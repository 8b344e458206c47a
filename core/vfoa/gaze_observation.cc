#include "vfoa/gaze_observation.h"

#include <algorithm>

namespace gazelab {

VfoaObservation vfoaObservation(const GazeSample& s, const std::vector<NamedTarget>& targets, const std::vector<std::string>& names) {
  static const AngleFrame kLab;  // z up
  VfoaObservation o;
  o.t = 1e-9 * static_cast<double>(s.stamp);
  o.targets.assign(names.size(), std::nullopt);
  ViewAngles a;
  if (!s.has_head_pose || !kLab.angles(s.head_pose.linear().col(0), a)) return o;
  o.head = a;
  const Eigen::Vector3d at = s.head_pose.translation();
  for (const NamedTarget& t : targets)
    if (const auto it = std::find(names.begin(), names.end(), t.name); it != names.end() && kLab.angles(t.point - at, a))
      o.targets[static_cast<size_t>(it - names.begin())] = a;
  if (s.source == GazeSource::Eyes && kLab.angles(s.gaze.direction, a)) {
    o.eyes = a;
    o.eyes_confidence = s.confidence;
  }
  return o;
}

}  // namespace gazelab
