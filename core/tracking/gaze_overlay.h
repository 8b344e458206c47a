#pragma once
// What the tracker saw, drawn on the colour image: the face box, its landmarks when there are any, the irises, the mouth and the
// gaze as a line from between the eyes (for the live views and `gazelab-cli track --overlay`).
#include <opencv2/core/mat.hpp>

#include "camera/camera_model.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

// `camera_to_lab`: the camera's pose (the sample's rays are in the lab frame).
void drawGazeOverlay(cv::Mat& bgr, const GazeSample& sample, const CameraModel& camera, const Pose& camera_to_lab);

}  // namespace gazelab
