#include "tracking/face_locator.h"

namespace gazelab {

FaceLocator::FaceLocator(const ChromaChart& chart, const RgbdCalibration& kinect, const Pose& camera_to_lab)
    : skin_chart_(chart, SkinFaceOptions()), followed_face_(SkinFaceOptions().follow_s), depth_(kinect), camera_to_lab_(camera_to_lab) {}

std::optional<Eigen::Vector3d> FaceLocator::locate(const RgbdFrame& frame) {
  if (frame.color.empty()) return std::nullopt;
  const SkinFaceDetector* following = skin_chart_.followingDetector(frame.stamp);
  const auto face = (following ? *following : skin_chart_.detector(frame.stamp)).detect(frame.color, followed_face_.box(frame.stamp));
  if (!face) return std::nullopt;
  const FaceFeatures features = findFaceFeatures(frame.color, face->box);
  followed_face_.update(*face, features.found, frame.stamp);
  skin_chart_.eyesSeen(frame.color, features, frame.stamp);
  depth_.update(frame.disparity, face->box);
  // A face's eyes lie about a quarter of its width below the top of its skin.
  const cv::Point2d eyes(face->centre.x, face->box.y + 0.25 * face->box.width);
  const auto p = depth_.pointAt(eyes, std::max(3.0, 0.1 * face->box.width));
  if (!p) return std::nullopt;
  return camera_to_lab_ * *p;
}

const SkinFaceDetector* FaceLocator::headImageDetector(TimestampNs stamp) { return skin_chart_.followingDetector(stamp); }

}  // namespace gazelab
