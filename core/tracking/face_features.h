#pragma once
// The eyes and the mouth inside a face found by skin colour, for images where dlib's landmarks
// are not to be had (the Kinect's 640x480 face is 50-60 px wide, an eye 10 px). Features are the
// pixels that differ from the face's own skin: in chromaticity (r, g, b over their sum) or much darker than the skin
// around them. An eye is a feature patch holding both white (sclera) and dark (iris, pupil)
// pixels, paired with another at the same height (or alone, near where a head pose expects it);
// the mouth is the largest feature patch below the pair. The iris centre is a darkness-weighted centroid inside a disc of the iris's size,
// iterated from the opening's centre, which keeps the eye corners out.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazelab {

struct FaceFeatureOptions {
  double chroma_distance = 4.0;  // chromaticity distance from the skin (percent) from which a pixel is a feature
  double darker = 0.72;          // or its lightness below this share of the skin's around it
  double iris_to_opening = 0.21; // iris radius / eye opening width (6 mm / 29 mm)
  int iris_iterations = 4;
};

struct EyeFeature {
  cv::Rect box;               // the opening's bounding box
  cv::Point2d opening;        // centroid of the opening (lids, sclera, iris)
  cv::Point2d corners[2];     // the opening's ends (the eye's corners, canthi): image left, right
  cv::Point2d iris;           // iris centre, sub-pixel
  double width = 0, height = 0;  // opening, px
  double contrast = 0;        // sclera minus iris lightness / sclera lightness, 0..1
  std::vector<cv::Point> pixels;  // the opening's pixels, image coordinates
};

// Where each eye should be in the image (pixels), from a head pose seen by another camera. With
// it, a pair of which neither eye lies within `tolerance_px` of its place is refused (brows above
// lowered lids), and when no pair is found a lone eye within `tolerance_px` of its place is
// taken: the other may be hidden by the face's turn from the camera or by an arm before it.
struct ExpectedEyes {
  cv::Point2d at[2];  // the participant's right eye, left eye
  double tolerance_px = 0;
};

struct FaceFeatures {
  bool found = false;
  int eyes = 0;                // 2, or 1 when found alone near its expected place (the other's pixels are empty)
  std::string reason;          // why not, when not found
  bool no_open_eye = false;    // not found because no patch in the face looked like an open eye
  EyeFeature eye[2];           // 0: the participant's right eye (left in the image), 1: left eye
  cv::Point2d mouth;
  bool has_mouth = false;
  cv::Rect face;               // the region searched
};

// `bgr`: 8-bit colour image; `face`: the face's box (the skin patch's, which may include the neck).
FaceFeatures findFaceFeatures(const cv::Mat& bgr, const cv::Rect& face, const FaceFeatureOptions& options = {},
                              const ExpectedEyes* expected = nullptr);

}  // namespace gazelab
