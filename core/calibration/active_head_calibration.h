#pragma once
// What the estimators take of the active head's calibrations at run time (the face follower, the
// gaze tracker, the workstation's scene): each camera's lens at its current zoom and focus, from
// its zoom fit (Willson's Eq. 1) or the lab file's lens, and each camera's pose at the current
// joint angles. The left camera is placed by the head's kinematics; with a stereo calibration
// that records its vergence reference, the right camera is placed from the left one by the
// pair's extrinsics moved to the current vergence angles (Atienza & Zelinsky Eq. 3-5), so that
// the two cameras' rays meet as the calibration measured them. Without one, both are placed by
// the kinematics. The focus that brings a distance into focus is the lab file's focus law, moved
// to agree with the camera's focus table where its zoom calibration has one.
#include <array>
#include <optional>

#include "calibration/focus_table.h"
#include "calibration/vergence.h"
#include "config/lab_config.h"

namespace gazelab {

struct ActiveHeadCalibration {
  ZoomLens lens[2];                   // left, right
  std::optional<VergenceModel> pair;  // the stereo calibration, with its vergence reference
  std::optional<FocusTable> focus_table[2];  // from each camera's zoom calibration

  // The lab file's lens for both cameras and no stereo calibration.
  static ActiveHeadCalibration nominal(const ActiveHeadConfig& head);

  CameraModel camera(int which, double zoom, double focus, const ActiveHeadConfig& head) const;
  // The focus setting (0..1) that brings `distance` (m) into focus for camera `which` at `zoom`:
  // the focus law, shifted by what the focus table measured at its own distance.
  double focusFor(int which, double zoom, double distance, const ActiveHeadConfig& head) const;
  // Camera to lab; `q`: pan, tilt, left vergence, right vergence (rad).
  Pose cameraPose(const ActiveHeadConfig& head, const std::array<double, 4>& q, int which) const;
};

}  // namespace gazelab
