#pragma once
// Ray-casting renderer of the simulated lab for one camera. The static lab is rendered once
// per camera pose and cached; each frame only the regions where something moves (the
// participant, the robot's arms, a posed checkerboard) are cast again, which keeps a 640x480
// colour + depth frame within a few milliseconds.
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "camera/camera_model.h"
#include "sim/participant.h"
#include "sim/scene.h"

namespace gazelab {

// Everything that moves, for one frame.
struct DynamicScene {
  const ParticipantTraits* traits = nullptr;
  const ParticipantState* participant = nullptr;  // nullptr: nobody in the lab
  std::vector<Primitive> parts;                   // robot links, hand markers, boards
  bool antialias_boards = true;                   // 4x4 supersampling on checkerboards
};

// The pixels of overlapping boxes as disjoint one-row rectangles, row by row, left to right.
std::vector<cv::Rect> disjointRowSpans(const std::vector<cv::Rect>& boxes);

class ViewRenderer {
 public:
  explicit ViewRenderer(const CameraModel& model);

  const CameraModel& model() const { return model_; }
  const Pose& pose() const { return pose_; }
  // Moving the camera drops the static cache; it is rebuilt on the next render.
  void setPose(const Pose& camera_to_lab);

  // colour: CV_8UC3 BGR; depth_z: CV_32F metres along the optical axis (0 where nothing).
  // Either may be null. The static scene must be the same on every call (it is cached).
  // recast, if given, receives the pixels cast again this frame as disjoint one-row spans:
  // outside them every pixel is the static lab's, so callers can reuse what they derived from
  // the static frame.
  void render(const std::vector<Primitive>& static_scene, const DynamicScene& dynamic, const Lighting& light,
              cv::Mat* color, cv::Mat* depth_z, std::vector<cv::Rect>* recast = nullptr);

  // Pixel box that an oriented box (local -> lab pose, half extents) may cover, clipped to the
  // image; conservative under lens distortion and for boxes that reach behind the camera.
  cv::Rect projectBox(const Pose& box_to_lab, const Eigen::Vector3d& half) const;
  // Within `box` (projectBox's), each row's first and last pixel whose ray may meet the oriented
  // box: the rows of its projected outline, tighter than the box for a slanting arm link.
  // Conservative as projectBox is; whole rows for a box that reaches behind the camera.
  void projectBoxSpans(const Pose& box_to_lab, const Eigen::Vector3d& half, const cv::Rect& box,
                       std::vector<std::pair<int, int>>& spans) const;

 private:
  void cacheStatic(const std::vector<Primitive>& scene, const Lighting& light);

  CameraModel model_;
  Pose pose_ = Pose::Identity();
  std::vector<Eigen::Vector3d> rays_;  // unit rays, camera frame, one per pixel
  std::vector<double> x_over_z_;       // each ray's x / z, for projectBoxSpans' bisection
  std::vector<float> ray_z_;           // each ray's z, for depth along the optical axis
  // Range of normalised x of each column and of normalised y of each row (for projectBox).
  std::vector<double> col_min_, col_max_, row_min_, row_max_;
  bool cache_valid_ = false;
  cv::Mat static_color_;  // CV_8UC3
  cv::Mat static_range_;  // CV_32F, distance along the ray
  cv::Mat static_z_;      // CV_32F, static depth along the optical axis
  cv::Mat range_;         // this frame's ranges; equal to static_range_ between renders
};

}  // namespace gazelab
