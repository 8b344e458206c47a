// gazelab-cli calibrate: the calibrations, headless, from image folders.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "calibration/board.h"
#include "calibration/calibration_file.h"
#include "calibration/camera_calibration.h"
#include "cli/cli_args.h"

namespace gazelab::cli {

namespace {

const char* kCalibrateUsage =
    "usage: gazelab-cli calibrate KIND [options]     gazelab-cli calibrate KIND --help\n"
    "\n"
    "kinds:\n"
    "  camera   intrinsics and lens distortion of one camera from chessboard images (Zhang)\n";

int calibrateCameraVerb(const Args& a) {
  if (a.has("help")) {
    std::puts(
        "usage: gazelab-cli calibrate camera --images DIR --board COLSxROWS --square METRES --out FILE.yaml\n"
        "                                    [--pattern GLOB] [--fix-aspect] [--zero-tangent] [--fix-k3]\n"
        "                                    [--subpix-window N] [--ros FILE.yaml] [--camera-name NAME]\n"
        "  finds the board (inner corners, e.g. 9x6) in every image of DIR whose name matches GLOB\n"
        "  (default *), fits fx, fy, cx, cy, k1, k2, p1, p2, k3 and every view's pose (Zhang's closed\n"
        "  form, then maximum likelihood in Ceres), prints the RMS, each parameter's standard\n"
        "  deviation and each view's error, and writes OpenCV FileStorage YAML to FILE (and ROS\n"
        "  camera_info YAML with --ros). --fix-aspect holds fx = fy; --subpix-window sets the\n"
        "  corner refinement's half window in pixels (default: from the corner spacing, at most 11).\n"
        "  Nothing is written when the calibration fails.");
    return 0;
  }
  for (const char* key : {"images", "out"})
    if (!a.has(key)) throw std::runtime_error(std::string("calibrate camera: --") + key + " is required (see --help)");
  BoardSpec board;
  try {
    board = BoardSpec::parse(a.get("board", "9x6"), number(a, "square", 0.025));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("calibrate camera: ") + e.what());
  }
  const FolderViews folder = loadBoardViews(a.get("images"), board, a.get("pattern", "*"), static_cast<int>(number(a, "subpix-window", 0)));
  std::printf("images       %s: %zu with the %s board, %zu without\n", a.get("images").c_str(), folder.views.size(),
              board.sizeText().c_str(), folder.rejected.size());
  for (const auto& r : folder.rejected) std::printf("  skipped    %s\n", r.c_str());

  CameraCalibrationOptions options;
  options.fix_aspect_ratio = a.has("fix-aspect");
  options.zero_tangential_distortion = a.has("zero-tangent");
  options.fix_k3 = a.has("fix-k3");
  std::vector<PlanarView> views;
  for (const auto& v : folder.views) views.push_back({board.objectPoints(), v.corners});
  CameraCalibration c;
  try {
    c = calibrateCamera(views, folder.image_size, options);
  } catch (const CalibrationError& e) {
    std::fprintf(stderr, "gazelab-cli: calibrate camera: %s\n  nothing was written.\n", e.what());
    return 1;
  }
  const CameraModel& m = c.camera;
  std::printf("RMS          %.4f px over %zu views\n", c.rms, views.size());
  std::printf("fx, fy       %.3f +- %.3f, %.3f +- %.3f px\n", m.fx, c.stddev[0], m.fy, c.stddev[1]);
  std::printf("cx, cy       %.3f +- %.3f, %.3f +- %.3f px\n", m.cx, c.stddev[2], m.cy, c.stddev[3]);
  std::printf("k1 k2 k3     %.5f +- %.5f, %.5f +- %.5f, %.5f +- %.5f\n", m.k1, c.stddev[4], m.k2, c.stddev[5], m.k3, c.stddev[8]);
  std::printf("p1 p2        %.6f +- %.6f, %.6f +- %.6f\n", m.p1, c.stddev[6], m.p2, c.stddev[7]);
  std::printf("per view     RMS px\n");
  for (size_t i = 0; i < views.size(); ++i)
    std::printf("  %-40s %.3f\n", std::filesystem::path(folder.views[i].source).filename().c_str(), c.per_view_rms[i]);

  CalibrationFileNotes notes;
  notes.board = board.sizeText() + ", " + std::to_string(board.square) + " m";
  for (const char* flag : {"fix-aspect", "zero-tangent", "fix-k3"})
    if (a.has(flag)) notes.flags += std::string(notes.flags.empty() ? "" : " ") + flag;
  for (const auto& v : folder.views) notes.views.push_back(std::filesystem::path(v.source).filename().string());
  saveCameraCalibration(a.get("out"), c, notes);
  std::printf("wrote        %s\n", a.get("out").c_str());
  if (a.has("ros")) {
    exportRosCameraInfo(a.get("ros"), m, a.get("camera-name", "camera"));
    std::printf("wrote        %s (ROS camera_info)\n", a.get("ros").c_str());
  }
  return 0;
}

}  // namespace

int cmdCalibrate(const Args& a) {
  if (a.positional.empty()) {
    std::fputs(kCalibrateUsage, a.has("help") ? stdout : stderr);
    return a.has("help") ? 0 : 2;
  }
  const std::string kind = a.positional[0];
  if (kind == "camera") return calibrateCameraVerb(a);
  std::fprintf(stderr, "gazelab-cli: calibrate: unknown kind '%s'\n\n%s", kind.c_str(), kCalibrateUsage);
  return 2;
}

}  // namespace gazelab::cli
