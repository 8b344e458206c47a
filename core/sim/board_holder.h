#pragma once
// The simulated lab's assistant who holds a calibration board in front of a camera, as a person
// does for a calibration: a new place in the image, distance and tilt every few seconds, held
// still for a while, then moved smoothly to the next. Part of the simulator: calibrations only
// ever see the images it produces.
#include <cstdint>
#include <vector>

#include "geometry/pose.h"
#include "sim/sim_lab.h"

namespace gazelab {

struct BoardHolderOptions {
  BoardPlacement board;              // squares and their size; pose is set by the holder
  double near = 0.55, far = 1.0;     // board centre's distance along the camera's axis, m
  double spread_x = 0.3, spread_y = 0.22;  // board centre within +-spread * distance of the axis
  double offset_y = 0.0;             // the span's centre below (+) or above (-) the axis, times distance
  double max_tilt_deg = 40, max_roll_deg = 20;
  double hold_s = 1.2, move_s = 0.8; // each place: held still, then moved to the next
};

class BoardHolder {
 public:
  BoardHolder(const BoardHolderOptions& options, std::uint64_t seed);

  // The k-th place, in the camera's optical frame (x right, y down, z ahead).
  Pose place(int k) const;
  // Where the board is at `seconds` after the start, in the camera's frame: place(k) while held,
  // moving smoothly to place(k + 1) after.
  Pose at(double seconds) const;
  bool still(double seconds) const;
  // The board in the lab for a camera at `camera_in_lab`.
  BoardPlacement placement(const Pose& camera_in_lab, double seconds) const;
  const BoardHolderOptions& options() const { return options_; }

 private:
  BoardHolderOptions options_;
  std::uint64_t seed_;
  mutable std::vector<Pose> places_;  // drawn on demand, in order, so place(k) never changes
};

// The zoom calibration's views: the 9x6 board of 20 mm squares held farther at higher zoom, so
// that it fills the view of the head's camera at (zoom, focus) alike, tilted up to 35 degrees.
BoardHolderOptions zoomViewHolder(const ActiveHeadConfig& head, double zoom, double focus);

}  // namespace gazelab
