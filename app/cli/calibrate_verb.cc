// gazelab-cli calibrate: the calibrations, headless, from capture folders
// (calibration/capture_folder.h; `gazelab-cli sim capture` records them on the simulated lab).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "calibration/board.h"
#include "calibration/calibration_file.h"
#include "calibration/camera_calibration.h"
#include "calibration/capture_folder.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/rgbd_calibration_check.h"
#include "calibration/robot_marker.h"
#include "calibration/robot_marker_poses.h"
#include "calibration/stereo_calibration.h"
#include "calibration/zoom_lens_fit.h"
#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "cli/progress_line.h"

namespace gazelab::cli {

namespace {

namespace fs = std::filesystem;

const char* kCalibrateUsage =
    "usage: gazelab-cli calibrate KIND [options]     gazelab-cli calibrate KIND --help\n"
    "\n"
    "kinds:\n"
    "  camera        intrinsics and lens distortion of one camera from chessboard images (Zhang)\n"
    "  stereo        the relative pose of two cameras (the active head's pair) from board images taken together\n"
    "  rgbd          the Kinect's colour and depth cameras, disparity model and its distortion (Herrera)\n"
    "  zoom          zoom-lens tables: every intrinsic as Eq. 1 of zoom and focus, from captures at lens settings\n"
    "  robot-marker  the robot base's pose in a camera and the marker's mount on the hand\n"
    "\n"
    "Every kind reads a capture folder (docs/calibration.md); `gazelab-cli sim capture KIND` records one on\n"
    "the simulated lab. When a calibration fails, nothing is written.\n";

void require(const Args& a, const std::string& kind, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (!a.has(key)) throw std::runtime_error("calibrate " + kind + ": --" + key + " is required (see --help)");
}

BoardSpec boardOption(const Args& a, const std::string& kind, const char* size, double square, bool square_allowed = false) {
  try {
    return BoardSpec::parse(a.get("board", size), number(a, "square", square), square_allowed);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("calibrate " + kind + ": " + e.what());
  }
}

void printRejected(const std::vector<std::string>& rejected) {
  for (const auto& r : rejected) std::printf("  skipped    %s\n", r.c_str());
}

int failed(const std::string& kind, const std::exception& e) {
  std::fprintf(stderr, "gazelab-cli: calibrate %s: %s%s\n  nothing was written.\n", kind.c_str(), e.what(),
               interrupted() ? (" (" + interruptReason() + ")").c_str() : "");
  return exitStatusAfterInterrupt(1);
}

void printCamera(const char* label, const CameraModel& m) {
  std::printf("%-12s fx %.3f fy %.3f cx %.3f cy %.3f  k1 %.5f k2 %.5f p1 %.6f p2 %.6f k3 %.5f\n", label, m.fx, m.fy, m.cx, m.cy, m.k1,
              m.k2, m.p1, m.p2, m.k3);
}

void printPose(const char* label, const Pose& p) {
  const Eigen::AngleAxisd aa(p.linear());
  std::printf("%-12s rotation %.4f deg about (%.4f %.4f %.4f), translation (%.5f %.5f %.5f) m\n", label, rad2deg(aa.angle()), aa.axis().x(),
              aa.axis().y(), aa.axis().z(), p.translation().x(), p.translation().y(), p.translation().z());
}

std::vector<std::string> names(const std::vector<BoardView>& views) {
  std::vector<std::string> out;
  for (const auto& v : views) out.push_back(fs::path(v.source).filename().string());
  return out;
}

CalibrationFileNotes notesFor(const BoardSpec& board, std::vector<std::string> views, std::string flags = {}) {
  CalibrationFileNotes n;
  n.board = board.sizeText() + ", " + std::to_string(board.square) + " m";
  n.views = std::move(views);
  n.flags = std::move(flags);
  return n;
}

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
  require(a, "camera", {"images", "out"});
  const BoardSpec board = boardOption(a, "camera", "9x6", 0.025);
  const FolderViews folder = loadBoardViews(a.get("images"), board, a.get("pattern", "*"), static_cast<int>(number(a, "subpix-window", 0)));
  std::printf("images       %s: %zu with the %s board, %zu without\n", a.get("images").c_str(), folder.views.size(),
              board.sizeText().c_str(), folder.rejected.size());
  printRejected(folder.rejected);

  CameraCalibrationOptions options;
  options.progress = [](int, double) { return !interrupted(); };
  options.fix_aspect_ratio = a.has("fix-aspect");
  options.zero_tangential_distortion = a.has("zero-tangent");
  options.fix_k3 = a.has("fix-k3");
  std::vector<PlanarView> views;
  for (const auto& v : folder.views) views.push_back({board.objectPoints(), v.corners});
  CameraCalibration c;
  try {
    c = calibrateCamera(views, folder.image_size, options);
  } catch (const CalibrationError& e) {
    return failed("camera", e);
  }
  const CameraModel& m = c.camera;
  std::printf("RMS          %.4f px over %zu views\n", c.rms, views.size());
  std::printf("fx, fy       %.3f +- %.3f, %.3f +- %.3f px\n", m.fx, c.stddev[0], m.fy, c.stddev[1]);
  std::printf("cx, cy       %.3f +- %.3f, %.3f +- %.3f px\n", m.cx, c.stddev[2], m.cy, c.stddev[3]);
  std::printf("k1 k2 k3     %.5f +- %.5f, %.5f +- %.5f, %.5f +- %.5f\n", m.k1, c.stddev[4], m.k2, c.stddev[5], m.k3, c.stddev[8]);
  std::printf("p1 p2        %.6f +- %.6f, %.6f +- %.6f\n", m.p1, c.stddev[6], m.p2, c.stddev[7]);
  std::printf("per view     RMS px\n");
  for (size_t i = 0; i < views.size(); ++i)
    std::printf("  %-40s %.3f\n", fs::path(folder.views[i].source).filename().c_str(), c.per_view_rms[i]);

  std::string flags;
  for (const char* flag : {"fix-aspect", "zero-tangent", "fix-k3"})
    if (a.has(flag)) flags += std::string(flags.empty() ? "" : " ") + flag;
  saveCameraCalibration(a.get("out"), c, notesFor(board, names(folder.views), flags));
  std::printf("wrote        %s\n", a.get("out").c_str());
  if (a.has("ros")) {
    exportRosCameraInfo(a.get("ros"), m, a.get("camera-name", "camera"));
    std::printf("wrote        %s (ROS camera_info)\n", a.get("ros").c_str());
  }
  return 0;
}

int calibrateStereoVerb(const Args& a) {
  if (a.has("help")) {
    std::puts(
        "usage: gazelab-cli calibrate stereo --images DIR --board COLSxROWS --square METRES --out FILE.yaml\n"
        "                                    [--left-pattern GLOB --right-pattern GLOB]\n"
        "                                    [--left CAMERA.yaml --right CAMERA.yaml] [--fix-intrinsics]\n"
        "                                    [--vergence-deg LEFT,RIGHT]\n"
        "  DIR/left and DIR/right hold the two cameras' images of the board at the same instants,\n"
        "  paired by the number in their names; with the patterns, DIR holds both (OpenCV's samples:\n"
        "  --left-pattern 'left*.jpg' --right-pattern 'right*.jpg'). Each camera starts from its file (--left, --right, as `calibrate camera`\n"
        "  writes them) or, without them, from its own calibration on these images; the left-to-right\n"
        "  pose, every instant's board pose and (unless --fix-intrinsics) both cameras' intrinsics are\n"
        "  then refined together. Writes OpenCV stereo_calib's keys: M1 D1 M2 D2 R T (x_right = R x_left + T).\n"
        "  --vergence-deg: the active head's vergence joint angles while the images were taken (what\n"
        "  `sim capture stereo` prints); the file keeps them, and a lab that names the file needs them to\n"
        "  move the pair's extrinsics with the vergence joints (Atienza & Zelinsky Eq. 3-5).");
    return 0;
  }
  require(a, "stereo", {"images", "out"});
  if (a.has("left") != a.has("right")) throw std::runtime_error("calibrate stereo: give both --left and --right, or neither");
  const BoardSpec board = boardOption(a, "stereo", "9x6", 0.025);
  if (a.has("left-pattern") != a.has("right-pattern"))
    throw std::runtime_error("calibrate stereo: give both --left-pattern and --right-pattern, or neither");
  std::optional<std::array<double, 2>> vergence;
  if (a.has("vergence-deg")) {
    double l = 0, r = 0;
    char end = 0;
    if (std::sscanf(a.get("vergence-deg").c_str(), "%lf,%lf%c", &l, &r, &end) != 2 || !std::isfinite(l) || !std::isfinite(r) ||
        std::abs(l) > 90 || std::abs(r) > 90)
      throw std::runtime_error("--vergence-deg: LEFT,RIGHT joint angles in degrees within +-90 are needed, not '" + a.get("vergence-deg") + "'");
    vergence = std::array<double, 2>{deg2rad(l), deg2rad(r)};
  }
  const std::string dir = a.get("images");
  const bool one_folder = a.has("left-pattern");
  const StereoFolderViews pairs =
      loadStereoViews(one_folder ? dir : (fs::path(dir) / "left").string(), a.get("left-pattern", "*"),
                      one_folder ? dir : (fs::path(dir) / "right").string(), a.get("right-pattern", "*"), board,
                      static_cast<int>(number(a, "subpix-window", 0)));
  std::printf("pairs        %s: %zu with the %s board in both images\n", a.get("images").c_str(), pairs.left.size(), board.sizeText().c_str());
  printRejected(pairs.rejected);
  try {
    CameraModel left, right;
    if (a.has("left")) {
      left = loadCameraCalibration(a.get("left")).camera;
      right = loadCameraCalibration(a.get("right")).camera;
    } else {
      left = calibrateCamera(pairs.left, pairs.image_size).camera;
      right = calibrateCamera(pairs.right, pairs.image_size).camera;
    }
    StereoCalibrationOptions options;
    options.refine_intrinsics = !a.has("fix-intrinsics");
    StereoCalibration s = calibrateStereo(pairs.left, pairs.right, left, right, options);
    s.vergence_reference = vergence;
    std::printf("RMS          %.4f px over %zu pairs (both images)\n", s.rms, pairs.left.size());
    printCamera("left", s.left_camera);
    printCamera("right", s.right_camera);
    printPose("right<-left", s.right_from_left);
    if (vergence) std::printf("vergence     %.3f %.3f deg (the reference of Eq. 3-5)\n", rad2deg((*vergence)[0]), rad2deg((*vergence)[1]));
    std::printf("baseline     %.2f mm; one sigma %.4f deg, %.3f mm\n", 1e3 * s.right_from_left.translation().norm(), s.rotation_sd_deg,
                1e3 * s.translation_sd_m);
    saveStereoCalibration(a.get("out"), s, notesFor(board, pairs.names, a.has("fix-intrinsics") ? "fix-intrinsics" : ""));
  } catch (const CalibrationError& e) {
    return failed("stereo", e);
  }
  std::printf("wrote        %s\n", a.get("out").c_str());
  return 0;
}

int calibrateRgbdVerb(const Args& a) {
  if (a.has("help")) {
    std::puts(
        "usage: gazelab-cli calibrate rgbd --images DIR --board COLSxROWS --square METRES --out FILE.yaml [--lab FILE] [--force]\n"
        "  DIR/color holds the colour images, DIR/disparity the raw 11-bit disparity of each (16-bit PNG\n"
        "  or PGM, fakenect's d-*.pgm too), paired by file name; DIR/ir may hold IR images (projector\n"
        "  covered) that also show the board. Starts from the lab file's factory values ([kinect]) and\n"
        "  fits Herrera's model: colour and depth intrinsics, z = 1/(c1 d + c0), the spatial distortion\n"
        "  Ddelta(u,v) exp(alpha0 - alpha1 d) and the depth-to-colour pose, each with its standard\n"
        "  deviation. Then calibrates the odd and the even views apart and compares them (split half).\n"
        "  A result a Kinect cannot have (depth fy/fx off 1 by more than 1%, a depth principal point\n"
        "  more than 40 px from the centre, a depth-to-colour rotation above 5 deg) is reported as\n"
        "  suspect with its likely cause and written only with --force. The file holds the colour\n"
        "  camera under the camera file's keys, depth_camera_matrix, R T (depth to colour), the model\n"
        "  and the standard deviations.");
    return 0;
  }
  require(a, "rgbd", {"images", "out"});
  const BoardSpec board = boardOption(a, "rgbd", "9x6", 0.025);
  const LabConfig lab = loadLab(a);
  const RgbdFolderViews folder = loadRgbdViews(a.get("images"), board, {lab.kinect.depth.width, lab.kinect.depth.height});
  size_t with_ir = 0;
  for (const auto& v : folder.views) with_ir += !v.ir.image.empty();
  std::printf("views        %s: %zu colour + disparity pairs with the %s board (%zu with IR corners)\n", a.get("images").c_str(),
              folder.views.size(), board.sizeText().c_str(), with_ir);
  printRejected(folder.rejected);
  RgbdCalibrationOptions o;
  o.depth_start = lab.kinect.depth;
  o.depth_to_color_start = poseFromXyzRpy(lab.kinect.depth_to_color_translation, {0, 0, 0});
  o.disparity_start = lab.kinect.disparity;
  ProgressLine progress("calibrating");
  o.progress = [&](int round, double cost) {
    char text[64];
    std::snprintf(text, sizeof text, "round %d, joint cost %.6g", round, cost);
    progress.update(static_cast<double>(round) / o.max_rounds, text);
    return !interrupted();
  };
  try {
    const RgbdCalibration r = calibrateRgbd(folder.views, folder.color_size, o);
    progress.finish();
    const RgbdUncertainty& sd = r.stddev;
    std::printf("rounds       %zu, %s (joint cost %.6g -> %.6g)\n", r.round_costs.size() - 1, r.stop_reason.c_str(), r.round_costs.front(),
                r.round_costs[static_cast<size_t>(r.best_round)]);
    std::printf("colour RMS   %.4f px%s\n", r.color_rms, with_ir ? "" : " (no IR corners: the depth intrinsics rest on the planes, its lens is held)");
    if (with_ir) std::printf("IR RMS       %.4f px\n", r.ir_rms);
    printCamera("colour", r.color);
    std::printf("depth fx, fy %.3f +- %.3f, %.3f +- %.3f px (fy/fx %.4f)\n", r.depth.fx, sd.depth_intrinsics[0], r.depth.fy, sd.depth_intrinsics[1],
                r.depth.fy / r.depth.fx);
    std::printf("depth cx, cy %.3f +- %.3f, %.3f +- %.3f px\n", r.depth.cx, sd.depth_intrinsics[2], r.depth.cy, sd.depth_intrinsics[3]);
    std::printf("depth lens   k1 %.5f k2 %.5f p1 %.6f p2 %.6f k3 %.5f (%s)\n", r.depth.k1, r.depth.k2, r.depth.p1, r.depth.p2, r.depth.k3,
                r.depth_distortion_fitted ? "fitted on the IR corners" : "held at the lab file's");
    printPose("colour<-depth", r.depth_to_color);
    std::printf("  sd         rotation (%.5f %.5f %.5f) deg, translation (%.3f %.3f %.3f) mm\n", rad2deg(sd.rotation[0]), rad2deg(sd.rotation[1]),
                rad2deg(sd.rotation[2]), 1e3 * sd.translation[0], 1e3 * sd.translation[1], 1e3 * sd.translation[2]);
    std::printf("disparity    c0 %.6f +- %.6f  c1 %.8f +- %.8f  alpha0 %.4f (held)  alpha1 %.6f +- %.6f\n", r.disparity.c0, sd.disparity[0],
                r.disparity.c1, sd.disparity[1], r.disparity.alpha0, r.disparity.alpha1, sd.alpha1);
    std::printf("residual     %.4f disparity units with Ddelta, %.4f without, over %zu samples\n", r.disparity_rms, r.disparity_rms_before,
                r.disparity_samples);
    std::printf("correlation  the residuals' spatial correlation inflates their variance %.2f times (1: white noise); the deviations count it\n",
                r.disparity_correlation);
    std::optional<SplitHalfCheck> halves;
    if (folder.views.size() >= 8) {
      std::fprintf(stderr, "split half: calibrating the odd and the even views apart...\n");
      RgbdCalibrationOptions stop_only = o;
      stop_only.progress = [](int, double) { return !interrupted(); };
      halves = splitHalfCheck(folder.views, folder.color_size, stop_only);
      std::printf("split half   %zu odd views against %zu even: %s\n", halves->odd_views, halves->even_views,
                  halves->agree() ? "every parameter agrees within 3 standard deviations" : "SOME PARAMETERS DISAGREE");
      std::printf("  %-14s %16s %12s %16s %12s %8s\n", "parameter", "odd", "sd", "even", "sd", "sigmas");
      for (const auto& row : halves->rows)
        std::printf("  %-14s %16.8g %12.4g %16.8g %12.4g %8.2f%s\n", (row.name + (row.unit.empty() ? "" : " (" + row.unit + ")")).c_str(), row.odd,
                    row.odd_sd, row.even, row.even_sd, row.sigmas(), row.agrees() ? "" : "  disagrees");
    } else {
      std::printf("split half   not run: %zu views (it needs 8)\n", folder.views.size());
    }
    const std::vector<std::string> suspicions = rgbdSuspicions(r);
    for (const auto& line : suspicions) std::printf("SUSPECT      %s\n", line.c_str());
    if (!suspicions.empty() && !a.has("force")) {
      std::fprintf(stderr, "gazelab-cli: calibrate rgbd: the calibration is suspect (above); %s was not written (--force writes it)\n",
                   a.get("out").c_str());
      return 1;
    }
    saveRgbdCalibration(a.get("out"), r, notesFor(board, folder.names, suspicions.empty() ? "" : "force"), halves ? &*halves : nullptr);
  } catch (const CalibrationError& e) {
    progress.finish();
    return failed("rgbd", e);
  }
  std::printf("wrote        %s\n", a.get("out").c_str());
  return 0;
}

int calibrateZoomVerb(const Args& a) {
  if (a.has("help")) {
    std::puts(
        "usage: gazelab-cli calibrate zoom --images DIR --board COLSxROWS --square METRES --out FILE.yaml\n"
        "  DIR/settings.csv lists the lens settings (columns zoom,focus,folder; zoom and focus in 0..1)\n"
        "  and, for each, a folder of board images taken at it. Each folder is calibrated (Zhang), then\n"
        "  every intrinsic is fitted as p = K0 + K1 z + K2 f + K3 z^2 + K4 f^2 + K5 z f (seed 000 Eq. 1).\n"
        "  Prints the fit's residuals and its leave-one-out prediction error of fx; needs 7 settings.\n"
        "  With DIR/focus_sweeps.csv (columns distance,zoom,focus,sharpness: a focus sweep per zoom of\n"
        "  an object at one distance), also fits Willson's focus-per-zoom table and saves it.");
    return 0;
  }
  require(a, "zoom", {"images", "out"});
  const BoardSpec board = boardOption(a, "zoom", "9x6", 0.025);
  const std::vector<ZoomSetting> settings = loadZoomSettings(a.get("images"));
  const std::optional<FocusSweeps> sweeps = loadFocusSweeps(a.get("images"));
  std::vector<ZoomCalibrationSample> samples;
  CameraCalibrationOptions options;
  options.zero_tangential_distortion = true;  // Eq. 1's lens model: radial distortion only
  try {
    std::optional<FocusTable> table;
    if (sweeps) {
      table = fitFocusTable(sweeps->distance, sweeps->sweeps);
      std::printf("focus table  for %.2f m: focus = %.4f %+.4f zoom, RMS %.4f about the line, from sweeps at", table->distance, table->a,
                  table->b, table->residual_rms);
      for (size_t i = 0; i < table->zoom.size(); ++i)
        std::printf(table->sharpest[i] ? " %.2f" : " (%.2f: no peak)", table->zoom[i]);
      std::printf("\n");
    }
    for (const ZoomSetting& s : settings) {
      const FolderViews f = loadBoardViews(s.folder, board);
      printRejected(f.rejected);
      std::vector<PlanarView> views;
      for (const auto& v : f.views) views.push_back({board.objectPoints(), v.corners});
      CameraCalibration c;
      try {
        c = calibrateCamera(views, f.image_size, options);
      } catch (const CalibrationError& e) {
        throw CalibrationError(s.folder + " (zoom " + std::to_string(s.zoom) + "): " + e.what());
      }
      std::printf("zoom %.3f focus %.3f  %2zu views  RMS %.3f px  fx %.2f fy %.2f ox %.2f oy %.2f\n", s.zoom, s.focus, views.size(), c.rms,
                  c.camera.fx, c.camera.fy, c.camera.cx, c.camera.cy);
      samples.push_back({s.zoom, s.focus, c.camera});
    }
    const ZoomLensFit fit = fitZoomLens(samples);
    std::printf("Eq. 1 fit    rank %d of 6; residual RMS fx %.3f fy %.3f ox %.3f oy %.3f px, k1 %.5f\n", fit.rank, fit.residual_rms[0],
                fit.residual_rms[1], fit.residual_rms[2], fit.residual_rms[3], fit.residual_rms[4]);
    std::printf("leave-one-out fx error: worst %.3f%% of fx\n", 100 * fit.leave_one_out_fx_max);
    saveZoomLensFit(a.get("out"), fit, samples, table);
  } catch (const CalibrationError& e) {
    return failed("zoom", e);
  }
  std::printf("wrote        %s\n", a.get("out").c_str());
  return 0;
}

int calibrateRobotMarkerVerb(const Args& a) {
  if (a.has("help")) {
    std::puts(
        "usage: gazelab-cli calibrate robot-marker --images DIR --camera CAMERA.yaml --board COLSxROWS --square METRES\n"
        "                                          --out FILE.yaml\n"
        "  DIR holds images of the marker (a small chessboard) on the robot's hand, and DIR/poses.csv\n"
        "  the hand's pose in the robot's base at each (columns image,x,y,z,qw,qx,qy,qz, from forward\n"
        "  kinematics). With the camera's intrinsics from CAMERA.yaml (a camera or rgbd file), fits the\n"
        "  base's pose in the camera and the marker's mount on the hand (seed 001 Eq. 60-65): a closed\n"
        "  form on the marker centres, then Ceres on the corners. A square marker (3x3) is allowed.");
    return 0;
  }
  require(a, "robot-marker", {"images", "camera", "out"});
  const BoardSpec marker = boardOption(a, "robot-marker", "3x3", 0.015, true);
  const CameraModel camera = loadCameraCalibration(a.get("camera")).camera;
  RobotMarkerFolder folder = loadRobotMarkerCapture(a.get("images"), marker);
  if (!folder.rejected.empty() && folder.samples.size() >= 6) {
    // A second look where a first fit on the poses found predicts the marker.
    try {
      const RobotMarkerCalibration first = calibrateRobotMarker(camera, marker, folder.samples);
      const size_t found = folder.samples.size();
      folder = loadRobotMarkerCapture(a.get("images"), marker, [&](const Pose& base_from_hand) -> std::optional<cv::Rect> {
        const Eigen::Vector3d c = first.camera_from_base * (base_from_hand * first.marker_centre_in_hand);
        const auto px = camera.project(c);
        if (!px) return std::nullopt;
        return markerSearchRegion({px->x(), px->y()}, {camera.width, camera.height});
      });
      std::printf("second look  %zu more poses where the first fit (%zu poses) predicts the marker\n", folder.samples.size() - found, found);
    } catch (const CalibrationError&) {
      // The full fit below says why.
    }
  }
  std::printf("poses        %s: %zu with the %s marker in view\n", a.get("images").c_str(), folder.samples.size(), marker.sizeText().c_str());
  printRejected(folder.rejected);
  if (folder.image_size != cv::Size(camera.width, camera.height))
    throw std::runtime_error(a.get("images") + ": images are " + std::to_string(folder.image_size.width) + "x" +
                             std::to_string(folder.image_size.height) + ", the camera file " + a.get("camera") + " is for " +
                             std::to_string(camera.width) + "x" + std::to_string(camera.height));
  try {
    const RobotMarkerCalibration r = calibrateRobotMarker(camera, marker, folder.samples);
    std::printf("RMS          %.4f px over %zu poses (closed form on the centres: %.2f mm)\n", r.rms, folder.samples.size(),
                1e3 * r.closed_form_position_rms);
    printPose("camera<-base", r.camera_from_base);
    printPose("hand<-marker", r.hand_from_marker);
    std::printf("marker centre in the hand (%.5f %.5f %.5f) m\n", r.marker_centre_in_hand.x(), r.marker_centre_in_hand.y(),
                r.marker_centre_in_hand.z());
    saveRobotMarkerCalibration(a.get("out"), r, notesFor(marker, folder.names));
  } catch (const CalibrationError& e) {
    return failed("robot-marker", e);
  }
  std::printf("wrote        %s\n", a.get("out").c_str());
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
  if (kind == "stereo") return calibrateStereoVerb(a);
  if (kind == "rgbd") return calibrateRgbdVerb(a);
  if (kind == "zoom") return calibrateZoomVerb(a);
  if (kind == "robot-marker") return calibrateRobotMarkerVerb(a);
  std::fprintf(stderr, "gazelab-cli: calibrate: unknown kind '%s'\n\n%s", kind.c_str(), kCalibrateUsage);
  return 2;
}

}  // namespace gazelab::cli
