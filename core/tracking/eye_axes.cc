#include "tracking/eye_axes.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "geometry/pose.h"

namespace gazelab {

namespace {
double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Openness (a closing lid flattens the opening) and the iris's contrast bound an eye's quality.
double shapeQuality(const EyeFeature& e) {
  const double openness = e.width > 0 ? e.height / e.width : 0.0;
  return clamp01((openness - 0.12) / 0.18) * clamp01(e.contrast / 0.45);
}
}  // namespace

std::vector<EyeAxis> fitEyeAxes(const cv::Mat& bgr, const FaceFeatures& f, const CameraModel& camera,
                                const std::array<std::optional<Eigen::Vector3d>, 2>& centres, double radius, const Eigen::Matrix3d& head,
                                const EyeModelOptions& options, IrisRadiusProbe* probe) {
  std::vector<EyeAxis> out;
  cv::Rect box = f.eye[0].box | f.eye[1].box;
  box = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (box.area() == 0) return out;
  cv::Mat lab, lightness;
  cv::cvtColor(bgr(box), lab, cv::COLOR_BGR2Lab);
  cv::extractChannel(lab, lightness, 0);
  lightness.convertTo(lightness, CV_32F);
  for (int k = 0; k < 2; ++k) {
    const EyeFeature& e = f.eye[k];
    const auto& centre = centres[static_cast<size_t>(k)];
    if (!centre || e.pixels.empty()) continue;
    const double shape = shapeQuality(e);
    if (shape <= 0) continue;
    const EyeModelOptions mo = eyeModelOptionsFor(e.pixels.size(), options);
    const EyeModelFit fit = fitEyeModel(lightness, box.tl(), e.pixels, camera, *centre, radius, head, mo);
    if (!fit.ok) continue;
    if (probe && mo.pupil && fit.angles.y() <= probe->max_tilt_rad)
      if (const auto r = irisRadiusOfLeastResidual(lightness, box.tl(), e.pixels, camera, *centre, radius, head, mo, fit, *probe))
        probe->radii.push_back(*r);
    // A fit whose residual is large against the iris's contrast has not found the iris.
    const double quality = shape * clamp01(1.0 - fit.rms / (0.5 * (fit.sclera - fit.iris)));
    out.push_back({k, fit.axis, *centre, quality});
  }
  return out;
}

std::vector<EyeAxis> pupilEyeAxes(const FaceFeatures& f, const CameraModel& camera, const std::array<std::optional<Eigen::Vector3d>, 2>& centres,
                                  double radius, double iris_radius) {
  std::vector<EyeAxis> out;
  const double r = std::sqrt(std::max(0.0, radius * radius - iris_radius * iris_radius));
  for (int k = 0; k < 2; ++k) {
    const EyeFeature& e = f.eye[k];
    const auto& c = centres[static_cast<size_t>(k)];
    const double shape = shapeQuality(e);
    if (!c || shape <= 0) continue;
    const Eigen::Vector3d d = camera.pixelRay({e.iris.x, e.iris.y});
    // |t d - c| = r: the nearer root, or the ray's nearest point to the centre when it misses.
    const double b = d.dot(*c), disc = b * b - (c->squaredNorm() - r * r);
    const double t = disc > 0 ? b - std::sqrt(disc) : b;
    out.push_back({k, (t * d - *c).normalized(), *c, shape});
  }
  return out;
}

EyePairGaze combineEyeAxes(const std::vector<EyeAxis>& all, double max_disagreement_deg) {
  // Two cameras give up to four axes of nearly one direction (the eyes verge by a few degrees):
  // the axis with the most others within half the limit is the consensus, and an axis further
  // from it than that (a fit on a lid, or on the socket's shadow) is dropped.
  std::vector<EyeAxis> axes = all;
  if (axes.size() > 2) {
    const double near = std::cos(deg2rad(0.5 * max_disagreement_deg));
    size_t best = 0;
    int best_support = -1;
    for (size_t i = 0; i < axes.size(); ++i) {
      int support = 0;
      for (size_t j = 0; j < axes.size(); ++j) support += j != i && axes[i].axis.dot(axes[j].axis) >= near;
      if (support > best_support) {
        best_support = support;
        best = i;
      }
    }
    if (best_support >= 1) {
      const Eigen::Vector3d consensus = axes[best].axis;
      axes.erase(std::remove_if(axes.begin(), axes.end(), [&](const EyeAxis& a) { return a.axis.dot(consensus) < near; }), axes.end());
    }
  }
  Eigen::Vector3d g[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, c[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double quality[2] = {0, 0};
  int seen[2] = {0, 0};
  for (const EyeAxis& a : axes) {
    g[a.eye] += a.axis;
    c[a.eye] += a.centre;
    quality[a.eye] = std::max(quality[a.eye], a.quality);
    ++seen[a.eye];
  }
  for (int k = 0; k < 2; ++k)
    if (seen[k]) {
      g[k].normalize();
      c[k] /= seen[k];
    }
  EyePairGaze out;
  if (seen[0] && seen[1]) {
    out.ok = true;
    out.direction = (g[0] + g[1]).normalized();
    out.origin = 0.5 * (c[0] + c[1]);
    const double disagreement = rad2deg(angleBetween(g[0], g[1]));
    out.confidence = std::min(quality[0], quality[1]) * clamp01(1.0 - disagreement / max_disagreement_deg);
  } else if (seen[0] || seen[1]) {
    const int k = seen[0] ? 0 : 1;
    out.ok = true;
    out.direction = g[k];
    out.origin = c[k];
    out.confidence = 0.7 * quality[k];  // one eye: no check against the other
    out.lone_eye = k;
  }
  return out;
}

void setGazeFromEyes(GazeSample& s, const std::vector<EyeAxis>& axes, double max_disagreement_deg, double min_confidence,
                     const std::array<Eigen::Vector3d, 2>* eye_points) {
  const EyePairGaze pair = combineEyeAxes(axes, max_disagreement_deg);
  s.confidence = pair.confidence;
  const Eigen::Vector3d origin = pair.ok ? pair.origin : Eigen::Vector3d(s.head_pose.translation());
  if (!pair.ok) s.reason = "the eye model fits neither eye";
  if (s.confidence >= min_confidence) {
    s.source = GazeSource::Eyes;
    s.gaze = {origin, pair.direction};
    // Half the way from this eye to the other, as the face's surface places them.
    if (pair.lone_eye >= 0 && eye_points) {
      const auto k = static_cast<size_t>(pair.lone_eye);
      s.between_eyes = origin + 0.5 * ((*eye_points)[1 - k] - (*eye_points)[k]);
    }
  } else {
    s.source = GazeSource::Head;
    s.gaze = {origin, s.head_pose.linear().col(0)};
  }
}

}  // namespace gazelab
