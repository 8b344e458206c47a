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
  std::vector<cv::Mat> disparity;  // the raw disparity grabbed with each view
  std::vector<PlanarView> ir;      // the board in the IR image at the same pose (empty where not found)
  CameraModel truth;
  cv::Size size;
  KinectTruth kinect;
  LabConfig lab;
};
// with_ir: also render the IR image at each pose and find the board there. lab_file: another
// lab than the default (resources/labs/kinect-high-res.lab: 1280x1024 colour, a real
// Kinect's correlated disparity noise and missing readings).
SimBoardViews simulatedKinectBoardViews(std::uint64_t seed, int count, bool with_ir = false, const std::string& lab_file = {});

// The same board (9x6, 40 mm) at 0.9-1.4 m in front of the simulated active head, above the
// table, seen by both of its cameras at zoom 0.1 and the given vergence (the left camera's
// joint angle; the right one's is its negative), kept when both cameras find it.
struct SimStereoViews {
  std::vector<PlanarView> left, right;
  CameraModel left_truth, right_truth;
  Pose right_from_left_truth = Pose::Identity();
  cv::Size size;
};
SimStereoViews simulatedHeadStereoViews(std::uint64_t seed, int count, double vergence_rad);

}  // namespace gazelab::testing
