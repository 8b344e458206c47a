#pragma once
// A session's record of the active head's control, for its plots (seed 000 Fig. 9: the face's
// distance, the zoom and the vergence over time) and its summary: streams/head_control.csv (who
// drove, the lens commanded, the distance) with the head's own readings of streams/active_head.csv
// (the vergence angle it reached). Refuses (FileError naming the file, line and column) a session
// without head control, a missing column and a value that is not a number.
#include <array>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "config/lab_config.h"
#include "control/behaviour_arbiter.h"

namespace gazelab {

struct HeadControlRecord {
  std::vector<double> t;                     // s from the first cycle
  std::vector<HeadController> controller;
  std::vector<double> distance;              // m; NaN where the control had no face
  std::vector<double> zoom_left, zoom_right, focus_left, focus_right;
  std::vector<std::array<double, 4>> velocity;  // rad/s, sent: pan, tilt, left and right vergence
  std::vector<double> vergence_t;            // s, the head's readings' times
  std::vector<double> vergence;              // rad, right minus left vergence joint: the angle between the cameras' axes
  std::vector<std::array<double, 4>> position;  // rad, the head's readings, at vergence_t
  int handovers = 0;
  double seconds[3] = {0, 0, 0};             // under none, the tracker, the skin follower
};

HeadControlRecord readHeadControlRecord(const std::string& session_dir);

// The commands of a record beyond the head's limits (devices/head_limits.h's rules, checked
// independently of it): a speed over max_velocity, a change from the last command over one
// acceleration step, a speed too high to brake before the joint's range ends from the head's
// last reading before the command, a zoom or focus outside 0..1. Each as "t s: what".
std::vector<std::string> headCommandsBeyondLimits(const HeadControlRecord& record, const ActiveHeadConfig& head);

// Fig. 9's three plots, one image each ("distance", "zoom", "vergence"), over a band that shows
// who drove the head; `width` x `height` pixels.
std::vector<std::pair<std::string, cv::Mat>> headControlPlots(const HeadControlRecord& record, int width = 900, int height = 300);

}  // namespace gazelab
