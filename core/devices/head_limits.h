#pragma once
// The active head's motion limits applied to a velocity command, the same for every backend and
// for the controller that sends it: each joint's speed within +-max_velocity, slow enough to brake
// at max_acceleration before its range ends, and within one acceleration step (max_acceleration
// times `dt`) of the last command. Takes the joints' measured positions, the wanted and the last
// sent velocities (rad, rad/s) and the time since the last command; gives the velocities to send.
// A wanted value that is not finite counts as zero, and so does a negative `dt`'s step.
#include <array>

#include "config/lab_config.h"

namespace gazelab {

std::array<double, 4> limitHeadVelocity(const ActiveHeadConfig& head, const std::array<double, 4>& position, const std::array<double, 4>& want,
                                        const std::array<double, 4>& last, double dt);

// Each joint's range and name ("pan", "tilt", "left vergence", "right vergence"), indexed by
// HeadJoint.
std::array<Eigen::Vector2d, 4> headJointLimits(const ActiveHeadConfig& head);
const char* headJointName(size_t joint);

}  // namespace gazelab
