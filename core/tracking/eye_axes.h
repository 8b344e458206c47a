#pragma once
// Each eye's optical axis from an image, given where its eyeball is, and the two eyes' gaze:
// the part of the pipeline that every camera shares, whatever placed the eyeballs (the Kinect's
// depth, or a head pose from landmarks).
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "camera/camera_model.h"
#include "tracking/eye_model_fit.h"
#include "tracking/face_features.h"
#include "tracking/gaze_sample.h"

namespace gazelab {

struct EyeAxis {
  int eye = 0;                                    // 0 right, 1 left
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit optical axis
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the eyeball's centre
  double quality = 0;                              // 0..1: openness, contrast, the fit's residual
};

// The eye model fitted to each eye of `features` (image `bgr`) whose eyeball centre is given
// (camera frame); `head`: the head's rotation in the camera frame. Axes and centres come back
// in the camera frame; eyes too closed, without contrast or not fitted are left out. With a
// `probe`, each large eye (eyeModelOptionsFor's pupil fit) looking down as far as it asks also
// gives its iris radius of least residual.
std::vector<EyeAxis> fitEyeAxes(const cv::Mat& bgr, const FaceFeatures& features, const CameraModel& camera,
                                const std::array<std::optional<Eigen::Vector3d>, 2>& centres, double radius, const Eigen::Matrix3d& head,
                                const EyeModelOptions& options = {}, IrisRadiusProbe* probe = nullptr);

// Each open eye's axis through its pupil (features' iris centre, found by its gradients on eyes
// large enough, eye_centre.h): the camera's ray to it meets the sphere the iris's centre moves
// on, sqrt(radius^2 - iris_radius^2) about the eyeball's centre (the ray's nearest point to the
// centre when it misses). Quality: openness and contrast. Camera frame.
std::vector<EyeAxis> pupilEyeAxes(const FaceFeatures& features, const CameraModel& camera, const std::array<std::optional<Eigen::Vector3d>, 2>& centres,
                                  double radius, double iris_radius);

struct EyePairGaze {
  bool ok = false;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX(), origin = Eigen::Vector3d::Zero();
  double confidence = 0;  // the lower eye's quality times the eyes' agreement; one eye alone 0.7 of its own
  int lone_eye = -1;      // the eye (0 right, 1 left) when only one was seen; its centre is the origin
};

// Each eye's axis the mean over the cameras that saw it (axes in one frame), the gaze the two
// eyes' mean; their directions `max_disagreement_deg` apart give confidence 0. Of more than two
// axes, those more than half that limit from the consensus are left out.
EyePairGaze combineEyeAxes(const std::vector<EyeAxis>& axes, double max_disagreement_deg);

// The sample's gaze from its eyes' axes (lab frame; s.head_pose set): the two eyes' combined,
// when their confidence reaches `min_confidence`, else the head's forward axis from the same
// origin (seed 000 §6); with no axis at all, the head's from its own origin, and a reason.
// With `eye_points` (the two eyes' points on the face, lab frame), a lone eye's sample gets the
// point between the eyes (GazeSample::between_eyes), which its ray is re-aimed from once where it
// meets the lab is known (placeGaze).
void setGazeFromEyes(GazeSample& s, const std::vector<EyeAxis>& axes, double max_disagreement_deg, double min_confidence,
                     const std::array<Eigen::Vector3d, 2>* eye_points = nullptr);

}  // namespace gazelab
