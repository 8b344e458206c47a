#include "recording/session_writer.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "recording/session_reader.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gazelab-writer-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

RgbdFrame frame(int i) {
  RgbdFrame f;
  f.stamp = 1000 + i;
  f.index = i;
  f.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(i, 2 * i, 3 * i));
  f.disparity = cv::Mat(480, 640, CV_16UC1, cv::Scalar(600 + i));
  f.disparity.at<std::uint16_t>(10, 10) = 2047;
  return f;
}

TEST(SessionWriter, WritesAReadableSession) {
  const fs::path dir = freshDir("ok");
  {
    SessionWriter w(dir.string(), SessionMetadata{"s1", "lab.lab", "Lab", "P07", "sim", 9, "png", {}});
    w.declareStream("streams/x.csv", {"t_ns", "value, with comma"});
    for (int i = 0; i < 5; ++i) {
      w.writeKinectFrame(frame(i));
      w.writeRow("streams/x.csv", {std::to_string(i), "say \"hi\", " + std::to_string(i)});
    }
    w.writeEvent(5, "speech", "Hello! how are you today?");
    w.close();
  }
  SessionReader r(dir.string());
  EXPECT_EQ(r.metadata("status"), "complete");
  EXPECT_EQ(r.metadata("participant"), "P07");
  ASSERT_EQ(r.kinectFrameCount(), 5u);
  const RgbdFrame f = r.kinectFrame(3);
  EXPECT_EQ(f.disparity.at<std::uint16_t>(0, 0), 603);  // lossless
  EXPECT_EQ(f.disparity.at<std::uint16_t>(10, 10), 2047);
  EXPECT_EQ(f.color.at<cv::Vec3b>(5, 5), cv::Vec3b(3, 6, 9));
  const CsvTable x = r.stream("streams/x.csv");
  ASSERT_EQ(x.rows.size(), 5u);
  EXPECT_EQ(x.columns[1], "value, with comma");
  EXPECT_EQ(x.rows[2][1], "say \"hi\", 2");
  const CsvTable ev = r.stream("streams/events.csv");
  ASSERT_EQ(ev.rows.size(), 1u);
  EXPECT_EQ(ev.rows[0][2], "Hello! how are you today?");
  fs::remove_all(dir);
}

TEST(SessionWriter, AnUnclosedSessionStaysReadableAndSaysSo) {
  const fs::path dir = freshDir("crash");
  {
    SessionWriter w(dir.string(), SessionMetadata{});
    for (int i = 0; i < 3; ++i) w.writeKinectFrame(frame(i));
  }  // destroyed without close(), as when a pipeline dies
  // A crash mid-line leaves a truncated last row: the reader drops it and says so.
  std::ofstream(dir / "streams" / "kinect.csv", std::ios::app) << "99,3,kinect/col";
  SessionReader r(dir.string());
  EXPECT_EQ(r.metadata("status"), "aborted");
  EXPECT_EQ(r.kinectFrameCount(), 3u);
  EXPECT_TRUE(r.stream("streams/kinect.csv").truncated);
  EXPECT_NO_THROW(r.kinectFrame(2));
  fs::remove_all(dir);
}

TEST(SessionWriter, RefusesToOverwriteASession) {
  const fs::path dir = freshDir("twice");
  { SessionWriter w(dir.string(), SessionMetadata{}); }
  EXPECT_THROW(SessionWriter(dir.string(), SessionMetadata{}), std::runtime_error);
  fs::remove_all(dir);
}

TEST(SessionReader, BadInputIsNamed) {
  EXPECT_THROW(SessionReader("/nonexistent/session"), std::runtime_error);
  const fs::path dir = freshDir("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.csv") << "a,b\n1,2\n1,2,3\n";
  try {
    readCsv((dir / "bad.csv").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 3 fields for 2 columns"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
