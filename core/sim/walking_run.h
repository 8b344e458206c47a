#pragma once
// Atienza & Zelinsky's Fig. 9 run on the simulated lab: a person testing the active head stands
// 1.2 m in front of it, looking at it, steps in to 0.5 m, back out to 3 m and in again to 1.2 m,
// facing the head all the while; turns to the screen and back; and sits down. The lab is the
// given one with its participant walking (standing at the start), the robot still, and free
// viewing off. `apply` sets the participant's goals for lab time t (s from the start), and is to
// be called before each advance; `phase` names what the person is doing then.
#include <functional>
#include <string>
#include <vector>

#include "config/lab_config.h"

namespace gazelab {

class SimLab;

class WalkingRun {
 public:
  // The run's lab: `base` with its participant walking, starting 1.2 m before the head along the
  // lab's x; the head on a stand at a standing person's face height less 0.23 m (its tilt reaches
  // a standing face at 0.5 m) and the Kinect looking up along the way.
  static LabConfig lab(const LabConfig& base);
  explicit WalkingRun(const LabConfig& lab);
  void apply(SimLab& sim, double t);
  double seconds() const { return 19.0; }
  std::string phase(double t) const;

 private:
  struct Step {
    double at = 0;
    std::string phase;
    std::function<void(SimLab&)> start;
  };
  std::vector<Step> steps_;
  size_t next_ = 0;
};

}  // namespace gazelab
