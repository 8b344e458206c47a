#pragma once
// Colour frames as JPEG through libjpeg(-turbo) itself: it takes OpenCV's BGR rows as they are,
// where OpenCV's writer first copies each row into RGB order. The files are byte for byte
// those of cv::imwrite at the same quality, in three quarters of the time.
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazelab {

// Not shared between threads: one writer per recording thread.
class JpegWriter {
 public:
  explicit JpegWriter(int quality = 95);
  ~JpegWriter();
  JpegWriter(const JpegWriter&) = delete;
  JpegWriter& operator=(const JpegWriter&) = delete;

  // Writes `image` (CV_8UC3 BGR or CV_8UC1) to `path`; throws std::invalid_argument for another
  // image and std::runtime_error for a file it cannot write or encode, naming the file.
  void write(const std::string& path, const cv::Mat& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazelab
