#include "recording/session_reader.h"

#include "config/key_value_file.h"
#include "recording/image_file.h"
#include "util/json_text.h"
#include "util/text_file.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <stdexcept>

namespace gazelab {

namespace fs = std::filesystem;

namespace {

// A whole decimal integer, or an error naming the file, the line and the column.
long long integerField(const std::string& text, const std::string& file, std::size_t line, const char* column) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::runtime_error(file + ":" + std::to_string(line) + ": " + column + " '" + text + "' is not an integer");
  return v;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable readCsv(const std::string& path, bool last_line_may_be_unterminated) {
  const std::string text = readTextFile(path, std::uintmax_t(1) << 30, "a GazeLab stream");
  CsvTable table;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  int line = 1, quote_line = 0, row_line = 1;
  auto addRow = [&] {
    if (row.size() != table.columns.size())
      throw FileError({{path, line, "", std::to_string(row.size()) + " fields for " + std::to_string(table.columns.size()) + " columns"}});
    table.rows.push_back(row);
    table.lines.push_back(row_line);
  };
  size_t i = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      quote_line = line;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      if (row.empty() && field.empty() && !any) {  // an empty line
        row_line = ++line;
        continue;
      }
      row.push_back(field);
      field.clear();
      if (table.columns.empty()) table.columns = row;
      else addRow();
      row.clear();
      ++line;
      row_line = line;
      any = false;
    } else if (c != '\r') {
      field += c;
      any = true;
    }
  }
  // A quote never closed would swallow every later row: refused, where a crash's cut line is
  // not (its quote can only be open on the last line).
  if (quoted && quote_line < line) throw FileError({{path, quote_line, "", "a quote opened here is never closed"}});
  if (any || !field.empty() || !row.empty()) {
    if (last_line_may_be_unterminated && !quoted && !table.columns.empty()) {
      row.push_back(field);
      addRow();
    } else {
      table.truncated = true;  // a line cut short by a crash
    }
  }
  if (table.columns.empty()) throw FileError({{path, 0, "", "no header line"}});
  return table;
}

SessionReader::SessionReader(const std::string& directory) : dir_(directory) {
  const fs::path meta = fs::path(directory) / "session.json";
  std::error_code ec;
  if (!fs::is_regular_file(meta, ec)) throw std::runtime_error(meta.string() + ": not a GazeLab session (no session.json)");
  const std::string text = readTextFile(meta.string(), 16 << 20, "a session's session.json");
  if (const auto error = jsonSyntaxError(text)) throw std::runtime_error(meta.string() + ": not JSON: " + *error);
  static const std::regex kv("\"([a-z_]+)\"\\s*:\\s*(\"((?:[^\"\\\\]|\\\\.)*)\"|(-?[0-9.eE+-]+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kv); it != std::sregex_iterator(); ++it)
    meta_[(*it)[1]] = (*it)[3].matched ? (*it)[3].str() : (*it)[4].str();
  if (meta_["format"] != "gazelab-session") throw std::runtime_error(meta.string() + ": field 'format' is not gazelab-session");
  if (meta_["format_version"] != "1")
    throw std::runtime_error(meta.string() + ": format_version " + (meta_["format_version"].empty() ? "is missing" : meta_["format_version"] + " is not 1") +
                             "; this GazeLab reads version 1");
  const std::string status = meta_["status"];
  if (status != "recording" && status != "complete" && status != "aborted" && status != "damaged")
    throw std::runtime_error(meta.string() + ": status '" + status + "' is not one of recording, complete, aborted, damaged");
  kinect_ = stream("streams/kinect.csv");
  {
    const std::string file = (fs::path(directory) / "streams/kinect.csv").string();
    std::string missing, header;
    for (const char* name : {"t_ns", "index", "color", "disparity"})
      if (kinect_.column(name) < 0) missing += std::string(missing.empty() ? "" : ", ") + name;
    for (const auto& c : kinect_.columns) header += (header.empty() ? "" : ",") + c;
    if (!missing.empty()) throw std::runtime_error(file + ":1: the header lacks the column(s) " + missing + " (it reads '" + header + "')");
    // One clock: stamps whole, not negative and increasing, frame after frame.
    const size_t ts = static_cast<size_t>(kinect_.column("t_ns"));
    for (size_t r = 0; r < kinect_.rows.size(); ++r) {
      const long long t = integerField(kinect_.rows[r][ts], file, r + 2, "t_ns");
      if (t < 0) throw std::runtime_error(file + ":" + std::to_string(r + 2) + ": t_ns " + std::to_string(t) + " is negative");
      if (!stamps_.empty() && t <= stamps_.back())
        throw std::runtime_error(file + ":" + std::to_string(r + 2) + ": t_ns " + std::to_string(t) + " is not after the line before's " +
                                 std::to_string(stamps_.back()) + " (repeated or out of order)");
      stamps_.push_back(t);
    }
    const std::string frames = std::to_string(kinect_.rows.size()) + " Kinect frames";
    if (status == "recording")
      notes_.push_back(directory + " was not closed (status 'recording': the recording ended without closing it, a crash or a kill); it holds " + frames);
    if (status == "damaged") notes_.push_back(directory + " is marked damaged (session.json's status); it holds " + frames + ", read as they are");
    if (kinect_.truncated) notes_.push_back(file + ": its last line was cut short and is left out; " + frames + " read");
  }
  // The active head's streams, when it recorded (older sessions and --no-head-cameras have none).
  const char* kHeadStreams[2] = {"streams/head_left.csv", "streams/head_right.csv"};
  for (int k = 0; k < 2; ++k) {
    if (!fs::exists(fs::path(directory) / kHeadStreams[k])) continue;
    const CsvTable t = stream(kHeadStreams[k]);
    const int ts = t.column("t_ns"), im = t.column("image");
    if (ts < 0 || im < 0) throw std::runtime_error((fs::path(directory) / kHeadStreams[k]).string() + ": needs the columns t_ns and image");
    const std::string file = (fs::path(directory) / kHeadStreams[k]).string();
    for (size_t r = 0; r < t.rows.size(); ++r)
      head_images_[k][integerField(t.rows[r][static_cast<size_t>(ts)], file, r + 2, "t_ns")] = t.rows[r][static_cast<size_t>(im)];
  }
  if (fs::exists(fs::path(directory) / "streams/active_head.csv")) {
    const CsvTable t = stream("streams/active_head.csv");
    const char* cols[] = {"t_ns", "pan", "tilt", "vergence_left", "vergence_right", "zoom_left", "zoom_right", "focus_left", "focus_right"};
    int c[9];
    for (int i = 0; i < 9; ++i)
      if ((c[i] = t.column(cols[i])) < 0) throw std::runtime_error((fs::path(directory) / "streams/active_head.csv").string() + ": no column " + cols[i]);
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const auto& row = t.rows[r];
      auto at = [&](int i) { return std::stod(row[static_cast<size_t>(c[i])]); };
      try {
        ActiveHeadState s;
        s.stamp = std::stoll(row[static_cast<size_t>(c[0])]);
        for (int j = 0; j < 4; ++j) s.position[static_cast<size_t>(j)] = at(1 + j);
        s.zoom = {at(5), at(6)};
        s.focus = {at(7), at(8)};
        head_states_[s.stamp] = s;
      } catch (const std::exception&) {
        throw std::runtime_error((fs::path(directory) / "streams/active_head.csv").string() + ":" + std::to_string(r + 2) + ": not a number");
      }
    }
  }
}

std::optional<ActiveHeadFrames> SessionReader::headFrames(TimestampNs stamp) const {
  const auto l = head_images_[0].find(stamp), r = head_images_[1].find(stamp);
  const auto st = head_states_.find(stamp);
  if (l == head_images_[0].end() || r == head_images_[1].end() || st == head_states_.end()) return std::nullopt;
  ActiveHeadFrames f;
  f.state = st->second;
  ImageFrame* img[2] = {&f.left, &f.right};
  const std::string* rel[2] = {&l->second, &r->second};
  for (int k = 0; k < 2; ++k) {
    const std::string path = (fs::path(dir_) / *rel[k]).string();
    img[k]->stamp = stamp;
    img[k]->image = readImageFile(path, cv::IMREAD_COLOR);
  }
  return f;
}

std::string SessionReader::metadata(const std::string& key) const {
  auto it = meta_.find(key);
  return it == meta_.end() ? std::string() : it->second;
}

CsvTable SessionReader::stream(const std::string& relative_path) const { return readCsv((fs::path(dir_) / relative_path).string()); }

RgbdFrame SessionReader::kinectFrame(std::size_t i) const {
  if (i >= kinect_.rows.size()) throw std::out_of_range("kinect frame " + std::to_string(i) + " of " + std::to_string(kinect_.rows.size()));
  const auto& row = kinect_.rows[i];
  RgbdFrame f;
  // The data rows start on line 2 (one line each as SessionWriter writes them).
  auto integer = [&](const char* name) {
    return integerField(row[static_cast<size_t>(kinect_.column(name))], (fs::path(dir_) / "streams/kinect.csv").string(), i + 2, name);
  };
  f.stamp = stamps_[i];
  f.index = integer("index");
  const std::string cpath = (fs::path(dir_) / row[static_cast<size_t>(kinect_.column("color"))]).string();
  const std::string dpath = (fs::path(dir_) / row[static_cast<size_t>(kinect_.column("disparity"))]).string();
  f.color = readImageFile(cpath, cv::IMREAD_COLOR);
  if (f.color.size() != cv::Size(640, 480) && f.color.size() != cv::Size(1280, 1024))
    throw std::runtime_error(cpath + ": a colour frame of " + std::to_string(f.color.cols) + "x" + std::to_string(f.color.rows) +
                             "; a Kinect's are 640x480 or 1280x1024");
  f.disparity = readImageFile(dpath, cv::IMREAD_UNCHANGED);
  if (f.disparity.type() != CV_16UC1 || f.disparity.size() != cv::Size(640, 480))
    throw std::runtime_error(dpath + ": not the Kinect's raw disparity (640x480, 16-bit, one channel)");
  return f;
}

}  // namespace gazelab
