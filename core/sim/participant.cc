#include "sim/participant.h"

#include <algorithm>
#include <cmath>

namespace gazelab {

namespace {

Eigen::Vector2d panTiltDelta(const Eigen::Vector2d& to, const Eigen::Vector2d& from) {
  return {wrapAngle(to.x() - from.x()), to.y() - from.y()};
}

double amplitudeDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return rad2deg(angleBetween(directionFromPanTilt(a.x(), a.y()), directionFromPanTilt(b.x(), b.y())));
}

// Minimum-jerk position profile, s in [0, 1].
double minimumJerk(double s) { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb jitter(Rgb c, Random& rng, double amount) {
  const double s = rng.uniform(1.0 - amount, 1.0 + amount);
  c.r = std::clamp(c.r * s + rng.normal(0, 3), 0.0, 255.0);
  c.g = std::clamp(c.g * s + rng.normal(0, 3), 0.0, 255.0);
  c.b = std::clamp(c.b * s + rng.normal(0, 3), 0.0, 255.0);
  return c;
}

template <typename T>
const T& pick(const std::vector<T>& v, Random& rng) {
  return v[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(v.size()) - 1))];
}

// The surface of the head ellipsoid ahead of a point (y, z) of the face, head frame.
double faceSurfaceX(const Eigen::Vector3d& semi, double y, double z) {
  const double s = 1.0 - (y / semi.y()) * (y / semi.y()) - (z / semi.z()) * (z / semi.z());
  return semi.x() * std::sqrt(std::max(0.0, s));
}

constexpr double kEyeHeight = 0.025;  // eyes above the head centre, head frame

}  // namespace

ParticipantTraits ParticipantTraits::draw(const ParticipantConfig& c, Random& rng) {
  ParticipantTraits t;
  t.eyeball_radius = rng.uniform(0.0115, 0.0125);
  t.iris_radius = rng.uniform(0.0055, 0.0065);
  t.pupil_radius = rng.uniform(0.0018, 0.0032);
  t.ipd = std::clamp(rng.normal(0.063, 0.0035), 0.054, 0.072);
  t.head_semi_axes = Eigen::Vector3d(0.095, 0.075, 0.115) * rng.uniform(0.93, 1.07);
  const double bias_mag = deg2rad(rng.uniform(c.bias_deg.x(), c.bias_deg.y()));
  const double bias_dir = rng.uniform(0.0, 2.0 * kPi);
  t.bias = Eigen::Vector2d(std::cos(bias_dir), std::sin(bias_dir)) * bias_mag;
  t.alpha_pan = rng.uniform(c.alpha_pan.x(), c.alpha_pan.y());
  t.alpha_tilt = rng.uniform(c.alpha_tilt.x(), c.alpha_tilt.y());
  t.saccade_intercept = rng.uniform(0.020, 0.027);
  t.saccade_slope = rng.uniform(0.0020, 0.0030);
  t.saccade_latency = rng.uniform(0.15, 0.25);
  t.microsaccade_rate = rng.uniform(1.0, 2.0);
  t.microsaccade_amplitude = rng.uniform(0.15, 0.4);
  t.drift = rng.uniform(0.08, 0.2);
  t.blink_rate = rng.uniform(0.15, 0.4);
  t.blink_duration = rng.uniform(0.10, 0.20);
  t.pursuit_gain = rng.uniform(0.85, 0.98);
  t.head_time_constant = rng.uniform(0.18, 0.35);
  static const std::vector<Rgb> kSkin = {{226, 184, 162}, {200, 142, 110}, {172, 120, 88}, {118, 78, 58}};
  const size_t k = static_cast<size_t>(rng.uniformInt(0, 2));
  t.skin = jitter(mix(kSkin[k], kSkin[k + 1], rng.uniform(0.0, 1.0)), rng, 0.04);
  static const std::vector<Rgb> kIris = {{95, 62, 35}, {70, 110, 150}, {85, 115, 70}, {120, 90, 50}, {45, 30, 20}};
  t.iris = jitter(pick(kIris, rng), rng, 0.08);
  static const std::vector<Rgb> kHair = {{30, 22, 18}, {70, 45, 25}, {150, 120, 70}, {110, 110, 110}, {15, 12, 10}};
  t.hair = jitter(pick(kHair, rng), rng, 0.1);
  t.lips = jitter(Rgb{t.skin.r * 0.82, t.skin.g * 0.55, t.skin.b * 0.6}, rng, 0.03);
  static const std::vector<Rgb> kShirt = {{40, 60, 120}, {60, 60, 65}, {30, 110, 70}, {20, 20, 25}, {220, 220, 225}, {120, 30, 40}};
  t.shirt = jitter(pick(kShirt, rng), rng, 0.1);
  // A stream of its own, so that the traits drawn before keep their values.
  Random social = rng.derive("speaker");
  t.speaker_look = social.uniform(c.speaker_look.x(), c.speaker_look.y());
  t.speaker_latency = social.uniform(c.speaker_latency_s.x(), c.speaker_latency_s.y());
  Random head = rng.derive("midline");
  t.midline = head.uniform(c.midline.x(), c.midline.y());
  t.recentre_s = head.uniform(c.recentre_s.x(), c.recentre_s.y());
  return t;
}

Pose ParticipantState::headPose() const {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(head_pan, Vector3d::UnitZ()) * Eigen::AngleAxisd(-head_tilt, Vector3d::UnitY()) *
                Eigen::AngleAxisd(head_roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = head_position;
  return p;
}

Eigen::Vector3d ParticipantState::eyeCenter(const ParticipantTraits& t, int eye) const {
  const double y = (eye == 0 ? -0.5 : 0.5) * t.ipd;
  const double x = faceSurfaceX(t.head_semi_axes, y, kEyeHeight) - t.eyeball_radius + 0.0015;
  return headPose() * Eigen::Vector3d(x, y, kEyeHeight);
}

Eigen::Vector3d ParticipantState::cyclopeanEye(const ParticipantTraits& t) const {
  return 0.5 * (eyeCenter(t, 0) + eyeCenter(t, 1));
}

Ray ParticipantState::gazeRay(const ParticipantTraits& t) const {
  return {cyclopeanEye(t), directionFromPanTilt(gaze.x(), gaze.y())};
}

Eigen::Vector3d ParticipantState::opticalAxis(const ParticipantTraits& t, int eye) const {
  const Ray g = gazeRay(t);
  const Eigen::Vector3d fixation = g.origin + g.direction * fixation_distance;
  const Eigen::Vector3d visual = (fixation - eyeCenter(t, eye)).normalized();
  const Eigen::Matrix3d R = headPose().linear();
  const Eigen::Vector2d pt = panTiltFromDirection(R.transpose() * visual);  // in the head frame
  return R * directionFromPanTilt(pt.x() + t.bias.x(), pt.y() + t.bias.y());
}

Participant::Participant(const ParticipantConfig& config, const ParticipantTraits& traits,
                         const Eigen::Vector3d& robot_face, Random rng)
    : config_(config), traits_(traits), robot_face_(robot_face), rng_(std::move(rng)) {
  base_position_ = Eigen::Vector3d(config.seat.x(), config.seat.y(), config.seat_eye_height - kEyeHeight);
  if (config.mode == "walking") base_position_.z() = config.seat_eye_height + 0.40;
  base_height_goal_ = base_position_.z();
  walk_target_ = base_position_.head<2>();
  state_.head_position = base_position_;
  const Eigen::Vector2d to_robot = panTiltFromDirection(robot_face_ - base_position_);
  body_reference_ = to_robot;
  state_.head_pan = to_robot.x();
  state_.head_tilt = to_robot.y();
  state_.gaze = to_robot;
  state_.fixation_distance = (robot_face_ - base_position_).norm();
  next_microsaccade_ = rng_.exponential(traits_.microsaccade_rate);
  next_blink_ = rng_.exponential(traits_.blink_rate);
}

void Participant::walkTo(const Eigen::Vector2d& spot, bool facing) {
  if (config_.mode != "walking") return;
  walk_target_ = spot;
  walk_facing_ = facing;
}

void Participant::setStanding(bool standing) {
  if (config_.mode != "walking") return;
  base_height_goal_ = config_.seat_eye_height - kEyeHeight + (standing ? 0.40 + kEyeHeight : 0.0);
}

void Participant::startSaccade(const Eigen::Vector2d& to, bool micro) {
  in_saccade_ = true;
  micro_ = micro;
  saccade_start_ = time_;
  saccade_from_ = state_.gaze;
  saccade_to_ = to;
  if (!micro) {
    // The midline effect (Sheikhi & Odobez Eq. 5-6): a shift back towards the body's midline
    // leaves the head short of its geometric share, nearer where it was.
    const double from = wrapAngle(state_.gaze.x() - body_reference_.x()), onto = wrapAngle(to.x() - body_reference_.x());
    const double geometric = traits_.alpha_pan * onto, head = wrapAngle(state_.head_pan - body_reference_.x());
    const double lagging = head + traits_.alpha_pan * (onto - head);
    // Only a real return (over 10 degrees of pan): the head barely takes part in small shifts.
    midline_offset_ = std::abs(from) - std::abs(onto) > deg2rad(10) ? traits_.midline * (lagging - geometric) : 0.0;
  }
  const double amplitude = amplitudeDeg(to, state_.gaze);
  saccade_duration_ = traits_.saccade_intercept + traits_.saccade_slope * amplitude;
  if (!micro) saccades_.push_back({time_, amplitude, saccade_duration_});
}

void Participant::step(double dt, const GazeGoal& goal) {
  time_ += dt;
  state_.stamp += fromSeconds(dt);
  const Eigen::Vector3d eye = state_.cyclopeanEye(traits_);

  // The goal: where it is, and how fast its direction moves (pursuit needs the velocity).
  if (goal.name != goal_name_) {
    goal_name_ = goal.name;
    goal_changed_at_ = time_;
    last_goal_point_ = goal.point;
    goal_velocity_.setZero();
  }
  const Eigen::Vector2d goal_pt = panTiltFromDirection(goal.point - eye);
  const Eigen::Vector2d goal_vel_now = panTiltDelta(goal_pt, panTiltFromDirection(last_goal_point_ - eye)) / dt;
  const double point_speed = (goal.point - last_goal_point_).norm() / dt;
  last_goal_point_ = goal.point;
  goal_velocity_ += (goal_vel_now - goal_velocity_) * std::min(1.0, dt / 0.05);
  const bool goal_ready = time_ - goal_changed_at_ >= traits_.saccade_latency;
  const bool goal_moving = point_speed > 0.02;  // m/s: a moving hand, not head sway parallax

  bool pursuing = false;
  if (in_saccade_) {
    const double s = (time_ - saccade_start_) / saccade_duration_;
    if (s >= 1.0) {
      state_.gaze = saccade_to_;
      in_saccade_ = false;
      if (!micro_) state_.target = goal_name_;
    } else {
      state_.gaze = saccade_from_ + panTiltDelta(saccade_to_, saccade_from_) * minimumJerk(s);
    }
  } else if (goal_ready) {
    const Eigen::Vector2d err = panTiltDelta(goal_pt, state_.gaze);
    const double amp = amplitudeDeg(goal_pt, state_.gaze);
    if (amp > (goal_moving ? 2.5 : 1.0)) {
      // A saccade to the goal (catch-up saccades aim where a moving goal will be), with a
      // landing error that grows with amplitude.
      const double duration = traits_.saccade_intercept + traits_.saccade_slope * amp;
      Eigen::Vector2d to = goal_pt + (goal_moving ? Eigen::Vector2d(goal_velocity_ * duration) : Eigen::Vector2d::Zero());
      const double landing = deg2rad(0.03 * amp);
      to += Eigen::Vector2d(rng_.normal(0, landing), rng_.normal(0, landing));
      startSaccade(to, false);
    } else if (goal_moving) {
      pursuing = true;
      state_.gaze += traits_.pursuit_gain * goal_velocity_ * dt + err * (3.0 * dt);
      state_.target = goal_name_;
    } else {
      const double sd = deg2rad(traits_.drift) * std::sqrt(dt);
      state_.gaze += Eigen::Vector2d(rng_.normal(0, sd), rng_.normal(0, sd)) + err * (1.5 * dt);
      if (time_ >= next_microsaccade_) {
        const double a = deg2rad(traits_.microsaccade_amplitude);
        const double dir = rng_.uniform(0, 2 * kPi);
        startSaccade(state_.gaze + 0.5 * err + a * Eigen::Vector2d(std::cos(dir), std::sin(dir)), true);
        next_microsaccade_ = time_ + rng_.exponential(traits_.microsaccade_rate);
      }
      state_.target = goal_name_;
    }
  } else {
    // Reaction time: the eyes stay where they were while the new goal is taken in.
    const double sd = deg2rad(traits_.drift) * std::sqrt(dt);
    state_.gaze += Eigen::Vector2d(rng_.normal(0, sd), rng_.normal(0, sd));
  }
  state_.gaze.x() = wrapAngle(state_.gaze.x());
  state_.gaze.y() = std::clamp(state_.gaze.y(), -1.2, 1.2);
  state_.fixation_distance = std::clamp((goal.point - eye).norm(), 0.2, 10.0);

  // Blinks.
  if (time_ >= next_blink_ && blink_start_ < 0) {
    blink_start_ = time_;
    next_blink_ = time_ + traits_.blink_duration + 0.3 + rng_.exponential(traits_.blink_rate);
  }
  state_.eyelid = 1.0;
  if (blink_start_ >= 0) {
    const double phase = (time_ - blink_start_) / traits_.blink_duration;
    if (phase >= 1.0) blink_start_ = -1;
    else state_.eyelid = phase < 0.4 ? 1.0 - phase / 0.4 : (phase - 0.4) / 0.6;
  }
  state_.event = blink_start_ >= 0 ? GazeEvent::Blink
                 : (in_saccade_ && !micro_) ? GazeEvent::Saccade
                 : pursuing ? GazeEvent::Pursuit
                            : GazeEvent::Fixation;
  if (state_.event == GazeEvent::Saccade) state_.target.clear();

  // Body: walking to a spot, or seated with sway; the reference direction drifts slowly.
  Eigen::Vector2d to_spot = walk_target_ - base_position_.head<2>();
  state_.walking = to_spot.norm() > 0.02;
  Eigen::Vector2d reference = panTiltFromDirection(robot_face_ - base_position_);
  if (state_.walking) {
    const double speed = walk_facing_ ? 0.6 : 0.9;
    base_position_.head<2>() += to_spot.normalized() * std::min(to_spot.norm(), speed * dt);
    if (!walk_facing_) reference = Eigen::Vector2d(std::atan2(to_spot.y(), to_spot.x()), -0.15);
  }
  const double rise = base_height_goal_ - base_position_.z();  // sitting down or standing up, at 0.3 m/s
  base_position_.z() += std::clamp(rise, -0.3 * dt, 0.3 * dt);
  const double tau_ref = 8.0, sd_ref = deg2rad(3.0) * std::sqrt(2.0 / tau_ref);
  reference_drift_ += -reference_drift_ * (dt / tau_ref) +
                      Eigen::Vector2d(rng_.normal(0, sd_ref), rng_.normal(0, 0.5 * sd_ref)) * std::sqrt(dt);
  const Eigen::Vector2d ref_target = reference + reference_drift_;
  body_reference_ += panTiltDelta(ref_target, body_reference_) * std::min(1.0, dt / (state_.walking ? 0.4 : 2.0));

  const double tau_sway = 1.5, sd_sway = std::sqrt(2.0 / tau_sway);
  sway_ += -sway_ * (dt / tau_sway) +
           Eigen::Vector3d(rng_.normal(0, 0.010), rng_.normal(0, 0.010), rng_.normal(0, 0.004)) * sd_sway * std::sqrt(dt);
  const double bob = state_.walking ? 0.02 * std::sin(2 * kPi * 1.8 * time_) : 0.0;
  state_.head_position = base_position_ + sway_ + Eigen::Vector3d(0, 0, bob);

  // Head: a fraction alpha of the gaze shift away from the body reference (Eq. 2, 4).
  const Eigen::Vector2d gaze_goal = in_saccade_ ? saccade_to_ : state_.gaze;
  const Eigen::Vector2d shift = panTiltDelta(gaze_goal, body_reference_);
  midline_offset_ *= std::exp(-dt / traits_.recentre_s);
  Eigen::Vector2d head_goal(body_reference_.x() + traits_.alpha_pan * shift.x() + midline_offset_,
                            body_reference_.y() + traits_.alpha_tilt * shift.y());
  const Eigen::Vector2d head_now(state_.head_pan, state_.head_tilt);
  Eigen::Vector2d dh = panTiltDelta(head_goal, head_now) * std::min(1.0, dt / traits_.head_time_constant);
  const double max_step = 3.0 * dt;  // rad/s
  if (dh.norm() > max_step) dh *= max_step / dh.norm();
  Eigen::Vector2d head = head_now + dh;
  // Eyes turn at most ~40 degrees in the head: beyond that, the head follows.
  const Eigen::Vector2d eye_in_head = panTiltDelta(state_.gaze, head);
  const double limit = deg2rad(40.0);
  for (int i = 0; i < 2; ++i)
    if (std::abs(eye_in_head(i)) > limit) head(i) += eye_in_head(i) - std::copysign(limit, eye_in_head(i));
  state_.head_pan = wrapAngle(head.x());
  state_.head_tilt = std::clamp(head.y(), -1.0, 1.0);
  const double tau_roll = 3.0;
  roll_drift_ += -roll_drift_ * (dt / tau_roll) + rng_.normal(0, deg2rad(3.0) * std::sqrt(2.0 / tau_roll)) * std::sqrt(dt);
  state_.head_roll = roll_drift_;
}

bool isHairOnHead(const Eigen::Vector3d& p) {
  return p.z() > 0.062 - 0.5 * std::min(0.0, p.x() - 0.03) || (p.x() < -0.02 && p.z() > -0.04);
}

}  // namespace gazelab
