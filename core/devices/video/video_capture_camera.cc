#include "devices/video/video_capture_camera.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace gazelab {

VideoCaptureCamera::VideoCaptureCamera(std::string name, std::string source, int width, int height, double rate_hz, const Clock& clock,
                                       std::function<CameraModel()> model)
    : name_(std::move(name)), source_(std::move(source)), width_(width), height_(height), rate_hz_(rate_hz), clock_(clock), model_(std::move(model)) {
  live_ = source_.rfind("/dev/video", 0) == 0;
  sequence_ = source_.find('%') != std::string::npos;
  capture_ = std::make_unique<cv::VideoCapture>();
  const bool opened = live_ ? capture_->open(source_, cv::CAP_V4L2) : capture_->open(source_);
  opened_ = clock_.now();
  if (!opened) {
    problem_ = source_ + ": OpenCV cannot open it (" + (live_ ? "no such V4L2 device, or it is busy" : "no such file, or not a video or image sequence") + ")";
    ended_ = true;
    return;
  }
  if (live_) {
    capture_->set(cv::CAP_PROP_FRAME_WIDTH, width_);
    capture_->set(cv::CAP_PROP_FRAME_HEIGHT, height_);
    thread_ = std::thread([this] { readDevice(); });
  }
}

VideoCaptureCamera::~VideoCaptureCamera() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

bool VideoCaptureCamera::accept(const cv::Mat& image) {
  if (image.cols == width_ && image.rows == height_ && image.type() == CV_8UC3) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  problem_ = source_ + ": a " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " image with " + std::to_string(image.channels()) +
             " channel(s); the lab's head cameras give " + std::to_string(width_) + "x" + std::to_string(height_) + " colour";
  return false;
}

void VideoCaptureCamera::readDevice() {
  cv::Mat image;
  while (!quit_) {
    if (!capture_->read(image) || image.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      problem_ = source_ + ": the device gives no more frames";
      ended_ = true;
      return;
    }
    const TimestampNs arrival = clock_.now();
    if (!accept(image)) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    newest_ = ImageFrame{arrival, frames_++, image.clone()};
    rate_.tick(arrival);
    problem_.clear();
  }
}

std::optional<ImageFrame> VideoCaptureCamera::grab() {
  if (live_) {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(newest_, std::nullopt);
  }
  if (ended_) return std::nullopt;
  // A file: read on until the next frame's time is still to come; give the newest before it.
  const TimestampNs now = clock_.now();
  std::optional<ImageFrame> out;
  while (true) {
    if (!ahead_) {
      cv::Mat image;
      const double position_ms = capture_->get(cv::CAP_PROP_POS_MSEC);  // the next frame's time, before it is read
      if (!capture_->read(image) || image.empty()) {
        std::lock_guard<std::mutex> lock(mutex_);
        ended_ = true;
        if (problem_.empty()) problem_ = source_ + ": the end of the recording";
        break;
      }
      // A video file has its frames' times; an image sequence has none of its own (OpenCV numbers
      // it at a nominal 25 Hz) and plays at rate_hz.
      const double t = sequence_ ? static_cast<double>(next_index_) / rate_hz_ : position_ms / 1000.0;
      ahead_ = ImageFrame{opened_ + fromSeconds(t), next_index_++, image};
    }
    if (ahead_->stamp > now) break;
    if (accept(ahead_->image)) out = std::move(ahead_);
    ahead_.reset();
  }
  if (out) {
    std::lock_guard<std::mutex> lock(mutex_);
    rate_.tick(now);
  }
  return out;
}

DeviceStatus VideoCaptureCamera::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  DeviceStatus s;
  s.name = name_ + " (" + source_ + ")";
  s.connected = !ended_;
  s.fault = !problem_.empty();
  s.message = problem_;
  s.frame_rate = rate_.hz(clock_.now());
  return s;
}

}  // namespace gazelab
