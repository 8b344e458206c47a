#pragma once
// Writes a session folder (docs/session-format.md): metadata, CSV streams and events on the one
// session clock, Kinect colour (JPEG or PNG) and lossless 16-bit disparity (TIFF).
//
// Writing never blocks the caller: every call queues work for a writer thread. Each CSV line is
// flushed as it is written and every image is written under a temporary name and renamed, so a
// crash leaves every completed row and frame readable; session.json says "recording" until
// close() marks it "complete" or "aborted".
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "devices/samples.h"

namespace gazelab {

struct SessionMetadata {
  std::string session_id;
  std::string lab_file;
  std::string lab_name;
  std::string participant;  // pseudonymous ID
  std::string source = "sim";  // sim, devices, replay
  std::uint64_t seed = 0;
  std::string color_format = "jpg";  // jpg or png
  std::map<std::string, std::string> extra;
};

class SessionWriter {
 public:
  // Creates the folder (which must not hold a session already); throws std::runtime_error naming it.
  SessionWriter(const std::string& directory, const SessionMetadata& metadata);
  ~SessionWriter();  // closes as "aborted" if close() was not called
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  const std::string& directory() const { return dir_; }

  // Declares a CSV stream (relative path such as "streams/robot_state.csv") and its columns.
  void declareStream(const std::string& path, const std::vector<std::string>& columns);
  void writeRow(const std::string& path, std::vector<std::string> values);
  void writeEvent(TimestampNs stamp, const std::string& kind, const std::string& detail);
  void writeKinectFrame(const RgbdFrame& frame);
  void writeImage(const std::string& camera, const ImageFrame& frame);  // streams/<camera>.csv + images
  // Small text files (calibrations, ground-truth parameters), written atomically.
  void writeFile(const std::string& path, std::string content);

  // Waits for the queue to drain, writes the final metadata; status "complete" or "aborted".
  void close(const std::string& status = "complete", const std::string& note = {});
  std::size_t backlog() const;
  std::size_t framesWritten() const { return frames_written_; }
  std::string lastError() const;

  static std::string format(double v);
  static std::string format(TimestampNs v) { return std::to_string(v); }

 private:
  void enqueue(std::function<void()> job);
  void run();
  void writeMetadata(const std::string& status, const std::string& note);
  struct Stream;
  struct Encoders;  // the image encoders, kept from frame to frame

  std::string dir_;
  SessionMetadata meta_;
  std::map<std::string, std::unique_ptr<Stream>> streams_;  // touched by the writer thread only
  std::unique_ptr<Encoders> encoders_;                      // touched by the writer thread only
  std::deque<std::function<void()>> queue_;
  mutable std::mutex mutex_;
  std::condition_variable cv_, drained_;
  bool stopping_ = false, closed_ = false, busy_ = false;
  std::size_t frames_written_ = 0;
  std::int64_t kinect_frames_ = 0, events_ = 0;
  std::map<std::string, std::int64_t> image_counts_;
  std::string error_;
  std::thread thread_;
};

// What a lab's backend records beside its devices' samples, once per recorded frame before
// them: the simulator's truth under truth/ and its participant's goals (sim/sim_truth_recorder.h).
class SessionAnnotator {
 public:
  virtual ~SessionAnnotator() = default;
  virtual void frame(SessionWriter& writer) = 0;
};

}  // namespace gazelab
