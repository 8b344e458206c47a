#pragma once
// A colour camera read through OpenCV's VideoCapture: a V4L2 device (/dev/video0), a video file
// or an image sequence (frames/%04d.png). A device is read on its own thread and grab() gives
// its newest frame, stamped with its arrival on the session clock. A file or a sequence plays in
// real time from the moment it is opened: grab() gives the newest frame whose time has come (a
// file's own timestamps; a sequence at `rate_hz`, ending at its first missing number), so a slow
// reader drops frames as it would with a device. The images must have the lab's image size: others are refused, frame by frame, in
// status(). nominalModel() is the caller's: the lens at the head's current zoom and focus.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "devices/camera.h"
#include "devices/rate_meter.h"
#include "util/clock.h"

namespace cv {
class VideoCapture;
}

namespace gazelab {

class VideoCaptureCamera final : public Camera {
 public:
  VideoCaptureCamera(std::string name, std::string source, int width, int height, double rate_hz, const Clock& clock,
                     std::function<CameraModel()> model);
  ~VideoCaptureCamera() override;
  VideoCaptureCamera(const VideoCaptureCamera&) = delete;
  VideoCaptureCamera& operator=(const VideoCaptureCamera&) = delete;

  DeviceStatus status() const override;
  std::optional<ImageFrame> grab() override;
  CameraModel nominalModel() const override { return model_(); }

 private:
  void readDevice();
  bool accept(const cv::Mat& image);  // the lab's size, or refused in status()
  std::string name_, source_;
  int width_, height_;
  double rate_hz_;
  const Clock& clock_;
  std::function<CameraModel()> model_;
  std::unique_ptr<cv::VideoCapture> capture_;
  bool live_ = false;
  bool sequence_ = false;  // frames/%04d.png
  TimestampNs opened_ = 0;
  std::int64_t next_index_ = 0;       // a file's next frame
  std::optional<ImageFrame> ahead_;   // a file's frame read, its time not yet come
  mutable std::mutex mutex_;
  std::optional<ImageFrame> newest_;  // a device's, not yet grabbed
  std::int64_t frames_ = 0;          // a device's, numbering them
  RateMeter rate_;
  std::string problem_;
  bool ended_ = false;
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace gazelab
