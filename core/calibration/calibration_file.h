#pragma once
// Camera calibration files: OpenCV FileStorage YAML with the keys OpenCV's own calibration
// samples write (image_width, image_height, camera_matrix, distortion_coefficients,
// avg_reprojection_error, per_view_reprojection_errors), and ROS camera_info YAML export.
#include <string>
#include <vector>

#include "camera/camera_model.h"

namespace gazelab {

struct CameraCalibration;

struct CameraFile {
  CameraModel camera;
  double avg_reprojection_error = -1;         // -1 when the file has none
  std::vector<double> per_view_reprojection_errors;
};

struct CalibrationFileNotes {
  std::string board;        // "9x6, 0.025 m"
  std::string flags;        // "fix_aspect_ratio" ...
  std::vector<std::string> views;  // image names, in the order of per_view_reprojection_errors
};

// Writes atomically (a temporary file renamed into place): a failed write leaves no file.
void saveCameraCalibration(const std::string& path, const CameraCalibration& calibration, const CalibrationFileNotes& notes);
// Reads and validates every field; throws FileError listing each problem with its field.
CameraFile loadCameraCalibration(const std::string& path);
// ROS camera_info YAML (camera_calibration_parsers' format, plumb_bob model), atomically.
void exportRosCameraInfo(const std::string& path, const CameraModel& camera, const std::string& camera_name);

}  // namespace gazelab
