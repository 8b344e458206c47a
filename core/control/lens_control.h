#pragma once
// The head cameras' zoom and focus from the face's distance (Atienza & Zelinsky §4.2): the zoom
// that gives the face a set width in the image on the camera's own calibrated lens (its zoom fit,
// Willson's Eq. 1, else the lab file's lens), and the focus that brings that distance into focus
// at that zoom (the focus law, moved onto the camera's focus table). In table mode the zoom takes
// one of five calibrated positions, the one that comes nearest the set width, as the seed's
// lookup table does. Each camera's zoom moves at most `zoom_rate` per second and holds while the
// width is within its dead band; the focus holds within its own dead band of dioptres: chasing
// each frame's noise would hunt, and every move changes the intrinsics. Takes the distance of
// the face from each camera (m, positive); gives the zoom and focus to command, each within 0..1.
#include <array>

#include "calibration/active_head_calibration.h"
#include "config/lab_config.h"
#include "devices/active_head.h"

namespace gazelab {

enum class ZoomMode { Continuous, Table };
const char* zoomModeName(ZoomMode m);  // "continuous", "table"

struct LensControlOptions {
  ZoomMode mode = ZoomMode::Continuous;
  double face_width_px = 150.0;  // the face's width wanted in the image
  // A face's skin patch across, cheek to cheek (what the skin-colour follower measures in px):
  // for the width a distance gives. 13 cm: the simulated faces', and about an adult's.
  double face_width_m = 0.13;
  double zoom_rate = 0.5;        // per second, at most
  // The zoom holds while the face's width is within this share of the one wanted, and the focus
  // while the face is within this many dioptres of the distance in focus (0.02 D blurs by 0.03 px
  // at the lens's aperture).
  double zoom_deadband = 0.05;
  double focus_deadband_dioptres = 0.02;
  std::array<double, 5> table_zooms{0.0, 0.25, 0.5, 0.75, 1.0};  // the table mode's positions
};

class LensControl {
 public:
  LensControl(const ActiveHeadConfig& head, const ActiveHeadCalibration& calibration, const LensControlOptions& options = {});

  // The zoom (0..1) that gives a face at `distance` the set width in camera `which` (mid focus),
  // or in table mode the table's position that comes nearest it.
  double zoomFor(int which, double distance) const;
  // The face's width (px) in camera `which` at `distance`, zoom and focus.
  double faceWidth(int which, double zoom, double focus, double distance) const;
  // Both cameras' zoom and focus a step of `dt` seconds towards the face at `distance[k]` from
  // camera k, from the head's present lens settings.
  void update(const ActiveHeadState& state, const std::array<double, 2>& distance, double dt, std::array<double, 2>& zoom,
              std::array<double, 2>& focus) const;
  const LensControlOptions& options() const { return options_; }

 private:
  ActiveHeadConfig head_;
  ActiveHeadCalibration calibration_;
  LensControlOptions options_;
};

}  // namespace gazelab
