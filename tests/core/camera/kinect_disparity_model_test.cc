#include "camera/kinect_disparity_model.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "devices/rgbd_camera.h"
#include "sim/sim_lab.h"

namespace gazelab {
namespace {

TEST(KinectDisparityModel, ForwardAndBackwardModelsInvert) {
  KinectDisparityModel m;
  m.distortion = cv::Mat(480, 640, CV_32F, cv::Scalar(3.0f));
  for (double z : {0.6, 1.0, 1.5, 2.5, 4.0}) {
    const double d = m.rawFromCorrected(m.correctedFromDepth(z), 100, 100);
    EXPECT_NEAR(m.depthFromRaw(d, 100, 100), z, 1e-9 * z);
    EXPECT_NE(d, m.correctedFromDepth(z));  // the pattern really shifts the raw reading
  }
}

// The batch inverse (one vectorised exp for a row's moving pixels) gives the scalar one's values,
// for weak, strong (Newton's) and zero patterns alike.
TEST(KinectDisparityModel, BatchInverseMatchesTheScalarOne) {
  KinectDisparityModel m;
  m.distortion = cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f));
  std::vector<int> u;
  std::vector<double> dk;
  for (int i = 0; i < 300; ++i) {
    u.push_back(2 * i);
    m.distortion.at<float>(7, 2 * i) = i % 3 == 0 ? 0.0f : static_cast<float>((i % 2 ? 1 : -1) * (0.5 + 0.2 * i));  // up to 60 units
    dk.push_back(m.correctedFromDepth(0.5 + 0.01 * i));
  }
  std::vector<double> raw(u.size());
  m.rawFromCorrected(static_cast<int>(u.size()), dk.data(), u.data(), 7, raw.data());
  for (size_t i = 0; i < u.size(); ++i) {
    const double scalar = m.rawFromCorrected(dk[i], u[i], 7);
    EXPECT_NEAR(raw[i], scalar, 1e-9 * std::abs(scalar)) << i;
    EXPECT_NEAR(m.correctedFromRaw(raw[i], u[i], 7), dk[i], 1e-6) << i;
  }
}

// The inverse holds for either sign of the pattern and for patterns far stronger than a
// Kinect's, where the Lambert W series no longer suffices on its own.
TEST(KinectDisparityModel, InverseHoldsForStrongAndNegativePatterns) {
  KinectDisparityModel m;
  for (float delta : {-8.0f, 0.5f, 9.0f, 40.0f, 60.0f}) {
    m.distortion = cv::Mat(4, 4, CV_32F, cv::Scalar(delta));
    for (double dk : {250.0, 500.0, 800.0, 1040.0}) {
      const double d = m.rawFromCorrected(dk, 1, 2);
      EXPECT_NEAR(m.correctedFromRaw(d, 1, 2), dk, 1e-8) << "delta " << delta << " dk " << dk;
    }
  }
}

// The simulated Kinect's raw disparity, read back through Herrera's backward model with the
// device's true parameters, gives the true depth within the noise the simulator injected.
TEST(KinectDisparityModel, SimulatedDisparityInvertsToTrueDepthWithinNoise) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  for (std::uint64_t seed : {1u, 2u}) {
    SimLab sim(lab, seed);
    sim.step(0.7);
    const RgbdFrame f = *sim.kinect().grab();
    const cv::Mat z = sim.renderTrueDepth();
    const KinectTruth& truth = sim.kinectTruth();
    double sum = 0, sum2 = 0;
    int n = 0, far_off = 0;
    for (int v = 0; v < z.rows; v += 2)
      for (int u = 0; u < z.cols; u += 2) {
        const std::uint16_t d = f.disparity.at<std::uint16_t>(v, u);
        const double zt = z.at<float>(v, u);
        if (d == KinectDisparityModel::kInvalid || zt < 0.5 || zt > 6.0) continue;
        const double zm = truth.disparity.depthFromRaw(d, u, v);
        // Compare in disparity units, where the Kinect's noise is homogeneous.
        const double e = truth.disparity.correctedFromDepth(zm) - truth.disparity.correctedFromDepth(zt);
        sum += e;
        sum2 += e * e;
        ++n;
        if (std::abs(e) > 6 * truth.noise_disparity + 1) ++far_off;
      }
    ASSERT_GT(n, 50000);
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    // Injected: Gaussian sigma plus rounding to whole disparity units.
    const double expected = std::sqrt(truth.noise_disparity * truth.noise_disparity + 1.0 / 12.0);
    EXPECT_NEAR(mean, 0.0, 0.05) << "seed " << seed;
    EXPECT_NEAR(sd, expected, 0.1 * expected) << "seed " << seed;
    EXPECT_LT(far_off, n / 1000) << "seed " << seed;
    // Without the spatial correction the same readings are measurably worse.
    double sum_nc2 = 0;
    for (int v = 0; v < z.rows; v += 2)
      for (int u = 0; u < z.cols; u += 2) {
        const std::uint16_t d = f.disparity.at<std::uint16_t>(v, u);
        const double zt = z.at<float>(v, u);
        if (d == KinectDisparityModel::kInvalid || zt < 0.5 || zt > 6.0) continue;
        const double e = d - truth.disparity.correctedFromDepth(zt);
        sum_nc2 += e * e;
      }
    EXPECT_GT(std::sqrt(sum_nc2 / n), 1.2 * sd);
  }
}

}  // namespace
}  // namespace gazelab
