#include "camera/kinect_disparity_model.h"

#include <cmath>

namespace gazelab {

double KinectDisparityModel::correctedFromRaw(double d, int u, int v) const {
  return d + spatial(u, v) * std::exp(alpha0 - alpha1 * d);
}

double KinectDisparityModel::rawFromCorrected(double dk, int u, int v) const {
  const double delta = spatial(u, v);
  if (delta == 0.0) return dk;
  // f(d) = d + delta*exp(alpha0 - alpha1 d) - dk is monotone for |alpha1*delta*e^...| < 1.
  double d = dk;
  for (int i = 0; i < 6; ++i) {
    const double e = delta * std::exp(alpha0 - alpha1 * d);
    const double f = d + e - dk;
    const double df = 1.0 - alpha1 * e;
    d -= f / df;
    if (std::abs(f) < 1e-9) break;
  }
  return d;
}

}  // namespace gazelab
