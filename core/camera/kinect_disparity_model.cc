#include "camera/kinect_disparity_model.h"

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace gazelab {

double KinectDisparityModel::correctedFromRaw(double d, int u, int v) const {
  return d + spatial(u, v) * std::exp(alpha0 - alpha1 * d);
}

namespace {

// The inverse of Eq. 45 given delta and e = exp(alpha0 - alpha1 dk). With x = dk - d, Eq. 45
// reads (alpha1 x) exp(-alpha1 x) = z, z = alpha1 delta e, so alpha1 x = -W(-z) (Lambert W,
// Eq. 47) = sum over n of n^(n-1)/n! z^n. For a Kinect (alpha1 ~ 3e-3, |delta| < 10 units) |z| is
// mostly below 0.03, where eight terms are exact to 1e-9 units; Newton's method polishes larger z.
double rawGivenExp(const KinectDisparityModel& m, double dk, double delta, double e) {
  if (delta == 0.0) return dk;
  const double z = m.alpha1 * delta * e;
  const double series =
      z * (1 + z * (1 + z * (1.5 + z * (8.0 / 3 + z * (125.0 / 24 + z * (54.0 / 5 + z * (16807.0 / 720 + z * (2097152.0 / 40320))))))));
  double d = dk - series / m.alpha1;
  if (std::abs(z) < 0.03) return d;
  for (int i = 0; i < 30; ++i) {  // f(d) = d + delta exp(alpha0 - alpha1 d) - dk, increasing while alpha1 x < 1
    const double ed = delta * std::exp(m.alpha0 - m.alpha1 * d);
    const double step = (d + ed - dk) / (1.0 - m.alpha1 * ed);
    d -= step;
    if (std::abs(step) < 1e-12 * (1.0 + std::abs(d))) break;
  }
  return d;
}

}  // namespace

double KinectDisparityModel::rawFromCorrected(double dk, int u, int v) const {
  const double delta = spatial(u, v);
  return delta == 0.0 ? dk : rawGivenExp(*this, dk, delta, std::exp(alpha0 - alpha1 * dk));
}

void KinectDisparityModel::rawFromCorrected(int n, const double* dk, const int* u, int v, double* raw) const {
  if (n <= 0) return;
  thread_local std::vector<double> arg;
  arg.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) arg[static_cast<size_t>(i)] = alpha0 - alpha1 * dk[i];
  cv::Mat a(1, n, CV_64F, arg.data()), e(1, n, CV_64F, raw);
  cv::exp(a, e);  // into raw, then replaced element by element
  const float* pattern = distortion.empty() ? nullptr : distortion.ptr<float>(v);  // spatial(), once a row
  for (int i = 0; i < n; ++i) raw[i] = rawGivenExp(*this, dk[i], pattern ? static_cast<double>(pattern[u[i]]) : 0.0, raw[i]);
}

}  // namespace gazelab
