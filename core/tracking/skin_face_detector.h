#pragma once
// Skin-colour face detection (seed 000 §3): every `step`-th pixel of each row and column is
// looked up in the chroma chart; pixels at or above the threshold are skin; the largest
// face-shaped patch of skin is the face, its centre the centre of its bounding rectangle. A
// patch that narrows at the neck and widens again below it (a skin-coloured shirt joined to the
// face) ends at the neck. It also keeps the active head on the face when the gaze tracker drops out.
#include <optional>

#include <opencv2/core/mat.hpp>

#include "tracking/chroma_chart.h"
#include "util/clock.h"

namespace gazelab {

struct SkinFaceOptions {
  double threshold = 0.3;  // chart probability from which a pixel is skin
  int step = 4;            // pixel skipping: one pixel in `step` along rows and columns
  int min_pixels = 12;     // sampled pixels a patch needs to be a face
  // A face with its neck fills an ellipse-like outline, under 0.88 of its bounding rectangle;
  // patches that fill more are flat rectangles (posters, boxes) of skin colour, not faces.
  double max_fill = 0.88;
  // How long a followed face (FollowedFace) may go unseen before a larger patch elsewhere is taken.
  double follow_s = 1.0;
};

// The mean of each step x step block of an 8-bit colour image: cv::resize's INTER_AREA to the
// bit, faster when the image is a whole number of blocks of 3 px or more (OpenCV then sums each
// output sample's inputs through an offset table); otherwise cv::resize itself.
cv::Mat blockMeans(const cv::Mat& bgr, int step);

struct SkinFace {
  cv::Rect box;         // in image pixels
  cv::Point2d centre;   // of the box
  int pixels = 0;       // sampled skin pixels in the patch
  double fill = 0;      // of the box by the patch
  bool followed = false;  // the patch overlaps the followed face's box
};

class SkinFaceDetector {
 public:
  explicit SkinFaceDetector(const ChromaChart& chart, const SkinFaceOptions& options = {});
  // Nothing when no patch qualifies. `image`: 8-bit BGR. `follow`: the followed face's box a
  // moment ago, or empty: a qualifying patch that overlaps it is the face before any larger one
  // elsewhere, so that a poster of skin colour cannot take a face that is being followed.
  std::optional<SkinFace> detect(const cv::Mat& image, const cv::Rect& follow = cv::Rect()) const;
  // The sampled skin mask of the last call's size (for overlays and tests): 255 = skin.
  cv::Mat skinMask(const cv::Mat& image) const;

 private:
  cv::Mat table_;  // [a][b] -> 255 skin
  SkinFaceOptions options_;
};

// The face followed from frame to frame: a patch becomes the followed face once its eyes are
// seen, and stays so on through each frame's patch that overlaps it, until it goes unseen for
// `hold_s`. Without it a skin-coloured poster larger than the face takes the face's place in a
// frame where the face's patch shrinks (a hand before it, the head bowed).
class FollowedFace {
 public:
  explicit FollowedFace(double hold_s) : hold_s_(hold_s) {}
  // The box to pass to SkinFaceDetector::detect at `now`: empty when no face is followed.
  cv::Rect box(TimestampNs now) const;
  // After detection: this frame's face, and whether its eyes were found.
  void update(const SkinFace& face, bool eyes_seen, TimestampNs now);

 private:
  double hold_s_;
  cv::Rect box_;
  TimestampNs stamp_ = 0;
};

}  // namespace gazelab
