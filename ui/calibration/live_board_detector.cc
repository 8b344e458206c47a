#include "live_board_detector.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace gazelab {

LiveBoardDetector::LiveBoardDetector(const BoardSpec& board, std::vector<WizardChannel> channels)
    : board_(board), channels_(std::move(channels)), last_found_(channels_.size()) {
  thread_ = std::thread([this] { run(); });
}

LiveBoardDetector::~LiveBoardDetector() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LiveBoardDetector::submit(const LabSnapshot& s, std::optional<cv::Rect> region) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::make_pair(s, region);
  }
  wake_.notify_all();
}

std::optional<BoardDetection> LiveBoardDetector::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::optional<std::vector<cv::Point2f>> LiveBoardDetector::find(size_t c, const cv::Mat& image, const std::optional<cv::Rect>& region) {
  if (image.empty()) return std::nullopt;
  const cv::Rect all(0, 0, image.cols, image.rows);
  std::optional<std::vector<cv::Point2f>> corners;
  // Near where it was, then where the caller expects it, then everywhere.
  if (last_found_[c].area() > 0) {
    const cv::Rect& r = last_found_[c];
    const int grow = std::max(40, r.width / 2);
    corners = detectBoard(image, board_, 0, cv::Rect(r.x - grow, r.y - grow, r.width + 2 * grow, r.height + 2 * grow) & all);
  }
  if (!corners && region) corners = detectBoard(image, board_, 0, *region & all);
  if (!corners && !region) corners = detectBoard(image, board_);
  last_found_[c] = corners ? cv::boundingRect(*corners) : cv::Rect();
  return corners;
}

void LiveBoardDetector::run() {
  std::optional<BoardDetection> previous;
  for (;;) {
    std::pair<LabSnapshot, std::optional<cv::Rect>> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
    }
    BoardDetection d;
    d.snapshot = std::move(job.first);
    for (size_t c = 0; c < channels_.size(); ++c)
      d.corners.push_back(find(c, channelImage(d.snapshot, channels_[c]), c == 0 ? job.second : std::nullopt));
    if (previous && d.corners[0] && previous->corners[0] && previous->corners[0]->size() == d.corners[0]->size()) {
      double worst = 0;
      for (size_t i = 0; i < d.corners[0]->size(); ++i) worst = std::max(worst, cv::norm((*d.corners[0])[i] - (*previous->corners[0])[i]));
      d.still = worst < 1.0;
    }
    previous = d;
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = std::move(d);
  }
}

}  // namespace gazelab
