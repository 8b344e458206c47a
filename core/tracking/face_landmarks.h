#pragma once
// Faces and their 68 landmarks in real images: dlib's HOG face detector and its shape predictor
// (Kazemi and Sullivan 2014) trained on iBUG 300-W, whose model Debian's libdlib-data ships. The
// points follow 300-W's numbering: 0-16 the jaw, 17-26 the brows, 27-35 the nose, 36-41 the
// right eye (the image's left), 42-47 the left eye, 48-67 the mouth. The simulated lab's faces
// have no nose and no shading for dlib to find: there the eyes come from skin colour
// (face_features.h), here from the landmarks, and both give the same FaceFeatures.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracking/face_features.h"

namespace gazelab {

struct FaceLandmarks {
  cv::Rect box;         // the detector's box (brows to chin)
  double score = 0;     // the detector's, larger is surer
  std::array<cv::Point2d, 68> points{};
};

// 300-W indices used by name.
namespace landmark {
constexpr int kChin = 8, kNasion = 27, kNoseTip = 30, kNostrilRight = 31, kSubnasale = 33, kNostrilLeft = 35;
constexpr int kRightEyeOuter = 36, kRightEyeInner = 39, kLeftEyeInner = 42, kLeftEyeOuter = 45;
constexpr int kMouthRight = 48, kMouthLeft = 54, kInnerLipTop = 62, kInnerLipBottom = 66;
constexpr int kEyeFirst[2] = {36, 42};  // each eye's six points, from its image-left corner clockwise
}  // namespace landmark

class FaceLandmarkDetector {
 public:
  // False when GazeLab was built without dlib (Debian's libdlib-dev).
  static bool available();
  // Debian's 68-point model, /usr/share/dlib/shape_predictor_68_face_landmarks.dat.
  static std::string defaultModelFile();

  // Loads the shape predictor (about a second, once per file in a process: every detector of
  // the file shares it); FileError naming the file when it cannot be read, std::runtime_error
  // when GazeLab was built without dlib.
  explicit FaceLandmarkDetector(const std::string& model_file = defaultModelFile());
  ~FaceLandmarkDetector();
  FaceLandmarkDetector(const FaceLandmarkDetector&) = delete;
  FaceLandmarkDetector& operator=(const FaceLandmarkDetector&) = delete;

  // Every face found in an 8-bit BGR or grey image, the surest first. `upsample`: times the
  // image is doubled first (each finds faces half as large, at four times the cost).
  std::vector<FaceLandmarks> detect(const cv::Mat& image, int upsample = 0) const;
  // The faces within `region` of the image, searched at `scale` (the region resized by it: a
  // face must be 80 px wide there for the detector, so a face of width w wants 90 / w), the
  // surest first, in the image's pixels.
  std::vector<FaceLandmarks> detectIn(const cv::Mat& image, const cv::Rect& region, double scale) const;
  // The landmarks of the face in `box` (the last frame's, when tracking), without the detector.
  FaceLandmarks fit(const cv::Mat& image, const cv::Rect& box) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LandmarkFeatureOptions {
  double min_white_share = 0.03;  // of an eye's opening pixels that must be sclera for it to be open
};

// The eyes and mouth of FaceFeatures from landmarks: each opening the polygon of its six
// points, its corners the outer and inner points, the iris centre by image gradients
// (eye_centre.h) inside it; an eye is open when part of the opening is sclera (lighter than
// the cheek below it and nearly colourless), its contrast that of sclera against iris. With
// no open eye, found is false and no_open_eye true.
FaceFeatures featuresFromLandmarks(const cv::Mat& bgr, const FaceLandmarks& landmarks, const LandmarkFeatureOptions& options = {});

}  // namespace gazelab
