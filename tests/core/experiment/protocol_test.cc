#include "experiment/protocol.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <cstdio>
#include <gtest/gtest.h>

#include "config/key_value_file.h"
#include "../mutations.h"

namespace gazelab {
namespace {

// The problems of a refused file, as "file:line field: message" lines.
std::string refusal(const std::string& text) {
  try {
    parseProtocol(text, "bad.protocol");
  } catch (const FileError& e) {
    std::string out;
    for (const FileIssue& i : e.issues()) out += i.file + ":" + std::to_string(i.line) + " " + i.field + ": " + i.message + "\n";
    return out;
  }
  return "accepted";
}

TEST(Protocol, ReadsEveryProtocolOfExperiments) {
  for (const char* name : {"E1", "E2", "E3", "E4", "E5"}) {
    const Protocol p = loadProtocol(protocolFilePath(name));
    EXPECT_EQ(p.name, name);
    EXPECT_FALSE(p.title.empty()) << name;
    EXPECT_GE(p.steps.size(), 4u) << name;
  }
  const Protocol e2 = loadProtocol(protocolFilePath("E2"));
  const auto fixate = std::find_if(e2.steps.begin(), e2.steps.end(), [](const ProtocolStep& s) { return s.action == StepAction::Fixate; });
  ASSERT_NE(fixate, e2.steps.end());
  EXPECT_EQ(fixate->targets.size(), 5u);
  EXPECT_EQ(fixate->order, TargetOrder::Counterbalanced);
  EXPECT_TRUE(fixate->until_key);
  EXPECT_TRUE(fixate->calibration);
}

TEST(Protocol, RefusesAnUnknownStepNamingFileLineAndField) {
  const std::string r = refusal("[protocol]\nname = X\n\n[step wave]\naction = dance\n");
  EXPECT_NE(r.find("bad.protocol:5 [step wave] action: 'dance' is not one of: say, look"), std::string::npos) << r;
}

TEST(Protocol, RefusesAMissingField) {
  const std::string r = refusal("[protocol]\nname = X\n\n[step go]\naction = move_hand\narm = left\nhold = 3\n");
  EXPECT_NE(r.find("bad.protocol:4 [step go] to: missing required field"), std::string::npos) << r;
}

TEST(Protocol, RefusesBadValuesAndUnknownKeys) {
  const std::string r = refusal(
      "[protocol]\nname = X\n\n[step points]\naction = reach_points\narm = right\ncount = many\nregion = 0.8 0.6 -0.5 -0.1 0 0.3\nhold = 3\n"
      "colour = red\n\n[step p]\naction = pause\nseconds = -1\n\n[step f]\naction = fixate\ntargets = marker:m1\nuntil = later\n");
  EXPECT_NE(r.find("bad.protocol:7 [step points] count:"), std::string::npos) << r;
  EXPECT_NE(r.find("bad.protocol:8 [step points] region: each range is low then high"), std::string::npos) << r;
  EXPECT_NE(r.find("bad.protocol:10 [step points] colour: unknown key"), std::string::npos) << r;
  EXPECT_NE(r.find("bad.protocol:14 [step p] seconds:"), std::string::npos) << r;
  EXPECT_NE(r.find("bad.protocol:19 [step f] until: 'later' is not one of: key, seconds"), std::string::npos) << r;
}

TEST(Protocol, RefusesAFileWithoutProtocolSectionOrSteps) {
  EXPECT_NE(refusal("[step s]\naction = pause\nseconds = 1\n").find("[protocol]: missing"), std::string::npos);
  EXPECT_NE(refusal("[protocol]\nname = X\n").find("the protocol has no steps"), std::string::npos);
  EXPECT_NE(refusal("[protocol]\nname = X\n[stage s]\n").find("bad.protocol:3 [stage s]: unknown section"), std::string::npos);
}

// A thousand seeded mutations of each protocol E1-E5 (200 each): each is read or refused
// naming the file, none crashes or hangs.
TEST(Protocol, SurvivesAThousandMutationsNamingTheFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("gazelab-mutant-" + std::to_string(::getpid()) + ".protocol");
  testing::MutationCounts all;
  for (int e = 1; e <= 5; ++e) {
    const auto c = testing::runMutations(testing::fileText(protocolFilePath("E" + std::to_string(e))), path, 200, 100 + static_cast<std::uint64_t>(e), [](const std::string& file) { loadProtocol(file); });
    all.tried += c.tried;
    all.refused += c.refused;
    all.accepted += c.accepted;
  }
  std::printf("protocol mutations: %d tried, %d refused naming the file, %d accepted\n", all.tried, all.refused, all.accepted);
  EXPECT_GT(all.refused, 300);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gazelab
