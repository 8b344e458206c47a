#include "sim/sim_truth_recorder.h"

#include <sstream>

#include "recording/session_writer.h"
#include "sim/sim_lab.h"

namespace gazelab {

namespace {

using F = SessionWriter;

std::string describeTruth(const SimLab& lab) {
  const ParticipantTraits& t = lab.participantTraits();
  const KinectTruth& k = lab.kinectTruth();
  std::ostringstream y;
  y.precision(9);
  y << "# The simulated lab's true parameters: for evaluation only, never for estimators.\n"
    << "participant:\n"
    << "  bias_pan_deg: " << rad2deg(t.bias.x()) << "\n  bias_tilt_deg: " << rad2deg(t.bias.y()) << "\n"
    << "  eyeball_radius: " << t.eyeball_radius << "\n  iris_radius: " << t.iris_radius << "\n"
    << "  ipd: " << t.ipd << "\n  alpha_pan: " << t.alpha_pan << "\n  alpha_tilt: " << t.alpha_tilt << "\n"
    << "  speaker_look: " << t.speaker_look << "\n  speaker_latency: " << t.speaker_latency << "\n"
    << "  midline: " << t.midline << "\n  recentre_s: " << t.recentre_s << "\n"
    << "  saccade_intercept_s: " << t.saccade_intercept << "\n  saccade_slope_s_per_deg: " << t.saccade_slope << "\n"
    << "kinect:\n"
    << "  color: [" << k.color.fx << ", " << k.color.fy << ", " << k.color.cx << ", " << k.color.cy << ", " << k.color.k1 << ", "
    << k.color.k2 << ", " << k.color.p1 << ", " << k.color.p2 << ", " << k.color.k3 << "]\n"
    << "  depth: [" << k.depth.fx << ", " << k.depth.fy << ", " << k.depth.cx << ", " << k.depth.cy << "]\n"
    << "  c0: " << k.disparity.c0 << "\n  c1: " << k.disparity.c1 << "\n"
    << "  alpha: [" << k.disparity.alpha0 << ", " << k.disparity.alpha1 << "]\n"
    << "  noise_disparity: " << k.noise_disparity << "\n"
    << "  depth_to_color_translation: [" << k.depth_to_color.translation().x() << ", " << k.depth_to_color.translation().y() << ", "
    << k.depth_to_color.translation().z() << "]\n";
  return y.str();
}

}  // namespace

SimTruthRecorder::SimTruthRecorder(const SimLab& lab, SessionWriter& writer) : lab_(lab) {
  writer.declareStream("truth/ground_truth.csv",
                       {"t_ns", "head_x", "head_y", "head_z", "head_qw", "head_qx", "head_qy", "head_qz", "gaze_ox", "gaze_oy", "gaze_oz",
                        "gaze_dx", "gaze_dy", "gaze_dz", "target", "goal", "event", "eyelid", "face_x", "face_y", "face_w", "face_h"});
  writer.writeFile("truth/parameters.yaml", describeTruth(lab));
}

void SimTruthRecorder::frame(SessionWriter& writer) {
  const GroundTruth gt = lab_.groundTruth();
  if (gt.goal != last_goal_) {
    writer.writeEvent(gt.stamp, "goal", gt.goal);
    last_goal_ = gt.goal;
  }
  const Eigen::Quaterniond q(gt.head_pose.linear());
  writer.writeRow("truth/ground_truth.csv",
                  {F::format(gt.stamp), F::format(gt.head_pose.translation().x()), F::format(gt.head_pose.translation().y()),
                   F::format(gt.head_pose.translation().z()), F::format(q.w()), F::format(q.x()), F::format(q.y()), F::format(q.z()),
                   F::format(gt.gaze.origin.x()), F::format(gt.gaze.origin.y()), F::format(gt.gaze.origin.z()), F::format(gt.gaze.direction.x()),
                   F::format(gt.gaze.direction.y()), F::format(gt.gaze.direction.z()), gt.target, gt.goal, gazeEventName(gt.event),
                   F::format(gt.eyelid), F::format(gt.face_box.x), F::format(gt.face_box.y), F::format(gt.face_box.width),
                   F::format(gt.face_box.height)});
}

}  // namespace gazelab
