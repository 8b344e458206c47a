#include "calibration_test_data.h"

#include <filesystem>

#include "devices/rgbd_camera.h"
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

SimBoardViews simulatedKinectBoardViews(std::uint64_t seed, int count) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, seed);
  SimBoardViews out;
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
    if (auto corners = detectBoard(f.color, spec)) out.views.push_back({spec.objectPoints(), *corners});
  }
  return out;
}

}  // namespace gazelab::testing
