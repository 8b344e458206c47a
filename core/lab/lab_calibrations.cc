#include "lab/lab_calibrations.h"

#include <functional>

namespace gazelab {

namespace {

// Calls `load` for each file the lab names, collecting what each refusal says.
std::vector<FileIssue> loadAll(const LabConfig& lab, LabCalibrations* out) {
  std::vector<FileIssue> issues;
  auto attempt = [&](const LabCalibrationFile& f, const char* key, const std::function<void()>& load) {
    if (f.path.empty()) return;
    try {
      load();
    } catch (const std::exception& e) {
      issues.push_back({lab.source_file, f.line, std::string("calibrations.") + key, f.path + ": " + e.what()});
    }
  };
  LabCalibrations c;
  const LabCalibrationFiles& files = lab.calibrations;
  attempt(files.rgbd, "rgbd", [&] { c.rgbd = loadRgbdCalibration(files.rgbd.path); });
  attempt(files.robot_marker, "robot_marker", [&] { c.robot_marker = loadRobotMarkerCalibration(files.robot_marker.path); });
  attempt(files.stereo, "stereo", [&] { c.stereo = loadStereoCalibration(files.stereo.path); });
  attempt(files.zoom_left, "zoom_left", [&] { c.zoom[0] = loadZoomLensFit(files.zoom_left.path); });
  attempt(files.zoom_right, "zoom_right", [&] { c.zoom[1] = loadZoomLensFit(files.zoom_right.path); });
  if (out) *out = std::move(c);
  return issues;
}

}  // namespace

std::vector<FileIssue> labCalibrationProblems(const LabConfig& lab) { return loadAll(lab, nullptr); }

LabCalibrations loadLabCalibrations(const LabConfig& lab) {
  LabCalibrations c;
  std::vector<FileIssue> issues = loadAll(lab, &c);
  if (!issues.empty()) throw FileError(std::move(issues));
  return c;
}

}  // namespace gazelab
