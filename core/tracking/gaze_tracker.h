#pragma once
// The tracking pipeline on the Kinect (seed 000 §3, §6): the face from dlib's detector and its
// 68 landmarks wherever they find it (real faces: searched near the last face every frame, and
// every 15th frame while there is none, in turn near the skin-colour face and over the whole
// image), else by skin colour; its eyes and mouth, their 3D points from the registered depth, the head pose from those points, and the
// gaze of each eye from a geometric eyeball model: the eyeball's centre sits behind the eye
// opening along the head's forward axis, and the iris centre seen in the image lies on the
// eyeball's sphere, so the eye looks along centre -> iris. The two eyes are combined; when
// their confidence is below the threshold the head's forward axis stands in for the gaze.
#include <array>
#include <memory>

#include "calibration/active_head_calibration.h"
#include "config/lab_config.h"
#include "devices/active_head.h"
#include "devices/samples.h"
#include "tracking/chroma_chart.h"
#include "tracking/eye_axes.h"
#include "tracking/eye_model_fit.h"
#include "tracking/face_features.h"
#include "tracking/face_landmarks.h"
#include "tracking/iris_radius_estimate.h"
#include "tracking/gaze_sample.h"
#include "tracking/participant_skin_chart.h"
#include "tracking/registered_depth.h"
#include "tracking/skin_face_detector.h"
#include "tracking/stereo_head_pose.h"

namespace gazelab {

// A plane fitted to the face's depth points: its normal (towards the camera) is the face's
// forward axis. Nothing for fewer than 30 points.
struct FacePlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
  double rms = 0;  // m, of the points kept
  int points = 0;
};
std::optional<FacePlane> fitFacePlane(std::vector<Eigen::Vector3d> points);
// The face's tangent plane at the point of its surface nearest `at` (along the plane's normal):
// a quadric fitted to the points' heights over `plane`. Nothing for fewer than 60 points.
std::optional<FacePlane> faceTangentPlane(const std::vector<Eigen::Vector3d>& points, const FacePlane& plane, const Eigen::Vector3d& at);

// The face's region in a camera's image: a head pose (lab frame, origin between the eyes, x
// forward) projected, brows to chin and cheek to cheek; empty when some of it is behind the camera.
cv::Rect projectedFaceRegion(const CameraModel& camera, const Pose& camera_to_lab, const Pose& head_lab);

// Human averages, not any one participant's: a personal calibration corrects the rest.
struct EyeballModel {
  double radius = 0.012;          // m
  double centre_behind = 0.011;   // m, from the eye opening back to the eyeball's centre
  // m, how far the eye's two corners lie behind the eye's plane on average: the face curves back
  // towards the temple, so the outer corner lies far behind the eye and the inner one in front.
  double corners_behind = 0.0025;
  // m, the same depth as the corners' height sees it. The head's cameras look up at the face
  // from 10-36 deg below its forward axis, the more the higher the participant looks, so a
  // corner put on the plane sits too low by its depth times the tangent of that angle, and the
  // eyes' tilt gains. With the true plane the whole depth undoes it; against the Kinect's eye
  // plane the whole depth over-corrects (the tracker's own tilt offset 3-5 deg on four
  // participants, its error after calibration up on five of eight), half of it does not
  // (docs/tracking.md).
  double corners_behind_for_height = 0.00125;
};

struct GazeTrackerOptions {
  SkinFaceOptions skin;
  FaceFeatureOptions features;
  EyeballModel eyeball;
  EyeModelOptions eye_model;
  double min_confidence = 0.3;    // below it, the head pose stands in for the eyes (seed 000 §6)
  double max_eye_disagreement_deg = 25.0;  // the two eyes' directions this far apart: confidence 0
  double max_hold_s = 0.07;       // how long the head cameras' last eyes stand for the present
  // An eye whose camera sees it from the nose's side, this far off the face's forward axis, is
  // not read there: its outer corner lies at the face's silhouette and is found short of it.
  double max_nasal_view_deg = 38.0;
  double lone_eye_tolerance = 0.12;  // of the face's width in a head camera: how far a lone eye may lie from where the head pose puts it
  double closed_lids_min_skin = 0.25;  // skin share about the eyes for a head camera without open eyes to see them closed
  double max_blink_s = 0.5;       // a head camera sees closed lids only this long after it saw the eyes open
  double max_head_pose_age_s = 0.3;  // how long the last head pose stands in when the Kinect loses the eyes
  // How long after the Kinect last saw the eyes the head's stereo pair may move its last head pose
  // on (the pair's features measure the head's motion well, its pose not: docs/tracking.md).
  double max_stereo_tie_age_s = 3.0;
  double max_stereo_step_deg = 12.0;  // the stereo pair's head moved further from the last pose: refused
  double head_filter_deg = 6.0;   // a head pose change this large is taken whole; smaller ones in part (0: no filter)
  double head_filter_m = 0.004;   // the same for the head's position
  ParticipantSkinChartOptions own_chart;  // the participant's own skin chart
  IrisRadiusEstimateOptions iris;         // the participant's iris radius, from the head's images
  // dlib's face and landmarks on the Kinect's image, when GazeLab has dlib and its model.
  bool dlib_faces = true;
  int dlib_search_frames = 15;     // without a face of dlib's: look for one every this many frames (a search costs about 10 frames' tracking)
  double dlib_hold_s = 0.5;        // how long dlib's last face is searched near
};

class GazeTracker {
 public:
  // `camera_to_lab`: the Kinect colour camera's pose in the lab (the robot-camera calibration,
  // or the lab file's nominal placement). `head`: the active head's lab file section, for its
  // cameras (nominal lens and kinematics); null when there is no active head.
  GazeTracker(const ChromaChart& chart, const RgbdCalibration& kinect, const Pose& camera_to_lab,
              const GazeTrackerOptions& options = {}, const ActiveHeadConfig* head = nullptr);
  ~GazeTracker();

  // The head's calibrations (each camera's zoom lens, the stereo pair at any vergence), in place
  // of the lab file's lens and kinematics.
  void setHeadCalibration(const ActiveHeadCalibration& calibration);
  // `head`: the active head's frames of the same moment, when there are any.
  GazeSample process(const RgbdFrame& frame, const ActiveHeadFrames* head = nullptr);
  // The participant's iris radius the eyes are fitted at (the average until it is measured).
  const IrisRadiusEstimate& irisRadius() const { return iris_; }

 private:
  // Both eyes' optical axes as one camera sees them, each eyeball behind its opening on the plane
  // with the face's normal through that eye's surface (axes and centres in the lab frame).
  std::vector<EyeAxis> eyeAxes(const cv::Mat& image, const FaceFeatures& features, const CameraModel& camera, const Pose& camera_to_lab,
                               const Eigen::Vector3d& normal_lab, const std::array<Eigen::Vector3d, 2>& eye_surface_lab,
                               const Eigen::Matrix3d& head_lab, double iris_radius, IrisRadiusProbe* probe = nullptr) const;

  // dlib's face in the Kinect's image: near its last one, else (on the search's schedule) near
  // the skin-colour face and over the whole image; nothing without dlib or a face.
  std::optional<FaceLandmarks> dlibFace(const cv::Mat& color, const std::optional<SkinFace>& skin, TimestampNs stamp);
  // The head pose from the Kinect's depth and eyes, filtered (into s), with the face's normal
  // and each eye's surface point (lab frame); false, with s.reason, without depth on the face.
  bool kinectHeadPose(const RgbdFrame& frame, const SkinFace& face, const FaceFeatures& features, GazeSample& s, Eigen::Vector3d& normal_lab,
                      std::array<Eigen::Vector3d, 2>& eye_surface);

  // One head camera's view of the face: its lens and pose, and the features found where the head
  // pose puts the face (no image: the face is not in it).
  struct HeadView {
    const cv::Mat* image = nullptr;
    CameraModel camera;
    Pose pose = Pose::Identity();
    FaceFeatures features;
  };
  HeadView headView(const ActiveHeadFrames& head, int k, const Pose& head_pose, const std::array<Eigen::Vector3d, 2>& eye_surface) const;
  // Keeps how the Kinect's head pose sits in the stereo pair's, averaged over the last frames.
  void tieStereoToKinect(const Pose& stereo, const Pose& kinect, TimestampNs stamp);
  // `head_pose` (the last one) moved to the stereo pair's `stereo` by the tie; false, leaving it,
  // when that is too far from it.
  bool movedByStereo(const Pose& stereo, Pose& head_pose) const;
  // Moves `pose` a share of the way from the last filtered head pose, and keeps it as that.
  void filterHeadPose(Pose& pose, TimestampNs stamp);

  GazeTrackerOptions options_;
  std::unique_ptr<FaceLandmarkDetector> dlib_;
  cv::Rect dlib_box_;
  std::optional<TimestampNs> dlib_stamp_;  // dlib's last face
  int dlib_frames_since_search_ = -1;      // -1: never searched
  bool dlib_whole_image_ = false;          // the last search was the whole image's
  ParticipantSkinChart skin_chart_;
  IrisRadiusEstimate iris_;
  FollowedFace followed_face_;
  RegisteredDepth depth_;
  Pose camera_to_lab_;
  std::unique_ptr<ActiveHeadConfig> head_config_;
  ActiveHeadCalibration head_calibration_;
  Pose filtered_head_ = Pose::Identity();
  TimestampNs filtered_head_stamp_ = 0;
  struct StereoTie {
    TimestampNs stamp = 0;  // of the last frame with both
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // the Kinect's head rotation in the stereo pair's head frame
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();              // the Kinect's head origin there
  } stereo_tie_;
  std::array<Eigen::Vector3d, 2> eye_surface_head_{};  // each eye's surface point, head frame, last seen
  std::array<TimestampNs, 2> head_eyes_seen_stamp_{};  // each head camera's last frame with open eyes
  struct Held {
    TimestampNs stamp = 0;
    std::vector<EyeAxis> axes;  // head frame
    bool closed = false;        // the head's cameras saw the lids closed
  } held_;
};

}  // namespace gazelab
