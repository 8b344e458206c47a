#include "calibration_test_data.h"

#include <filesystem>

#include "devices/samples.h"
#include "devices/rgbd_camera.h"
#include "sim/sim_lab_internal.h"
#include "util/random.h"

namespace gazelab::testing {

std::string openCvSampleFolder() {
  const std::string dir = OPENCV_SAMPLES_DIR;
  return std::filesystem::exists(dir + "/left01.jpg") ? dir : std::string();
}

std::vector<PlanarView> planarViews(const std::vector<BoardView>& views, const BoardSpec& board) {
  std::vector<PlanarView> out;
  for (const auto& v : views) out.push_back({board.objectPoints(), v.corners});
  return out;
}

SimBoardViews simulatedKinectBoardViews(std::uint64_t seed, int count, bool with_ir, const std::string& lab_file) {
  const LabConfig lab = LabConfig::load(lab_file.empty() ? defaultLabFilePath() : lab_file);
  SimLab sim(lab, seed);
  SimBoardViews out;
  out.lab = lab;
  out.kinect = sim.kinectTruth();
  out.truth = sim.kinectTruth().color;
  out.size = cv::Size(out.truth.width, out.truth.height);
  BoardSpec spec;  // 9x6 inner corners of 40 mm squares: a board that reaches the image's corners
  spec.square = 0.04;
  Random rng(seed * 7919 + 1);
  const Pose cam = sim.kinectColorPose();
  for (int attempt = 0; static_cast<int>(out.views.size()) < count && attempt < 8 * count; ++attempt) {
    BoardPlacement board;
    board.square = spec.square;
    const double z = rng.uniform(0.55, 1.0);
    const double x = rng.uniform(-0.3, 0.3) * z, y = rng.uniform(-0.22, 0.22) * z;  // board centre across the image
    const Eigen::Vector3d tilt(deg2rad(rng.uniform(-40, 40)), deg2rad(rng.uniform(-40, 40)), deg2rad(rng.uniform(-20, 20)));
    board.pose = cam * poseFromXyzRpy({x, y, z}, tilt) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
    sim.setBoard(board);
    const RgbdFrame f = *sim.kinect().grab();
    if (auto corners = detectBoard(f.color, spec)) {
      out.views.push_back({spec.objectPoints(), *corners});
      out.disparity.push_back(f.disparity.clone());
      auto ir = with_ir ? detectBoard(sim.renderKinectIr(), spec) : std::nullopt;
      out.ir.push_back(ir ? PlanarView{spec.objectPoints(), *ir} : PlanarView{});
    }
  }
  return out;
}

SimStereoViews simulatedHeadStereoViews(std::uint64_t seed, int count, double vergence_rad) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, seed);
  sim.setFreeViewing(false);
  sim.headSim().q = {0, 0, vergence_rad, -vergence_rad};
  sim.headSim().zoom = {0.1, 0.1};  // wide: the board clears the table's objects
  const double focus = lab.active_head.focusFor(0.1, 1.2);  // focused on the boards' span
  sim.headSim().focus = {focus, focus};
  SimStereoViews out;
  out.left_truth = sim.activeHeadCameraModel(0);
  out.right_truth = sim.activeHeadCameraModel(1);
  out.size = cv::Size(out.left_truth.width, out.left_truth.height);
  out.right_from_left_truth = sim.activeHeadCameraPose(1).inverse() * sim.activeHeadCameraPose(0);
  BoardSpec spec;
  spec.square = 0.04;
  // A frame between the cameras looking along the head's zero direction (OpenCV axes).
  const ActiveHeadConfig& hc = lab.active_head;
  const Pose ahead = poseFromXyzRpy(hc.position, {0, 0, hc.yaw}) * bodyFromOptical();
  Random rng(seed * 104729 + 3);
  for (int attempt = 0; static_cast<int>(out.left.size()) < count && attempt < 8 * count; ++attempt) {
    BoardPlacement board;
    board.square = spec.square;
    const double z = rng.uniform(0.7, 2.0);
    const Eigen::Vector3d tilt(deg2rad(rng.uniform(-35, 35)), deg2rad(rng.uniform(-35, 35)), deg2rad(rng.uniform(-20, 20)));
    board.pose = ahead * poseFromXyzRpy({rng.uniform(-0.12, 0.12) * z, rng.uniform(-0.24, -0.08) * z, z}, tilt) *
                 poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
    sim.setBoard(board);
    ImageFrame l, r;
    sim.renderHeadCamera(0, l);
    sim.renderHeadCamera(1, r);
    auto cl = detectBoard(l.image, spec), cr = detectBoard(r.image, spec);
    if (!cl || !cr) continue;
    out.left.push_back({spec.objectPoints(), *cl});
    out.right.push_back({spec.objectPoints(), *cr});
  }
  return out;
}

}  // namespace gazelab::testing
