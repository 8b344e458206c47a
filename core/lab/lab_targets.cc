#include "lab/lab_targets.h"

#include <algorithm>

namespace gazelab {

std::vector<std::string> labTargetNames(const LabConfig& lab) {
  std::vector<std::string> names = {"robot_face", "left_hand", "right_hand", "screen"};
  for (const auto& m : lab.markers) {
    // A marker with an object standing on it (E3) is hidden: one looks at the object.
    const bool covered = std::any_of(lab.objects.begin(), lab.objects.end(), [&](const SceneObject& o) {
      return (o.position.head<2>() - m.position.head<2>()).norm() < 0.5 * o.size.head<2>().minCoeff();
    });
    if (!covered) names.push_back("marker:" + m.name);
  }
  for (const auto& o : lab.objects) names.push_back("object:" + o.name);
  return names;
}

std::optional<Eigen::Vector3d> labTargetPoint(const LabConfig& lab, const BaxterKinematics& kinematics,
                                              const RobotPosture& robot, const std::string& name) {
  if (name == "robot_face") return kinematics.screenPose(robot.head_pan).translation();
  if (name == "left_hand") return kinematics.forward(Arm::Left, robot.left) * lab.hand_marker_offset;
  if (name == "right_hand") return kinematics.forward(Arm::Right, robot.right) * lab.hand_marker_offset;
  if (name == "screen") return lab.screen_center;
  const auto colon = name.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const std::string kind = name.substr(0, colon), item = name.substr(colon + 1);
  if (kind == "marker")
    for (const auto& m : lab.markers)
      if (m.name == item) return m.position;
  if (kind == "object")
    for (const auto& o : lab.objects)  // a quarter of the way up: where the eye lands on a solid
      if (o.name == item) return o.position + Eigen::Vector3d(0, 0, o.size.z() * 0.25);
  return std::nullopt;
}

std::vector<NamedTarget> labTargets(const LabConfig& lab, const BaxterKinematics& kinematics, const RobotPosture& robot,
                                    const std::vector<std::string>& names) {
  std::vector<NamedTarget> out;
  for (const std::string& name : names)
    if (const auto p = labTargetPoint(lab, kinematics, robot, name)) out.push_back({name, *p});
  return out;
}

}  // namespace gazelab
