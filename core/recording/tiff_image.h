#pragma once
// Lossless TIFF written through libtiff itself, for the Kinect's raw disparity (16-bit grey) and
// the active head's colour images (8-bit BGR): OpenCV's TIFF writer cannot set a compression
// level, and its LZW (3.6 ms a disparity frame), like PNG's per-row filter search and deflate
// (4 ms a 320x240 head image), was the recorder's bottleneck. Zstandard at level 1 over TIFF's
// horizontal predictor is lossless and several times as fast; any libtiff 4.0.10 or later (and
// OpenCV's imread, which gives BGR back) reads it. Without Zstandard in libtiff: LZW.
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazelab {

// Keeps one Zstandard context for every image it writes (libtiff makes one per file, a fifth of
// the time), compresses the strips itself and hands them to libtiff as they are. Not shared
// between threads: one writer per recording thread.
class TiffWriter {
 public:
  TiffWriter();
  ~TiffWriter();
  TiffWriter(const TiffWriter&) = delete;
  TiffWriter& operator=(const TiffWriter&) = delete;

  // Writes `image` (CV_16UC1, CV_8UC1, or CV_8UC3 in OpenCV's BGR order, stored as TIFF's RGB) to
  // `path`; throws std::invalid_argument for another image and std::runtime_error for a file it
  // cannot write, naming the file.
  void write(const std::string& path, const cv::Mat& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazelab
