#pragma once
// Baxter's arm kinematics from its URDF (urdfdom + Orocos KDL, no ROS): forward kinematics and
// damped-least-squares inverse kinematics that respects the joint limits.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "geometry/pose.h"

namespace gazelab {

enum class Arm { Left = 0, Right = 1 };
const char* armName(Arm arm);  // "left" / "right", as in Baxter's joint names

using ArmJoints = std::array<double, 7>;  // s0 s1 e0 e1 w0 w1 w2
constexpr ArmJoints kBaxterNeutral = {0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0};

struct JointLimits {
  ArmJoints lower{}, upper{}, velocity{};
};

struct IkOptions {
  int max_iterations = 400;
  double damping = 0.05;           // lambda of (J^T J + lambda^2 I)
  double position_tolerance = 1e-5;  // m
  double orientation_tolerance = 1e-4;  // rad
  bool orientation = true;         // false: position only (the 3D hand target of E1)
  int restarts = 12;               // random restarts from inside the limits when stuck
  unsigned seed = 1;
};

struct IkResult {
  bool converged = false;
  ArmJoints joints{};
  double position_error = 0;     // m
  double orientation_error = 0;  // rad
  int iterations = 0;
};

class BaxterKinematics {
 public:
  // Parses the URDF; throws std::runtime_error naming the file when a chain is missing.
  explicit BaxterKinematics(const std::string& urdf_path);
  ~BaxterKinematics();
  BaxterKinematics(const BaxterKinematics&) = delete;
  BaxterKinematics& operator=(const BaxterKinematics&) = delete;

  const JointLimits& limits(Arm arm) const;
  ArmJoints clampToLimits(Arm arm, const ArmJoints& q) const;

  // Pose of the gripper (endpoint) in the base frame.
  Pose forward(Arm arm, const ArmJoints& q) const;
  // Positions of the joint frames s0..w2 and the endpoint (8 points), to draw the arm.
  std::array<Vector3d, 8> jointPositions(Arm arm, const ArmJoints& q) const;
  IkResult inverse(Arm arm, const Pose& target, const ArmJoints& seed, const IkOptions& options = {}) const;
  // The joints that put the gripper at `position` (any orientation) within 1 mm, from `seed`;
  // nothing when the point is out of reach. A robot's moveArmTo.
  std::optional<ArmJoints> reach(Arm arm, const Vector3d& position, const ArmJoints& seed) const;

  // Head pan joint and the head camera / screen frames.
  double headPanLower() const { return head_pan_lower_; }
  double headPanUpper() const { return head_pan_upper_; }
  Pose headCameraPose(double head_pan) const;
  Pose screenPose(double head_pan) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double head_pan_lower_ = -1.3963, head_pan_upper_ = 1.3963;
};

}  // namespace gazelab
