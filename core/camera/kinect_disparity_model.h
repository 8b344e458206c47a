#pragma once
// Herrera's Kinect disparity model (seed 001 §6):
//   depth from corrected disparity   z = 1 / (c1 * dk + c0)                      (Eq. 43)
//   corrected from raw disparity     dk = d + Ddelta(u,v) * exp(alpha0 - alpha1*d) (Eq. 45)
// and the forward model the simulator needs (Eq. 46-47), the raw disparity d that a pixel
// whose true depth is z reads out, through the series of the Lambert W function (Eq. 47).
#include <opencv2/core/mat.hpp>

namespace gazelab {

struct KinectDisparityModel {
  double c0 = 3.3309;
  double c1 = -0.0030711;
  double alpha0 = 1.1;
  double alpha1 = 0.0030;
  cv::Mat distortion;  // Ddelta, CV_32F, one value per depth pixel; empty means zero

  static constexpr int kInvalid = 2047;  // what the Kinect reports where it has no depth

  double spatial(int u, int v) const {
    return distortion.empty() ? 0.0 : static_cast<double>(distortion.at<float>(v, u));
  }
  double correctedFromRaw(double d, int u, int v) const;  // Eq. 45
  double depthFromCorrected(double dk) const { return 1.0 / (c1 * dk + c0); }
  double correctedFromDepth(double z) const { return (1.0 / z - c0) / c1; }  // Eq. 46
  double rawFromCorrected(double dk, int u, int v) const;  // inverse of Eq. 45
  // The same for n pixels of row v at columns u[i] (the simulator's moving pixels): one
  // vectorised exp over them all.
  void rawFromCorrected(int n, const double* dk, const int* u, int v, double* raw) const;
  double depthFromRaw(double d, int u, int v) const { return depthFromCorrected(correctedFromRaw(d, u, v)); }
};

}  // namespace gazelab
