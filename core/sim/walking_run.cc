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

WalkingRun::WalkingRun(const LabConfig& lab) : head_(lab.active_head.position.head<2>()) {
  steps_ = {{0.0, "standing at 1.2 m"}, {1.0, "stepping in to 0.5 m"},   {3.5, "stepping back to 3 m"}, {9.0, "stepping in to 1.2 m"},
            {13.0, "turned to the screen"}, {15.0, "looking at the head"}, {16.0, "sitting down"}};
}

Eigen::Vector2d WalkingRun::along(double distance) const { return head_ + Eigen::Vector2d(distance, 0.0); }

std::string WalkingRun::phase(double t) const {
  std::string p = steps_.front().phase;
  for (const Step& s : steps_)
    if (t >= s.at) p = s.phase;
  return p;
}

void WalkingRun::apply(SimLab& sim, double t) {
  for (; next_ < steps_.size() && t >= steps_[next_].at; ++next_) {
    switch (next_) {
      case 0:
        sim.setFreeViewing(false);
        sim.setRobotReaching(false);
        sim.setGazeGoal("active_head");
        break;
      case 1: sim.walkTo(along(0.5), true); break;
      case 2: sim.walkTo(along(3.0), true); break;
      case 3: sim.walkTo(along(1.2), true); break;
      case 4: sim.setGazeGoal("screen"); break;
      case 5: sim.setGazeGoal("active_head"); break;
      case 6: sim.setStanding(false); break;
      default: break;
    }
  }
}

}  // namespace gazelab
