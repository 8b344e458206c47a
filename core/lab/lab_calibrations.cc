#include "lab/lab_calibrations.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.h"
#include "util/text_file.h"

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
    write("calibration/" + std::string(kind) + ".yaml", readTextFile(f.path, 64 << 20, "a calibration file"));
  }
}

void putLabCalibration(const std::string& lab_file, const std::string& key, const std::string& calibration_file, const std::string& into) {
  namespace fs = std::filesystem;
  if (std::none_of(std::begin(kKinds), std::end(kKinds), [&](const auto& k) { return key == k.first; }))
    throw FileError({{lab_file, 0, "calibrations." + key, "is not a calibration a lab file names (rgbd, robot_marker, stereo, zoom_left, zoom_right)"}});
  const std::string text = readTextFile(lab_file, 4 << 20, "a lab file");
  const KeyValueDocument doc = KeyValueDocument::parse(text, lab_file);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);

  const fs::path folder = fs::absolute(into).parent_path();
  const fs::path calibration = fs::absolute(calibration_file).lexically_normal();
  const fs::path relative = calibration.lexically_relative(folder);
  const bool beneath = !relative.empty() && *relative.begin() != "..";
  const std::string entry = key + " = " + (beneath ? relative : calibration).string();

  // Every earlier value of the key goes (the last one read would count); the new one ends the
  // last [calibrations] section, or a new section ends the file.
  std::vector<bool> drop(lines.size(), false);
  int insert_after = -1;  // 1-based line
  for (const Section* sec : doc.sectionsOfType("calibrations")) {
    insert_after = sec->line;
    for (const KeyValue& kv : sec->entries) {
      if (kv.key == key) drop[static_cast<size_t>(kv.line - 1)] = true;
      else insert_after = std::max(insert_after, kv.line);
    }
  }
  std::string edited;
  if (insert_after < 0) {
    for (const std::string& l : lines) edited += l + "\n";
    edited += "\n[calibrations]\n" + entry + "\n";
  } else {
    for (size_t i = 0; i < lines.size(); ++i) {
      if (!drop[i]) edited += lines[i] + "\n";
      if (static_cast<int>(i + 1) == insert_after) edited += entry + "\n";
    }
  }
  // Judged where it will be read from (relative paths), before the lab file is replaced.
  const std::string check = (folder / (".gazelab-check-" + fs::path(into).filename().string())).string();
  struct RemovedAtExit {
    std::string path;
    ~RemovedAtExit() {
      std::error_code ec;
      fs::remove(path, ec);
    }
  } removed{check};
  writeTextFile(check, edited);
  auto named = [&](std::vector<FileIssue> issues) {
    for (FileIssue& p : issues)
      if (p.file == check) p.file = into;
    return FileError(std::move(issues));
  };
  LabConfig edited_lab;
  try {
    edited_lab = LabConfig::load(check);
  } catch (const FileError& e) {
    throw named(e.issues());
  }
  if (std::vector<FileIssue> problems = labCalibrationProblems(edited_lab); !problems.empty()) throw named(std::move(problems));
  writeTextFile(into, edited);
}

RgbdCalibration LabCalibrations::kinectModels(const KinectConfig& nominal) const { return rgbd ? *rgbd : nominalRgbdCalibration(nominal); }

Pose LabCalibrations::kinectPose(const KinectConfig& nominal) const {
  return robot_marker ? Pose(robot_marker->camera_from_base.inverse()) : cameraLookAt(nominal.position, nominal.look_at);
}

ActiveHeadCalibration LabCalibrations::activeHead(const ActiveHeadConfig& nominal) const {
  ActiveHeadCalibration c = ActiveHeadCalibration::nominal(nominal);
  for (int k = 0; k < 2; ++k)
    if (zoom[k]) {
      c.lens[k] = zoom[k]->lens;
      c.focus_table[k] = zoom[k]->focus_table;
    }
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
