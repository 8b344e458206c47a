#pragma once
// The simulated lab: a virtual participant, Kinect, Baxter and active head in the lab of a lab
// file, stepped on one clock, with ground truth. Estimators only ever see the device interfaces
// (devices/sim/); ground truth is for tests and evaluation.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "config/lab_config.h"
#include "devices/active_head.h"
#include "devices/baxter_kinematics.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "devices/samples.h"
#include "sim/participant.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "util/random.h"

namespace gazelab {

class HelperThread;

struct GroundTruth {
  TimestampNs stamp = 0;
  Pose head_pose = Pose::Identity();
  Ray gaze;
  std::string target;   // what the participant looks at; "" in flight
  std::string goal;     // what they were asked to, or chose to, look at
  GazeEvent event = GazeEvent::Fixation;
  double eyelid = 1.0;
  cv::Rect2d face_box;  // the face's box (hairline to chin, ear to ear) in the Kinect colour image (empty if out of view)
};

// The true parameters the simulator drew for the Kinect (what calibration must recover).
struct KinectTruth {
  CameraModel color, depth;
  Pose color_to_lab = Pose::Identity();
  Pose depth_to_color = Pose::Identity();
  KinectDisparityModel disparity;
  double noise_disparity = 0.5;
};

struct ActiveHeadTruth {
  ZoomLens lens[2];  // left, right
  // Each camera's optical frame in its vergence joint's frame (x forward, y left, z up along
  // the vergence axis): a real camera's centre of projection sits millimetres in front of
  // the axis and its axes are not quite aligned with the joint's (seed 000 §4.1).
  Pose camera_in_joint[2] = {Pose::Identity(), Pose::Identity()};
  // Each camera's focus law (lab file focus_dioptres, varied): 1 / distance in focus = a + b f + c z.
  Eigen::Vector3d focus_dioptres[2];
  double inFocusDioptres(int which, double zoom, double focus) const {
    const Eigen::Vector3d& k = focus_dioptres[which];
    return k.x() + k.y() * focus + k.z() * zoom;
  }
  // The focus setting that brings `distance` into focus at `zoom`.
  double focusFor(int which, double zoom, double distance) const { return focusForDistance(focus_dioptres[which], zoom, distance); }
};

// Baxter's head camera as the simulator renders it (half of the real 640x400 mode).
CameraModel baxterHeadCameraModel();

// A posed checkerboard for calibration captures.
struct BoardPlacement {
  int cols = 10, rows = 7;  // squares (9x6 inner corners)
  double square = 0.025;
  Pose pose = Pose::Identity();  // board centre; the board lies in its local xy-plane
};

class SimLab {
 public:
  SimLab(const LabConfig& lab, std::uint64_t seed);
  ~SimLab();

  const LabConfig& config() const { return lab_; }
  std::uint64_t seed() const { return seed_; }
  TimestampNs now() const { return now_; }

  // Advances the world by `seconds` in 1 ms steps.
  void step(double seconds);

  // Free viewing (the default): the participant chooses targets and the robot reaches around.
  // A sequencer turns it off and sets goals itself.
  void setFreeViewing(bool on) { free_viewing_ = on; }
  // Whether the robot reaches around at random while the participant views freely (a
  // sequencer drives the robot itself).
  void setRobotReaching(bool on) { robot_reaching_ = on; }
  // Puts an object on a marker ("marker:m3" or "m3"), as an operator would; false if either is unknown.
  bool placeObject(const std::string& object, const std::string& marker);
  // "robot_face", "left_hand", "marker:m1", ...; also "active_head" (between its cameras), which
  // is no attention target of the lab's (lab/lab_targets.h) but what a person testing the head looks at.
  void setGazeGoal(const std::string& target);
  std::optional<Eigen::Vector3d> targetPoint(const std::string& target) const;
  std::vector<std::string> targetNames() const;
  void walkTo(const std::string& spot);
  // A walking participant to a lab point (xy), keeping the way they face (Participant::walkTo),
  // and sitting down or standing up where they are.
  void walkTo(const Eigen::Vector2d& spot, bool facing);
  void setStanding(bool standing);
  void setBoard(std::optional<BoardPlacement> board) { board_ = board; }
  // A dark card held before the participant's eyes (it moves with the head), as an occlusion of
  // the eyes alone: the face's skin around it stays in view.
  void setEyesCovered(bool on) { eyes_covered_ = on; }

  GroundTruth groundTruth() const;
  const KinectTruth& kinectTruth() const { return kinect_truth_; }
  const ActiveHeadTruth& activeHeadTruth() const { return head_truth_; }
  const ParticipantTraits& participantTraits() const { return participant_->traits(); }
  const ParticipantState& participantState() const { return participant_->state(); }
  const Participant& participant() const { return *participant_; }
  const BaxterKinematics& kinematics() const { return *kinematics_; }

  // Devices (owned by the lab; valid while it lives).
  RgbdCamera& kinect();
  Robot& robot();
  ActiveHead& activeHead();
  // The head's cameras on a real head: from now on its joints and lenses are `measured` (the
  // real head's readings), set at every call, and the simulated head no longer moves itself.
  void mountHeadOn(const ActiveHeadState& measured);
  // The same for a real robot: the simulated world's Baxter stands where `measured` says.
  void mountRobotOn(const RobotState& measured);

  // Rendering, used by the simulated devices.
  void renderKinect(RgbdFrame& out);
  void renderHeadCamera(int which, ImageFrame& out);   // active head: 0 left, 1 right
  // The active head's camera `which` as its device gives it. Its two cameras are triggered
  // together: the first grab at a lab time renders both, and the other's frame waits for its
  // own grab at that time (a grab at a later time renders anew).
  ImageFrame grabHeadCamera(int which);
  void renderRobotCamera(ImageFrame& out);
  Pose kinectColorPose() const;
  // Ground truth for tests: the depth camera's noise-free depth (metres along its axis).
  cv::Mat renderTrueDepth();
  // The Kinect's IR camera (the depth camera) as an 8-bit image with its projector covered, as
  // libfreenect's IR video mode gives it: what calibrates the depth camera's own intrinsics.
  cv::Mat renderKinectIr();
  Pose activeHeadCameraPose(int which) const;
  CameraModel activeHeadCameraModel(int which) const;  // true model at the current zoom/focus

  // Robot and head internals, driven by the device adapters.
  struct RobotSim;
  struct HeadSim;
  RobotSim& robotSim() { return *robot_sim_; }
  HeadSim& headSim() { return *head_sim_; }
  double kinectTilt() const { return tilt_deg_; }
  // Harness for tests and benchmarks: puts the active head's joints at once where they look at a
  // lab point (nominal kinematics), both cameras at `zoom` and focused on the point.
  void aimActiveHead(const Eigen::Vector3d& point, double zoom);
  void setKinectTiltTarget(double deg);

 private:
  void stepOnce(double dt);
  void freeViewingStep();
  DynamicScene dynamicScene() const;
  void addColorNoise(cv::Mat& image, const cv::Rect& window) const;
  // The Kinect's disparity image of this frame's scene, its noise window at (dx, dy).
  void renderKinectDisparity(const DynamicScene& dyn, const Pose& depth_pose, int dx, int dy, cv::Mat& disparity);
  std::vector<Primitive> robotParts() const;
  cv::Rect headNoiseWindow();        // the next head frame's noise window (draws noise_rng_)
  void prepareHeadView(int which);  // the view at the head's current lens and pose
  void renderHeadView(int which, const DynamicScene& dyn, const cv::Rect& noise, ImageFrame& out);

  LabConfig lab_;
  std::uint64_t seed_;
  Random rng_;
  Random noise_rng_;  // per-frame noise windows; apart from rng_ so rendering never changes behaviour
  TimestampNs now_ = 0;
  std::vector<Primitive> static_scene_;
  Lighting lighting_;
  std::unique_ptr<BaxterKinematics> kinematics_;
  std::unique_ptr<Participant> participant_;
  std::unique_ptr<RobotSim> robot_sim_;
  std::unique_ptr<HeadSim> head_sim_;
  KinectTruth kinect_truth_;
  ActiveHeadTruth head_truth_;
  std::optional<BoardPlacement> board_;
  bool eyes_covered_ = false;

  bool free_viewing_ = true;
  bool robot_reaching_ = true;
  std::string goal_ = "robot_face";
  double next_goal_change_ = 1.0;
  double next_reach_ = 2.0;
  // The robot's remarks in free viewing, and the participant's look at it after each.
  Random remarks_rng_;
  double next_remark_ = -1;  // s; below 0: no remarks
  std::size_t speech_heard_ = 0;  // the robot's utterances the participant has heard
  double look_at_speaker_ = -1;  // s: when the participant turns to the robot; below 0: not asked
  double tilt_deg_ = 0, tilt_target_deg_ = 0;

  std::unique_ptr<ViewRenderer> kinect_color_view_, kinect_depth_view_, robot_view_;
  // The second core's share: the Kinect's depth image while its colour image renders, and one
  // head camera while the other renders.
  std::unique_ptr<HelperThread> render_helper_;
  std::unique_ptr<ViewRenderer> head_view_[2];
  // Colour noise, larger than a frame (a random window per frame), split by sign so that two
  // saturating 8-bit passes add it: + color_noise_up_, - color_noise_down_.
  cv::Mat color_noise_up_, color_noise_down_;  // CV_8UC3
  cv::Mat disparity_noise_;  // CV_32F
  cv::Mat static_disparity_; // CV_32F raw disparity of the static lab
  cv::Mat static_depth_;     // CV_32F depth of the static lab
  cv::Mat depth_z_;          // this frame's depth, reused between frames
  cv::Mat head_depth_[2];    // the head cameras' depth, for their defocus
  std::optional<ImageFrame> pending_head_[2];  // rendered with the other camera, not yet grabbed
  Pose static_disparity_pose_ = Pose::Identity();
  std::int64_t kinect_frames_ = 0, head_frames_[2] = {0, 0}, robot_frames_ = 0;

  std::unique_ptr<RgbdCamera> kinect_device_;
  std::unique_ptr<Robot> robot_device_;
  std::unique_ptr<ActiveHead> head_device_;
};

}  // namespace gazelab
