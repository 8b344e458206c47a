#pragma once
// What a gaze ray is on: the looked-at target of seed 001 Eq. 18 (the target whose direction
// from the eyes makes the smallest angle e = arccos(u.v) with the gaze, counted only below a
// threshold tau), and the gaze point where the ray meets the lab's table top or screen.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/lab_config.h"
#include "geometry/pose.h"

namespace gazelab {

struct NamedTarget {
  std::string name;
  Eigen::Vector3d point;
};

struct NearestTarget {
  std::string name;
  double angle = 0;  // rad, between the gaze and the target's direction
};

// The target nearest the gaze in angle (nothing without targets); the caller compares its
// angle with tau.
std::optional<NearestTarget> nearestTarget(const Ray& gaze, const std::vector<NamedTarget>& targets);

// The nearest point ahead where the gaze meets the table top or the screen, within their edges.
std::optional<Eigen::Vector3d> gazePoint(const Ray& gaze, const LabConfig& lab);

}  // namespace gazelab
