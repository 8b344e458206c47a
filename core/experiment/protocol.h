#pragma once
// A gaze experiment's protocol (seed 001 §8.7-§8.11) as the sequencer reads it from a protocol
// file in experiments/ (the schema is experiments/README.md): a [protocol] section and one
// [step NAME] section per step, in order. Reading checks every field and throws FileError with
// every problem's file, line and field, so a bad file is refused before a session starts.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gazelab {

enum class StepAction {
  Say,           // the robot says a sentence
  Look,          // the participant is asked to look at a target ("free": wherever they like)
  RaiseHand,     // the robot raises a hand (a greeting)
  MoveHand,      // a hand to a point, then held
  ReachPoints,   // a hand to `count` random reachable points of a region, each held
  Home,          // arms back to the start posture
  Trajectory,    // a hand along a figure eight (smooth pursuit)
  ShowFace,      // a face on the robot's screen
  Ask,           // the robot asks a question; the operator's key marks the answer's end
  Fixate,        // targets fixated one after the other, each until a key or for a time
  PlaceObjects,  // the operator places objects on markers (which on which is recorded)
  WalkTo,        // the participant walks to a floor spot; the operator's key marks arrival
  WaitKey,       // until the operator's key
  WaitFixation,  // until the live gaze has stayed on a target for a while (or a timeout)
  Annotate,      // the operator annotates actions with keys, until Next or a time
  Pause,         // a time
};
const char* stepActionName(StepAction a);

enum class TargetOrder { Fixed, Random, Counterbalanced };

struct ProtocolStep {
  StepAction action = StepAction::Pause;
  std::string name;   // the section's name
  int line = 0;       // of the section, in the protocol file
  std::string text;   // say / ask / wait_key prompt / fixate instruction ({target}, {n})
  bool wait = true;   // say, raise_hand: the next step waits for this one to finish
  std::string target; // look, wait_fixation
  std::string arm = "right";  // left, right; home: also both
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // move_hand: lab frame, m; trajectory: centre
  Eigen::Matrix<double, 6, 1> region = Eigen::Matrix<double, 6, 1>::Zero();  // reach_points: x0 x1 y0 y1 z0 z1
  int count = 0;             // reach_points
  double min_apart = 0.1;    // reach_points: m between points
  double hold_s = 0;         // move_hand, reach_points, fixate (until = seconds)
  double speed = 0.3;        // of the joints' velocity limits
  bool calibration = false;  // the holds (or the pursuit) are calibration windows
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // trajectory: width, height, m
  double period_s = 6;       // trajectory: one figure eight
  int cycles = 1;
  std::string expression = "neutral";  // show_face
  std::vector<std::string> targets;    // fixate
  std::vector<std::string> objects;    // place_objects
  std::vector<std::string> markers;    // place_objects: where they go
  TargetOrder order = TargetOrder::Fixed;
  bool until_key = true;     // fixate: until the operator's key (else hold_s)
  std::string spot;          // walk_to
  double min_s = 1.0;        // wait_fixation: how long the gaze must stay
  double timeout_s = 10;     // wait_fixation, annotate (0: no limit)
  std::vector<std::string> labels;  // annotate: the actions keys 1..9 stand for
};

struct Protocol {
  std::string file;
  std::string name;    // E1 .. E5
  std::string title;
  std::string description;
  std::vector<ProtocolStep> steps;
};

// Throws FileError (config/key_value_file.h) naming the file, line and field of every problem.
Protocol parseProtocol(const std::string& text, const std::string& file_name);
Protocol loadProtocol(const std::string& path);

// experiments/ in the source tree (or installed), and a protocol's file there by name ("E2").
std::string experimentsDirectory();
std::string protocolFilePath(const std::string& name_or_path);

}  // namespace gazelab
