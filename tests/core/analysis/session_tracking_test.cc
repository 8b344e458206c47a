#include "analysis/session_tracking.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "lab/lab_calibrations.h"
#include "recording/session_writer.h"
#include "../tracking/real_face_photo.h"

namespace gazelab {
namespace {

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area(), uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0;
}

// A session recorded from a real photograph, as a Kinect would give it: each colour frame the
// photograph (a dark-skinned face before tree bark, 1024x1024) resized to 640x480 and moved by
// a few pixels from frame to frame, each disparity frame a flat plane at 0.8 m. The tracker's
// face comes from dlib's detector and landmarks, as on any real face, not from skin colour
// (whose default chart takes a patch of the hair here): a face in at least 90% of the frames,
// each with IoU >= 0.5 against dlib's own box on the photograph.
TEST(SessionTracking, TheFaceOfARealPhotographIsDlibsNotTheSkinColours) {
  REQUIRE_DLIB_AND_PHOTO();
  const cv::Mat photo = cv::imread(kRealFacePhoto);
  ASSERT_FALSE(photo.empty());
  cv::Mat frame_image;
  cv::resize(photo, frame_image, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  const std::vector<FaceLandmarks> truth = sharedLandmarkDetector()->detect(frame_image);
  ASSERT_FALSE(truth.empty()) << "dlib finds no face on the resized photograph";

  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  const RgbdCalibration kinect = LabCalibrations{}.kinectModels(lab.kinect);
  cv::Mat disparity(480, 640, CV_16UC1);
  const double corrected = kinect.disparity.correctedFromDepth(0.8);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) disparity.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::lround(kinect.disparity.rawFromCorrected(corrected, u, v)));

  const std::string dir = (std::filesystem::temp_directory_path() / "gazelab_photo_session").string();
  std::filesystem::remove_all(dir);
  const int frames = 60;
  std::vector<cv::Rect> boxes;  // dlib's box, moved with each frame
  {
    SessionMetadata meta;
    meta.session_id = "photo";
    meta.source = "replay";
    meta.color_format = "png";
    SessionWriter writer(dir, meta);
    for (int i = 0; i < frames; ++i) {
      const cv::Point shift(static_cast<int>(std::lround(6 * std::sin(0.3 * i))), static_cast<int>(std::lround(4 * std::cos(0.2 * i))));
      const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
      RgbdFrame f;
      f.stamp = fromSeconds(i / 30.0);
      f.index = i;
      cv::warpAffine(frame_image, f.color, move, frame_image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      f.disparity = disparity;
      writer.writeKinectFrame(f);
      boxes.push_back(truth.front().box + shift);
    }
    writer.close();
  }
  SessionTrackingOptions o;
  o.use_head_cameras = false;
  const TrackedSession t = trackRecordedSession(dir, o);
  ASSERT_EQ(t.samples.size(), static_cast<size_t>(frames));
  int matched = 0, with_landmarks = 0, with_pose = 0;
  for (int i = 0; i < frames; ++i) {
    const GazeSample& s = t.samples[static_cast<size_t>(i)];
    matched += iou(s.face, boxes[static_cast<size_t>(i)]) >= 0.5;
    with_landmarks += s.landmarks.size() == 68;
    with_pose += s.has_head_pose;
    if (s.landmarks.size() != 68) std::printf("  frame %d: no landmarks, face %d %d %d %d, IoU %.2f, %s\n", i, s.face.x, s.face.y, s.face.width, s.face.height, iou(s.face, boxes[static_cast<size_t>(i)]), s.reason.c_str());
  }
  std::printf("photograph session: a face with IoU >= 0.5 against dlib's box in %d of %d frames, landmarks in %d, a head pose in %d\n", matched,
              frames, with_landmarks, with_pose);
  EXPECT_GE(matched, 0.9 * frames);
  EXPECT_GE(with_landmarks, 0.9 * frames);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
