#include "experiment/protocol_run.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <cstdio>

#include <gtest/gtest.h>

#include "analysis/head_control_record.h"

#include "config/key_value_file.h"
#include "recording/session_reader.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("gazelab_run_" + name);
  fs::remove_all(p);
  return p.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ParticipantRecord participant(const std::string& id) {
  ParticipantRecord p;
  p.id = id;
  p.consent = true;
  p.number = participantNumberFromId(id);
  return p;
}

ProtocolRunSummary run(const std::string& protocol, const std::string& out, std::uint64_t seed, const std::function<bool()>& stop = {},
                       bool head_cameras = false) {
  ProtocolRunOptions o;
  o.seed = seed;
  o.out_dir = out;
  o.head_cameras = head_cameras;  // by default the Kinect alone: faster, and the sequencer is what is tested
  return runProtocol(LabConfig::load(defaultLabFilePath()), loadProtocol(protocolFilePath(protocol)), participant("P03"), o, {}, stop);
}

// Every file of the session, by relative path.
std::map<std::string, std::string> files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

TEST(ProtocolRun, TheSameSeedGivesTheSameSessionBitForBit) {
  const std::string a = tempDir("same_a"), b = tempDir("same_b");
  ASSERT_EQ(run("E2", a, 7).status, "finished");
  ASSERT_EQ(run("E2", b, 7).status, "finished");
  auto fa = files(a), fb = files(b);
  ASSERT_EQ(fa.size(), fb.size());
  ASSERT_GT(fa.size(), 1000u);  // the frames
  // session.json holds when it was written (the wall clock); the rest must be identical.
  auto dropWallClock = [](std::string s) {
    const size_t at = s.find("\"written_unix_ms\"");
    return at == std::string::npos ? s : s.substr(0, at) + s.substr(s.find('\n', at));
  };
  fa["session.json"] = dropWallClock(fa["session.json"]);
  fb["session.json"] = dropWallClock(fb["session.json"]);
  for (const auto& [path, bytes] : fa) {
    ASSERT_TRUE(fb.count(path)) << path;
    EXPECT_TRUE(bytes == fb[path]) << path << " differs";
  }
  fs::remove_all(b);
  // Another seed, another session (another participant's lab draws).
  const std::string c = tempDir("same_c");
  ASSERT_EQ(run("E2", c, 8).status, "finished");
  EXPECT_NE(slurp(fs::path(a) / "streams/events.csv"), slurp(fs::path(c) / "streams/events.csv"));
  fs::remove_all(a);
  fs::remove_all(c);
}

TEST(ProtocolRun, AnAbortLeavesAReadableSessionUpToThatMoment) {
  const std::string dir = tempDir("abort");
  int checks = 0;
  const ProtocolRunSummary s = run("E1", dir, 4, [&] { return ++checks > 300; });  // 10 s in
  EXPECT_EQ(s.status, "aborted by the operator");
  EXPECT_LT(s.steps_done, s.steps);
  const SessionReader r(dir);
  EXPECT_EQ(r.metadata("status"), "aborted");
  EXPECT_EQ(r.kinectFrameCount(), 300u);
  EXPECT_EQ(r.kinectFrame(299).color.cols, 640);  // the last frame is whole
  const CsvTable ev = r.stream("streams/events.csv");
  ASSERT_GE(ev.rows.size(), 3u);
  const int kind = ev.column("kind"), detail = ev.column("detail");
  EXPECT_EQ(ev.rows[ev.rows.size() - 2][static_cast<size_t>(kind)], "protocol_end");
  EXPECT_EQ(ev.rows[ev.rows.size() - 2][static_cast<size_t>(detail)], "aborted: aborted by the operator");
  EXPECT_EQ(ev.rows.back()[static_cast<size_t>(kind)], "session_end");
  EXPECT_FALSE(slurp(fs::path(dir) / "participant.txt").empty());
  EXPECT_NE(slurp(fs::path(dir) / "protocol.txt").find("name = E1"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ProtocolRun, ARunPastItsTimeLimitIsAbortedAndSaysWhy) {
  const std::string dir = tempDir("limit");
  ProtocolRunOptions o;
  o.seed = 3;
  o.out_dir = dir;
  o.head_cameras = false;
  o.max_seconds = 5;  // E2 needs about 35 s
  const ProtocolRunSummary s = runProtocol(LabConfig::load(defaultLabFilePath()), loadProtocol(protocolFilePath("E2")), participant("P03"), o);
  EXPECT_EQ(s.status, "still running after 5 s (the run's limit)");
  EXPECT_NEAR(s.sim_seconds, 5.0, 0.05);
  EXPECT_EQ(SessionReader(dir).metadata("status"), "aborted");
  fs::remove_all(dir);
}

TEST(ProtocolRun, ARefusedProtocolOrParticipantWritesNothing) {
  const std::string dir = tempDir("refused"), file = tempDir("refused.protocol");
  std::ofstream(file) << "[protocol]\nname = X\n\n[step a]\naction = fixate\ntargets = marker:m1 marker:m7\n";
  ProtocolRunOptions o;
  o.out_dir = dir;
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  EXPECT_THROW(runProtocol(lab, loadProtocol(file), participant("P01"), o), FileError);
  EXPECT_FALSE(fs::exists(dir));
  ParticipantRecord named = participant("P01");
  named.id = "Jane Doe";
  EXPECT_THROW(runProtocol(lab, loadProtocol(protocolFilePath("E2")), named, o), std::invalid_argument);
  ParticipantRecord no_consent = participant("P01");
  no_consent.consent = false;
  EXPECT_THROW(runProtocol(lab, loadProtocol(protocolFilePath("E2")), no_consent, o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(file);
}

// E4 (the participant walks between five floor spots) with the head following on its cameras:
// every command the head's control sent over the whole session kept the head's limits, checked
// from the session's own record.
TEST(ProtocolRun, EveryHeadCommandOfAWalkingRunKeepsTheHeadsLimits) {
  const std::string dir = tempDir("E4_limits");
  ASSERT_EQ(run("E4", dir, 6, {}, true).status, "finished");
  const HeadControlRecord control = readHeadControlRecord(dir);
  EXPECT_GT(control.t.size(), 300u);
  const std::vector<std::string> beyond = headCommandsBeyondLimits(control, LabConfig::load(defaultLabFilePath()).active_head);
  std::printf("%zu head commands over %.1f s, %zu beyond the limits; the tracker drove %.0f%% of the time\n", control.t.size(), control.t.back(),
              beyond.size(), 100 * control.seconds[static_cast<int>(HeadController::Tracker)] / control.t.back());
  EXPECT_TRUE(beyond.empty()) << "the first: " << (beyond.empty() ? std::string() : beyond.front());
  fs::remove_all(dir);
}

// Each protocol end to end: every step ends, and inside each fixation window the simulated
// participant (who only hears the instructions) looks at the window's target.
class EachProtocol : public ::testing::TestWithParam<const char*> {};

TEST_P(EachProtocol, RunsEndToEndAndTheParticipantLooksWhereAsked) {
  const std::string dir = tempDir(GetParam());
  const ProtocolRunSummary s = run(GetParam(), dir, 11);
  ASSERT_EQ(s.status, "finished");
  EXPECT_EQ(s.steps_done, s.steps);
  const SessionReader r(dir);
  EXPECT_EQ(r.metadata("status"), "complete");
  const CsvTable ev = r.stream("streams/events.csv"), truth = r.stream("truth/ground_truth.csv");
  const int kind = ev.column("kind"), detail = ev.column("detail"), t_ns = truth.column("t_ns"), target = truth.column("target");
  int ends = 0, placements = 0, on = 0, in = 0;
  for (const auto& row : ev.rows) {
    const std::string& k = row[static_cast<size_t>(kind)];
    ends += k == "step_end";
    placements += k == "object_placement";
    if (k != "fixation_window") continue;
    std::istringstream d(row[static_cast<size_t>(detail)]);
    std::string what;
    long long from = 0, to = 0;
    d >> what >> from >> to;
    for (const auto& tr : truth.rows) {
      const long long t = std::stoll(tr[static_cast<size_t>(t_ns)]);
      if (t < from || t > to) continue;
      ++in;
      on += tr[static_cast<size_t>(target)] == what;
    }
  }
  EXPECT_EQ(ends, s.steps);
  if (std::string(GetParam()) == "E3") EXPECT_EQ(placements, 5);
  if (std::string(GetParam()) != "E4" && std::string(GetParam()) != "E5") {
    ASSERT_GT(in, 100) << "frames inside fixation windows";
    EXPECT_GE(on, 0.85 * in) << on << " of " << in << " window frames on the window's target";
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Protocols, EachProtocol, ::testing::Values("E1", "E3", "E4", "E5"));

}  // namespace
}  // namespace gazelab
