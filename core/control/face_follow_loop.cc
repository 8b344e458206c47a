#include "control/face_follow_loop.h"

#include "devices/camera.h"
#include "geometry/pose.h"
#include "tracking/chroma_chart.h"

namespace gazelab {

FaceFollowLoop::FaceFollowLoop(const LabConfig& lab, const LabCalibrations& calibrations, const FaceFollowerOptions& options)
    : head_position_(lab.active_head.position),
      head_config_(lab.active_head),
      head_(calibrations.activeHead(lab.active_head)),
      locator_(ChromaChart::defaultChart(), calibrations.kinectModels(lab.kinect), calibrations.kinectPose(lab.kinect)),
      head_faces_(ChromaChart::defaultChart()),
      follower_(lab.active_head, options) {}

FaceFollowLoop::~FaceFollowLoop() = default;

void FaceFollowLoop::kinectFrame(const RgbdFrame& frame) { kinect_face_ = locator_.locate(frame); }

void FaceFollowLoop::headFrames(ActiveHead& head, const ImageFrame* left, const ImageFrame* right, double dt) {
  std::optional<HeadFaceFollower::FaceInImage> seen[2];
  const ActiveHeadState state = head.state();
  const ImageFrame* frames[2] = {left, right};
  for (HeadCamera c : {HeadCamera::Left, HeadCamera::Right}) {
    const ImageFrame* f = frames[static_cast<int>(c)];
    if (!f || f->image.empty()) continue;
    // The servo's point is the eyes' level: a third of the face's width below its top.
    // With the participant's own colours once the Kinect's frames have trained them (the lab's
    // chart alone may take only a darker participant's neck, and the servo would aim at it).
    const SkinFaceDetector* own = locator_.headImageDetector(f->stamp);
    if (const auto face = (own ? *own : head_faces_).detect(f->image))
      seen[static_cast<int>(c)] = HeadFaceFollower::FaceInImage{{face->centre.x, face->box.y + 0.35 * face->box.width}, double(face->box.width),
                                                                head_.camera(static_cast<int>(c), state.zoom[static_cast<size_t>(c)], state.focus[static_cast<size_t>(c)], head_config_)};
  }
  std::optional<double> distance;
  if (kinect_face_) distance = (*kinect_face_ - head_position_).norm();
  const HeadCommand cmd = seen[0] && seen[1] ? follower_.updateFromImages(state, *seen[0], *seen[1], distance, dt)
                         : seen[0]           ? follower_.updateFromImage(state, 0, *seen[0], distance, dt)
                         : seen[1]           ? follower_.updateFromImage(state, 1, *seen[1], distance, dt)
                                             : follower_.update(state, kinect_face_, dt);
  head.commandVelocity(cmd.velocity);
  head.setZoomFocus(HeadCamera::Left, cmd.zoom[0], cmd.focus[0]);
  head.setZoomFocus(HeadCamera::Right, cmd.zoom[1], cmd.focus[1]);
}

}  // namespace gazelab
