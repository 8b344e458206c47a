#include "tracking/face_locator.h"

#include <algorithm>
#include <cmath>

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
  // A face's eyes lie about a quarter of its width below the top of its skin: the depth there is
  // all that is needed. (Not bounded by the face's width, as the tracker's is: a skin patch
  // smaller than the face would put the face itself nearer than the bound.)
  const cv::Point2d eyes(face->centre.x, face->box.y + 0.25 * face->box.width);
  const double radius = std::max(3.0, 0.1 * face->box.width);
  const int reach = static_cast<int>(std::ceil(radius)) + 1;
  depth_.update(frame.disparity, cv::Rect(cvRound(eyes.x) - reach, cvRound(eyes.y) - reach, 2 * reach + 1, 2 * reach + 1));
  const auto p = depth_.pointAt(eyes, radius);
  if (!p) return std::nullopt;
  return camera_to_lab_ * *p;
}

const SkinFaceDetector* FaceLocator::headImageDetector(TimestampNs stamp) { return skin_chart_.followingDetector(stamp); }

}  // namespace gazelab
