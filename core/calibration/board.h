#pragma once
// Calibration boards and the views of them that a calibration is fitted to: a chessboard's
// inner corners, found with sub-pixel accuracy in images from a folder or a live camera.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazelab {

struct BoardSpec {
  int cols = 9;          // inner corners along a row
  int rows = 6;          // inner corners along a column
  double square = 0.025; // side of a square, metres

  // "9x6" with the square side in metres; throws std::invalid_argument naming what is wrong.
  // A square board (9x9) has no defined orientation and is refused unless `square_allowed`
  // (the robot-marker calibration resolves a square marker's orientation from the hand poses).
  static BoardSpec parse(const std::string& size, double square, bool square_allowed = false);
  // Corner positions on the board (z = 0), row by row, in the order OpenCV reports them.
  std::vector<cv::Point3f> objectPoints() const;
  std::string sizeText() const { return std::to_string(cols) + "x" + std::to_string(rows); }
};

// One image in which the whole board was found.
struct BoardView {
  std::string source;               // file name or "live view N"
  std::vector<cv::Point2f> corners; // sub-pixel, in objectPoints() order
};

// The board's inner corners in an image (grey or BGR), refined to sub-pixel; nothing when the
// whole board is not in view or a corner is misplaced. refine_half_window: cornerSubPix's
// half window in pixels; 0 sizes it from the corner spacing (at most 11, OpenCV's samples').
// search: where to look (empty: everywhere). A failed search of a whole 640x480 image for a
// small board takes OpenCV seconds, so a caller that can predict the board gives the region.
std::optional<std::vector<cv::Point2f>> detectBoard(const cv::Mat& image, const BoardSpec& board, int refine_half_window = 0,
                                                    const cv::Rect& search = {});

// Every image of a folder, in name order, with the board found in it or the reason it was not.
struct FolderViews {
  cv::Size image_size;
  std::vector<BoardView> views;
  std::vector<std::string> rejected;  // "FILE: reason", one per image that gave no view
};
// `pattern` selects file names (shell wildcards, "left*.jpg"). Throws FileError when the
// folder cannot be read, holds no matching images, or its images differ in size; images that
// cannot be decoded (unreadable or truncated) or show no board are rejected, with the reason.
FolderViews loadBoardViews(const std::string& folder, const BoardSpec& board, const std::string& pattern = "*",
                           int refine_half_window = 0);

}  // namespace gazelab
