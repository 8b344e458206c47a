#include "sim/walking_run.h"

#include "sim/sim_lab.h"

namespace gazelab {

LabConfig WalkingRun::lab(const LabConfig& base) {
  LabConfig lab = base;
  lab.participant.mode = "walking";
  lab.participant.seat = lab.active_head.position.head<2>() + Eigen::Vector2d(1.2, 0.0);
  lab.active_head.position.z() = lab.participant.seat_eye_height + 0.40 - 0.23;
  lab.kinect.look_at = Eigen::Vector3d(lab.active_head.position.x() + 1.6, lab.active_head.position.y() / 2, lab.participant.seat_eye_height + 0.25);
  return lab;
}

WalkingRun::WalkingRun(const LabConfig& lab) {
  const Eigen::Vector2d head = lab.active_head.position.head<2>();
  auto along = [head](double distance) { return Eigen::Vector2d(head + Eigen::Vector2d(distance, 0.0)); };  // before the head
  steps_ = {{0.0, "standing at 1.2 m",
             [](SimLab& sim) {
               sim.setFreeViewing(false);
               sim.setRobotReaching(false);
               sim.setGazeGoal("active_head");
             }},
            {1.0, "stepping in to 0.5 m", [=](SimLab& sim) { sim.walkTo(along(0.5), true); }},
            {3.5, "stepping back to 3 m", [=](SimLab& sim) { sim.walkTo(along(3.0), true); }},
            {9.0, "stepping in to 1.2 m", [=](SimLab& sim) { sim.walkTo(along(1.2), true); }},
            {13.0, "turned to the screen", [](SimLab& sim) { sim.setGazeGoal("screen"); }},
            {15.0, "looking at the head", [](SimLab& sim) { sim.setGazeGoal("active_head"); }},
            {16.0, "sitting down", [](SimLab& sim) { sim.setStanding(false); }}};
}

std::string WalkingRun::phase(double t) const {
  std::string p = steps_.front().phase;
  for (const Step& s : steps_)
    if (t >= s.at) p = s.phase;
  return p;
}

void WalkingRun::apply(SimLab& sim, double t) {
  for (; next_ < steps_.size() && t >= steps_[next_].at; ++next_) steps_[next_].start(sim);
}

}  // namespace gazelab
