#pragma once
// Joint-level dynamics of the simulated robot and active head, shared by SimLab and the
// simulated device adapters. Every joint is bounded in position, velocity and acceleration.
#include <array>
#include <string>
#include <vector>

#include "sim/sim_lab.h"

namespace gazelab {

struct SimLab::RobotSim {
  ArmJoints q[2] = {kBaxterNeutral, kBaxterNeutral};
  ArmJoints target[2] = {kBaxterNeutral, kBaxterNeutral};
  double speed_ratio[2] = {0.3, 0.3};
  double head_pan = 0, head_target = 0, head_speed = 0.5;
  bool stopped = false;
  std::vector<std::pair<TimestampNs, std::string>> speech;  // what was said, when
  TimestampNs speech_until = 0;
  bool mounted = false;  // a real robot's joints, set from outside: not stepped here

  void step(const BaxterKinematics& kin, double dt);
  bool moving() const;
};

struct SimLab::HeadSim {
  std::array<double, 4> q{}, v{}, v_cmd{};
  std::array<double, 2> zoom{0.3, 0.3}, focus{0.5, 0.5};
  bool stopping = false;
  bool mounted = false;  // a real head's joints and lenses, set from outside: not stepped here

  void step(const ActiveHeadConfig& cfg, double dt);
};

}  // namespace gazelab
