#pragma once
// The calibration files a lab file names in [calibrations] (RGB-D, robot-marker, stereo with its
// vergence reference, each head camera's zoom lens with its focus table), loaded with the
// loaders of calibration/calibration_file.h, and what the estimators take of them: the
// calibrated value where the lab has one, else the lab file's nominal value. A file that does
// not load is refused as a FileError naming the lab file, the key's line and the key, with the
// loader's own message. A session keeps copies of the files it was recorded with, under
// calibration/ (docs/session-format.md), which tracking and evaluation read.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/active_head_calibration.h"
#include "calibration/calibration_file.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/robot_marker.h"
#include "calibration/stereo_calibration.h"
#include "config/key_value_file.h"
#include "config/lab_config.h"

namespace gazelab {

struct LabCalibrations {
  std::optional<RgbdCalibration> rgbd;
  std::optional<RobotMarkerCalibration> robot_marker;
  std::optional<StereoCalibration> stereo;
  std::optional<ZoomLensFile> zoom[2];  // left, right

  // The Kinect's colour, depth and disparity models: the RGB-D calibration's, or nominal.
  RgbdCalibration kinectModels(const KinectConfig& nominal) const;
  // The Kinect colour camera's pose in the lab (the robot's base frame): the robot-marker
  // calibration's, or the lab file's position and look_at.
  Pose kinectPose(const KinectConfig& nominal) const;
  // Each head camera's lens (its zoom fit's, or the lab file's) and the stereo pair's extrinsics
  // at any vergence (the stereo file's, moved by Eq. 3-5; the intrinsics the stereo file holds are
  // those of one zoom setting, and are not used).
  ActiveHeadCalibration activeHead(const ActiveHeadConfig& nominal) const;
};

// Every problem found, one per file (empty when all load).
std::vector<FileIssue> labCalibrationProblems(const LabConfig& lab);
// Throws FileError with every problem found.
LabCalibrations loadLabCalibrations(const LabConfig& lab);

// A session's copies: SESSION/calibration/{rgbd,robot_marker,stereo,zoom_left,zoom_right}.yaml,
// those present. Writing copies every file the lab names there, through the session's writer
// (`write(relative path, text)`).
LabCalibrationFiles sessionCalibrationFiles(const std::string& session_dir);
void copyLabCalibrations(const LabConfig& lab, const std::function<void(const std::string&, const std::string&)>& write);
// Loads `files` (a session's), each refusal naming `owner` (the session folder) and the file.
LabCalibrations loadCalibrationFiles(const LabCalibrationFiles& files, const std::string& owner);

// A wizard's result put into a lab file: `lab_file` with [calibrations] `key` (rgbd, robot_marker,
// stereo, zoom_left, zoom_right) set to `calibration_file`, every other line kept as it was,
// written to `into` (the lab file itself, or a new lab file: a copy of a lab the program ships).
// The path is written relative to the written file's folder when the calibration lies beneath
// it. Written atomically, and only once the edited lab loads with every calibration it names;
// otherwise refused as a FileError naming the problem, with nothing written.
void putLabCalibration(const std::string& lab_file, const std::string& key, const std::string& calibration_file, const std::string& into);

}  // namespace gazelab
