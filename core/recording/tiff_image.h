#pragma once
// 16-bit greyscale TIFF written through libtiff itself, for the Kinect's raw disparity: OpenCV's
// TIFF writer cannot set a compression level, and its LZW (3.6 ms a frame) was the recorder's
// bottleneck. Zstandard at level 1 over TIFF's horizontal predictor is lossless, smaller, and
// three times as fast; any libtiff 4.0.10 or later (and OpenCV's imread) reads it. Without
// Zstandard in libtiff: LZW.
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazelab {

// Keeps one Zstandard context for every image it writes (libtiff makes one per file, a fifth of
// the time), compresses the strips itself and hands them to libtiff as they are. Not shared
// between threads: one writer per recording thread.
class Tiff16Writer {
 public:
  Tiff16Writer();
  ~Tiff16Writer();
  Tiff16Writer(const Tiff16Writer&) = delete;
  Tiff16Writer& operator=(const Tiff16Writer&) = delete;

  // Writes `image` (CV_16UC1) to `path`; throws std::invalid_argument for another image and
  // std::runtime_error for a file it cannot write, naming the file.
  void write(const std::string& path, const cv::Mat& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazelab
