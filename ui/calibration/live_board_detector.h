#pragma once
// Finds the board in the latest live frame on its own thread, so the UI never waits on the
// detector (a failed search of a whole image can take OpenCV a second). Frames that arrive
// while it is busy are dropped: it always works on the newest.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "calibration/board.h"
#include "wizard_spec.h"

namespace gazelab {

class LiveBoardDetector {
 public:
  LiveBoardDetector(const BoardSpec& board, std::vector<WizardChannel> channels);
  ~LiveBoardDetector();
  LiveBoardDetector(const LiveBoardDetector&) = delete;
  LiveBoardDetector& operator=(const LiveBoardDetector&) = delete;

  // `region`: where the board should be in the first channel, when known.
  void submit(const LabSnapshot& s, std::optional<cv::Rect> region = std::nullopt);
  std::optional<BoardDetection> latest() const;

 private:
  void run();
  std::optional<std::vector<cv::Point2f>> find(size_t channel, const cv::Mat& image, const std::optional<cv::Rect>& region);

  BoardSpec board_;
  std::vector<WizardChannel> channels_;
  std::vector<cv::Rect> last_found_;   // per channel: where the board was last, searched first
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::pair<LabSnapshot, std::optional<cv::Rect>>> pending_;
  std::optional<BoardDetection> latest_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace gazelab
