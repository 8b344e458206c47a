#include "tracking/gaze_overlay.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace gazelab {

void drawGazeOverlay(cv::Mat& bgr, const GazeSample& s, const CameraModel& camera, const Pose& camera_to_lab) {
  const cv::Scalar face_colour(0, 200, 255), iris_colour(0, 255, 0), gaze_colour = s.source == GazeSource::Head ? cv::Scalar(0, 128, 255) : cv::Scalar(255, 64, 255);
  if (s.face.area() > 0) cv::rectangle(bgr, s.face, face_colour, 1);
  for (const cv::Point2d& p : s.iris)
    if (p.x >= 0) cv::circle(bgr, cv::Point(cvRound(p.x), cvRound(p.y)), 2, iris_colour, 1, cv::LINE_AA);
  const int dot = std::max(1, s.face.width / 150);
  for (const cv::Point2f& p : s.landmarks) cv::circle(bgr, cv::Point(cvRound(p.x), cvRound(p.y)), dot, face_colour, cv::FILLED);
  if (s.mouth.x >= 0) cv::drawMarker(bgr, cv::Point(cvRound(s.mouth.x), cvRound(s.mouth.y)), face_colour, cv::MARKER_CROSS, 6);
  if (!s.hasGaze()) {
    cv::putText(bgr, s.reason, {8, bgr.rows - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
    return;
  }
  const Pose lab_to_camera = camera_to_lab.inverse();
  const auto a = camera.project(lab_to_camera * s.gaze.origin);
  const auto b = camera.project(lab_to_camera * (s.gaze.origin + 0.25 * s.gaze.direction));
  if (a && b) cv::arrowedLine(bgr, cv::Point(cvRound(a->x()), cvRound(a->y())), cv::Point(cvRound(b->x()), cvRound(b->y())), gaze_colour, 1, cv::LINE_AA, 0, 0.2);
}

}  // namespace gazelab
