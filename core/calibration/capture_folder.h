#pragma once
// Calibration captures on disk: the folders the headless calibrations read and that the
// wizards and `gazelab-cli sim capture` write (docs/calibration.md, "Capture folders").
//   camera        DIR/*.png                          one camera's board images
//   stereo        DIR/left/NAME, DIR/right/NAME      the pair at the same instants, paired by name
//   rgbd          DIR/color/NAME, DIR/disparity/NAME raw 11-bit disparity (16-bit PNG or PGM, also
//                 [DIR/ir/NAME]                      fakenect's little-endian d-*.pgm), optional IR
//   zoom          DIR/settings.csv                   zoom,focus,folder: a camera capture per lens setting
//                 [DIR/focus_sweeps.csv]             distance,zoom,focus,sharpness: the focus sweeps
//                                                    of the table the settings' focus came from
//   robot-marker  DIR/poses.csv + DIR/NAME           image,x,y,z,qw,qx,qy,qz: the hand's pose in the
//                                                    robot's base (forward kinematics) at each image
// Files are paired by name without extension (view_003.png with view_003.pgm); the stereo
// pair's images by the number in their names (left01.jpg with right01.jpg).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calibration/board.h"
#include "calibration/focus_table.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/robot_marker.h"

namespace gazelab {

// Raw Kinect disparity: CV_16UC1 with values 0..2047. Reads 16-bit PNG and PGM (big-endian as
// the PGM standard says, or little-endian as fakenect writes; the one whose values fit 11 bits).
// Throws FileError naming the file for an unreadable file, another bit depth or channel count,
// values beyond 11 bits, or (with `expected` set) another size.
cv::Mat readDisparityImage(const std::string& path, cv::Size expected = {});

// Writes an image (colour, grey or 16-bit disparity; the format from the extension) under a
// temporary name and renames it: a failed write leaves nothing. Throws FileError.
void writeImageFile(const std::string& path, const cv::Mat& image);

struct StereoFolderViews {
  cv::Size image_size;
  std::vector<std::string> names;       // pairs in which both images show the board
  std::vector<PlanarView> left, right;
  std::vector<std::string> rejected;    // "FILE: reason"
};
// The pair's images in two folders (or one, told apart by the patterns, as OpenCV's samples
// left01.jpg, right01.jpg), paired by the number in their names (by the name without one).
StereoFolderViews loadStereoViews(const std::string& left_dir, const std::string& left_pattern, const std::string& right_dir,
                                  const std::string& right_pattern, const BoardSpec& board, int refine_half_window = 0);

struct RgbdFolderViews {
  cv::Size color_size;
  std::vector<std::string> names;
  std::vector<RgbdView> views;          // with IR corners where DIR/ir holds the same name with the board
  std::vector<std::string> rejected;
};
// Throws FileError for a missing color or disparity folder and for disparity images that are
// not raw 11-bit disparity of `depth_size` (each named).
RgbdFolderViews loadRgbdViews(const std::string& dir, const BoardSpec& board, cv::Size depth_size);

struct RobotMarkerFolder {
  cv::Size image_size;
  std::vector<std::string> names;
  std::vector<RobotMarkerSample> samples;
  std::vector<std::string> rejected;
};
// Throws FileError naming poses.csv and the line for a missing column, a value that is not a
// number, a rotation that is not a unit quaternion or an image not in the folder. A small
// marker is hard to find in a whole image: where it is not found, `search` (when given) may
// say where to look from the hand's pose (a first calibration's prediction).
RobotMarkerFolder loadRobotMarkerCapture(const std::string& dir, const BoardSpec& marker,
                                          const std::function<std::optional<cv::Rect>(const Pose&)>& search = {});
// The header and one row of poses.csv.
std::string robotMarkerPosesHeader();
std::string robotMarkerPoseRow(const std::string& image, const Pose& base_from_hand);

struct ZoomSetting {
  double zoom = 0, focus = 0;
  std::string folder;  // absolute, resolved against DIR
};
// Throws FileError naming settings.csv and the line for a missing column, a value outside 0..1
// or a folder that does not exist.
std::vector<ZoomSetting> loadZoomSettings(const std::string& dir);

// DIR/focus_sweeps.csv: one row per image of a sweep, a sweep's rows together and in increasing
// focus. Nothing when the file is absent. Throws FileError naming the line and column for a
// value outside its range, distances that differ, a focus out of order or a sweep of fewer
// than 3 rows.
struct FocusSweeps {
  double distance = 0;
  std::vector<FocusSweep> sweeps;
};
std::optional<FocusSweeps> loadFocusSweeps(const std::string& dir);


}  // namespace gazelab
