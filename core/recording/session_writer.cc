#include "recording/session_writer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "recording/jpeg_image.h"
#include "recording/tiff_image.h"
#include "util/json_text.h"

namespace gazelab {

namespace fs = std::filesystem;

namespace {

std::string csvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// `write` writes the file under a hidden temporary name (with the same extension), renamed
// to `path` once complete.
void writeAtomically(const fs::path& path, const std::function<void(const std::string&)>& write) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp" + path.extension().string());
  write(tmp.string());
  fs::rename(tmp, path);
}

void writeAtomically(const fs::path& path, const std::string& content) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
    out << content;
    if (!out.flush()) throw std::runtime_error(path.string() + ": write failed");
  });
}

void writeImageAtomically(const fs::path& path, const cv::Mat& image, const std::vector<int>& params) {
  writeAtomically(path, [&](const std::string& tmp) {
    if (!cv::imwrite(tmp, image, params)) throw std::runtime_error(path.string() + ": cannot write image");
  });
}

std::string frameName(std::int64_t index, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld.%s", static_cast<long long>(index), ext.c_str());
  return buf;
}

}  // namespace

struct SessionWriter::Encoders {
  JpegWriter jpeg{95};
  TiffWriter tiff;
};

struct SessionWriter::Stream {
  std::ofstream out;
  std::size_t columns = 0;
};

std::string SessionWriter::format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

SessionWriter::SessionWriter(const std::string& directory, const SessionMetadata& metadata)
    : dir_(directory), meta_(metadata), encoders_(std::make_unique<Encoders>()) {
  const fs::path dir(directory);
  std::error_code ec;
  if (fs::exists(dir / "session.json", ec)) throw std::runtime_error(directory + ": already holds a session; choose another folder");
  fs::create_directories(dir / "streams", ec);
  if (ec) throw std::runtime_error(directory + ": cannot create the session folder: " + ec.message());
  fs::create_directories(dir / "kinect" / "color");
  fs::create_directories(dir / "kinect" / "disparity");
  if (meta_.color_format != "jpg" && meta_.color_format != "png")
    throw std::runtime_error("color_format must be jpg or png, not '" + meta_.color_format + "'");
  writeMetadata("recording", "");
  declareStream("streams/events.csv", {"t_ns", "kind", "detail"});
  declareStream("streams/kinect.csv", {"t_ns", "index", "color", "disparity"});
  thread_ = std::thread([this] { run(); });
}

SessionWriter::~SessionWriter() {
  if (!closed_) {
    try {
      close("aborted", "the writer was destroyed before close()");
    } catch (...) {
    }
  }
}

void SessionWriter::enqueue(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    queue_.push_back(std::move(job));
  }
  cv_.notify_one();
}

void SessionWriter::run() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) {
        if (stopping_) return;
        continue;
      }
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    try {
      job();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = false;
      if (queue_.empty()) drained_.notify_all();
    }
  }
}

void SessionWriter::declareStream(const std::string& path, const std::vector<std::string>& columns) {
  auto open = [this, path, columns] {
    if (streams_.count(path)) return;
    auto s = std::make_unique<Stream>();
    const fs::path p = fs::path(dir_) / path;
    fs::create_directories(p.parent_path());
    s->out.open(p, std::ios::binary | std::ios::trunc);
    if (!s->out) throw std::runtime_error(p.string() + ": cannot create stream");
    s->columns = columns.size();
    for (size_t i = 0; i < columns.size(); ++i) s->out << (i ? "," : "") << csvEscape(columns[i]);
    s->out << "\n";
    s->out.flush();
    streams_[path] = std::move(s);
  };
  if (thread_.joinable()) enqueue(open);
  else open();  // from the constructor, before the thread runs
}

void SessionWriter::writeRow(const std::string& path, std::vector<std::string> values) {
  enqueue([this, path, values = std::move(values)] {
    auto it = streams_.find(path);
    if (it == streams_.end()) throw std::runtime_error(path + ": row for an undeclared stream");
    if (values.size() != it->second->columns)
      throw std::runtime_error(path + ": row has " + std::to_string(values.size()) + " values for " + std::to_string(it->second->columns) + " columns");
    std::string line;
    for (size_t i = 0; i < values.size(); ++i) line += (i ? "," : "") + csvEscape(values[i]);
    line += "\n";
    it->second->out << line;
    it->second->out.flush();
  });
}

void SessionWriter::writeEvent(TimestampNs stamp, const std::string& kind, const std::string& detail) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++events_;
  }
  writeRow("streams/events.csv", {format(stamp), kind, detail});
}

void SessionWriter::writeKinectFrame(const RgbdFrame& frame) {
  const std::int64_t index = kinect_frames_++;
  const std::string cname = "kinect/color/" + frameName(index, meta_.color_format);
  const std::string dname = "kinect/disparity/" + frameName(index, "tiff");
  const std::string ext = meta_.color_format;
  // Copy-free hand-off: cv::Mat shares the pixels; the device gives a fresh Mat per frame.
  enqueue([this, frame, cname, dname, ext] {
    if (ext == "jpg") writeAtomically(fs::path(dir_) / cname, [&](const std::string& tmp) { encoders_->jpeg.write(tmp, frame.color); });
    else writeImageAtomically(fs::path(dir_) / cname, frame.color, {cv::IMWRITE_PNG_COMPRESSION, 1});
    // Lossless TIFF (recording/tiff_image.h): PNG's per-row filter search, then OpenCV's LZW,
    // were the recorder's bottleneck.
    writeAtomically(fs::path(dir_) / dname, [&](const std::string& tmp) { encoders_->tiff.write(tmp, frame.disparity); });
    ++frames_written_;
  });
  writeRow("streams/kinect.csv", {format(frame.stamp), std::to_string(frame.index), cname, dname});
}

void SessionWriter::writeImage(const std::string& camera, const ImageFrame& frame) {
  const std::string stream = "streams/" + camera + ".csv";
  std::int64_t index;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    index = image_counts_[camera]++;
  }
  if (index == 0) {
    std::error_code ec;
    fs::create_directories(fs::path(dir_) / camera, ec);
    declareStream(stream, {"t_ns", "index", "image"});
  }
  // Lossless: the eyes are read in these images, and a JPEG's halved chroma would smear an
  // iris's colour into the lids and brows around it. TIFF as the disparity: PNG took four times
  // as long, and the head's images were half of what the recorder wrote.
  const std::string name = camera + "/" + frameName(index, "tiff");
  enqueue([this, frame, name] {
    writeAtomically(fs::path(dir_) / name, [&](const std::string& tmp) { encoders_->tiff.write(tmp, frame.image); });
    ++frames_written_;
  });
  writeRow(stream, {format(frame.stamp), std::to_string(frame.index), name});
}

void SessionWriter::writeFile(const std::string& path, std::string content) {
  enqueue([this, path, content = std::move(content)] {
    const fs::path p = fs::path(dir_) / path;
    fs::create_directories(p.parent_path());
    writeAtomically(p, content);
  });
}

std::size_t SessionWriter::backlog() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

std::string SessionWriter::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void SessionWriter::close(const std::string& status, const std::string& note) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (closed_) return;
    drained_.wait(lock, [&] { return queue_.empty() && !busy_; });
    stopping_ = true;
    closed_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  for (auto& [path, s] : streams_) s->out.close();
  std::string final_note = note;
  if (!error_.empty()) final_note += (final_note.empty() ? "" : "; ") + std::string("write error: ") + error_;
  writeMetadata(error_.empty() ? status : "damaged", final_note);
}

void SessionWriter::writeMetadata(const std::string& status, const std::string& note) {
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  std::ostringstream j;
  j << "{\n"
    << "  \"format\": \"gazelab-session\",\n"
    << "  \"format_version\": 1,\n"
    << "  \"session_id\": \"" << jsonEscape(meta_.session_id) << "\",\n"
    << "  \"status\": \"" << jsonEscape(status) << "\",\n"
    << "  \"note\": \"" << jsonEscape(note) << "\",\n"
    << "  \"source\": \"" << jsonEscape(meta_.source) << "\",\n"
    << "  \"seed\": " << meta_.seed << ",\n"
    << "  \"lab_file\": \"" << jsonEscape(meta_.lab_file) << "\",\n"
    << "  \"lab_name\": \"" << jsonEscape(meta_.lab_name) << "\",\n"
    << "  \"participant\": \"" << jsonEscape(meta_.participant) << "\",\n"
    << "  \"clock\": \"nanoseconds on the session's monotonic clock\",\n"
    << "  \"color_format\": \"" << jsonEscape(meta_.color_format) << "\",\n"
    << "  \"kinect_frames\": " << kinect_frames_ << ",\n"
    << "  \"events\": " << events_ << ",\n";
  for (const auto& [k, v] : meta_.extra) j << "  \"" << jsonEscape(k) << "\": \"" << jsonEscape(v) << "\",\n";
  j << "  \"written_unix_ms\": " << std::chrono::duration_cast<std::chrono::milliseconds>(wall).count() << "\n}\n";
  writeAtomically(fs::path(dir_) / "session.json", j.str());
}

}  // namespace gazelab
