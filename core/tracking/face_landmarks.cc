#include "tracking/face_landmarks.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "tracking/eye_centre.h"

#if GAZELAB_HAVE_DLIB
#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>
#endif

namespace gazelab {

namespace {

cv::Mat toGrey(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  if (image.type() != CV_8UC3) throw std::invalid_argument("face landmarks: needs an 8-bit BGR or grey image");
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

double median(std::vector<float> v) {
  if (v.empty()) return 0;
  const auto m = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), m, v.end());
  return *m;
}

}  // namespace

#if GAZELAB_HAVE_DLIB

struct FaceLandmarkDetector::Impl {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  std::shared_ptr<const dlib::shape_predictor> shared;
  const dlib::shape_predictor& predictor() const { return *shared; }
};

namespace {
// The shape predictors loaded in this process, by file: a model is 100 MB and a second to read.
std::shared_ptr<const dlib::shape_predictor> loadPredictor(const std::string& model_file) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const dlib::shape_predictor>> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto p = loaded[model_file]) return p;
  auto p = std::make_shared<dlib::shape_predictor>();
  dlib::deserialize(model_file) >> *p;
  loaded[model_file] = p;
  return p;
}
}  // namespace

bool FaceLandmarkDetector::available() { return true; }

FaceLandmarkDetector::FaceLandmarkDetector(const std::string& model_file) : impl_(std::make_unique<Impl>()) {
  if (!std::filesystem::exists(model_file))
    throw FileError({{model_file, 0, "", "no such file (the 68-point landmark model: Debian's libdlib-data installs it)"}});
  try {
    impl_->shared = loadPredictor(model_file);
  } catch (const std::exception& e) {
    throw FileError({{model_file, 0, "", std::string("not a dlib shape predictor: ") + e.what()}});
  }
  if (impl_->predictor().num_parts() != 68)
    throw FileError({{model_file, 0, "", "a shape predictor of " + std::to_string(impl_->predictor().num_parts()) + " points, not 68"}});
}

namespace {
FaceLandmarks toLandmarks(const dlib::full_object_detection& shape, double score) {
  FaceLandmarks out;
  const dlib::rectangle r = shape.get_rect();
  out.box = cv::Rect(static_cast<int>(r.left()), static_cast<int>(r.top()), static_cast<int>(r.width()), static_cast<int>(r.height()));
  out.score = score;
  for (unsigned i = 0; i < 68; ++i) out.points[i] = cv::Point2d(static_cast<double>(shape.part(i).x()), static_cast<double>(shape.part(i).y()));
  return out;
}
}  // namespace

std::vector<FaceLandmarks> FaceLandmarkDetector::detect(const cv::Mat& image, int upsample) const {
  const cv::Mat grey = toGrey(image);
  std::vector<FaceLandmarks> out;
  if (upsample < 0 || upsample > 2) throw std::invalid_argument("face landmarks: upsample must be 0, 1 or 2");
  dlib::array2d<unsigned char> img;
  dlib::assign_image(img, dlib::cv_image<unsigned char>(grey));
  double scale = 1;
  for (int i = 0; i < upsample; ++i) {
    dlib::pyramid_up(img);
    scale *= 2;
  }
  std::vector<dlib::rect_detection> found;
  impl_->detector(img, found, 0.0);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.detection_confidence > b.detection_confidence; });
  const dlib::cv_image<unsigned char> full(grey);
  for (const auto& d : found) {
    const dlib::rectangle r(std::lround(d.rect.left() / scale), std::lround(d.rect.top() / scale), std::lround(d.rect.right() / scale),
                            std::lround(d.rect.bottom() / scale));
    out.push_back(toLandmarks(impl_->predictor()(full, r), d.detection_confidence));
  }
  return out;
}

std::vector<FaceLandmarks> FaceLandmarkDetector::detectIn(const cv::Mat& image, const cv::Rect& region, double scale) const {
  const cv::Mat grey = toGrey(image);
  const cv::Rect roi = region & cv::Rect(0, 0, grey.cols, grey.rows);
  std::vector<FaceLandmarks> out;
  if (roi.width < 8 || roi.height < 8 || !(scale > 0)) return out;
  cv::Mat scaled;
  cv::resize(grey(roi), scaled, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (scaled.cols < 80 || scaled.rows < 80) return out;  // smaller than the detector's window
  dlib::array2d<unsigned char> img;
  dlib::assign_image(img, dlib::cv_image<unsigned char>(scaled));
  std::vector<dlib::rect_detection> found;
  impl_->detector(img, found, 0.0);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.detection_confidence > b.detection_confidence; });
  const dlib::cv_image<unsigned char> full(grey);
  for (const auto& d : found) {
    const dlib::rectangle r(roi.x + std::lround(d.rect.left() / scale), roi.y + std::lround(d.rect.top() / scale),
                            roi.x + std::lround(d.rect.right() / scale), roi.y + std::lround(d.rect.bottom() / scale));
    out.push_back(toLandmarks(impl_->predictor()(full, r), d.detection_confidence));
  }
  return out;
}

FaceLandmarks FaceLandmarkDetector::fit(const cv::Mat& image, const cv::Rect& box) const {
  const cv::Mat grey = toGrey(image);
  const dlib::rectangle r(box.x, box.y, box.x + box.width - 1, box.y + box.height - 1);
  return toLandmarks(impl_->predictor()(dlib::cv_image<unsigned char>(grey), r), 0.0);
}

#else

struct FaceLandmarkDetector::Impl {};

bool FaceLandmarkDetector::available() { return false; }

FaceLandmarkDetector::FaceLandmarkDetector(const std::string&) {
  throw std::runtime_error("GazeLab was built without dlib: install Debian's libdlib-dev and libdlib-data and rebuild for face landmarks");
}

std::vector<FaceLandmarks> FaceLandmarkDetector::detect(const cv::Mat&, int) const { return {}; }
std::vector<FaceLandmarks> FaceLandmarkDetector::detectIn(const cv::Mat&, const cv::Rect&, double) const { return {}; }
FaceLandmarks FaceLandmarkDetector::fit(const cv::Mat&, const cv::Rect&) const { return {}; }

#endif

FaceLandmarkDetector::~FaceLandmarkDetector() = default;

std::string FaceLandmarkDetector::defaultModelFile() { return "/usr/share/dlib/shape_predictor_68_face_landmarks.dat"; }

FaceFeatures featuresFromLandmarks(const cv::Mat& bgr, const FaceLandmarks& lm, const LandmarkFeatureOptions& o) {
  FaceFeatures out;
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("featuresFromLandmarks: needs an 8-bit BGR image");
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  out.face = lm.box & image;
  int open = 0;
  for (int k = 0; k < 2; ++k) {
    EyeFeature& e = out.eye[k];
    std::vector<cv::Point> poly;
    for (int i = 0; i < 6; ++i) poly.emplace_back(cv::Point(lm.points[static_cast<size_t>(landmark::kEyeFirst[k] + i)]));
    const cv::Point2d c0 = lm.points[static_cast<size_t>(landmark::kEyeFirst[k])], c1 = lm.points[static_cast<size_t>(landmark::kEyeFirst[k] + 3)];
    e.corners[0] = c0;
    e.corners[1] = c1;
    e.width = std::hypot(c1.x - c0.x, c1.y - c0.y);
    // The lids' mean distance: points 1-5 and 2-4 of the six.
    auto at = [&](int i) { return lm.points[static_cast<size_t>(landmark::kEyeFirst[k] + i)]; };
    e.height = 0.5 * (cv::norm(at(1) - at(5)) + cv::norm(at(2) - at(4)));
    const cv::Rect poly_box = cv::boundingRect(poly);
    e.box = poly_box & image;
    if (e.box.area() == 0 || e.width < 4) continue;
    // The cheek below the eye, as far below as the eye is wide: the skin the sclera is lighter than.
    const cv::Rect cheek = cv::Rect(poly_box.x, poly_box.y + static_cast<int>(0.6 * e.width), poly_box.width, poly_box.height) & image;
    if (cheek.area() == 0) continue;
    cv::Mat lab;
    cv::cvtColor(bgr(cheek), lab, cv::COLOR_BGR2Lab);
    std::vector<float> cheek_l, cheek_c;
    for (int y = 0; y < lab.rows; ++y)
      for (int x = 0; x < lab.cols; ++x) {
        const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
        cheek_l.push_back(p[0]);
        cheek_c.push_back(static_cast<float>(std::hypot(p[1] - 128.0, p[2] - 128.0)));
      }
    const double skin_l = median(cheek_l), skin_c = median(cheek_c);
    cv::Mat mask = cv::Mat::zeros(e.box.size(), CV_8U);
    std::vector<cv::Point> local;
    for (const cv::Point& p : poly) local.push_back(p - e.box.tl());
    cv::fillConvexPoly(mask, local, 255);
    cv::cvtColor(bgr(e.box), lab, cv::COLOR_BGR2Lab);
    std::vector<float> white_l;
    double sx = 0, sy = 0;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) {
        if (!mask.at<uchar>(y, x)) continue;
        e.pixels.emplace_back(x + e.box.x, y + e.box.y);
        sx += x + e.box.x;
        sy += y + e.box.y;
        const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
        if (p[0] > 0.9 * skin_l && std::hypot(p[1] - 128.0, p[2] - 128.0) < 0.5 * skin_c) white_l.push_back(p[0]);
      }
    if (e.pixels.empty()) continue;
    e.opening = cv::Point2d(sx / e.pixels.size(), sy / e.pixels.size());
    cv::Mat grey;  // the eye's own, not the whole image's
    cv::cvtColor(bgr(e.box), grey, cv::COLOR_BGR2GRAY);
    const EyeCentre centre = locateEyeCentre(grey, cv::Rect(0, 0, grey.cols, grey.rows), mask);
    e.iris = centre.ok ? centre.centre + cv::Point2d(e.box.tl()) : e.opening;
    const double white_share = static_cast<double>(white_l.size()) / e.pixels.size();
    if (white_share < o.min_white_share) continue;  // closed: contrast 0 tells the eye model to leave it
    // Contrast: the sclera against a disc of the iris's size (a fifth of the opening's width).
    const double r = 0.2 * e.width;
    std::vector<float> iris_l;
    for (const cv::Point& p : e.pixels)
      if (std::hypot(p.x - e.iris.x, p.y - e.iris.y) <= r) iris_l.push_back(lab.at<cv::Vec3b>(p - e.box.tl())[0]);
    const double sclera = median(white_l), iris = median(iris_l);
    e.contrast = sclera > 0 ? std::clamp((sclera - iris) / sclera, 0.0, 1.0) : 0.0;
    if (e.contrast > 0) ++open;
  }
  const cv::Point2d mouth = 0.5 * (lm.points[landmark::kMouthRight] + lm.points[landmark::kMouthLeft]);
  out.mouth = mouth;
  out.has_mouth = image.contains(cv::Point(mouth));
  out.found = open > 0;
  out.no_open_eye = open == 0;
  if (!out.found) out.reason = "no open eye in the face (closed, or turned away)";
  return out;
}

}  // namespace gazelab
