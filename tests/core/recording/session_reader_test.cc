#include "recording/session_reader.h"

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "recording/session_writer.h"
#include "../mutations.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// A closed two-frame session whose streams/kinect.csv is then replaced by `csv`.
fs::path sessionWithKinectCsv(const std::string& name, const std::string& csv) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab-reader-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    SessionWriter w(dir.string(), SessionMetadata{"s1", "lab.lab", "Lab", "P01", "sim", 1, "png", {}});
    for (int i = 0; i < 2; ++i) {
      RgbdFrame f;
      f.stamp = 1000 + i;
      f.index = i;
      f.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
      f.disparity = cv::Mat(480, 640, CV_16UC1, cv::Scalar(700));
      w.writeKinectFrame(f);
    }
    w.close();
  }
  const std::string text = testing::fileText(dir / "streams/kinect.csv");
  const std::string body = text.substr(text.find('\n') + 1);
  std::ofstream(dir / "streams/kinect.csv", std::ios::trunc) << (csv.empty() ? text : csv + body);
  return dir;
}

std::string refusal(const fs::path& dir, bool read_frame) {
  try {
    SessionReader r(dir.string());
    if (read_frame) r.kinectFrame(0);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// A header without t_ns (or naming colour or depth) crashed track and evaluate: the columns
// were indexed at -1.
TEST(SessionReader, AKinectHeaderWithoutItsColumnsIsRefusedNamingThem) {
  for (const std::string header : {"time,index,color,disparity\n", "t_ns,index,colour,depth\n"}) {
    const fs::path dir = sessionWithKinectCsv("header", header);
    const std::string e = refusal(dir, false);
    EXPECT_NE(e.find("streams/kinect.csv:1"), std::string::npos) << e;
    EXPECT_NE(e.find(header[0] == 't' && header[1] == 'i' ? "t_ns" : "color, disparity"), std::string::npos) << e;
    fs::remove_all(dir);
  }
}

TEST(SessionReader, ATimestampThatIsNotAnIntegerIsNamedWithItsLine) {
  const fs::path dir = sessionWithKinectCsv("stamp", "");
  {
    std::ifstream in(dir / "streams/kinect.csv");
    std::string header, first, second;
    std::getline(in, header);
    std::getline(in, first);
    std::getline(in, second);
    in.close();
    std::ofstream(dir / "streams/kinect.csv", std::ios::trunc) << header << "\n12x4" << first.substr(first.find(',')) << "\n" << second << "\n";
  }
  const std::string e = refusal(dir, true);
  EXPECT_NE(e.find("streams/kinect.csv:2: t_ns '12x4' is not an integer"), std::string::npos) << e;
  fs::remove_all(dir);
}

// A thousand seeded mutations each of a session's kinect.csv and of its session.json: the
// session is read (every frame) or refused naming the file, nothing crashes or hangs.
TEST(SessionReader, SurvivesAThousandMutationsOfItsFilesNamingThem) {
  const fs::path dir = sessionWithKinectCsv("mutants", "");
  auto readAll = [&](const std::string&) {
    SessionReader r(dir.string());
    for (size_t i = 0; i < r.kinectFrameCount(); ++i) r.kinectFrame(i);
  };
  for (const char* file : {"streams/kinect.csv", "session.json"}) {
    const std::string good = testing::fileText(dir / file);
    const auto c = testing::runMutations(good, dir / file, 1000, 41, readAll, dir.string());
    std::printf("%s mutations: %d tried, %d refused naming the file, %d accepted\n", file, c.tried, c.refused, c.accepted);
    EXPECT_GT(c.refused, 200) << file;
    std::ofstream(dir / file, std::ios::binary | std::ios::trunc) << good;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
