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

// A protocol step as the sequencer runs it: the file's step with its random draws made and its
// text filled in (a fixate step becomes one per target, reach_points one move_hand per point).
struct PlannedStep : ProtocolStep {
  std::string label;       // what the operator reads: "fixate marker:m3 (2 of 5)"
  Arm hand = Arm::Right;   // `arm` as Baxter's arm
  bool both_arms = false;  // home
  std::vector<std::pair<std::string, std::string>> placements;  // place_objects: object, marker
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
