#pragma once
// The calibration files a lab file names in [calibrations] (RGB-D, robot-marker, stereo with its
// vergence reference, each head camera's zoom lens with its focus table), loaded with the
// loaders of calibration/calibration_file.h. A file that does not load is refused as a
// FileError naming the lab file, the key's line and the key, with the loader's own message.
#include <optional>
#include <vector>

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
};

// Every problem found, one per file (empty when all load).
std::vector<FileIssue> labCalibrationProblems(const LabConfig& lab);
// Throws FileError with every problem found.
LabCalibrations loadLabCalibrations(const LabConfig& lab);

}  // namespace gazelab
