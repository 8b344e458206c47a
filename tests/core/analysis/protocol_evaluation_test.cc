#include "analysis/protocol_evaluation.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include "config/lab_config.h"
#include "experiment/protocol_run.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// E2 and E3 for one simulated participant (a 5-10 deg personal bias), recorded with the active
// head's cameras as the workstation records, once for the tests below.
struct Sessions {
  std::string e2, e3;
  Sessions() {
    // One folder per process: ctest runs this file's tests in parallel processes.
    const fs::path root = fs::temp_directory_path() / ("gazelab_protocol_evaluation_" + std::to_string(::getpid()));
    fs::remove_all(root);
    LabConfig lab = LabConfig::load(defaultLabFilePath());
    lab.participant.bias_deg = Eigen::Vector2d(5, 10);
    ParticipantRecord p;
    p.id = "P02";
    p.consent = true;
    p.number = 2;
    for (const char* name : {"E2", "E3"}) {
      ProtocolRunOptions o;
      o.seed = 2;
      o.out_dir = (root / name).string();
      const ProtocolRunSummary s = runProtocol(lab, loadProtocol(protocolFilePath(name)), p, o);
      EXPECT_EQ(s.status, "finished") << name;
    }
    e2 = (root / "E2").string();
    e3 = (root / "E3").string();
    root_ = root;
  }
  ~Sessions() { fs::remove_all(root_); }
  fs::path root_;
};
const Sessions& sessions() {
  static const Sessions s;
  return s;
}

const EvaluationRow* row(const ProtocolEvaluation& e, const std::string& test) {
  for (const EvaluationRow& r : e.rows)
    if (r.test == test) return &r;
  return nullptr;
}
const MethodScore& method(const EvaluationRow& r, const std::string& name) {
  for (const MethodScore& m : r.methods)
    if (m.method == name) return m;
  throw std::runtime_error("no method " + name);
}

TEST(ProtocolEvaluation, ReadsTheWindowsAProtocolRecorded) {
  const std::vector<GazeWindow> w = readGazeWindows(sessions().e2);
  ASSERT_EQ(w.size(), 5u);
  for (const GazeWindow& x : w) {
    EXPECT_EQ(x.kind, "fixation");
    EXPECT_EQ(x.target.rfind("marker:", 0), 0u) << x.target;
    EXPECT_NEAR(toSeconds(x.to - x.from), 3.0 - 1.2, 0.05) << "the operator's 3-s holds without their ends";
  }
}

TEST(ProtocolEvaluation, RefusesAWindowWithoutItsSpanNamingTheLine) {
  const fs::path dir = fs::temp_directory_path() / "gazelab_bad_windows";
  fs::create_directories(dir / "streams");
  std::ofstream(dir / "streams/events.csv") << "t_ns,kind,detail\n0,step_start,0 say\n5,fixation_window,marker:m1 12\n";
  try {
    readGazeWindows(dir.string());
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("events.csv:3: a fixation_window event needs"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Calibrated on some of E2's markers, tested on the others, the bias correction removes most of
// the error; calibrated on E2's points it carries over to E3's objects and back (Q2). The targets
// come from the protocol's windows alone: nothing here reads the simulator's truth.
TEST(ProtocolEvaluation, CrossValidatesWithinAProtocolAndAcrossConditions) {
  const ProtocolEvaluation e = evaluateProtocolSessions({sessions().e2, sessions().e3});
  std::fputs(protocolEvaluationTable(e).c_str(), stdout);
  const EvaluationRow* e2 = row(e, "E2 5-fold");
  ASSERT_TRUE(e2);
  EXPECT_EQ(e2->participant, "P02");
  ASSERT_GT(e2->test_frames, 100);
  const double before = method(*e2, "none").mean_deg;
  EXPECT_GT(before, 5.0) << "a 5-10 deg bias should show before correction";
  EXPECT_LT(method(*e2, "lmeds").mean_deg, 0.5 * before);
  EXPECT_GT(method(*e2, "lmeds").accuracy[1], method(*e2, "none").accuracy[1]);  // tau = 10
  for (const char* q : {"Q2 point -> object", "Q2 object -> point"}) {
    const EvaluationRow* r = row(e, q);
    ASSERT_TRUE(r) << q;
    EXPECT_GT(r->test_frames, 100) << q;
    EXPECT_LT(method(*r, "lmeds").mean_deg, 0.6 * method(*r, "none").mean_deg) << q;
  }
  EXPECT_FALSE(row(e, "Q1 fixation -> pursuit")) << "no E1 session: nothing for Q1";
  // The report: a CSV line per test and method, JSON, and a plot.
  const std::string csv = protocolEvaluationCsv(e);
  EXPECT_EQ(static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + 5 * e.rows.size());
  EXPECT_NE(protocolEvaluationJson(e).find("\"test\": \"E2 5-fold\""), std::string::npos);
  const std::string png = (fs::temp_directory_path() / "gazelab_protocol_report.png").string();
  writeProtocolEvaluationPlot(e, png);
  const cv::Mat plot = cv::imread(png);
  EXPECT_GT(plot.cols, 400);
  fs::remove(png);
}

}  // namespace
}  // namespace gazelab
