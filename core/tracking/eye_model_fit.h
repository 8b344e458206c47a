#pragma once
// The eye's optical axis by analysis by synthesis: a geometric eyeball (a sphere with a dark
// iris disc and a darker pupil at its front) is posed until the lightness it predicts for every
// pixel of the eye opening matches the image. At the Kinect's resolution an iris is 4-5 px
// across and the lids hide its top and bottom, so the visible iris's centroid moves less than the
// iris does (vertically about half as much); the model predicts what the lids hide, and lets
// the part of the iris that shows, and the sclera beside it, place the disc. With `shading`, a
// term linear in the surface normal (Lambert's law about the front of the eye) takes up the
// light's gradient across the eyeball; on a 10-pixel eye it trades with the iris's position
// and costs accuracy (measured in docs/tracking.md), so it is off by default. With `pupil`, the
// refinement adds the pupil as a disc of its own (its level unknown), which the lids do not
// hide when the iris fills the opening's height.
// Pose: a coarse grid over the axis, then Ceres (each pixel one residual under a Cauchy loss, the
// axis and the lightness levels refined together).
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "camera/camera_model.h"

namespace gazelab {

struct EyeModelOptions {
  double iris_radius = 0.006;    // m, human average
  double edge_softness_deg = 3.0;  // the disc's edge, as an angle on the eyeball
  double search_deg = 45.0;      // the coarse grid's half range about the head's forward axis
  double grid_step_deg = 5.0;    // 9 on eyes of more than 80 pixels, whose cost has a wider basin
  double robust_scale = 15.0;    // lightness residual (8-bit L) beyond which a pixel counts less (Cauchy)
  int samples = 3;               // per pixel, along each axis
  bool shading = false;
  bool pupil = false;            // a darker pupil disc inside the iris (else the pupil counts as iris)
};

// The options for an eye of `pixels` opening pixels: a large eye (over 80, as in the active
// head's zoomed images) has enough pixels to place the disc with fewer rays each, to measure
// the light's gradient across the eyeball, which a 10-pixel eye cannot tell from the disc, and
// to see the pupil.
EyeModelOptions eyeModelOptionsFor(size_t pixels, EyeModelOptions base = {});

struct EyeModelFit {
  bool ok = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit optical axis, camera frame
  Eigen::Vector2d angles{0, 0};  // pan, tilt of the axis in the head frame, rad
  double sclera = 0, iris = 0;  // lightness levels (8-bit L)
  double rms = 0;                // lightness residual over the opening
  int pixels = 0;
};

// `lightness`: CV_32F lightness of the whole image (or a region starting at `origin`);
// `opening`: the eye opening's pixels (image coordinates); `centre`, `radius`: the eyeball,
// camera frame; `head`: the head's rotation in the camera frame (its x axis forward).
EyeModelFit fitEyeModel(const cv::Mat& lightness, const cv::Point& origin, const std::vector<cv::Point>& opening,
                        const CameraModel& camera, const Eigen::Vector3d& centre, double radius,
                        const Eigen::Matrix3d& head, const EyeModelOptions& options = {});

// Asks an eye fit for the iris radius that explains the eye best (iris_radius_estimate.h).
// IrisRadiusEstimate::probe fills in its trial radii from its options.
struct IrisRadiusProbe {
  double around = 0;          // m, the middle trial radius
  double step = 0;            // m, between the trial radii
  int steps = 0;              // trial radii either side of the middle one
  double max_tilt_rad = 0;    // only eyes looking down this far in the head frame are read
  std::vector<double> radii;  // m, what each read eye gave
};

// The iris radius that leaves the least residual: the eye fitted at each of the probe's trial
// radii, the least residual's refined by the parabola through it and its neighbours. `fit` is
// the eye's fit at `options`, which stands for the trial at its radius. Nothing when a fit fails.
std::optional<double> irisRadiusOfLeastResidual(const cv::Mat& lightness, const cv::Point& origin, const std::vector<cv::Point>& opening,
                                                const CameraModel& camera, const Eigen::Vector3d& centre, double radius,
                                                const Eigen::Matrix3d& head, const EyeModelOptions& options, const EyeModelFit& fit,
                                                const IrisRadiusProbe& probe);

}  // namespace gazelab
