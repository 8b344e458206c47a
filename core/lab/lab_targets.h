#pragma once
// The lab's targets, what a participant may look at, by name, and where each is: the robot's
// face (Baxter's screen, which turns with the head pan), its hands (the hand markers, from the
// joint angles), the lab's screen, the table markers and the objects. Names: "robot_face",
// "left_hand", "right_hand", "screen", "marker:NAME", "object:NAME". Shared by the simulator
// (where its participant looks) and the estimators (what a gaze ray is on).
#include <optional>
#include <string>
#include <vector>

#include "config/lab_config.h"
#include "devices/baxter_kinematics.h"

namespace gazelab {

struct NamedTarget {
  std::string name;
  Eigen::Vector3d point;
};

struct RobotPosture {
  ArmJoints left = kBaxterNeutral, right = kBaxterNeutral;
  double head_pan = 0;
};

// Every target of the lab; a marker an object stands on is hidden under it and is none.
std::vector<std::string> labTargetNames(const LabConfig& lab);
// Nothing for a name the lab does not have.
std::optional<Eigen::Vector3d> labTargetPoint(const LabConfig& lab, const BaxterKinematics& kinematics,
                                              const RobotPosture& robot, const std::string& name);

// Where each of `names` is (those the lab has) with the robot in `robot`.
std::vector<NamedTarget> labTargets(const LabConfig& lab, const BaxterKinematics& kinematics, const RobotPosture& robot,
                                    const std::vector<std::string>& names);

}  // namespace gazelab
