#pragma once
// Camera calibration files: OpenCV FileStorage YAML with the keys OpenCV's own calibration
// samples write (image_width, image_height, camera_matrix, distortion_coefficients,
// avg_reprojection_error, per_view_reprojection_errors), and ROS camera_info YAML export.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/focus_table.h"
#include "camera/camera_model.h"
#include "config/lab_config.h"

namespace cv {
class FileStorage;
}

namespace gazelab {

struct CameraCalibration;
struct StereoCalibration;
struct RgbdCalibration;
struct SplitHalfCheck;
struct RobotMarkerCalibration;
struct ZoomLensFit;
struct ZoomCalibrationSample;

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
// OpenCV YAML written atomically: `write` fills the file after its calibration_time; a failed
// write leaves no file. Throws FileError naming the path.
void writeCalibrationYaml(const std::string& path, const std::function<void(cv::FileStorage&)>& write);
// A camera under the camera file's keys, each prefixed (e.g. "depth_"): image_width,
// image_height, camera_matrix, distortion_coefficients (k1 k2 p1 p2 k3).
void writeCameraFields(cv::FileStorage& fs, const std::string& prefix, const CameraModel& camera);
// A stereo pair under the keys of OpenCV's stereo_calib sample (M1 D1 M2 D2 R T), and the head's
// vergence_reference_rad (left, right) when known.
void saveStereoCalibration(const std::string& path, const StereoCalibration& calibration, const CalibrationFileNotes& notes);
// Herrera's RGB-D calibration: the colour camera under the camera file's keys (so that
// loadCameraCalibration reads it), depth_camera_matrix, R T (depth to colour), the disparity
// model and its per-pixel distortion, every fitted parameter's standard deviation, the rounds'
// joint costs and why they stopped, and (when given) the split-half check's table.
void saveRgbdCalibration(const std::string& path, const RgbdCalibration& calibration, const CalibrationFileNotes& notes,
                         const SplitHalfCheck* split_half = nullptr);
// Eq. 1's coefficients per intrinsic, the fit's residuals and the samples it was fitted to; with
// the focus table the settings' focus came from, its distance, line and sweeps' sharpest focus
// (-1 where a sweep found no peak).
void saveZoomLensFit(const std::string& path, const ZoomLensFit& fit, const std::vector<ZoomCalibrationSample>& samples,
                     const std::optional<FocusTable>& focus_table = std::nullopt);
void saveRobotMarkerCalibration(const std::string& path, const RobotMarkerCalibration& calibration, const CalibrationFileNotes& notes);
// The loaders read and validate every field; each throws FileError listing every problem with
// its field, and returns nothing half-read. Errors the file does not carry read as -1.
CameraFile loadCameraCalibration(const std::string& path);
StereoCalibration loadStereoCalibration(const std::string& path);
// Also what loadCameraCalibration reads of an RGB-D file: its colour camera.
RgbdCalibration loadRgbdCalibration(const std::string& path);
struct ZoomLensFile {
  ZoomLens lens;
  std::optional<FocusTable> focus_table;
};
ZoomLensFile loadZoomLensFit(const std::string& path);
RobotMarkerCalibration loadRobotMarkerCalibration(const std::string& path);
// ROS camera_info YAML (camera_calibration_parsers' format, plumb_bob model), atomically.
void exportRosCameraInfo(const std::string& path, const CameraModel& camera, const std::string& camera_name);

}  // namespace gazelab
