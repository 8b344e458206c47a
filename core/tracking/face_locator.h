#pragma once
// The skin-colour tracker of seed 000 §3 and §5: where the face is in the lab, from the largest
// face-shaped skin patch of the Kinect's colour image and the depth at its upper middle (where
// the eyes are), for keeping the active head on the face when nothing better is to be had. Once
// a face's eyes are seen, the skin chart is ParticipantSkinChart's following chart, and that
// face is followed (FollowedFace) against larger skin-coloured patches elsewhere.
#include <optional>

#include "devices/samples.h"
#include "tracking/participant_skin_chart.h"
#include "tracking/registered_depth.h"

namespace gazelab {

class FaceLocator {
 public:
  FaceLocator(const ChromaChart& chart, const RgbdCalibration& kinect, const Pose& camera_to_lab);
  // The face's centre between the eyes (lab frame), or nothing without a face or its depth.
  std::optional<Eigen::Vector3d> locate(const RgbdFrame& frame);
  // For the active head's images: ParticipantSkinChart's following detector once trained; else null.
  const SkinFaceDetector* headImageDetector(TimestampNs stamp);

 private:
  ParticipantSkinChart skin_chart_;
  FollowedFace followed_face_;
  RegisteredDepth depth_;
  Pose camera_to_lab_;
};

}  // namespace gazelab
