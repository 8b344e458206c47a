#include "analysis/head_control_record.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/key_value_file.h"

namespace gazelab {
namespace {

std::string sessionWith(const std::string& name, const std::string& control, const std::string& head) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("gazelab-head-control-" + name)).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/streams");
  std::ofstream(dir + "/streams/head_control.csv") << control;
  std::ofstream(dir + "/streams/active_head.csv") << head;
  return dir;
}

const char* kHeader = "t_ns,controller,v_pan,v_tilt,v_vergence_left,v_vergence_right,zoom_left,zoom_right,focus_left,focus_right,distance_m,halted,latched\n";
const char* kHead = "t_ns,pan,tilt,vergence_left,vergence_right,zoom_left,zoom_right,focus_left,focus_right\n"
                    "1000000000,0,0,-0.1,0.1,0.5,0.5,0.5,0.5\n1500000000,0,0,-0.2,0.2,0.6,0.6,0.5,0.5\n";

// Who drove and for how long, the hand-overs, the distance (none where the control had no face)
// and the vergence angle the head reached, on the first cycle's clock.
TEST(HeadControlRecord, ReadsWhoDroveTheLensAndTheVergence) {
  const std::string dir = sessionWith("good",
                                      std::string(kHeader) + "1000000000,tracker,0,0,0,0,0.5,0.5,0.5,0.5,1.2,0,0\n"
                                                             "1500000000,skin follower,0,0,0,0,0.6,0.6,0.5,0.5,,0,0\n"
                                                             "2500000000,tracker,0,0,0,0,0.7,0.6,0.5,0.5,1.4,0,0\n",
                                      kHead);
  const HeadControlRecord r = readHeadControlRecord(dir);
  ASSERT_EQ(r.t.size(), 3u);
  EXPECT_DOUBLE_EQ(r.t[2], 1.5);
  EXPECT_EQ(r.controller[1], HeadController::SkinFollower);
  EXPECT_EQ(r.handovers, 2);
  EXPECT_DOUBLE_EQ(r.seconds[static_cast<int>(HeadController::Tracker)], 0.5);
  EXPECT_DOUBLE_EQ(r.seconds[static_cast<int>(HeadController::SkinFollower)], 1.0);
  EXPECT_TRUE(std::isnan(r.distance[1]));
  EXPECT_DOUBLE_EQ(r.zoom_left[2], 0.7);
  ASSERT_EQ(r.vergence.size(), 2u);
  EXPECT_DOUBLE_EQ(r.vergence[1], 0.4);
  EXPECT_DOUBLE_EQ(r.vergence_t[1], 0.5);
  const auto plots = headControlPlots(r, 600, 240);
  ASSERT_EQ(plots.size(), 3u);
  EXPECT_EQ(plots[0].first, "distance");
  EXPECT_EQ(plots[2].second.cols, 600);
}

// A value that is not a number, an unknown controller and a session without the record are
// refused naming the file, the line and the column.
TEST(HeadControlRecord, RefusesBadValuesNamingTheLine) {
  auto refusal = [](const std::string& dir) {
    try {
      readHeadControlRecord(dir);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string bad_number = refusal(sessionWith("number", std::string(kHeader) + "1000000000,tracker,0,0,0,0,0.5,0.5,0.5,0.5,1.2,0,0\n"
                                                                                 "1500000000,tracker,0,0,0,0,fast,0.5,0.5,0.5,1.2,0,0\n",
                                                     kHead));
  EXPECT_NE(bad_number.find("head_control.csv:3"), std::string::npos) << bad_number;
  EXPECT_NE(bad_number.find("zoom_left"), std::string::npos) << bad_number;
  const std::string bad_name = refusal(sessionWith("name", std::string(kHeader) + "1000000000,robot,0,0,0,0,0.5,0.5,0.5,0.5,1.2,0,0\n", kHead));
  EXPECT_NE(bad_name.find("'robot'"), std::string::npos) << bad_name;
  const std::string dir = sessionWith("none", "", kHead);
  std::filesystem::remove(dir + "/streams/head_control.csv");
  EXPECT_NE(refusal(dir).find("no head control record"), std::string::npos);
}

}  // namespace
}  // namespace gazelab
