#include "tracking/landmark_gaze_tracker.h"

#include "tracking/eye_axes.h"

namespace gazelab {

namespace {

cv::Point2d centroid(const FaceLandmarks& lm) {
  cv::Point2d c(0, 0);
  for (const cv::Point2d& p : lm.points) c += p;
  return c / 68.0;
}

double eyeSpan(const FaceLandmarks& lm) { return cv::norm(lm.points[landmark::kLeftEyeOuter] - lm.points[landmark::kRightEyeOuter]); }

}  // namespace

LandmarkGazeTracker::LandmarkGazeTracker(const FaceLandmarkDetector& detector, const CameraModel& camera, const Pose& camera_to_lab,
                                         const LandmarkGazeOptions& options)
    : detector_(detector), camera_(camera), camera_to_lab_(camera_to_lab), options_(options) {}

GazeSample LandmarkGazeTracker::process(const cv::Mat& bgr, TimestampNs stamp) {
  GazeSample s;
  s.stamp = stamp;
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    s.reason = "no colour image";
    return s;
  }
  // Landmarks that the generic face cannot be posed to (the shape predictor run on something
  // that is not a face, or lost as the face moved) are no face.
  LandmarkHeadPose pose;
  auto plausible = [&](const FaceLandmarks& lm) {
    pose = headPoseFromLandmarks(lm, camera_);
    const double span = eyeSpan(lm);
    return pose.ok && span > 0 && pose.rms_px <= options_.max_rms_share * span;
  };
  std::optional<FaceLandmarks> found;
  if (landmarks_ && since_detection_ < options_.redetect_every) {
    // Followed from the last frame: its box moved with its landmarks, and scaled with them.
    FaceLandmarks lm = detector_.fit(bgr, landmarks_->box);
    const double scale = eyeSpan(lm) / std::max(1.0, eyeSpan(*landmarks_));
    const cv::Point2d c0 = centroid(*landmarks_), c1 = centroid(lm);
    const cv::Rect2d b(landmarks_->box);
    lm.box = cv::Rect(cvRound(c1.x + (b.x - c0.x) * scale), cvRound(c1.y + (b.y - c0.y) * scale), cvRound(b.width * scale), cvRound(b.height * scale));
    lm.score = landmarks_->score;
    if (plausible(lm)) {
      found = lm;
      ++since_detection_;
    }
  }
  if (!found) {
    since_detection_ = 0;
    for (const FaceLandmarks& f : detector_.detect(bgr, options_.upsample))
      if (plausible(f)) {
        found = f;
        break;
      }
  }
  landmarks_ = found;
  pose_ = found ? pose : LandmarkHeadPose{};
  if (!found) {
    s.reason = "no face (the face detector found none)";
    return s;
  }
  const FaceLandmarks& lm = *found;
  s.face = lm.box;
  for (const cv::Point2d& p : lm.points) s.landmarks.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  // A face the image's edge cuts: the detector's box reaches past it, and the landmarks of the
  // part not seen are guesses.
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  bool cut = (lm.box & image) != lm.box;
  for (const FaceModelPoint& p : genericFaceModel()) cut = cut || !image.contains(cv::Point(lm.points[static_cast<size_t>(p.index)]));
  if (cut) {
    s.reason = "the face is cut by the image edge";
    return s;
  }
  s.head_pose = camera_to_lab_ * pose.head_to_camera;
  s.has_head_pose = true;

  const FaceFeatures features = featuresFromLandmarks(bgr, lm, options_.features);
  if (features.has_mouth) s.mouth = features.mouth;
  for (int k = 0; k < 2; ++k)
    if (features.eye[k].contrast > 0) s.iris[k] = features.eye[k].iris;
  if (!features.found) {
    s.reason = features.reason;
    s.lids_closed = features.no_open_eye;
    return s;
  }
  // Each eyeball behind the middle of its eye's corners on the posed generic face.
  std::array<std::optional<Eigen::Vector3d>, 2> centres;
  const auto& model = genericFaceModel();
  auto modelPoint = [&](int index) {
    for (const FaceModelPoint& p : model)
      if (p.index == index) return p.head;
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  const int corners[2][2] = {{landmark::kRightEyeOuter, landmark::kRightEyeInner}, {landmark::kLeftEyeInner, landmark::kLeftEyeOuter}};
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d mid = 0.5 * (modelPoint(corners[k][0]) + modelPoint(corners[k][1]));
    centres[static_cast<size_t>(k)] = pose.head_to_camera * Eigen::Vector3d(mid - options_.gaze.eyeball.centre_behind * Eigen::Vector3d::UnitX());
  }
  std::vector<EyeAxis> axes = pupilEyeAxes(features, camera_, centres, options_.gaze.eyeball.radius, options_.gaze.eye_model.iris_radius);
  for (EyeAxis& a : axes) {
    a.axis = camera_to_lab_.linear() * a.axis;
    a.centre = camera_to_lab_ * a.centre;
  }
  s.eyes_camera = "camera";
  setGazeFromEyes(s, axes, options_.gaze.max_eye_disagreement_deg, options_.gaze.min_confidence);
  return s;
}

}  // namespace gazelab
