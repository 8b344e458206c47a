#pragma once
// One gaze sample per frame: what the tracking pipeline gives every consumer (the recorder, the
// VFOA models, the GUI overlays, the evaluation).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "geometry/pose.h"
#include "lab/gaze_event.h"
#include "util/clock.h"

namespace gazelab {

// Where a sample's gaze direction came from: the eyes, or the head pose standing in for them
// when the eyes' confidence is below the threshold (seed 000 §6).
enum class GazeSource { None = 0, Eyes = 1, Head = 2 };
const char* gazeSourceName(GazeSource s);

struct GazeSample {
  TimestampNs stamp = 0;
  GazeSource source = GazeSource::None;  // None: no gaze, and `reason` says why
  std::string reason;
  bool has_head_pose = false;
  Pose head_pose = Pose::Identity();  // head frame (x forward, y left, z up, origin between the eyes), lab frame
  Ray gaze;                           // lab frame
  double confidence = 0;              // of the eyes' direction, 0..1
  std::string eyes_camera;            // which camera's image the eyes were read in: "kinect", "head" or "camera"
  bool head_from_stereo = false;      // the head pose is the Kinect's last, moved as the active head's two cameras saw the head move
  bool eyes_held = false;             // the eyes are the head cameras' of their last frame, turned with the head (they run slower)
  bool lids_closed = false;           // the face was seen with no open eye in it (a blink, or eyes shut)
  // The head pose is this frame's own tracking: the face's features were found in this frame (the
  // Kinect's eyes, or the head cameras' eyes or closed lids), not held from a moment ago. What the
  // head's control counts as the tracker's output.
  bool tracked_now = false;
  // One eye's gaze: the point between the eyes (lab frame). Its ray starts at that eye, and its
  // direction differs from the two eyes' by their vergence (3 deg at the table); placeGaze re-aims
  // it from here through where it meets the lab, and clears this.
  std::optional<Eigen::Vector3d> between_eyes;
  std::optional<Eigen::Vector3d> point;  // where the gaze meets the lab (screen, table, a target)
  std::string target;                 // what is looked at; "" when nothing is within the threshold
  GazeEvent event = GazeEvent::Fixation;

  // Image evidence, for overlays (pixels of the colour image; empty when not found).
  cv::Rect face;
  cv::Point2d iris[2] = {{-1, -1}, {-1, -1}};
  cv::Point2d mouth{-1, -1};
  std::vector<cv::Point2f> landmarks;  // the face's 68 landmarks, when they were found (real images)

  bool hasGaze() const { return source != GazeSource::None; }
};

}  // namespace gazelab
