#pragma once
// The skin chroma chart of seed 000 §3: how likely a colour is to be skin, over CIE Lab's a and b
// alone (8-bit OpenCV Lab: a, b in 0..255, 128 neutral), so that brightness and shading do not
// matter. Built from skin samples: their a, b accumulated in a 256x256 array, convolved with a 2D
// Gaussian and normalised so that its peak is 1.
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

 private:
  cv::Mat counts_ = cv::Mat::zeros(256, 256, CV_64F);
  cv::Mat chart_;  // CV_32F, 0..1
  size_t samples_ = 0;
};

}  // namespace gazelab
