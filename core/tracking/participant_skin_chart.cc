#include "tracking/participant_skin_chart.h"

#include <algorithm>

namespace gazelab {

ParticipantSkinChart::ParticipantSkinChart(const ChromaChart& lab_chart, const SkinFaceOptions& skin, const ParticipantSkinChartOptions& options)
    : skin_(skin),
      options_(options),
      lab_chart_(lab_chart),
      search_chart_(options.search_published_skin ? ChromaChart::unite({lab_chart, ChromaChart::publishedChart()}) : lab_chart),
      detector_(search_chart_, skin),
      following_(lab_chart, skin) {}

void ParticipantSkinChart::dropIfStale(TimestampNs stamp) {
  if (frames_ > 0 && (stamp < eyes_seen_stamp_ || stamp - eyes_seen_stamp_ > fromSeconds(options_.reset_s))) {
    own_ = ChromaChart();
    frames_ = 0;
    detector_ = SkinFaceDetector(search_chart_, skin_);
  }
}

const SkinFaceDetector& ParticipantSkinChart::detector(TimestampNs stamp) {
  dropIfStale(stamp);
  return detector_;
}

const SkinFaceDetector* ParticipantSkinChart::followingDetector(TimestampNs stamp) {
  dropIfStale(stamp);
  return frames_ > 0 ? &following_ : nullptr;
}

void ParticipantSkinChart::eyesSeen(const cv::Mat& bgr, const FaceFeatures& f, TimestampNs stamp) {
  if (!f.found) return;
  eyes_seen_stamp_ = stamp;
  if (frames_ >= options_.frames) return;
  // Below the eyes and above the mouth, from one eye's centre to the other's: cheeks and nose,
  // skin without lids, brows or lips.
  const EyeFeature &r_eye = f.eye[0], &l_eye = f.eye[1];
  const double span = l_eye.opening.x - r_eye.opening.x;
  const int top = cvRound(std::max(r_eye.box.br().y, l_eye.box.br().y) + 0.1 * span);
  const int bottom = cvRound(f.has_mouth ? f.mouth.y - 0.2 * span : 0.5 * (r_eye.opening.y + l_eye.opening.y) + 0.8 * span);
  const cv::Rect cheeks =
      cv::Rect(cv::Point(cvRound(r_eye.opening.x), top), cv::Point(cvRound(l_eye.opening.x), bottom)) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (cheeks.width < 2 || cheeks.height < 2) return;
  own_.accumulate(bgr, cheeks);
  ++frames_;
  own_.finish(options_.sigma);
  detector_ = SkinFaceDetector(own_, skin_);
  const cv::Point2d cheek = own_.meanChroma();
  const bool lab_takes_skin = lab_chart_.probability(cvRound(cheek.x), cvRound(cheek.y)) >= skin_.threshold;
  following_ = SkinFaceDetector(lab_takes_skin ? lab_chart_ : ChromaChart::unite({lab_chart_, own_}), skin_);
}

}  // namespace gazelab
