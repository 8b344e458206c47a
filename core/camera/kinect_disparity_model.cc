#include "camera/kinect_disparity_model.h"

#include <cmath>

namespace gazelab {

double KinectDisparityModel::correctedFromRaw(double d, int u, int v) const {
  return d + spatial(u, v) * std::exp(alpha0 - alpha1 * d);
}

double KinectDisparityModel::rawFromCorrected(double dk, int u, int v) const {
  const double delta = spatial(u, v);
  if (delta == 0.0) return dk;
  // With x = dk - d, Eq. 45 reads (alpha1 x) exp(-alpha1 x) = z, z = alpha1 delta exp(alpha0 - alpha1 dk),
  // so alpha1 x = -W(-z) (Lambert W, Eq. 47) = sum over n of n^(n-1)/n! z^n. For a Kinect
  // (alpha1 ~ 3e-3, |delta| < 10 units) |z| is mostly below 0.03, where eight terms are exact
  // to 1e-9 units; Newton's method polishes larger z.
  const double z = alpha1 * delta * std::exp(alpha0 - alpha1 * dk);
  const double series =
      z * (1 + z * (1 + z * (1.5 + z * (8.0 / 3 + z * (125.0 / 24 + z * (54.0 / 5 + z * (16807.0 / 720 + z * (2097152.0 / 40320))))))));
  double d = dk - series / alpha1;
  if (std::abs(z) < 0.03) return d;
  for (int i = 0; i < 30; ++i) {  // f(d) = d + delta exp(alpha0 - alpha1 d) - dk, increasing while alpha1 x < 1
    const double e = delta * std::exp(alpha0 - alpha1 * d);
    const double step = (d + e - dk) / (1.0 - alpha1 * e);
    d -= step;
    if (std::abs(step) < 1e-12 * (1.0 + std::abs(d))) break;
  }
  return d;
}

}  // namespace gazelab
