#pragma once
// The live loop that keeps the active head on the participant's face (seed 000 §5's arbitration):
// each Kinect frame places the face in the lab by skin colour and depth; each pair of head
// images looks for the face in both. With a camera on the face the visual servo moves the
// head; otherwise the Kinect's face points it; without either it holds still. Used by the
// recorder and by the workstation's live lab, on the lab's calibrations where it has them (the
// Kinect's models and pose, each head camera's zoom lens) and the lab file's values elsewhere.
#include <memory>
#include <optional>

#include "config/lab_config.h"
#include "control/head_face_follower.h"
#include "devices/active_head.h"
#include "devices/samples.h"
#include "lab/lab_calibrations.h"
#include "tracking/face_locator.h"

namespace gazelab {

class FaceFollowLoop {
 public:
  FaceFollowLoop(const LabConfig& lab, const LabCalibrations& calibrations, const FaceFollowerOptions& options = {});
  ~FaceFollowLoop();

  // A new Kinect frame: where the face is now.
  void kinectFrame(const RgbdFrame& frame);
  // The head's new images (either may be missing): commands the head for the next `dt` seconds.
  void headFrames(ActiveHead& head, const ImageFrame* left, const ImageFrame* right, double dt);

 private:
  Eigen::Vector3d head_position_;
  ActiveHeadConfig head_config_;
  ActiveHeadCalibration head_;
  FaceLocator locator_;
  SkinFaceDetector head_faces_;
  HeadFaceFollower follower_;
  std::optional<Eigen::Vector3d> kinect_face_;
};

}  // namespace gazelab
