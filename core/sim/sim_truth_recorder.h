#pragma once
// The simulated lab's part of a session: its true parameters (truth/parameters.yaml), the
// truth of every recorded frame (truth/ground_truth.csv: head pose, gaze ray, target, goal, gaze
// event, eyelid, face box) and the participant's goals as events. For evaluation only: no
// estimator reads truth/.
#include <string>

#include "recording/session_writer.h"

namespace gazelab {

class SimLab;

class SimTruthRecorder final : public SessionAnnotator {
 public:
  // Declares truth/ground_truth.csv and writes truth/parameters.yaml.
  SimTruthRecorder(const SimLab& lab, SessionWriter& writer);
  void frame(SessionWriter& writer) override;

 private:
  const SimLab& lab_;
  std::string last_goal_;
};

}  // namespace gazelab
