#pragma once
// Calibration captures recorded on the simulated lab, as an operator would take them: the
// assistant (sim/board_holder.h) holds the board at one place after another, and a view is
// kept when the board is found in it; for the robot–marker capture Baxter's arms are driven
// through a planned pose set. Written as the capture folders of calibration/capture_folder.h,
// with the simulator's true values beside them in truth.yaml, for evaluation only.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "calibration/focus_table.h"
#include "config/lab_config.h"

namespace gazelab {

enum class CaptureKind { Camera, Stereo, Rgbd, Zoom, RobotMarker };
// "camera", "stereo", "rgbd", "zoom", "robot-marker"; throws std::invalid_argument naming the word.
CaptureKind parseCaptureKind(const std::string& word);

struct SimCaptureOptions {
  CaptureKind kind = CaptureKind::Camera;
  std::string out_dir;        // created; must not hold a capture already
  std::uint64_t seed = 1;
  int views = 20;             // per camera (per lens setting for zoom, per hand pose for robot-marker)
  int zoom_settings = 9;      // zoom: settings over 0..1
  double focus_distance = kFocusTableDistance;  // zoom: m, the distance the focus table brings into focus
  std::function<void(double fraction)> progress;
};

struct SimCaptureSummary {
  int views = 0;              // images with the board kept
  int attempts = 0;           // places (or poses) tried
  std::string board;          // what to pass as --board and --square, e.g. "9x6 0.04"
  std::optional<std::array<double, 2>> vergence;  // stereo: the head's vergence joints, left and right (rad), as --vergence-deg
};

// Throws std::runtime_error naming the folder when it cannot be created or written.
SimCaptureSummary captureSimulated(const LabConfig& lab, const SimCaptureOptions& options);

}  // namespace gazelab
