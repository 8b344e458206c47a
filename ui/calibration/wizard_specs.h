#pragma once
// The calibration wizards, in the order an operator runs them: a camera's intrinsics, the
// Kinect's colour and depth together (RGB-D), the robot–camera transform with the marker on
// Baxter's hand, and the active head's zoom-lens tables.
#include "camera/camera_model.h"
#include "config/lab_config.h"
#include "wizard_spec.h"

namespace gazelab {

// Zhang on the Kinect's colour camera or one of the head's cameras; saved as a camera file.
WizardSpec cameraWizard(const LabConfig& lab, WizardChannel camera);
// Herrera on the Kinect's colour images, raw disparity and IR images, from the lab file's factory values.
WizardSpec rgbdWizard(const LabConfig& lab);
// Baxter driven through a planned pose set; `camera` is the Kinect colour camera's calibration.
WizardSpec robotMarkerWizard(const LabConfig& lab, const CameraModel& camera);
// The head's pair at its stereo set-up (straight ahead, verging by kStereoVergence, wide zoom).
constexpr double kStereoVergence = -0.12;  // left joint, rad; the right one's is its negative
WizardSpec stereoWizard(const LabConfig& lab, int views = 20);
// The head's left camera calibrated at lens settings across the zoom range, then Eq. 1 fitted.
WizardSpec zoomWizard(const LabConfig& lab, int settings = 8, int views_per_setting = 9);

}  // namespace gazelab
