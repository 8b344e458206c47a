#include "tracking/gaze_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "tracking/eye_model_fit.h"

namespace gazelab {

namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace

std::optional<FacePlane> fitFacePlane(std::vector<Eigen::Vector3d> points) {
  // Least squares, twice more without the points beyond 2.5 sigma (hair, background, the nose
  // of a real face), the normal turned towards the camera.
  if (points.size() < 30) return std::nullopt;
  // Points far behind the face's median depth are the wall seen past its edge.
  std::vector<double> zs;
  for (const auto& p : points) zs.push_back(p.z());
  std::nth_element(zs.begin(), zs.begin() + static_cast<long>(zs.size() / 2), zs.end());
  const double z_med = zs[zs.size() / 2];
  points.erase(std::remove_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return std::abs(p.z() - z_med) > 0.1; }), points.end());
  FacePlane plane;
  for (int round = 0; round < 3; ++round) {
    if (points.size() < 30) return std::nullopt;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    plane.normal = eig.eigenvectors().col(0);
    if (plane.normal.dot(-mean) < 0) plane.normal = -plane.normal;
    plane.point = mean;
    double sq = 0;
    for (const auto& p : points) sq += std::pow((p - mean).dot(plane.normal), 2);
    plane.rms = std::sqrt(sq / static_cast<double>(points.size()));
    plane.points = static_cast<int>(points.size());
    const double limit = std::max(2.5 * plane.rms, 0.003);
    points.erase(std::remove_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return std::abs((p - mean).dot(plane.normal)) > limit; }),
                 points.end());
  }
  return plane;
}

namespace {

}  // namespace

GazeTracker::GazeTracker(const ChromaChart& chart, const RgbdCalibration& kinect, const Pose& camera_to_lab,
                         const GazeTrackerOptions& options)
    : options_(options), detector_(chart, options.skin), depth_(kinect), camera_to_lab_(camera_to_lab) {}

GazeTracker::~GazeTracker() = default;

GazeSample GazeTracker::process(const RgbdFrame& frame) {
  GazeSample s;
  s.stamp = frame.stamp;
  features_ = FaceFeatures();
  if (frame.color.empty() || frame.color.type() != CV_8UC3) {
    s.reason = "no colour image";
    return s;
  }
  const std::optional<SkinFace> face = detector_.detect(frame.color);
  if (!face) {
    s.reason = "no face (no face-shaped skin patch)";
    return s;
  }
  s.face = face->box;
  const cv::Rect image(0, 0, frame.color.cols, frame.color.rows);
  if ((face->box & cv::Rect(1, 1, image.width - 2, image.height - 2)) != face->box) {
    s.reason = "the face is cut by the image edge";
    return s;
  }
  features_ = findFaceFeatures(frame.color, face->box, options_.features);
  if (!features_.found) {
    s.reason = features_.reason;
    return s;
  }
  for (int k = 0; k < 2; ++k) s.iris[k] = features_.eye[k].iris;
  if (features_.has_mouth) s.mouth = features_.mouth;

  // The head pose from the face's surface: a plane fitted to the registered depth between the
  // brows and the mouth (its normal is the face's forward axis; thousands of points average the
  // Kinect's noise, which two or three landmark depths would not), and the line between the eyes.
  depth_.update(frame.disparity, face->box);
  const EyeFeature &r_eye = features_.eye[0], &l_eye = features_.eye[1];
  const double span = l_eye.opening.x - r_eye.opening.x;
  const double eye_y = 0.5 * (r_eye.opening.y + l_eye.opening.y);
  const double bottom = features_.has_mouth ? features_.mouth.y + 0.15 * span : eye_y + 1.4 * span;
  const cv::Rect surface(cvRound(r_eye.opening.x - 0.35 * span), cvRound(eye_y - 0.25 * span), cvRound(1.7 * span), cvRound(bottom - eye_y + 0.25 * span));
  const std::optional<FacePlane> plane = fitFacePlane(depth_.pointsIn(surface));
  if (!plane) {
    s.reason = "no depth on the face";
    return s;
  }
  const CameraModel& cam = depth_.calibration().color;
  auto onPlane = [&](const cv::Point2d& px) {
    const Eigen::Vector3d d = cam.pixelRay({px.x, px.y});
    return Eigen::Vector3d(d * (plane->normal.dot(plane->point) / plane->normal.dot(d)));
  };
  const Eigen::Vector3d e0 = onPlane(r_eye.opening), e1 = onPlane(l_eye.opening);
  const Eigen::Vector3d x = plane->normal;
  Eigen::Vector3d y = e1 - e0;
  y = (y - y.dot(x) * x).normalized();
  const Eigen::Vector3d z = x.cross(y);
  Pose head_cam = Pose::Identity();
  head_cam.linear() << x, y, z;
  head_cam.translation() = 0.5 * (e0 + e1);
  s.head_pose = camera_to_lab_ * head_cam;
  s.has_head_pose = true;

  // Each eye: the eyeball's centre behind its opening, its axis posed to match the opening's
  // pixels (eye_model_fit.h).
  cv::Rect eyes_box = features_.eye[0].box | features_.eye[1].box;
  eyes_box = cv::Rect(eyes_box.x - 2, eyes_box.y - 2, eyes_box.width + 4, eyes_box.height + 4) & image;
  cv::Mat lab, lightness;
  cv::cvtColor(frame.color(eyes_box), lab, cv::COLOR_BGR2Lab);
  cv::extractChannel(lab, lightness, 0);
  lightness.convertTo(lightness, CV_32F);
  Eigen::Vector3d g[2], c[2];
  double fit_quality = 1.0;
  for (int k = 0; k < 2; ++k) {
    const EyeFeature& e = features_.eye[k];
    const Eigen::Vector3d& p = k == 0 ? e0 : e1;
    c[k] = p - x * options_.eyeball.centre_behind;
    const EyeModelFit fit = fitEyeModel(lightness, eyes_box.tl(), e.pixels, cam, c[k], options_.eyeball.radius, head_cam.linear(), options_.eye_model);
    if (!fit.ok) {
      s.reason = "the eye model does not fit the eye opening";
      fit_quality = 0;
      g[k] = x;
      continue;
    }
    g[k] = fit.axis;
    // A fit whose residual is large against the iris's contrast has not found the iris.
    fit_quality = std::min(fit_quality, clamp01(1.0 - fit.rms / (0.5 * (fit.sclera - fit.iris))));
  }
  const Eigen::Vector3d gaze_cam = (g[0] + g[1]).normalized();

  // Confidence: each eye's openness (a closing lid flattens it) and iris contrast, and the
  // two eyes' agreement.
  double conf = fit_quality;
  for (const EyeFeature& e : features_.eye) {
    const double openness = e.width > 0 ? e.height / e.width : 0.0;
    conf = std::min(conf, clamp01((openness - 0.12) / 0.18) * clamp01(e.contrast / 0.45));
  }
  const double disagreement = rad2deg(angleBetween(g[0], g[1]));
  conf *= clamp01(1.0 - disagreement / options_.max_eye_disagreement_deg);
  s.confidence = conf;

  const Eigen::Vector3d origin = 0.5 * (c[0] + c[1]);
  if (conf >= options_.min_confidence) {
    s.source = GazeSource::Eyes;
    s.gaze = {camera_to_lab_ * origin, (camera_to_lab_.linear() * gaze_cam).normalized()};
  } else {
    s.source = GazeSource::Head;
    s.gaze = {camera_to_lab_ * origin, (camera_to_lab_.linear() * x).normalized()};
  }
  return s;
}

}  // namespace gazelab
