#include "calibration/board.h"

#include <algorithm>
#include <fnmatch.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "recording/image_file.h"

namespace gazelab {

namespace fs = std::filesystem;

BoardSpec BoardSpec::parse(const std::string& size, double square, bool square_allowed) {
  BoardSpec b;
  char x = 0;
  char rest = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &b.cols, &x, &b.rows, &rest) != 3 || (x != 'x' && x != 'X'))
    throw std::invalid_argument("board '" + size + "': expected inner corners as COLSxROWS, for example 9x6");
  if (b.cols < 2 || b.rows < 2) throw std::invalid_argument("board '" + size + "': needs at least 2x2 inner corners");
  if (b.cols == b.rows && !square_allowed)
    throw std::invalid_argument("board '" + size + "': a square board has no defined orientation; use one with COLS != ROWS");
  if (!(square > 0)) throw std::invalid_argument("square size must be positive (metres)");
  b.square = square;
  return b;
}

std::vector<cv::Point3f> BoardSpec::objectPoints() const {
  std::vector<cv::Point3f> p;
  p.reserve(static_cast<size_t>(cols * rows));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) p.emplace_back(static_cast<float>(c * square), static_cast<float>(r * square), 0.f);
  return p;
}

std::optional<std::vector<cv::Point2f>> detectBoard(const cv::Mat& image, const BoardSpec& board, int refine_half_window,
                                                    const cv::Rect& search) {
  if (!search.empty()) {
    const cv::Rect r = search & cv::Rect(0, 0, image.cols, image.rows);
    if (r.width < 16 || r.height < 16) return std::nullopt;
    auto corners = detectBoard(image(r), board, refine_half_window);
    if (corners)
      for (auto& c : *corners) c += cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y));
    return corners;
  }
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else grey = image;
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(board.cols, board.rows);
  if (!cv::findChessboardCorners(grey, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  // A misdetected corner breaks the grid's smoothness: along rows and columns the second
  // difference of neighbouring corners stays a small part of their spacing under perspective
  // and lens distortion. Such a view is refused rather than fitted.
  double spacing = 1e9;
  auto at = [&](int r, int c) { return corners[static_cast<size_t>(r * board.cols + c)]; };
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c) {
      const cv::Point2f p = at(r, c);
      for (const auto& [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
        if (r + 2 * dr >= board.rows || c + 2 * dc >= board.cols) {
          if (r + dr < board.rows && c + dc < board.cols) spacing = std::min(spacing, static_cast<double>(cv::norm(at(r + dr, c + dc) - p)));
          continue;
        }
        const cv::Point2f q = at(r + dr, c + dc), w = at(r + 2 * dr, c + 2 * dc);
        const double step = 0.5 * cv::norm(w - p);
        spacing = std::min(spacing, static_cast<double>(cv::norm(q - p)));
        if (cv::norm(p - 2 * q + w) > std::max(1.5, 0.25 * step)) return std::nullopt;
      }
    }
  // Sub-pixel refinement in a window that stays within the corner's four squares: OpenCV's
  // samples use a half size of 11 px, which small or steeply tilted boards cannot hold.
  const int half = refine_half_window > 0 ? refine_half_window : std::clamp(static_cast<int>(0.5 * spacing), 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
  return corners;
}

namespace {

bool isImageName(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm" || ext == ".ppm" || ext == ".tif" || ext == ".tiff";
}

[[noreturn]] void fail(const std::string& file, const std::string& message) { throw FileError({FileIssue{file, 0, "", message}}); }

}  // namespace

FolderViews loadBoardViews(const std::string& folder, const BoardSpec& board, const std::string& pattern, int refine_half_window) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) fail(folder, "is not a folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && isImageName(e.path()) && fnmatch(pattern.c_str(), e.path().filename().c_str(), 0) == 0)
      files.push_back(e.path());
  if (ec) fail(folder, "cannot be listed: " + ec.message());
  if (files.empty()) fail(folder, "holds no images named " + pattern + " (png, jpg, bmp, pgm, ppm, tif)");
  std::sort(files.begin(), files.end());

  FolderViews out;
  std::vector<std::pair<fs::path, cv::Mat>> images;
  std::map<std::pair<int, int>, int> sizes;
  for (const fs::path& f : files) {
    try {
      cv::Mat image = readImageFile(f.string(), cv::IMREAD_GRAYSCALE);
      ++sizes[{image.cols, image.rows}];
      images.emplace_back(f, std::move(image));
    } catch (const FileError& e) {
      out.rejected.push_back(e.issues().front().toString());
    }
  }
  if (images.empty()) return out;
  // One camera at one resolution: the size most images have; the others are named.
  const auto common = std::max_element(sizes.begin(), sizes.end(), [](const auto& x, const auto& y) { return x.second < y.second; })->first;
  out.image_size = cv::Size(common.first, common.second);
  std::vector<FileIssue> size_issues;
  for (const auto& [f, image] : images) {
    if (image.size() != out.image_size) {
      size_issues.push_back({f.string(), 0, "", "is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + ", the other images " +
                                                    std::to_string(out.image_size.width) + "x" + std::to_string(out.image_size.height) +
                                                    ": one calibration needs one camera at one resolution"});
      continue;
    }
    auto corners = detectBoard(image, board, refine_half_window);
    if (!corners) {
      out.rejected.push_back(f.string() + ": no " + board.sizeText() +
                             " board found (inner corners COLSxROWS; the whole board must be in view, its corners consistent)");
      continue;
    }
    out.views.push_back({f.string(), std::move(*corners)});
  }
  if (!size_issues.empty()) throw FileError(size_issues);
  return out;
}

}  // namespace gazelab
