#pragma once
// Keeps the active head's cameras on the participant's face (seed 000 §2, §5). When both
// cameras see the face, a visual servo: pan turns by the mean of the two cameras' horizontal
// angle errors (the symmetry angle), each vergence joint by its camera's share of the
// difference, tilt by the mean vertical error, all under proportional control; the zoom moves
// the face's width in the image towards the width wanted. Otherwise the face's lab position
// from the Kinect points the head (pan and tilt at it, vergence alpha/2 = atan((b/2)/z), zoom
// from its distance), each within a dead band. Focus follows the lens's focus law at the face's
// distance, within its own dead band. Commands are
// velocities within the head's limits; without a face the head holds still. When one camera
// alone sees the face, that camera's servo moves pan and tilt.
#include <array>
#include <optional>

#include <opencv2/core/types.hpp>

#include "camera/camera_model.h"
#include "config/lab_config.h"
#include "devices/active_head.h"

namespace gazelab {

struct FaceFollowerOptions {
  double gain = 3.0;             // 1/s: joint velocity per radian of error
  double face_width_px = 150.0;  // the face's width wanted in the image
  double face_width_m = 0.15;
  double zoom_rate = 0.5;        // per second, at most
  // The zoom holds while the face's width is within this share of the wanted width, and the
  // focus while the face is within this many dioptres of the distance in focus (0.02 D blurs by
  // 0.03 px at the lens's aperture): chasing each frame's width and distance, whose noise is a
  // few pixels and millimetres, would hunt, and every move changes the cameras' intrinsics.
  double zoom_deadband = 0.05;
  double focus_deadband_dioptres = 0.02;
  double max_velocity = 1.5;     // rad/s, below the head's own limit
};

struct HeadCommand {
  std::array<double, 4> velocity{};
  std::array<double, 2> zoom{}, focus{};
};

class HeadFaceFollower {
 public:
  explicit HeadFaceFollower(const ActiveHeadConfig& head, const FaceFollowerOptions& options = {});
  // `face`: the face's centre in the lab frame, when one is tracked; `dt`: since the last update.
  HeadCommand update(const ActiveHeadState& state, const std::optional<Eigen::Vector3d>& face, double dt) const;
  // The visual servo: where each camera sees the face (pixel of its eyes' level, its width in
  // px) with the camera's current model; `distance` (m) for the focus, when known.
  struct FaceInImage {
    cv::Point2d centre;
    double width = 0;
    CameraModel camera;
  };
  HeadCommand updateFromImages(const ActiveHeadState& state, const FaceInImage& left, const FaceInImage& right,
                               std::optional<double> distance, double dt) const;
  // One camera's visual servo, when the other has lost the face (cut by its image's edge, an arm
  // before it): pan and tilt centre the face in camera `which` (0 left, 1 right); the vergence
  // joints turn to meet at `distance` (alpha/2 = atan((b/2)/z)), where a face centred in one
  // camera lies on both cameras' axes, and hold without it. Both zooms follow the face's width.
  HeadCommand updateFromImage(const ActiveHeadState& state, int which, const FaceInImage& face, std::optional<double> distance, double dt) const;
  // The zoom (0..1) at which the nominal lens gives focal length fx (at mid focus).
  double zoomForFocalLength(double fx) const;

 private:
  double limited(double velocity) const;  // within +-max_velocity
  // Camera k's zoom a step towards the one that gives `face` the wanted width, and its focus at `distance`.
  void zoomTowards(const ActiveHeadState& state, size_t k, const FaceInImage& face, std::optional<double> distance, double dt, HeadCommand& c) const;
  // Camera k's focus at `distance` for its commanded zoom, unless it is in focus there already.
  void focusAt(const ActiveHeadState& state, size_t k, double distance, HeadCommand& c) const;

  ActiveHeadConfig head_;
  FaceFollowerOptions options_;
};

}  // namespace gazelab
