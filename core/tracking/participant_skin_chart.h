#pragma once
// The participant's own skin chart (seed 000 §3's chart, trained on this face). Until it is
// trained, the lab's chart united with the published skin colours' (ChromaChart::publishedChart,
// every population's skin) finds the face. Once a face's eyes are seen, the colours of its
// cheeks and nose over the next frames make the participant's own chart, which alone is used
// from then on: the published colours also take the robot's red arms and blonde hair, this
// face's own colours do not. It is dropped when no face's eyes are seen for a while: someone
// else may sit down.
#include "tracking/face_features.h"
#include "tracking/skin_face_detector.h"
#include "util/clock.h"

namespace gazelab {

struct ParticipantSkinChartOptions {
  bool search_published_skin = true;  // search with the lab's and the published colours (else the lab's alone)
  int frames = 30;                    // frames whose cheeks train it (0: never trained, the search chart always)
  double sigma = 4.0;                 // its Gaussian, in chart bins: a face's shading spreads its colours
  double reset_s = 5.0;               // no face's eyes for this long: back to the search chart
};

class ParticipantSkinChart {
 public:
  ParticipantSkinChart(const ChromaChart& lab_chart, const SkinFaceOptions& skin, const ParticipantSkinChartOptions& options = {});

  // The detector for a frame at `stamp`: the participant's chart, or the search chart when none
  // is trained or it has gone stale (both detectors drop a stale chart).
  const SkinFaceDetector& detector(TimestampNs stamp);
  // A face whose eyes were found in `bgr` at `stamp`: its cheeks train the chart (the first
  // `frames` such frames), and it is fresh again.
  void eyesSeen(const cv::Mat& bgr, const FaceFeatures& features, TimestampNs stamp);
  bool trained() const { return frames_ > 0; }
  // For following the face (the active head's follower, on the Kinect's and the head's images),
  // null until trained: the lab's chart where it takes the participant's skin (the cheeks' mean
  // colour), else the lab's chart united with the participant's. The lab's chart is what the
  // follower was tuned on: with the participant's chart alone, or united with the lab's, it held
  // pale faces less well (the Kinect's cheeks do not hold every colour another camera, zoomed in
  // under another angle of the light, sees of the face).
  const SkinFaceDetector* followingDetector(TimestampNs stamp);

 private:
  void dropIfStale(TimestampNs stamp);

  SkinFaceOptions skin_;
  ParticipantSkinChartOptions options_;
  ChromaChart lab_chart_, search_chart_;
  SkinFaceDetector detector_, following_;
  ChromaChart own_;
  int frames_ = 0;                    // frames in the participant's chart so far
  TimestampNs eyes_seen_stamp_ = 0;   // the last frame with a face's eyes
};

}  // namespace gazelab
