#pragma once
// What a gaze ray is on: the looked-at target of seed 001 Eq. 18 (the target whose direction
// from the eyes makes the smallest angle e = arccos(u.v) with the gaze, counted only below a
// threshold tau), and the gaze point where the ray meets the lab's table top or screen.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lab/lab_targets.h"
#include "config/lab_config.h"
#include "geometry/pose.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

struct NearestTarget {
  std::string name;
  double angle = 0;  // rad, between the gaze and the target's direction
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// The target nearest the gaze in angle (nothing without targets); the caller compares its
// angle with tau.
std::optional<NearestTarget> nearestTarget(const Ray& gaze, const std::vector<NamedTarget>& targets);

// The nearest point ahead where the gaze meets the table top or the screen, within their edges.
std::optional<Eigen::Vector3d> gazePoint(const Ray& gaze, const LabConfig& lab);

// A lone eye's ray (GazeSample::between_eyes set) re-aimed from between the eyes through where it
// meets the lab: the target it is on (below `tau`, at that target's distance along it), else the
// table or the screen; a ray that meets nothing keeps its direction. Clears between_eyes; any
// other sample is left as it is.
void reaimFromBetweenTheEyes(GazeSample& sample, const std::vector<NamedTarget>& targets, const LabConfig& lab, double tau);

// A sample's gaze point and looked-at target (below `tau`, rad) among `targets`, a lone eye's ray
// re-aimed first; nothing for a sample without gaze.
void placeGaze(GazeSample& sample, const std::vector<NamedTarget>& targets, const LabConfig& lab, double tau);

}  // namespace gazelab
