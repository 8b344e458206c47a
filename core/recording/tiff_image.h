#pragma once
// 16-bit greyscale TIFF written through libtiff itself, for the Kinect's raw disparity: OpenCV's
// TIFF writer cannot set a compression level, and its LZW (3.6 ms a frame) was the recorder's
// bottleneck. Zstandard at level 1 is lossless, as small, and twice as fast; any libtiff 4.0.10
// or later (and OpenCV's imread) reads it. Without Zstandard in libtiff: LZW.
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazelab {

// Writes `image` (CV_16UC1) to `path`; throws std::runtime_error naming the file.
void writeTiff16(const std::string& path, const cv::Mat& image);

}  // namespace gazelab
