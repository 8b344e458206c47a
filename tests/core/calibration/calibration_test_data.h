#pragma once
// Views for the calibration tests: OpenCV's real sample images (Debian's opencv-doc) and
// boards posed in front of the simulated lab's Kinect.
#include <string>
#include <vector>

#include "calibration/board.h"
#include "calibration/camera_calibration.h"
#include "sim/sim_lab.h"

namespace gazelab::testing {

// Folder of OpenCV's samples (left01..left14.jpg, left_intrinsics.yml), or "" when absent.
std::string openCvSampleFolder();

std::vector<PlanarView> planarViews(const std::vector<BoardView>& views, const BoardSpec& board);

// `count` boards of 9x6 inner corners, 40 mm squares, posed at 0.55-1.0 m in front of the
// simulated Kinect's colour camera across its image with tilts up to 40 degrees, detected in
// its images.
struct SimBoardViews {
  std::vector<PlanarView> views;
  CameraModel truth;
  cv::Size size;
};
SimBoardViews simulatedKinectBoardViews(std::uint64_t seed, int count);

}  // namespace gazelab::testing
