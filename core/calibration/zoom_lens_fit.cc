#include "calibration/zoom_lens_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "calibration/camera_calibration.h"

namespace gazelab {

namespace {

Eigen::Matrix<double, 1, 6> terms(double z, double f) {
  Eigen::Matrix<double, 1, 6> t;
  t << 1.0, z, f, z * z, f * f, z * f;  // the order of Eq. 1's K0..K5
  return t;
}

double parameter(const CameraModel& c, int p) {
  switch (p) {
    case 0: return c.fx;
    case 1: return c.fy;
    case 2: return c.cx;
    case 3: return c.cy;
    case 4: return c.k1;
    case 5: return c.k2;
    default: return c.k3;
  }
}

ZoomPolynomial& polynomial(ZoomLens& lens, int p) {
  ZoomPolynomial* all[7] = {&lens.fx, &lens.fy, &lens.ox, &lens.oy, &lens.k1, &lens.k2, &lens.k3};
  return *all[p];
}

// Least squares of every parameter on the samples but `skip`; returns the rank of the terms.
int fit(const std::vector<ZoomCalibrationSample>& s, size_t skip, ZoomLens& lens) {
  const size_t n = s.size() - (skip < s.size() ? 1 : 0);
  Eigen::MatrixXd A(n, 6), B(n, 7);
  for (size_t i = 0, r = 0; i < s.size(); ++i) {
    if (i == skip) continue;
    A.row(static_cast<Eigen::Index>(r)) = terms(s[i].zoom, s[i].focus);
    for (int p = 0; p < 7; ++p) B(static_cast<Eigen::Index>(r), p) = parameter(s[i].camera, p);
    ++r;
  }
  // Columns scaled to unit norm so that the rank threshold means the same for every term.
  const Eigen::VectorXd scale = A.colwise().norm().cwiseMax(1e-12).transpose();
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-6);
  const Eigen::MatrixXd K = scale.cwiseInverse().asDiagonal() * svd.solve(B);  // minimum norm where rank-deficient
  for (int p = 0; p < 7; ++p) polynomial(lens, p).k = K.col(p);
  return static_cast<int>(svd.rank());
}

}  // namespace

ZoomLensFit fitZoomLens(const std::vector<ZoomCalibrationSample>& samples) {
  if (samples.size() < 7)
    throw CalibrationError("zoom-lens fit needs calibrations at 7 or more lens settings (Eq. 1 has 6 terms); got " + std::to_string(samples.size()));
  ZoomLensFit out;
  out.rank = fit(samples, samples.size(), out.lens);
  for (int p = 0; p < 7; ++p) {
    double sum = 0;
    for (const auto& s : samples) {
      const double e = polynomial(out.lens, p)(s.zoom, s.focus) - parameter(s.camera, p);
      sum += e * e;
    }
    out.residual_rms[static_cast<size_t>(p)] = std::sqrt(sum / static_cast<double>(samples.size()));
  }
  for (size_t i = 0; i < samples.size(); ++i) {
    ZoomLens without;
    fit(samples, i, without);
    const double predicted = without.fx(samples[i].zoom, samples[i].focus);
    out.leave_one_out_fx.push_back(std::abs(predicted - samples[i].camera.fx) / samples[i].camera.fx);
  }
  out.leave_one_out_fx_max = *std::max_element(out.leave_one_out_fx.begin(), out.leave_one_out_fx.end());
  return out;
}

}  // namespace gazelab
