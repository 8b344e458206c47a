#include "lab/lab_calibrations.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace gazelab {

namespace {

// Calls `load` for each file the lab names, collecting what each refusal says.
std::vector<FileIssue> loadAll(const LabCalibrationFiles& files, const std::string& owner, LabCalibrations* out) {
  std::vector<FileIssue> issues;
  auto attempt = [&](const LabCalibrationFile& f, const char* key, const std::function<void()>& load) {
    if (f.path.empty()) return;
    try {
      load();
    } catch (const std::exception& e) {
      issues.push_back({owner, f.line, std::string("calibrations.") + key, f.path + ": " + e.what()});
    }
  };
  LabCalibrations c;
  attempt(files.rgbd, "rgbd", [&] { c.rgbd = loadRgbdCalibration(files.rgbd.path); });
  attempt(files.robot_marker, "robot_marker", [&] { c.robot_marker = loadRobotMarkerCalibration(files.robot_marker.path); });
  attempt(files.stereo, "stereo", [&] { c.stereo = loadStereoCalibration(files.stereo.path); });
  attempt(files.zoom_left, "zoom_left", [&] { c.zoom[0] = loadZoomLensFit(files.zoom_left.path); });
  attempt(files.zoom_right, "zoom_right", [&] { c.zoom[1] = loadZoomLensFit(files.zoom_right.path); });
  if (out) *out = std::move(c);
  return issues;
}

const std::pair<const char*, LabCalibrationFile LabCalibrationFiles::*> kKinds[] = {
    {"rgbd", &LabCalibrationFiles::rgbd},
    {"robot_marker", &LabCalibrationFiles::robot_marker},
    {"stereo", &LabCalibrationFiles::stereo},
    {"zoom_left", &LabCalibrationFiles::zoom_left},
    {"zoom_right", &LabCalibrationFiles::zoom_right}};

}  // namespace

std::vector<FileIssue> labCalibrationProblems(const LabConfig& lab) { return loadAll(lab.calibrations, lab.source_file, nullptr); }

LabCalibrations loadCalibrationFiles(const LabCalibrationFiles& files, const std::string& owner) {
  LabCalibrations c;
  std::vector<FileIssue> issues = loadAll(files, owner, &c);
  if (!issues.empty()) throw FileError(std::move(issues));
  return c;
}

LabCalibrations loadLabCalibrations(const LabConfig& lab) { return loadCalibrationFiles(lab.calibrations, lab.source_file); }

LabCalibrationFiles sessionCalibrationFiles(const std::string& session_dir) {
  LabCalibrationFiles files;
  for (const auto& [kind, member] : kKinds) {
    const std::filesystem::path p = std::filesystem::path(session_dir) / "calibration" / (std::string(kind) + ".yaml");
    if (std::filesystem::exists(p)) (files.*member).path = p.string();
  }
  return files;
}

void copyLabCalibrations(const LabConfig& lab, const std::function<void(const std::string&, const std::string&)>& write) {
  for (const auto& [kind, member] : kKinds) {
    const LabCalibrationFile& f = lab.calibrations.*member;
    if (f.path.empty()) continue;
    std::ifstream in(f.path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw std::runtime_error(f.path + ": cannot be read (to keep with the session)");
    write("calibration/" + std::string(kind) + ".yaml", text.str());
  }
}

RgbdCalibration LabCalibrations::kinectModels(const KinectConfig& nominal) const { return rgbd ? *rgbd : nominalRgbdCalibration(nominal); }

Pose LabCalibrations::kinectPose(const KinectConfig& nominal) const {
  return robot_marker ? Pose(robot_marker->camera_from_base.inverse()) : cameraLookAt(nominal.position, nominal.look_at);
}

ZoomLens LabCalibrations::headLens(int which, const ActiveHeadConfig& nominal) const {
  return zoom[which] ? zoom[which]->lens : nominal.lens;
}

CameraModel LabCalibrations::headCamera(int which, double z, double f, const ActiveHeadConfig& nominal) const {
  return headLens(which, nominal).at(z, f, nominal.width, nominal.height);
}

}  // namespace gazelab
