#include "tracking/skin_face_detector.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazelab {

namespace {

// The part of a patch that is the face: all of it, unless the patch narrows below the face (the
// neck) and widens again further down (a skin-coloured shirt or bare shoulders joined to it),
// when it ends at the narrowest row between. Row widths (extents) are smoothed over three rows
// against the mask's ragged edges.
cv::Rect facePart(const cv::Mat& labels, int label, const cv::Rect& box) {
  // Each row's extent, first to last pixel: the eyes and the mouth are holes, not narrowings.
  std::vector<double> w(static_cast<size_t>(box.height), 0.0);
  for (int y = 0; y < box.height; ++y) {
    const int* row = labels.ptr<int>(box.y + y);
    int first = -1, last = -1;
    for (int x = box.x; x < box.br().x; ++x)
      if (row[x] == label) {
        if (first < 0) first = x;
        last = x;
      }
    w[static_cast<size_t>(y)] = first < 0 ? 0.0 : last - first + 1.0;
  }
  std::vector<double> smooth(w.size());
  for (size_t y = 0; y < w.size(); ++y) {
    const size_t a = y > 0 ? y - 1 : y, b = std::min(w.size() - 1, y + 1);
    double sum = 0;
    for (size_t k = a; k <= b; ++k) sum += w[k];
    smooth[y] = sum / static_cast<double>(b - a + 1);
  }
  double widest = 0;
  size_t neck = 0;
  bool narrowed = false;
  for (size_t y = 0; y < smooth.size(); ++y) {
    if (!narrowed) {
      widest = std::max(widest, smooth[y]);
      // A face is taller than it is wide: a narrower row nearer its top (the forehead's edge
      // under the hair) is no neck.
      if (smooth[y] < 0.8 * widest && static_cast<double>(y) >= widest) {
        narrowed = true;
        neck = y;
      }
      continue;
    }
    if (smooth[y] < smooth[neck]) neck = y;
    if (smooth[y] > 1.3 * smooth[neck] && smooth[y] > 0.9 * widest) {
      // The face's columns: those of its rows.
      int x0 = box.br().x, x1 = box.x - 1;
      for (int r = box.y; r <= box.y + static_cast<int>(neck); ++r) {
        const int* row = labels.ptr<int>(r);
        for (int x = box.x; x < box.br().x; ++x)
          if (row[x] == label) {
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
          }
      }
      return cv::Rect(x0, box.y, x1 - x0 + 1, static_cast<int>(neck) + 1);
    }
  }
  return box;
}

}  // namespace

SkinFaceDetector::SkinFaceDetector(const ChromaChart& chart, const SkinFaceOptions& options)
    : table_(chart.skinTable(options.threshold)), options_(options) {
  if (!chart.ready()) throw std::invalid_argument("skin face detector: the chroma chart is not finished");
  if (options.step < 1) throw std::invalid_argument("skin face detector: step must be at least 1");
}

cv::Mat blockMeans(const cv::Mat& bgr, int step) {
  cv::Mat out;
  // OpenCV's own 2x2 path is vectorised (and rounds halves up, not to even).
  if (step < 3 || bgr.cols % step != 0 || bgr.rows % step != 0 || bgr.type() != CV_8UC3) {
    cv::resize(bgr, out, cv::Size(bgr.cols / step, bgr.rows / step), 0, 0, cv::INTER_AREA);
    return out;
  }
  out.create(bgr.rows / step, bgr.cols / step, CV_8UC3);
  const int samples = bgr.cols * 3;
  std::vector<int> column_sums(static_cast<size_t>(samples));
  const float scale = 1.f / static_cast<float>(step * step);  // OpenCV's: the sum times the area's reciprocal, rounded
  for (int y = 0; y < out.rows; ++y) {
    std::fill(column_sums.begin(), column_sums.end(), 0);
    for (int r = 0; r < step; ++r) {
      const uchar* in = bgr.ptr<uchar>(y * step + r);
      for (int k = 0; k < samples; ++k) column_sums[static_cast<size_t>(k)] += in[k];
    }
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < out.cols; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int i = 0; i < step; ++i) sum += column_sums[static_cast<size_t>((x * step + i) * 3 + c)];
        o[x * 3 + c] = cv::saturate_cast<uchar>(static_cast<float>(sum) * scale);
      }
  }
  return out;
}

cv::Mat SkinFaceDetector::skinMask(const cv::Mat& image) const {
  if (image.type() != CV_8UC3) throw std::invalid_argument("skin face detector: needs an 8-bit colour image");
  // One sample per step x step block, its mean: as cheap as skipping pixels, and the sensor's
  // noise, which scatters single pixels' chroma off the chart, averages out.
  cv::Mat sampled = image;
  if (options_.step > 1) sampled = blockMeans(image, options_.step);
  cv::Mat lab;
  cv::cvtColor(sampled, lab, cv::COLOR_BGR2Lab);
  cv::Mat mask(lab.size(), CV_8U);
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* p = lab.ptr<cv::Vec3b>(y);
    uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < lab.cols; ++x) m[x] = table_.at<uchar>(p[x][1], p[x][2]);
  }
  return mask;
}

std::optional<SkinFace> SkinFaceDetector::detect(const cv::Mat& image, const cv::Rect& follow) const {
  cv::Mat mask = skinMask(image);
  // Closed, so that the eyes, brows and mouth do not cut the face's patch apart.
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double sx = static_cast<double>(image.cols) / mask.cols, sy = static_cast<double>(image.rows) / mask.rows;
  // The followed face's box in the mask's samples.
  const cv::Rect2d followed(follow.x / sx, follow.y / sy, follow.width / sx, follow.height / sy);
  int best = -1, best_area = options_.min_pixels - 1;
  bool best_followed = false;
  double best_fill = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    const cv::Rect2d box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
                         stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const double fill = area / box.area();
    if (area < options_.min_pixels || fill > options_.max_fill) continue;
    const bool is_followed = followed.area() > 0 && (box & followed).area() >= 0.3 * std::min(box.area(), followed.area());
    if ((is_followed && !best_followed) || (is_followed == best_followed && area > best_area)) {
      best = i;
      best_area = area;
      best_followed = is_followed;
      best_fill = fill;
    }
  }
  if (best < 0) return std::nullopt;
  SkinFace f;
  const cv::Rect part = facePart(labels, best, cv::Rect(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                                                         stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT)));
  const int left = part.x, top = part.y, width = part.width, height = part.height;
  f.box = cv::Rect(cv::Point(static_cast<int>(left * sx), static_cast<int>(top * sy)),
                   cv::Point(static_cast<int>((left + width) * sx), static_cast<int>((top + height) * sy)));
  f.centre = cv::Point2d(f.box.x + 0.5 * f.box.width, f.box.y + 0.5 * f.box.height);
  f.pixels = best_area;
  f.fill = best_fill;
  f.followed = best_followed;
  return f;
}

cv::Rect FollowedFace::box(TimestampNs now) const {
  return stamp_ > 0 && now >= stamp_ && now - stamp_ <= fromSeconds(hold_s_) ? box_ : cv::Rect();
}

void FollowedFace::update(const SkinFace& face, bool eyes_seen, TimestampNs now) {
  if (!eyes_seen && !face.followed) return;
  box_ = face.box;
  stamp_ = now;
}

}  // namespace gazelab
