#pragma once
// The skin chroma chart of seed 000 §3: how likely a colour is to be skin, over CIE Lab's a and b
// alone (8-bit OpenCV Lab: a, b in 0..255, 128 neutral), so that brightness and shading do not
// matter. Built from skin samples: their a, b accumulated in a 256x256 array, convolved with a 2D
// Gaussian and normalised so that its peak is 1. Charts of several populations (a lab's own
// samples, published skin colours) are combined by their maximum: a colour is as likely skin as
// the population it is likeliest in says, whichever population has the most samples.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gazelab {

class ChromaChart {
 public:
  // Adds the pixels of `bgr` (8-bit, 3 channels) within `region` (empty: all of it).
  void accumulate(const cv::Mat& bgr, const cv::Rect& region = {});
  // Convolves the counts with a Gaussian of `sigma` bins and normalises the peak to 1. Throws
  // std::invalid_argument when nothing was accumulated.
  void finish(double sigma = 2.5);
  bool ready() const { return !chart_.empty(); }
  size_t samples() const { return samples_; }
  // The mean 8-bit Lab (a, b) of the accumulated samples; (128, 128) before any.
  cv::Point2d meanChroma() const;

  // The chart's value at an 8-bit Lab (a, b); 0 before finish().
  float probability(int a, int b) const { return chart_.empty() ? 0.f : chart_.at<float>(a, b); }
  // 255 where the chart is at least `threshold`, else 0: a lookup table indexed [a][b].
  cv::Mat skinTable(double threshold) const;

  // A 16-bit grey PNG, 256x256, row a and column b (0..65535 for 0..1); written atomically.
  // Throws FileError naming the file for an unwritable file, or on load an unreadable one,
  // another size or depth, or an all-zero chart.
  void save(const std::string& path) const;
  static ChromaChart load(const std::string& path);
  // The chart in resources/ (docs/tracking.md says how it was made).
  static ChromaChart defaultChart();
  // The chart of published skin colours in resources/ (every population's skin; it also takes
  // redder and yellower things than a face: the robot's red arms, blonde hair).
  static ChromaChart publishedChart();
  // The maximum of finished charts (std::invalid_argument when one is not finished, or none given).
  static ChromaChart unite(const std::vector<ChromaChart>& charts);

 private:
  cv::Mat counts_ = cv::Mat::zeros(256, 256, CV_64F);
  cv::Mat chart_;  // CV_32F, 0..1
  size_t samples_ = 0;
};

// A published skin colour measurement: CIE L*a*b* (D65) mean and spread of a group of people.
struct SkinColourMeasurement {
  std::string source;  // who measured whom, where on the face
  double L = 0, a = 0, b = 0;
  double sd_L = 5, sd_a = 2.5, sd_b = 2.5;
};

// Reads `source,L,a,b,sd_L,sd_a,sd_b` rows ('#' comments); FileError naming the file, line and
// field for a bad row.
std::vector<SkinColourMeasurement> loadSkinColourMeasurements(const std::string& path);

// `n` colours drawn from the measurement's spread, each seen in 8-bit sRGB at every exposure (a
// share of the measuring light, applied in linear light: the lab's dimmer lighting and shading),
// as a BGR image of one row per exposure, for ChromaChart::accumulate.
cv::Mat skinColourSamples(const SkinColourMeasurement& m, const std::vector<double>& exposures, int n, std::uint64_t seed);

}  // namespace gazelab
