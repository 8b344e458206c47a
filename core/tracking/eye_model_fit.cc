#include "tracking/eye_model_fit.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ceres/ceres.h>
#include <Eigen/Dense>
#include <opencv2/core/mat.hpp>

#include "geometry/pose.h"

namespace gazelab {

namespace {

// One pixel of the opening: where its sub-pixel rays meet the eyeball (unit vectors from the
// centre, head frame) and the lightness seen.
struct PixelSamples {
  std::vector<Eigen::Vector3d> w;
  Eigen::Vector3d mean_w = Eigen::Vector3d::Zero();  // the surface normal, averaged over the pixel
  double lightness = 0;
};

template <typename T>
T sigmoid(const T& x) {
  using std::exp;
  return T(1.0) / (T(1.0) + exp(-x));
}

// Share of a pixel's samples inside a disc about the unit axis g (head frame) whose edge lies
// where g.w = cos_edge.
template <typename T, typename C>
T discCoverage(const PixelSamples& p, const T* g, const C& cos_edge, const C& softness) {
  T inside(0);
  for (const Eigen::Vector3d& w : p.w) inside += sigmoid((g[0] * w.x() + g[1] * w.y() + g[2] * w.z() - cos_edge) / softness);
  return inside / static_cast<double>(p.w.size());
}

// Lambert's shading about the front of the eye: it scales what the surface reflects, sclera,
// iris and pupil alike (levels[2], levels[3] its gradient across the eyeball).
template <typename T>
T lambert(const PixelSamples& p, const T* levels, double shade) {
  return T(1.0) + shade * (levels[2] * p.mean_w.y() + levels[3] * p.mean_w.z());
}

// The levels whose rows (one per pixel, the levels' weights there) best explain the pixels'
// lightness by least squares, and the robust cost of what is left.
template <int N, typename Robust>
double linearLevels(const std::vector<Eigen::Matrix<double, N, 1>>& rows, const std::vector<PixelSamples>& pixels, const Robust& robust,
                    Eigen::Matrix<double, N, 1>& levels) {
  Eigen::Matrix<double, N, N> AtA = Eigen::Matrix<double, N, N>::Identity() * 1e-6;
  Eigen::Matrix<double, N, 1> Atb = Eigen::Matrix<double, N, 1>::Zero();
  for (size_t i = 0; i < pixels.size(); ++i) {
    AtA += rows[i] * rows[i].transpose();
    Atb += rows[i] * pixels[i].lightness;
  }
  levels = AtA.ldlt().solve(Atb);
  double cost = 0;
  for (size_t i = 0; i < pixels.size(); ++i) cost += robust(std::pow(pixels[i].lightness - rows[i].dot(levels), 2));
  return cost;
}

// The refinement's unknowns are the axis as a unit vector (on Ceres' sphere manifold) and the
// four levels: a pixel's residual is then a few products and its samples' sigmoids, with no
// trigonometry per pixel and per evaluation.
struct EyePixelResidual {
  const PixelSamples* p;
  double cos_iris, softness, shade;
  template <typename T>
  bool operator()(const T* axis, const T* levels, T* r) const {
    const T iris = discCoverage(*p, axis, T(cos_iris), T(softness));
    // The sclera, less what the iris takes off, shaded.
    r[0] = T(p->lightness) - (levels[0] - (levels[0] - levels[1]) * iris) * lambert(*p, levels, shade);
    return true;
  }
};

// With the pupil: a darker disc inside the iris, of a given size and its own lightness. The lids
// hide the iris's top and bottom when the eye looks ahead, so that the iris alone hardly says its
// height; the pupil they do not hide. Its size is chosen before (fitted with the axis it took
// three times as many iterations).
struct EyePupilPixelResidual {
  const PixelSamples* p;
  double cos_iris, cos_pupil, softness, shade;
  template <typename T>
  bool operator()(const T* axis, const T* levels, const T* pupil_level, T* r) const {
    const T iris = discCoverage(*p, axis, T(cos_iris), T(softness));
    const T pupil = discCoverage(*p, axis, T(cos_pupil), T(softness));
    const T albedo = levels[0] - (levels[0] - levels[1]) * iris - (levels[1] - pupil_level[0]) * pupil;
    r[0] = T(p->lightness) - albedo * lambert(*p, levels, shade);
    return true;
  }
};

}  // namespace

EyeModelOptions eyeModelOptionsFor(size_t pixels, EyeModelOptions o) {
  if (pixels > 80) {
    o.samples = 1;
    o.shading = true;
    o.pupil = true;
    o.grid_step_deg = 9.0;
  }
  return o;
}

EyeModelFit fitEyeModel(const cv::Mat& L, const cv::Point& origin, const std::vector<cv::Point>& opening, const CameraModel& camera,
                        const Eigen::Vector3d& centre, double radius, const Eigen::Matrix3d& head, const EyeModelOptions& o) {
  EyeModelFit fit;
  // Rays through each pixel's sub-samples, onto the sphere.
  std::vector<PixelSamples> pixels;
  const int n = std::max(1, o.samples);
  for (const cv::Point& q : opening) {
    const cv::Point local = q - origin;
    if (local.x < 0 || local.y < 0 || local.x >= L.cols || local.y >= L.rows) continue;
    PixelSamples p;
    p.lightness = L.at<float>(local.y, local.x);
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const Eigen::Vector3d d = camera.pixelRay({q.x + (ix + 0.5) / n - 0.5, q.y + (iy + 0.5) / n - 0.5});
        const double b = d.dot(centre), disc = b * b - centre.squaredNorm() + radius * radius;
        if (disc < 0) continue;  // past the eyeball's rim: the socket, not the eye
        p.w.push_back(head.transpose() * ((d * (b - std::sqrt(disc)) - centre) / radius));
      }
    if (static_cast<int>(p.w.size()) * 2 <= n * n) continue;
    for (const auto& w : p.w) p.mean_w += w;
    p.mean_w /= static_cast<double>(p.w.size());
    pixels.push_back(std::move(p));
  }
  fit.pixels = static_cast<int>(pixels.size());
  if (pixels.size() < 6) return fit;
  const double cos_iris = std::cos(std::asin(std::min(1.0, o.iris_radius / radius)));
  const double softness = std::sin(std::asin(std::min(1.0, o.iris_radius / radius))) * deg2rad(o.edge_softness_deg);

  // Coarse grid: for each axis the levels are linear, solved by least squares.
  // The robust cost of a residual (Cauchy, as in the refinement): the eye's corners, where the
  // socket shows past the eyeball, are outliers to the model.
  const double scale = o.robust_scale;
  auto robust = [&](double r2) { return scale * scale * std::log1p(r2 / (scale * scale)); };
  const double shade = o.shading ? 1.0 : 0.0;
  // The grid leaves shading out (it would trade with the disc's place over a coarse grid); the
  // refinement adds it.
  std::vector<Eigen::Vector4d> grid_rows(pixels.size());
  auto levelsFor = [&](const Eigen::Vector3d& g, Eigen::Vector4d& levels) {
    // L = sclera (1 - iris) + iris_level iris + shading, linear in the four unknowns.
    for (size_t i = 0; i < pixels.size(); ++i) {
      const double iris = discCoverage(pixels[i], g.data(), cos_iris, softness);
      grid_rows[i] = Eigen::Vector4d(1.0 - iris, iris, 0.0, 0.0);
    }
    return linearLevels(grid_rows, pixels, robust, levels);
  };
  double best = 1e300;
  double angles[2] = {0, 0};
  Eigen::Vector4d levels(200, 80, 0, 0);
  // The grid, coarse to fine: steps of 15 deg over the whole range (the iris disc is 30 deg
  // across, so some node always overlaps it), then the grid's own step about the best node.
  auto search = [&](double pan0, double tilt0, double half, double step) {
    const int k = static_cast<int>(std::floor(half / step + 1e-9));
    for (int j = -k; j <= k; ++j)
      for (int i = -k; i <= k; ++i) {
        const double a[2] = {pan0 + deg2rad(i * step), tilt0 + deg2rad(j * step)};
        Eigen::Vector4d lv;
        const double cost = levelsFor(directionFromPanTilt(a[0], a[1]), lv);
        if (cost < best && lv(0) > lv(1)) {  // the sclera is lighter than the iris
          best = cost;
          angles[0] = a[0];
          angles[1] = a[1];
          levels = lv;
        }
      }
  };
  const double coarse = std::max(o.grid_step_deg, 15.0);
  search(0, 0, o.search_deg, coarse);
  if (best >= 1e300) return fit;
  if (coarse > o.grid_step_deg) search(angles[0], angles[1], coarse, o.grid_step_deg);

  double lv[4] = {levels(0), levels(1), 0.0, 0.0};
  Eigen::Vector3d axis = directionFromPanTilt(angles[0], angles[1]);
  ceres::Solver::Options so;
  // Six unknowns against hundreds of pixels: the normal equations are small and well posed.
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = 30;
  so.function_tolerance = 1e-5;   // a hundred-thousandth of the cost: far below a tenth of a degree
  so.parameter_tolerance = 1e-4;  // of the angles: hundredths of a degree
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  // The axis and the levels, with the pupil (of the given size) or without it.
  double pupil_level = 0;
  auto refine = [&](std::optional<double> cos_pupil) {
    ceres::Problem problem;
    for (const PixelSamples& p : pixels) {
      if (cos_pupil)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EyePupilPixelResidual, 1, 3, 4, 1>(
                                     new EyePupilPixelResidual{&p, cos_iris, *cos_pupil, softness, shade}),
                                 new ceres::CauchyLoss(scale), axis.data(), lv, &pupil_level);
      else
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EyePixelResidual, 1, 3, 4>(new EyePixelResidual{&p, cos_iris, softness, shade}),
                                 new ceres::CauchyLoss(scale), axis.data(), lv);
    }
    problem.SetManifold(axis.data(), new ceres::SphereManifold<3>());
    // Without shading its two levels are not observed: held at zero.
    if (!o.shading) problem.SetManifold(lv, new ceres::SubsetManifold(4, {2, 3}));
    ceres::Solve(so, &problem, &summary);
  };
  refine(std::nullopt);
  if (o.pupil && summary.IsSolutionUsable()) {
    // The pupil's size, among a person's in room light, is the one whose disc about the axis
    // explains the pixels best (the levels linear in it); then the axis again with it.
    axis.normalize();
    // The iris and the shading at the refined axis do not depend on the pupil's size.
    std::vector<double> iris(pixels.size()), lit(pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
      iris[i] = discCoverage(pixels[i], axis.data(), cos_iris, softness);
      lit[i] = lambert(pixels[i], lv, shade);
    }
    std::vector<Eigen::Vector3d> rows(pixels.size());
    double best_cost = 1e300, best_cos = 0;
    for (double r = 1.6e-3; r <= 3.61e-3; r += 0.4e-3) {
      const double cos_pupil = std::cos(std::asin(std::min(1.0, r / radius)));
      for (size_t i = 0; i < pixels.size(); ++i) {
        const double pupil = discCoverage(pixels[i], axis.data(), cos_pupil, softness);
        rows[i] = lit[i] * Eigen::Vector3d(1.0 - iris[i], iris[i] - pupil, pupil);
      }
      Eigen::Vector3d x;
      const double cost = linearLevels(rows, pixels, robust, x);
      if (!(x(2) < x(1))) continue;  // no pupil darker than the iris at this size
      if (cost < best_cost) {
        best_cost = cost;
        best_cos = cos_pupil;
        pupil_level = x(2);
      }
    }
    if (best_cost < 1e300) refine(best_cos);
  }

  axis.normalize();
  const Eigen::Vector2d refined = panTiltFromDirection(axis);
  // An axis beyond the search's range (by its margin) is no eye the grid could have started from.
  const double limit = deg2rad(o.search_deg + 10);
  fit.ok = summary.IsSolutionUsable() && lv[0] > lv[1] && std::abs(refined.x()) <= limit && std::abs(refined.y()) <= limit;
  fit.angles = refined;
  fit.axis = head * axis;
  fit.sclera = lv[0];
  fit.iris = lv[1];
  fit.rms = std::sqrt(2.0 * summary.final_cost / static_cast<double>(pixels.size()));
  return fit;
}

std::optional<double> irisRadiusOfLeastResidual(const cv::Mat& L, const cv::Point& origin, const std::vector<cv::Point>& opening,
                                                const CameraModel& camera, const Eigen::Vector3d& centre, double radius,
                                                const Eigen::Matrix3d& head, const EyeModelOptions& o, const EyeModelFit& fit,
                                                const IrisRadiusProbe& probe) {
  if (probe.step <= 0 || probe.steps < 1) return std::nullopt;
  std::vector<double> rms;
  for (int k = -probe.steps; k <= probe.steps; ++k) {
    EyeModelOptions trial = o;
    trial.iris_radius = probe.around + k * probe.step;
    const EyeModelFit f = trial.iris_radius == o.iris_radius ? fit : fitEyeModel(L, origin, opening, camera, centre, radius, head, trial);
    if (!f.ok) return std::nullopt;
    rms.push_back(f.rms);
  }
  const size_t best = static_cast<size_t>(std::min_element(rms.begin(), rms.end()) - rms.begin());
  double offset = 0;
  if (best > 0 && best + 1 < rms.size()) {
    const double curve = rms[best - 1] - 2 * rms[best] + rms[best + 1];
    if (curve > 0) offset = std::clamp(0.5 * (rms[best - 1] - rms[best + 1]) / curve, -0.5, 0.5);
  }
  return probe.around + (static_cast<double>(best) - probe.steps + offset) * probe.step;
}

}  // namespace gazelab
