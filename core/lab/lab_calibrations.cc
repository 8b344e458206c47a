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
  attempt(files.stereo, "stereo", [&] {
    c.stereo = loadStereoCalibration(files.stereo.path);
    // Without its reference the pair's extrinsics hold at one vergence only, which the head leaves.
    if (!c.stereo->vergence_reference)
      throw std::runtime_error("has no vergence_reference_rad (the head's vergence joints while the pair was captured): "
                               "calibrate it again with --vergence-deg LEFT,RIGHT");
  });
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

ActiveHeadCalibration LabCalibrations::activeHead(const ActiveHeadConfig& nominal) const {
  ActiveHeadCalibration c = ActiveHeadCalibration::nominal(nominal);
  for (int k = 0; k < 2; ++k)
    if (zoom[k]) c.lens[k] = zoom[k]->lens;
  if (stereo && stereo->vergence_reference) {
    VergenceModel pair;  // each camera turning about its own "up" axis through its centre (Eq. 3-5)
    pair.reference_angle[0] = (*stereo->vergence_reference)[0];
    pair.reference_angle[1] = (*stereo->vergence_reference)[1];
    pair.right_from_left_reference = stereo->right_from_left;
    c.pair = pair;
  }
  return c;
}

}  // namespace gazelab
