#include "sim/sim_lab.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include "lab/lab_targets.h"
#include "devices/active_head_kinematics.h"
#include "devices/sim/sim_devices.h"
#include "sim/sim_lab_internal.h"
#include "util/helper_thread.h"

namespace gazelab {

namespace {

constexpr double kDt = 0.001;  // the lab's integration step

Primitive segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const Rgb& color, std::string name) {
  const Eigen::Vector3d d = b - a;
  Pose p = Pose::Identity();
  p.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()).toRotationMatrix();
  p.translation() = 0.5 * (a + b);
  return Primitive::make(Primitive::Kind::Cylinder, p, {radius, radius, 0.5 * d.norm()}, color, std::move(name));
}

// Disparity distortion pattern Ddelta(u, v): smooth, strongest towards the corners, drawn per device.
cv::Mat drawDisparityPattern(int w, int h, double amplitude, Random& rng) {
  cv::Mat m(h, w, CV_32F);
  const double px = rng.uniform(0, 2 * kPi), py = rng.uniform(0, 2 * kPi), fx = rng.uniform(0.8, 1.6);
  const double ax = rng.uniform(-0.2, 0.2), ay = rng.uniform(-0.2, 0.2);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double x = (u - w / 2.0) / (w / 2.0) + ax, y = (v - h / 2.0) / (h / 2.0) + ay;
      const double r2 = x * x + y * y;
      m.at<float>(v, u) = static_cast<float>(amplitude * (0.7 * r2 - 0.35 + 0.3 * std::sin(fx * kPi * x + px) * std::cos(kPi * y + py)));
    }
  return m;
}

CameraModel perturb(const CameraModel& nominal, double spread, Random& rng) {
  CameraModel c = nominal;
  c.fx *= 1.0 + rng.normal(0, spread);
  c.fy = c.fx * (nominal.fy / nominal.fx) * (1.0 + rng.normal(0, spread * 0.1));
  c.cx += rng.normal(0, spread * 200);
  c.cy += rng.normal(0, spread * 200);
  c.k1 += rng.normal(0, spread * 2);
  c.k2 += rng.normal(0, spread * 3);
  c.p1 += rng.normal(0, spread * 0.05);
  c.p2 += rng.normal(0, spread * 0.05);
  c.k3 += rng.normal(0, spread * 2);
  return c;
}

ZoomPolynomial perturb(const ZoomPolynomial& p, double spread, Random& rng) {
  ZoomPolynomial out = p;
  const double scale = std::max(std::abs(p.k(0)), 1e-3);
  for (int i = 0; i < 6; ++i) out.k(i) += rng.normal(0, spread) * (i == 0 ? scale : 0.3 * std::abs(p.k(i)) + 0.05 * scale);
  return out;
}

ZoomLens perturb(const ZoomLens& l, double spread, Random& rng) {
  ZoomLens out;
  out.fx = perturb(l.fx, spread, rng);
  out.fy = perturb(l.fy, spread, rng);
  out.ox = perturb(l.ox, spread, rng);
  out.oy = perturb(l.oy, spread, rng);
  out.k1 = perturb(l.k1, spread, rng);
  out.k2 = perturb(l.k2, spread, rng);
  out.k3 = perturb(l.k3, spread, rng);
  return out;
}

}  // namespace

CameraModel baxterHeadCameraModel() {
  CameraModel m;
  m.width = 320;
  m.height = 200;
  m.fx = m.fy = 203.0;
  m.cx = 159.5;
  m.cy = 99.5;
  return m;
}

void SimLab::RobotSim::step(const BaxterKinematics& kin, double dt) {
  if (mounted) return;
  if (stopped) return;
  for (int a = 0; a < 2; ++a) {
    const JointLimits& lim = kin.limits(static_cast<Arm>(a));
    for (int j = 0; j < 7; ++j) {
      const double vmax = lim.velocity[j] * speed_ratio[a];
      const double err = target[a][j] - q[a][j];
      // Proportional approach, saturated at the speed limit: smooth arrival, bounded speed.
      const double v = std::clamp(4.0 * err, -vmax, vmax);
      q[a][j] = std::clamp(q[a][j] + v * dt, lim.lower[j], lim.upper[j]);
    }
  }
  const double herr = head_target - head_pan;
  head_pan += std::clamp(4.0 * herr, -2.0 * head_speed, 2.0 * head_speed) * dt;
}

bool SimLab::RobotSim::moving() const {
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < 7; ++j)
      if (std::abs(target[a][j] - q[a][j]) > 1e-3) return !stopped;
  return !stopped && std::abs(head_target - head_pan) > 1e-3;
}

void SimLab::HeadSim::step(const ActiveHeadConfig& cfg, double dt) {
  if (mounted) return;
  const Eigen::Vector2d lim[4] = {cfg.pan_limits, cfg.tilt_limits, cfg.vergence_limits, cfg.vergence_limits};
  for (int j = 0; j < 4; ++j) {
    const double want = stopping ? 0.0 : std::clamp(v_cmd[j], -cfg.max_velocity, cfg.max_velocity);
    const double dv = std::clamp(want - v[j], -cfg.max_acceleration * dt, cfg.max_acceleration * dt);
    v[j] += dv;
    // Stop at a joint limit: braking distance at the acceleration limit.
    const double brake = v[j] * v[j] / (2 * cfg.max_acceleration);
    if ((v[j] > 0 && q[j] + brake >= lim[j].y()) || (v[j] < 0 && q[j] - brake <= lim[j].x()))
      v[j] -= std::copysign(std::min(std::abs(v[j]), cfg.max_acceleration * dt), v[j]);
    q[j] = std::clamp(q[j] + v[j] * dt, lim[j].x(), lim[j].y());
  }
}

SimLab::SimLab(const LabConfig& lab, std::uint64_t seed)
    : lab_(lab), seed_(seed), rng_(Random(seed).derive("lab")), noise_rng_(Random(seed).derive("render.noise")), remarks_rng_(Random(seed).derive("robot.remarks")) {
  if (lab.robot_remarks_every_s.y() > 0) next_remark_ = remarks_rng_.uniform(lab.robot_remarks_every_s.x(), lab.robot_remarks_every_s.y());
  kinematics_ = std::make_unique<BaxterKinematics>(robotUrdfPath(lab));
  static_scene_ = buildStaticScene(lab);

  Random root(seed);
  Random light_rng = root.derive("lighting");
  lighting_.direction = Eigen::Vector3d(light_rng.uniform(-0.6, 0.2), light_rng.uniform(-0.5, 0.5), -1.0).normalized();
  lighting_.ambient = light_rng.uniform(0.35, 0.5);
  lighting_.diffuse = light_rng.uniform(0.5, 0.7);
  lighting_.tint = Eigen::Vector3d(light_rng.uniform(0.94, 1.06), 1.0, light_rng.uniform(0.94, 1.06));

  Random person_rng = root.derive("participant");
  const ParticipantTraits traits = ParticipantTraits::draw(lab.participant, person_rng);
  robot_sim_ = std::make_unique<RobotSim>();
  head_sim_ = std::make_unique<HeadSim>();
  participant_ = std::make_unique<Participant>(lab.participant, traits, *targetPoint("robot_face"), root.derive("participant.motion"));

  // The Kinect's true parameters, drawn around the lab file's nominal ones.
  Random kin_rng = root.derive("kinect");
  const KinectConfig& kc = lab.kinect;
  kinect_truth_.color = perturb(kc.color, kc.intrinsics_spread, kin_rng);
  kinect_truth_.depth = perturb(kc.depth, kc.intrinsics_spread, kin_rng);
  kinect_truth_.depth_to_color = poseFromXyzRpy(
      kc.depth_to_color_translation + Eigen::Vector3d(kin_rng.normal(0, 0.002), kin_rng.normal(0, 0.002), kin_rng.normal(0, 0.002)),
      Eigen::Vector3d(kin_rng.normal(0, 0.004), kin_rng.normal(0, 0.004), kin_rng.normal(0, 0.004)));
  kinect_truth_.disparity = kc.disparity;
  kinect_truth_.disparity.c0 *= 1.0 + kin_rng.normal(0, 0.005);
  kinect_truth_.disparity.c1 *= 1.0 + kin_rng.normal(0, 0.005);
  kinect_truth_.disparity.alpha0 += kin_rng.normal(0, 0.05);
  kinect_truth_.disparity.alpha1 *= 1.0 + kin_rng.normal(0, 0.05);
  kinect_truth_.disparity.distortion = drawDisparityPattern(kc.depth.width, kc.depth.height, kc.pattern_amplitude, kin_rng);
  kinect_truth_.noise_disparity = kc.noise_disparity;
  kinect_truth_.color_to_lab = cameraLookAt(kc.position, kc.look_at);
  if (kc.pose_spread.maxCoeff() > 0) {
    // Drawn last, so that every other draw is the same with or without a spread.
    const Eigen::Vector3d dp(kin_rng.normal(0, kc.pose_spread(0)), kin_rng.normal(0, kc.pose_spread(0)), kin_rng.normal(0, kc.pose_spread(0)));
    const Eigen::Vector3d dr(kin_rng.normal(0, deg2rad(kc.pose_spread(1))), kin_rng.normal(0, deg2rad(kc.pose_spread(1))),
                             kin_rng.normal(0, deg2rad(kc.pose_spread(1))));
    kinect_truth_.color_to_lab = poseFromXyzRpy(dp, dr) * kinect_truth_.color_to_lab;
  }

  Random head_rng = root.derive("active_head");
  const ActiveHeadConfig& hc = lab.active_head;
  for (int i = 0; i < 2; ++i) head_truth_.lens[i] = perturb(hc.lens, hc.lens_spread, head_rng);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d offset(head_rng.uniform(0.005, 0.02), head_rng.uniform(-0.002, 0.002), head_rng.uniform(-0.002, 0.002));
    const Eigen::Vector3d tilt(deg2rad(head_rng.uniform(-0.6, 0.6)), deg2rad(head_rng.uniform(-0.6, 0.6)), deg2rad(head_rng.uniform(-0.6, 0.6)));
    head_truth_.camera_in_joint[i] = poseFromXyzRpy(offset, tilt) * bodyFromOptical();
  }
  Random focus_rng = root.derive("active_head.focus");
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d& k = hc.focus_dioptres;
    head_truth_.focus_dioptres[i] = Eigen::Vector3d(k.x() * (1 + focus_rng.uniform(-hc.focus_spread, hc.focus_spread)),
                                                    k.y() * (1 + focus_rng.uniform(-hc.focus_spread, hc.focus_spread)), k.z());
  }
  // The active head starts looking at the seat.
  head_sim_->q = activeHeadLookAt(hc, Eigen::Vector3d(lab.participant.seat.x(), lab.participant.seat.y(), lab.participant.seat_eye_height));

  kinect_color_view_ = std::make_unique<ViewRenderer>(kinect_truth_.color);
  render_helper_ = std::make_unique<HelperThread>();
  kinect_depth_view_ = std::make_unique<ViewRenderer>(kinect_truth_.depth);
  robot_view_ = std::make_unique<ViewRenderer>(baxterHeadCameraModel());
  for (int i = 0; i < 2; ++i) head_view_[i] = std::make_unique<ViewRenderer>(activeHeadCameraModel(i));

  Random noise_rng = root.derive("kinect.noise");
  const int pad = 64;
  color_noise_up_.create(kc.color.height + pad, kc.color.width + pad, CV_8UC3);
  color_noise_down_.create(kc.color.height + pad, kc.color.width + pad, CV_8UC3);
  disparity_noise_.create(kc.depth.height + pad, kc.depth.width + pad, CV_32F);
  for (int v = 0; v < color_noise_up_.rows; ++v)
    for (int u = 0; u < color_noise_up_.cols; ++u) {
      auto& up = color_noise_up_.at<cv::Vec3b>(v, u);
      auto& down = color_noise_down_.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) {
        const long n = std::lround(noise_rng.normal(0, 2.5));
        up[c] = cv::saturate_cast<uchar>(std::max(n, 0L));
        down[c] = cv::saturate_cast<uchar>(std::max(-n, 0L));
      }
      // (The colour image is as large as the depth image or larger, 1280x1024: the same draws
      // as ever where both are 640x480.)
      if (v < disparity_noise_.rows && u < disparity_noise_.cols)
        disparity_noise_.at<float>(v, u) = static_cast<float>(noise_rng.normal(0, kc.noise_disparity));
    }
  if (kc.noise_correlation_px.maxCoeff() > 0) {
    // Correlated as a real Kinect's block matching makes it, at the same standard deviation.
    cv::GaussianBlur(disparity_noise_, disparity_noise_, cv::Size(), std::max(1e-3, kc.noise_correlation_px.x()),
                     std::max(1e-3, kc.noise_correlation_px.y()), cv::BORDER_REFLECT);
    cv::Scalar mean, sd;
    cv::meanStdDev(disparity_noise_, mean, sd);
    if (sd[0] > 0) disparity_noise_ = (disparity_noise_ - mean[0]) * (kc.noise_disparity / sd[0]);
  }
  if (kc.missing_readings > 0) {
    // Clumps without a reading: the top share of a smooth random field; there the noise is far
    // enough below zero that every reading is lost.
    Random hole_rng = root.derive("kinect.missing");
    cv::Mat field(disparity_noise_.size(), CV_32F);
    for (int v = 0; v < field.rows; ++v)
      for (int u = 0; u < field.cols; ++u) field.at<float>(v, u) = static_cast<float>(hole_rng.normal(0, 1));
    cv::GaussianBlur(field, field, cv::Size(), 1.5, 1.5, cv::BORDER_REFLECT);
    std::vector<float> sorted(field.begin<float>(), field.end<float>());
    const size_t k = std::min(sorted.size() - 1, static_cast<size_t>((1.0 - kc.missing_readings) * static_cast<double>(sorted.size())));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    const float threshold = sorted[k];
    for (int v = 0; v < field.rows; ++v)
      for (int u = 0; u < field.cols; ++u)
        if (field.at<float>(v, u) > threshold) disparity_noise_.at<float>(v, u) = -1e5f;
  }

  kinect_device_ = std::make_unique<SimKinect>(*this);
  robot_device_ = std::make_unique<SimBaxter>(*this);
  head_device_ = std::make_unique<SimActiveHead>(*this);
}

SimLab::~SimLab() = default;

RgbdCamera& SimLab::kinect() { return *kinect_device_; }
Robot& SimLab::robot() { return *robot_device_; }
ActiveHead& SimLab::activeHead() { return *head_device_; }

void SimLab::mountRobotOn(const RobotState& measured) {
  RobotSim& r = *robot_sim_;
  r.mounted = true;
  for (int a = 0; a < 2; ++a) r.q[a] = r.target[a] = measured.arm[a];
  r.head_pan = r.head_target = measured.head_pan;
}

void SimLab::mountHeadOn(const ActiveHeadState& measured) {
  HeadSim& h = *head_sim_;
  h.mounted = true;
  h.q = measured.position;
  h.v = measured.velocity;
  h.zoom = measured.zoom;
  h.focus = measured.focus;
}

std::optional<Eigen::Vector3d> SimLab::targetPoint(const std::string& target) const {
  if (target == "active_head") return lab_.active_head.position;
  RobotPosture posture;
  if (robot_sim_) {
    posture.left = robot_sim_->q[static_cast<int>(Arm::Left)];
    posture.right = robot_sim_->q[static_cast<int>(Arm::Right)];
    posture.head_pan = robot_sim_->head_pan;
  }
  return labTargetPoint(lab_, *kinematics_, posture, target);
}

std::vector<std::string> SimLab::targetNames() const { return labTargetNames(lab_); }

void SimLab::setGazeGoal(const std::string& target) {
  if (targetPoint(target)) goal_ = target;
}

void SimLab::walkTo(const std::string& spot) {
  for (const auto& s : lab_.floor_spots)
    if (s.name == spot) participant_->walkTo(s.position.head<2>());
}

void SimLab::walkTo(const Eigen::Vector2d& spot, bool facing) { participant_->walkTo(spot, facing); }

void SimLab::setStanding(bool standing) { participant_->setStanding(standing); }

bool SimLab::placeObject(const std::string& object, const std::string& marker) {
  if (!placeObjectOnMarker(lab_, object, marker)) return false;
  static_scene_ = buildStaticScene(lab_);
  static_disparity_.release();  // the static lab's disparity is rendered again
  return true;
}

void SimLab::setKinectTiltTarget(double deg) { tilt_target_deg_ = std::clamp(deg, -27.0, 27.0); }

void SimLab::freeViewingStep() {
  const double t = toSeconds(now_);
  // The robot remarks now and then; the participant may turn to it (the speaker) a moment after
  // its first word, as listeners do, and stays on it a while.
  if (next_remark_ >= 0 && t >= next_remark_) {
    static const char* kRemarks[] = {"Hello, I am Baxter.", "Look at what I am holding.", "Thank you for taking part.", "The next part starts soon.",
                                     "Please stay where you are.", "That was very good."};
    robot().say(kRemarks[remarks_rng_.uniformInt(0, 5)]);
    next_remark_ = t + remarks_rng_.uniform(lab_.robot_remarks_every_s.x(), lab_.robot_remarks_every_s.y());
  }
  // Whoever made the robot speak (its remarks, the operator, a calibration page), the participant
  // hears it: what was said just now, not what was said while a protocol held their gaze.
  for (const auto& said = robot_sim_->speech; speech_heard_ < said.size(); ++speech_heard_)
    if (now_ - said[speech_heard_].first <= fromSeconds(0.5) && remarks_rng_.bernoulli(participant_->traits().speaker_look))
      look_at_speaker_ = toSeconds(said[speech_heard_].first) + participant_->traits().speaker_latency;
  if (look_at_speaker_ >= 0 && t >= look_at_speaker_) {
    look_at_speaker_ = -1;
    goal_ = "robot_face";
    const ParticipantConfig& pc = lab_.participant;
    next_goal_change_ = t + remarks_rng_.uniform(pc.speaker_hold_s.x(), pc.speaker_hold_s.y());
  }
  if (t >= next_goal_change_) {
    const ParticipantConfig& pc = lab_.participant;
    next_goal_change_ = t + rng_.uniform(pc.dwell_s.x(), pc.dwell_s.y());
    const double r = rng_.uniform(0, 1);
    std::string next;
    if (r < 0.3) next = "robot_face";
    else if (r < 0.55) next = robot_sim_->moving() ? (rng_.bernoulli(0.5) ? "left_hand" : "right_hand") : "robot_face";
    else if (r < 0.75) next = "marker:" + lab_.markers[static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(lab_.markers.size()) - 1))].name;
    else if (r < 0.9 && !lab_.objects.empty()) next = "object:" + lab_.objects[static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(lab_.objects.size()) - 1))].name;
    else next = "screen";
    if (next == goal_) next = "robot_face";
    goal_ = next;
    if (lab_.participant.mode == "walking" && !lab_.floor_spots.empty() && rng_.bernoulli(0.15))
      participant_->walkTo(lab_.floor_spots[static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(lab_.floor_spots.size()) - 1))].position.head<2>());
  }
  if (robot_reaching_ && t >= next_reach_ && !robot_sim_->stopped) {
    next_reach_ = t + rng_.uniform(3.0, 6.0);
    const Arm arm = rng_.bernoulli(0.5) ? Arm::Left : Arm::Right;
    const double side = arm == Arm::Left ? 1.0 : -1.0;
    const Eigen::Vector3d point(rng_.uniform(0.55, 0.85), side * rng_.uniform(0.05, 0.45), rng_.uniform(-0.05, 0.35));
    robot().moveArmTo(arm, point, 0.3);
  }
}

void SimLab::stepOnce(double dt) {
  now_ += fromSeconds(dt);
  if (free_viewing_) freeViewingStep();
  robot_sim_->step(*kinematics_, dt);
  head_sim_->step(lab_.active_head, dt);
  tilt_deg_ += std::clamp(tilt_target_deg_ - tilt_deg_, -15.0 * dt, 15.0 * dt);
  GazeGoal goal{goal_, *targetPoint(goal_)};
  participant_->step(dt, goal);
}

void SimLab::step(double seconds) {
  const int n = std::max(1, static_cast<int>(std::lround(seconds / kDt)));
  for (int i = 0; i < n; ++i) stepOnce(kDt);
}

GroundTruth SimLab::groundTruth() const {
  const ParticipantState& s = participant_->state();
  GroundTruth gt;
  gt.stamp = now_;
  gt.head_pose = s.headPose();
  gt.gaze = s.gazeRay(participant_->traits());
  gt.target = s.target;
  gt.goal = goal_;
  gt.event = s.event;
  gt.eyelid = s.eyelid;
  // The face box as face detectors and their benchmarks box a face: the skin of the face from
  // the hairline to the chin, ear to ear (not the hair above it, nor the neck below); the head
  // ellipsoid's surface where it is not hair, sampled, as the Kinect sees it.
  const Pose cam_inv = kinectColorPose().inverse();
  const Eigen::Vector3d& a = participant_->traits().head_semi_axes;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int i = 0; i < 48; ++i)
    for (int j = 1; j < 24; ++j) {
      const double th = kPi * j / 24.0, ph = 2 * kPi * i / 48.0;
      const Eigen::Vector3d local(a.x() * std::sin(th) * std::cos(ph), a.y() * std::sin(th) * std::sin(ph), a.z() * std::cos(th));
      if (isHairOnHead(local)) continue;
      const Eigen::Vector3d p = gt.head_pose * local;
      if (auto px = kinect_truth_.color.project(cam_inv * p)) {
        x0 = std::min(x0, px->x()); y0 = std::min(y0, px->y());
        x1 = std::max(x1, px->x()); y1 = std::max(y1, px->y());
      }
    }
  const cv::Rect2d img(0, 0, kinect_truth_.color.width, kinect_truth_.color.height);
  if (x1 > x0) gt.face_box = cv::Rect2d(x0, y0, x1 - x0, y1 - y0) & img;
  return gt;
}

Pose SimLab::kinectColorPose() const {
  // The tilt motor turns the camera about its own x axis (positive tilts it up).
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(deg2rad(-tilt_deg_), Eigen::Vector3d::UnitX()).toRotationMatrix();
  return kinect_truth_.color_to_lab * tilt;
}

std::vector<Primitive> SimLab::robotParts() const {
  std::vector<Primitive> parts;
  const Rgb arm_color{128, 26, 26};
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmJoints& q = robot_sim_->q[static_cast<int>(arm)];
    const auto pts = kinematics_->jointPositions(arm, q);
    for (size_t i = 0; i + 1 < pts.size(); ++i)
      if ((pts[i + 1] - pts[i]).norm() > 0.03) parts.push_back(segment(pts[i], pts[i + 1], i < 3 ? 0.06 : 0.045, arm_color, std::string(armName(arm)) + "_arm"));
    // The hand marker: a 4x4 checkerboard of 15 mm squares, mounted on the gripper as the lab file says.
    const Pose hand = kinematics_->forward(arm, q);
    Primitive marker = Primitive::make(Primitive::Kind::Rect, hand * poseFromXyzRpy(lab_.hand_marker_offset, lab_.hand_marker_rpy), {0.036, 0.036, 0},
                                       {240, 240, 240}, std::string(armName(arm)) + "_marker");
    marker.cols = marker.rows = 4;
    marker.square = 0.015;
    parts.push_back(marker);
  }
  // Baxter's head: the face screen turns with the head pan.
  const Pose screen = kinematics_->screenPose(robot_sim_->head_pan);
  parts.push_back(Primitive::make(Primitive::Kind::Box, screen, {0.11, 0.08, 0.02}, {70, 20, 20}, "robot_head"));
  return parts;
}

DynamicScene SimLab::dynamicScene() const {
  DynamicScene d;
  d.traits = &participant_->traits();
  d.participant = &participant_->state();
  d.parts = robotParts();
  if (board_) {
    Primitive b = Primitive::make(Primitive::Kind::Rect, board_->pose, {(board_->cols + 1) * board_->square / 2, (board_->rows + 1) * board_->square / 2, 0}, {235, 235, 235}, "board");
    b.cols = board_->cols;
    b.rows = board_->rows;
    b.square = board_->square;
    d.parts.push_back(b);
  }
  if (eyes_covered_) {
    const ParticipantState& ps = participant_->state();
    Pose card = ps.headPose();
    card.translation() = ps.cyclopeanEye(participant_->traits()) + card.linear().col(0) * 0.03;
    d.parts.push_back(Primitive::make(Primitive::Kind::Box, card, {0.003, 0.085, 0.04}, {40, 45, 70}, "eye_cover"));
  }
  return d;
}

void SimLab::addColorNoise(cv::Mat& image, const cv::Rect& window) const {
  cv::add(image, color_noise_up_(window), image);
  cv::subtract(image, color_noise_down_(window), image);
}

void SimLab::renderKinect(RgbdFrame& out) {
  out.stamp = now_;
  out.index = kinect_frames_++;
  const DynamicScene dyn = dynamicScene();
  const Pose color_pose = kinectColorPose();
  const int pad = 64;
  // (y before x: the order GCC gave the draws when they were a constructor's arguments.)
  const int cy = noise_rng_.uniformInt(0, pad - 1), cx = noise_rng_.uniformInt(0, pad - 1);
  const int dy = noise_rng_.uniformInt(0, pad - 1), dx = noise_rng_.uniformInt(0, pad - 1);
  // The depth camera's image on the helper thread while the colour camera's renders here: the
  // two share only what they read (the scenes, the lighting).
  const Pose depth_pose = color_pose * kinect_truth_.depth_to_color;
  render_helper_->runBeside([&] { renderKinectDisparity(dyn, depth_pose, dx, dy, out.disparity); },
                            [&] {
                              kinect_color_view_->setPose(color_pose);
                              kinect_color_view_->render(static_scene_, dyn, lighting_, &out.color, nullptr);
                              addColorNoise(out.color, cv::Rect(cx, cy, out.color.cols, out.color.rows));
                            });
}

void SimLab::renderKinectDisparity(const DynamicScene& dyn, const Pose& depth_pose, int dx, int dy, cv::Mat& disparity) {
  // True depth along the depth camera's axis, then Herrera's forward model and noise.
  kinect_depth_view_->setPose(depth_pose);
  cv::Mat& z = depth_z_;
  std::vector<cv::Rect> recast;
  kinect_depth_view_->render(static_scene_, DynamicScene{dyn.traits, dyn.participant, dyn.parts, false}, lighting_, nullptr, &z, &recast);
  const KinectDisparityModel& model = kinect_truth_.disparity;
  // No reading outside the Kinect's range; far enough below zero that noise cannot bring it back.
  constexpr float kNoReading = -1e4f;
  auto rawFromDepth = [&](float depth, int u, int v) -> float {
    if (depth < 0.4f || depth > 8.0f) return kNoReading;
    return static_cast<float>(model.rawFromCorrected(model.correctedFromDepth(depth), u, v));
  };
  // Noise, rounding to whole units, and 2047 wherever the reading leaves the 11-bit range.
  auto quantise = [](float noisy) -> std::uint16_t {
    return (noisy < 0.f || noisy > 2046.f) ? KinectDisparityModel::kInvalid : cv::saturate_cast<std::uint16_t>(noisy);
  };
  if (static_disparity_.empty() || !static_disparity_pose_.isApprox(depth_pose, 1e-12)) {
    // Cache the static lab's disparity (no one in it) for this pose.
    cv::Mat z_static;
    kinect_depth_view_->render(static_scene_, DynamicScene{}, lighting_, nullptr, &z_static);
    static_disparity_.create(z.rows, z.cols, CV_32F);
    for (int v = 0; v < z.rows; ++v)
      for (int u = 0; u < z.cols; ++u) static_disparity_.at<float>(v, u) = rawFromDepth(z_static.at<float>(v, u), u, v);
    static_disparity_pose_ = depth_pose;
    static_depth_ = z_static;
  }
  const cv::Rect dwin(dx, dy, z.cols, z.rows);
  disparity.create(z.rows, z.cols, CV_16UC1);
  // The static lab's disparity everywhere, in one pass (OpenCV's vector intrinsics, the same
  // rounding as quantise), then this frame's where the depth changed.
  const int cols = z.cols;
  for (int v = 0; v < z.rows; ++v) {
    const float* sd = static_disparity_.ptr<float>(v);
    const float* nr = disparity_noise_.ptr<float>(v + dwin.y) + dwin.x;
    std::uint16_t* dr = disparity.ptr<std::uint16_t>(v);
    int u = 0;
#if CV_SIMD128
    const cv::v_float32x4 lo = cv::v_setzero_f32(), hi = cv::v_setall_f32(2046.f);
    const cv::v_int32x4 invalid = cv::v_setall_s32(KinectDisparityModel::kInvalid);
    for (; u + 8 <= cols; u += 8) {
      const cv::v_float32x4 a = cv::v_load(sd + u) + cv::v_load(nr + u), b = cv::v_load(sd + u + 4) + cv::v_load(nr + u + 4);
      const cv::v_int32x4 ra = cv::v_select(cv::v_reinterpret_as_s32((a >= lo) & (a <= hi)), cv::v_round(a), invalid);
      const cv::v_int32x4 rb = cv::v_select(cv::v_reinterpret_as_s32((b >= lo) & (b <= hi)), cv::v_round(b), invalid);
      cv::v_store(dr + u, cv::v_pack_u(ra, rb));
    }
#endif
    for (; u < cols; ++u) dr[u] = quantise(sd[u] + nr[u]);
  }
  // Where something moved, row by row: the pixels in range at once (one vectorised exp).
  std::vector<int> us;
  std::vector<double> dks, raws;
  for (const cv::Rect& box : recast)
    for (int v = box.y; v < box.y + box.height; ++v) {
      const float* zr = z.ptr<float>(v);
      const float* zs = static_depth_.ptr<float>(v);
      const float* nr = disparity_noise_.ptr<float>(v + dwin.y) + dwin.x;
      std::uint16_t* dr = disparity.ptr<std::uint16_t>(v);
      us.clear();
      dks.clear();
      for (int u = box.x; u < box.x + box.width; ++u) {
        if (zr[u] == zs[u]) continue;
        if (zr[u] < 0.4f || zr[u] > 8.0f) {
          dr[u] = quantise(kNoReading + nr[u]);
          continue;
        }
        us.push_back(u);
        dks.push_back(model.correctedFromDepth(zr[u]));
      }
      raws.resize(dks.size());
      model.rawFromCorrected(static_cast<int>(us.size()), dks.data(), us.data(), v, raws.data());
      for (size_t i = 0; i < us.size(); ++i) dr[us[i]] = quantise(static_cast<float>(raws[i]) + nr[us[i]]);
    }
}

cv::Mat SimLab::renderKinectIr() {
  const DynamicScene dyn = dynamicScene();
  kinect_depth_view_->setPose(kinectColorPose() * kinect_truth_.depth_to_color);
  cv::Mat color, grey;
  kinect_depth_view_->render(static_scene_, dyn, lighting_, &color, nullptr);
  cv::cvtColor(color, grey, cv::COLOR_BGR2GRAY);
  const int pad = 64;
  const cv::Rect win(noise_rng_.uniformInt(0, pad - 1), noise_rng_.uniformInt(0, pad - 1), grey.cols, grey.rows);
  cv::Mat up, down;
  cv::extractChannel(color_noise_up_(win), up, 0);
  cv::extractChannel(color_noise_down_(win), down, 0);
  cv::add(grey, up, grey);
  cv::subtract(grey, down, grey);
  return grey;
}

cv::Mat SimLab::renderTrueDepth() {
  const DynamicScene dyn = dynamicScene();
  kinect_depth_view_->setPose(kinectColorPose() * kinect_truth_.depth_to_color);
  cv::Mat z;
  kinect_depth_view_->render(static_scene_, DynamicScene{dyn.traits, dyn.participant, dyn.parts, false}, lighting_, nullptr, &z);
  return z;
}

CameraModel SimLab::activeHeadCameraModel(int i) const {
  const ActiveHeadConfig& hc = lab_.active_head;
  return head_truth_.lens[i].at(head_sim_->zoom[i], head_sim_->focus[i], hc.width, hc.height);
}

void SimLab::aimActiveHead(const Eigen::Vector3d& point, double zoom) {
  head_sim_->q = activeHeadLookAt(lab_.active_head, point);
  head_sim_->v = {};
  const double distance = (point - lab_.active_head.position).norm();
  for (int i = 0; i < 2; ++i) {
    head_sim_->zoom[static_cast<size_t>(i)] = zoom;
    head_sim_->focus[static_cast<size_t>(i)] = std::clamp(head_truth_.focusFor(i, zoom, distance), 0.0, 1.0);
  }
}

Pose SimLab::activeHeadCameraPose(int i) const {
  return gazelab::activeHeadCameraPose(lab_.active_head, head_sim_->q, i, head_truth_.camera_in_joint[i]);
}

void SimLab::renderHeadCamera(int which, ImageFrame& out) {
  const DynamicScene dyn = dynamicScene();
  const cv::Rect noise = headNoiseWindow();
  prepareHeadView(which);
  renderHeadView(which, dyn, noise, out);
}

ImageFrame SimLab::grabHeadCamera(int which) {
  ImageFrame out;
  if (pending_head_[which] && pending_head_[which]->stamp == now_) {
    out = std::move(*pending_head_[which]);
    pending_head_[which].reset();
    return out;
  }
  // Both at once, the other camera on the helper thread: the two share only what they read (the
  // scenes, the lighting); each has its own view and depth. The noise windows are drawn in the
  // order of a left grab then a right one, so that frames are those of two grabs in turn.
  const DynamicScene dyn = dynamicScene();
  const cv::Rect noise[2] = {headNoiseWindow(), headNoiseWindow()};
  prepareHeadView(0);
  prepareHeadView(1);
  const int other = 1 - which;
  pending_head_[other].emplace();
  render_helper_->runBeside([&] { renderHeadView(other, dyn, noise[other], *pending_head_[other]); },
                            [&] { renderHeadView(which, dyn, noise[which], out); });
  return out;
}

cv::Rect SimLab::headNoiseWindow() {
  // (y before x: the order GCC gave the draws when they were a constructor's arguments.)
  const int y = noise_rng_.uniformInt(0, 63), x = noise_rng_.uniformInt(0, 63);
  return {x, y, lab_.active_head.width, lab_.active_head.height};
}

void SimLab::prepareHeadView(int which) {
  const CameraModel m = activeHeadCameraModel(which);
  const CameraModel& cur = head_view_[which]->model();
  if (m.fx != cur.fx || m.fy != cur.fy || m.cx != cur.cx || m.cy != cur.cy || m.k1 != cur.k1)
    head_view_[which] = std::make_unique<ViewRenderer>(m);  // the zoom moved: new rays
  head_view_[which]->setPose(activeHeadCameraPose(which));
}

void SimLab::renderHeadView(int which, const DynamicScene& dyn, const cv::Rect& noise, ImageFrame& out) {
  out.stamp = now_;
  out.index = head_frames_[which]++;
  const CameraModel& m = head_view_[which]->model();
  cv::Mat& depth = head_depth_[which];
  head_view_[which]->render(static_scene_, dyn, lighting_, &out.image, &depth);
  // Defocus by depth: each pixel blurred by the mismatch of its distance with the distance in
  // focus, sigma = aperture * fx * |1/z - in focus| (lab file), composed from a few blur levels.
  const double aperture = lab_.active_head.aperture;
  if (aperture > 0) {
    const double in_focus = head_truth_.inFocusDioptres(which, head_sim_->zoom[which], head_sim_->focus[which]);
    constexpr double kLevels[] = {0.0, 0.15, 0.3, 0.45, 0.6, 0.8, 1.1, 1.5, 2.0, 2.8, 3.6};
    constexpr int kCount = sizeof(kLevels) / sizeof(kLevels[0]);
    cv::Mat level(depth.size(), CV_8U);
    // Each level's pixels' bounding box: only there is its blur needed.
    int u0[kCount], u1[kCount], v0[kCount], v1[kCount];
    std::fill(u0, u0 + kCount, depth.cols), std::fill(u1, u1 + kCount, -1), std::fill(v0, v0 + kCount, depth.rows), std::fill(v1, v1 + kCount, -1);
    for (int v = 0; v < depth.rows; ++v)
      for (int u = 0; u < depth.cols; ++u) {
        const float z = depth.at<float>(v, u);
        const double sigma = z > 0.05f ? aperture * m.fx * std::abs(1.0 / z - in_focus) : kLevels[kCount - 1];
        int k = 0;
        while (k + 1 < kCount && sigma > 0.5 * (kLevels[k] + kLevels[k + 1])) ++k;
        level.at<uchar>(v, u) = static_cast<uchar>(k);
        u0[k] = std::min(u0[k], u), u1[k] = std::max(u1[k], u), v0[k] = std::min(v0[k], v), v1[k] = std::max(v1[k], v);
      }
    const cv::Mat sharp = out.image.clone();
    for (int k = 1; k < kCount; ++k) {
      if (u1[k] < 0) continue;
      // The box grown by the kernel's reach (3 sigma) and blurred on its own, reflected at its
      // edges as the whole image is at its own: within the box, the whole image's blur to the bit.
      // (Blurred as a view that reads past its edges, OpenCV takes another path, a level off.)
      const cv::Rect box(u0[k], v0[k], u1[k] - u0[k] + 1, v1[k] - v0[k] + 1);
      const int reach = static_cast<int>(std::ceil(4 * kLevels[k])) + 1;  // more than the kernel's radius
      const cv::Rect grown = (box - cv::Point(reach, reach) + cv::Size(2 * reach, 2 * reach)) & cv::Rect(0, 0, depth.cols, depth.rows);
      cv::Mat blurred;
      cv::GaussianBlur(sharp(grown), blurred, cv::Size(), kLevels[k], 0, cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
      const cv::Rect inner = box - grown.tl();
      blurred(inner).copyTo(out.image(box), level(box) == k);
    }
  }
  addColorNoise(out.image, noise);
}

void SimLab::renderRobotCamera(ImageFrame& out) {
  out.stamp = now_;
  out.index = robot_frames_++;
  // The URDF's head_camera frame has image "up" along +y; turn it to OpenCV's (y down).
  robot_view_->setPose(kinematics_->headCameraPose(robot_sim_->head_pan) * poseFromXyzRpy({0, 0, 0}, {0, 0, kPi}));
  robot_view_->render(static_scene_, dynamicScene(), lighting_, &out.image, nullptr);
}

}  // namespace gazelab
