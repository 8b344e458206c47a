#pragma once
// A verb's progress on stderr: rewritten in place on a terminal; when stderr is not one (a log
// file, a pipe, CI) one line each time another tenth of the work is done, so that a log holds
// ten lines and not thousands of carriage returns.
#include <mutex>
#include <string>

namespace gazelab::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  // fraction in 0..1; detail follows the percentage ("round 3, joint cost 1.2e4"). Thread-safe.
  void update(double fraction, const std::string& detail = {});
  // Ends the line on a terminal; further updates start a new one.
  void finish();

 private:
  std::string label_;
  bool terminal_;
  int tenths_ = -1;  // the last tenth printed off a terminal
  bool open_ = false;
  std::mutex mutex_;  // updates may come from worker threads
};

}  // namespace gazelab::cli
