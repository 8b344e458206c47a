#pragma once
// Reads a session folder back (for replay, analysis and tests). Tolerates what a crash leaves,
// and says so in notes(): a CSV whose last line was cut short, a session.json still saying
// "recording". Refuses (naming the file and line) another format_version, an unknown status,
// a kinect.csv without its columns, stamps that are not whole, negative, repeated or out of
// order, and a quote never closed.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "devices/active_head.h"
#include "devices/samples.h"

namespace gazelab {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // the line each row starts on (1 is the header)
  int column(const std::string& name) const;  // -1 when absent
  bool truncated = false;  // the last line was incomplete and was dropped
};

// Parses CSV as SessionWriter writes it (RFC 4180 quoting); throws naming the file and line.
// Empty lines are skipped. A last line without its newline is a row cut by a crash and dropped
// (`truncated`), unless `last_line_may_be_unterminated` (a file another program wrote).
CsvTable readCsv(const std::string& path, bool last_line_may_be_unterminated = false);

class SessionReader {
 public:
  explicit SessionReader(const std::string& directory);  // throws std::runtime_error naming what is missing

  const std::string& directory() const { return dir_; }
  std::string metadata(const std::string& key) const;  // a top-level string or number of session.json
  // What a reader should tell its user: a session not closed, marked damaged, or whose
  // kinect.csv was cut short, each with how many frames it holds.
  const std::vector<std::string>& notes() const { return notes_; }
  CsvTable stream(const std::string& relative_path) const;
  std::size_t kinectFrameCount() const { return kinect_.rows.size(); }
  RgbdFrame kinectFrame(std::size_t i) const;  // throws naming the file when unreadable
  // The active head's images taken at `stamp` (both cameras) with its state then; nothing when
  // the session has no head images at that moment. Throws naming a file that is unreadable.
  std::optional<ActiveHeadFrames> headFrames(TimestampNs stamp) const;

 private:
  std::string dir_;
  std::map<std::string, std::string> meta_;
  CsvTable kinect_;
  std::vector<long long> stamps_;  // kinect.csv's t_ns, checked increasing
  std::vector<std::string> notes_;
  std::map<TimestampNs, std::string> head_images_[2];  // stamp -> image path, left and right
  std::map<TimestampNs, ActiveHeadState> head_states_;
};

}  // namespace gazelab
