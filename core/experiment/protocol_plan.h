#pragma once
// A protocol made concrete for one lab and one participant: random points drawn and orders set
// from the participant's seed and counterbalancing number, every target, object, marker and
// floor spot checked against the lab file and every hand point against Baxter's reach. What
// the sequencer runs, step by step.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/lab_config.h"
#include "devices/baxter_kinematics.h"
#include "experiment/protocol.h"

namespace gazelab {

struct PlannedStep {
  StepAction action = StepAction::Pause;
  std::string label;     // what the operator reads: "fixate marker:m3 (2 of 5)"
  int line = 0;          // the protocol file's step section
  std::string text;      // what the robot says (say, ask, fixate's instruction) or the operator's prompt
  bool wait = true;
  std::string target;    // look, fixate, wait_fixation; a hand's hold or pursuit: left_hand / right_hand
  Arm arm = Arm::Right;
  bool both_arms = false;  // home
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // move_hand, raise_hand: lab frame; trajectory: centre
  double hold_s = 0;
  double speed = 0.3;
  bool calibration = false;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double period_s = 6;
  int cycles = 1;
  std::string expression;
  bool until_key = true;
  std::vector<std::pair<std::string, std::string>> placements;  // object, marker
  std::string spot;
  double min_s = 1, timeout_s = 10;
  std::vector<std::string> labels;
};

struct ProtocolPlan {
  std::string protocol;  // E1 ..
  std::string file;
  std::uint64_t seed = 0;
  int participant_number = 0;
  std::vector<PlannedStep> steps;
};

// Throws FileError naming the protocol file, the step's line and the field of every target,
// object, spot or point the lab does not have or the robot cannot reach.
ProtocolPlan planProtocol(const Protocol& protocol, const LabConfig& lab, const BaxterKinematics& kinematics, std::uint64_t seed,
                          int participant_number);

// Row `row` of a Williams balanced Latin square of n items: across n rows (2n for odd n) every
// item comes in every place once and follows every other item once (first-order carry-over).
std::vector<int> balancedLatinSquareRow(int n, int row);

// Where a hand is raised to greet (lab frame).
Eigen::Vector3d greetingHandPoint(Arm arm);

}  // namespace gazelab
