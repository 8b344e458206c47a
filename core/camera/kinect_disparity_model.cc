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
  // Chord steps (the slope of the start kept): from d = dk the error is the correction x (a few
  // units) and each step multiplies it by about alpha1*(change of e), ~1e-4, so three steps
  // take it below 1e-10 disparity units. The exponential is evaluated once: a step of d changes
  // it by the factor exp(alpha1*step), whose 4th-order series is exact to ~1e-9 for the small
  // steps taken (|alpha1*step| < 0.05).
  double d = dk;
  double e = delta * std::exp(alpha0 - alpha1 * d);
  const double inverse_slope = 1.0 / (1.0 - alpha1 * e);
  for (int i = 0; i < 3; ++i) {
    const double step = (d + e - dk) * inverse_slope;
    d -= step;
    const double s = alpha1 * step;
    e = std::abs(s) < 0.05 ? e * (1.0 + s * (1.0 + s * (0.5 + s * (1.0 / 6.0 + s / 24.0)))) : delta * std::exp(alpha0 - alpha1 * d);
  }
  return d;
}

}  // namespace gazelab
