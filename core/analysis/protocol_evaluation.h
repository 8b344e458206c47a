#pragma once
// The calibration evaluation of seed 001 §8 on protocol sessions (E1-E5). Each session is tracked
// as the live pipeline tracks. The protocol's own events say which target each stretch looked at:
// the fixation and pursuit windows (already without their first and last 0.6 s), and the answers
// of E4, when the participant faces the robot. No simulator truth is read, so real sessions
// evaluate alike. Per participant, the error of the eyes' gaze against the window's target,
// before and after each bias correction (seed 001 Eq. 54-59, and affine), comes from:
//  - n-fold cross-validation within each session: its windows in n folds, each tested on a
//    calibration fitted to the others (5 folds, or one per window when fewer);
//  - the cross-condition tests, calibrated on one condition and tested on the other:
//    Q1 fixation vs pursuit (E1's holds and figure eights), Q2 point vs object (E2's markers, E3's
//    objects), Q3 vertical vs horizontal (the robot's hands and face, the table), Q4 seated vs
//    moving (E1-E3, E4's answers on the floor spots).
// The figures are the mean angular error and the accuracy at tau = 5, 10, 15, 20 deg (the
// looked-at target, Eq. 18, is the window's), as in seed 001 Fig. 11.
#include <functional>
#include <string>
#include <vector>

#include "attention/bias_correction.h"
#include "util/clock.h"

namespace gazelab {

struct GazeWindow {
  std::string kind;    // fixation, pursuit, answer
  std::string target;  // a lab target name
  TimestampNs from = 0, to = 0;
};
// A protocol session's windows, from streams/events.csv. Throws naming the file and line.
std::vector<GazeWindow> readGazeWindows(const std::string& session_dir);

struct ProtocolEvaluationOptions {
  std::string chart_file, rgbd_calibration;  // as for evaluate (empty: the defaults)
  bool use_head_cameras = true;
  int folds = 5;
  std::vector<double> tau_deg = {5, 10, 15, 20};
  std::function<void(const std::string& what, double fraction)> progress;
};

struct MethodScore {
  std::string method;  // none, mean, median, lmeds, affine
  int frames = 0;
  double mean_deg = 0, median_deg = 0;
  std::vector<double> accuracy;  // per tau
};

struct EvaluationRow {
  std::string participant;
  std::string test;         // "E2 5-fold", "Q1 fixation -> pursuit", ...
  int train_frames = 0, test_frames = 0;
  std::vector<MethodScore> methods;  // none first
};

struct ProtocolEvaluation {
  std::vector<std::string> sessions;
  std::vector<double> tau_deg;
  std::vector<EvaluationRow> rows;
  std::vector<std::string> notes;  // what could not be evaluated, and why
};

// Throws std::runtime_error naming the session or file that cannot be read.
ProtocolEvaluation evaluateProtocolSessions(const std::vector<std::string>& session_dirs, const ProtocolEvaluationOptions& options = {});

std::string protocolEvaluationTable(const ProtocolEvaluation& e);
std::string protocolEvaluationCsv(const ProtocolEvaluation& e);
std::string protocolEvaluationJson(const ProtocolEvaluation& e);
// A PNG report: per test, the mean error of each method as bars (cv::imwrite's formats).
void writeProtocolEvaluationPlot(const ProtocolEvaluation& e, const std::string& png_path);

}  // namespace gazelab
