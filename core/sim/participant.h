#pragma once
// The simulated participant: a head that moves in 6 DoF (seated, or walking between floor
// spots) and two eyes whose gaze makes fixations with microsaccades and drift, saccades on the
// main sequence (duration = intercept + slope * amplitude), smooth pursuit of moving targets
// with catch-up saccades, and blinks. Head-eye coordination follows Sheikhi & Odobez: the head
// covers a fraction alpha of a gaze shift away from a body reference that drifts (Eq. 2-4); back
// towards the body's midline it stops short, then re-centres (the midline effect, Eq. 5-6).
//
// Each participant's traits (eye geometry, personal gaze bias, dynamics, colours) are drawn
// from a seed, away from any estimator's defaults. The visual axis (the ground-truth gaze) is
// what the participant looks along; the eyes are rendered along the optical axis, which the
// personal bias turns away from it, as a real eye's kappa angle does.
#include <string>

#include "config/lab_config.h"
#include "geometry/pose.h"
#include "lab/gaze_event.h"
#include "util/clock.h"
#include "util/random.h"

namespace gazelab {


struct ParticipantTraits {
  double eyeball_radius = 0.012;   // m
  double iris_radius = 0.006;
  double pupil_radius = 0.0025;
  double ipd = 0.063;              // interpupillary distance
  Eigen::Vector3d head_semi_axes{0.095, 0.075, 0.115};  // depth, half width, half height
  Eigen::Vector2d bias{0, 0};      // optical minus visual axis (pan, tilt), rad, in the head frame
  double alpha_pan = 0.6, alpha_tilt = 0.4;
  double saccade_intercept = 0.022;  // s
  double saccade_slope = 0.0025;     // s per degree
  double saccade_latency = 0.2;      // s from target change to saccade onset
  double microsaccade_rate = 1.5;    // Hz
  double microsaccade_amplitude = 0.25;  // deg
  double drift = 0.15;               // deg/sqrt(s)
  double blink_rate = 0.25;          // Hz
  double blink_duration = 0.15;      // s
  double pursuit_gain = 0.92;
  double head_time_constant = 0.25;  // s
  double midline = 0.5;              // the midline effect's strength (Sheikhi & Odobez Eq. 5-6)
  double recentre_s = 3.0;           // how fast the head re-centres after it
  double speaker_look = 0.8;         // the chance of looking at the robot when it speaks
  double speaker_latency = 0.6;      // s after its first word
  Rgb skin, iris, hair, lips, shirt;

  static ParticipantTraits draw(const ParticipantConfig& config, Random& rng);
};

// Where the head's surface (head frame: x forward, y left, z up, origin at the head ellipsoid's
// centre) is hair rather than skin: above the hairline, which rises towards the forehead, and
// the back of the head. The renderer paints it; the truth's face box leaves it out.
bool isHairOnHead(const Eigen::Vector3d& p_head);

struct ParticipantState {
  TimestampNs stamp = 0;
  Eigen::Vector3d head_position = Eigen::Vector3d::Zero();  // head centre, lab frame
  double head_pan = kPi, head_tilt = 0, head_roll = 0;       // head forward axis, lab frame
  Eigen::Vector2d gaze{kPi, 0};  // visual axis, pan/tilt, lab frame
  double fixation_distance = 1.5;  // m, along the gaze (sets the eyes' vergence)
  double eyelid = 1.0;             // 1 open .. 0 closed
  GazeEvent event = GazeEvent::Fixation;
  std::string target;              // what is looked at ("" while in flight)
  bool walking = false;

  Pose headPose() const;                 // head frame: x forward, y left, z up
  Eigen::Vector3d eyeCenter(const ParticipantTraits& t, int eye) const;  // 0 = right eye, 1 = left eye
  Eigen::Vector3d cyclopeanEye(const ParticipantTraits& t) const;
  Ray gazeRay(const ParticipantTraits& t) const;  // ground truth: visual axis from between the eyes
  // Unit optical axis of one eye (what the rendered iris shows), lab frame.
  Eigen::Vector3d opticalAxis(const ParticipantTraits& t, int eye) const;
};

// Where the participant should look now: a name and a point (which may move).
struct GazeGoal {
  std::string name;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

class Participant {
 public:
  Participant(const ParticipantConfig& config, const ParticipantTraits& traits, const Eigen::Vector3d& robot_face,
              Random rng);

  const ParticipantTraits& traits() const { return traits_; }
  const ParticipantState& state() const { return state_; }

  // Advances by dt (seconds, small: the lab steps at 1 ms) towards the goal.
  void step(double dt, const GazeGoal& goal);
  // Walking participants go to a floor spot (lab xy); seated ones ignore it. `facing`: they keep
  // facing where they stood facing (stepping back or sideways, slower), rather than turn to
  // where they walk.
  void walkTo(const Eigen::Vector2d& spot, bool facing = false);
  // A walking participant sits down (its eyes down to the seat's height) or stands up, in about
  // a second and a half, where they are.
  void setStanding(bool standing);

  // Ground truth of the last completed saccade (amplitude deg, duration s), for tests.
  struct SaccadeRecord {
    double start = 0, amplitude_deg = 0, duration = 0;
  };
  const std::vector<SaccadeRecord>& saccades() const { return saccades_; }

 private:
  void startSaccade(const Eigen::Vector2d& to, bool micro);

  ParticipantConfig config_;
  ParticipantTraits traits_;
  Eigen::Vector3d robot_face_;
  Random rng_;
  ParticipantState state_;
  double time_ = 0;

  // gaze dynamics
  std::string goal_name_;
  double goal_changed_at_ = -1;
  Eigen::Vector3d last_goal_point_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d goal_velocity_{0, 0};  // pan/tilt rad/s of the goal direction
  bool in_saccade_ = false, micro_ = false;
  double saccade_start_ = 0, saccade_duration_ = 0;
  Eigen::Vector2d saccade_from_{0, 0}, saccade_to_{0, 0};
  double next_microsaccade_ = 0;
  double blink_start_ = -1, next_blink_ = 0;

  // head and body
  Eigen::Vector2d body_reference_{kPi, 0};
  double midline_offset_ = 0;  // rad: how far the head's pan goal stays from its geometric share
  Eigen::Vector2d reference_drift_{0, 0};
  Eigen::Vector3d sway_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d walk_target_;
  bool walk_facing_ = false;
  double base_height_goal_ = 0;
  Eigen::Vector3d base_position_;
  double roll_drift_ = 0;

  std::vector<SaccadeRecord> saccades_;
};

}  // namespace gazelab
