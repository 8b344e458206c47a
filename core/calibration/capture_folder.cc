#include "calibration/capture_folder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "recording/image_file.h"
#include "recording/session_reader.h"

namespace gazelab {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message, int line = 0, const std::string& field = {}) {
  throw FileError({FileIssue{file, line, field, message}});
}

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// A binary PGM (P5) with a 16-bit maxval, read raw so that both byte orders can be tried.
cv::Mat readPgm16(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened");
  std::string magic;
  in >> magic;
  auto next = [&](const char* what) {
    int v = -1;
    while (in >> std::ws && in.peek() == '#') in.ignore(1 << 20, '\n');
    if (!(in >> v) || v <= 0) fail(path, std::string("is not a binary PGM: bad ") + what + " in its header");
    return v;
  };
  if (magic != "P5") fail(path, "is not a binary PGM (P5) image");
  const int w = next("width"), h = next("height"), maxval = next("maxval");
  in.get();  // the single white-space byte before the data
  if (maxval < 256) fail(path, "is 8-bit; raw Kinect disparity needs 16 bits per pixel (11 used)");
  cv::Mat raw(h, w, CV_16UC1);
  in.read(reinterpret_cast<char*>(raw.data), static_cast<std::streamsize>(raw.total() * 2));
  if (in.gcount() != static_cast<std::streamsize>(raw.total() * 2))
    fail(path, "is truncated: " + std::to_string(in.gcount()) + " of " + std::to_string(raw.total() * 2) + " data bytes");
  return raw;  // in the file's byte order, read as this machine's
}

}  // namespace

cv::Mat readDisparityImage(const std::string& path, cv::Size expected) {
  if (!fs::is_regular_file(path)) fail(path, "cannot be opened");
  const std::string ext = fs::path(path).extension().string();
  cv::Mat d;
  if (ext == ".pgm" || ext == ".PGM") {
    cv::Mat raw = readPgm16(path);
    double little_max = 0, big_max = 0;
    cv::minMaxLoc(raw, nullptr, &little_max);
    cv::Mat swapped(raw.size(), CV_16UC1);
    for (size_t i = 0; i < raw.total(); ++i) {
      const std::uint16_t v = raw.ptr<std::uint16_t>()[i];
      swapped.ptr<std::uint16_t>()[i] = static_cast<std::uint16_t>((v >> 8) | (v << 8));
    }
    cv::minMaxLoc(swapped, nullptr, &big_max);
    // This machine is little-endian: `raw` is the little-endian reading (fakenect's), `swapped` PGM's own.
    d = little_max <= KinectDisparityModel::kInvalid ? raw : swapped;
  } else {
    d = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (d.empty()) fail(path, "cannot be decoded as an image");
    if (d.depth() != CV_16U) fail(path, "is 8-bit; raw Kinect disparity needs 16 bits per pixel (11 used)");
  }
  if (d.channels() != 1) fail(path, "has " + std::to_string(d.channels()) + " channels; disparity has one");
  double max = 0;
  cv::minMaxLoc(d, nullptr, &max);
  if (max > KinectDisparityModel::kInvalid)
    fail(path, "holds values up to " + std::to_string(static_cast<int>(max)) + ": not raw 11-bit disparity (at most 2047)");
  if (expected.area() > 0 && d.size() != expected)
    fail(path, "is " + sizeText(d.size()) + "; the depth camera's images are " + sizeText(expected));
  return d;
}

void writeImageFile(const std::string& path, const cv::Mat& image) {
  const fs::path p(path);
  const std::string tmp = (p.parent_path() / (p.stem().string() + ".part" + p.extension().string())).string();
  bool ok = false;
  try {
    ok = cv::imwrite(tmp, image);
  } catch (const cv::Exception& e) {
    ok = false;
  }
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    fail(path, "cannot be written");
  }
}

namespace {

// The digits of a file's name ("left03.jpg" -> "03"), or its name without extension when it has none.
std::string pairKey(const std::string& path) {
  std::string digits;
  for (char c : stem(path))
    if (c >= '0' && c <= '9') digits += c;
  return digits.empty() ? stem(path) : digits;
}

}  // namespace

StereoFolderViews loadStereoViews(const std::string& left_dir, const std::string& left_pattern, const std::string& right_dir,
                                  const std::string& right_pattern, const BoardSpec& board, int window) {
  const FolderViews left = loadBoardViews(left_dir, board, left_pattern, window);
  const FolderViews right = loadBoardViews(right_dir, board, right_pattern, window);
  const std::string dir = left_dir == right_dir ? left_dir : left_dir + " and " + right_dir;
  StereoFolderViews out;
  out.rejected = left.rejected;
  out.rejected.insert(out.rejected.end(), right.rejected.begin(), right.rejected.end());
  if (left.image_size != right.image_size && !left.views.empty() && !right.views.empty())
    fail(dir, "left images are " + sizeText(left.image_size) + ", right images " + sizeText(right.image_size) +
                  ": the pair's calibration needs each camera at one resolution; calibrate each at its own size");
  out.image_size = left.image_size;
  std::map<std::string, const BoardView*> by_name;
  for (const auto& v : right.views) by_name[pairKey(v.source)] = &v;
  for (const auto& l : left.views) {
    const auto it = by_name.find(pairKey(l.source));
    if (it == by_name.end()) {
      out.rejected.push_back(l.source + ": the board is in no right image of the same number");
      continue;
    }
    out.names.push_back(stem(l.source));
    out.left.push_back({board.objectPoints(), l.corners});
    out.right.push_back({board.objectPoints(), it->second->corners});
  }
  return out;
}

RgbdFolderViews loadRgbdViews(const std::string& dir, const BoardSpec& board, cv::Size depth_size) {
  const fs::path root(dir);
  const fs::path disparity_dir = root / "disparity";
  if (!fs::is_directory(disparity_dir)) fail(disparity_dir.string(), "is not a folder (the raw disparity images, paired by name with color/)");
  const FolderViews color = loadBoardViews((root / "color").string(), board);
  std::map<std::string, const BoardView*> ir;
  FolderViews ir_views;
  if (fs::is_directory(root / "ir")) {
    ir_views = loadBoardViews((root / "ir").string(), board);
    for (const auto& v : ir_views.views) ir[stem(v.source)] = &v;
  }
  std::map<std::string, fs::path> disparity;
  for (const auto& e : fs::directory_iterator(disparity_dir))
    if (e.is_regular_file()) disparity[e.path().stem().string()] = e.path();

  RgbdFolderViews out;
  out.color_size = color.image_size;
  out.rejected = color.rejected;
  std::vector<FileIssue> bad;
  for (const auto& v : color.views) {
    const auto d = disparity.find(stem(v.source));
    if (d == disparity.end()) {
      out.rejected.push_back(v.source + ": no disparity image of the same name in " + disparity_dir.string());
      continue;
    }
    RgbdView view;
    view.color = {board.objectPoints(), v.corners};
    try {
      view.disparity = readDisparityImage(d->second.string(), depth_size);
    } catch (const FileError& e) {
      bad.insert(bad.end(), e.issues().begin(), e.issues().end());
      continue;
    }
    if (const auto i = ir.find(stem(v.source)); i != ir.end()) view.ir = {board.objectPoints(), i->second->corners};
    out.names.push_back(stem(v.source));
    out.views.push_back(std::move(view));
  }
  if (!bad.empty()) throw FileError(bad);
  return out;
}

std::string robotMarkerPosesHeader() { return "image,x,y,z,qw,qx,qy,qz"; }

std::string robotMarkerPoseRow(const std::string& image, const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f", image.c_str(), p.translation().x(), p.translation().y(),
                p.translation().z(), q.w(), q.x(), q.y(), q.z());
  return buf;
}

namespace {

// The number in `row` under `column`, or a FileIssue naming the line and column.
double cell(const CsvTable& t, size_t row, const std::string& column, const std::string& file, std::vector<FileIssue>& issues) {
  const int c = t.column(column);
  const int line = static_cast<int>(row) + 2;  // line 1 is the header
  if (c < 0 || static_cast<size_t>(c) >= t.rows[row].size()) {
    issues.push_back({file, line, column, "missing"});
    return NAN;
  }
  const std::string& text = t.rows[row][static_cast<size_t>(c)];
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    issues.push_back({file, line, column, "'" + text + "' is not a number"});
    return NAN;
  }
  return v;
}

CsvTable readTable(const std::string& file, const std::vector<std::string>& columns) {
  if (!fs::is_regular_file(file)) fail(file, "cannot be opened");
  CsvTable t;
  try {
    t = readCsv(file);
  } catch (const std::runtime_error& e) {
    fail(file, e.what());
  }
  std::vector<FileIssue> issues;
  for (const auto& c : columns)
    if (t.column(c) < 0) issues.push_back({file, 1, c, "column missing from the header (needs " + [&] {
                                             std::string all;
                                             for (const auto& x : columns) all += (all.empty() ? "" : ",") + x;
                                             return all;
                                           }() + ")"});
  if (!issues.empty()) throw FileError(issues);
  if (t.rows.empty()) fail(file, "holds no rows");
  return t;
}

}  // namespace

RobotMarkerFolder loadRobotMarkerCapture(const std::string& dir, const BoardSpec& marker,
                                          const std::function<std::optional<cv::Rect>(const Pose&)>& search) {
  const std::string file = (fs::path(dir) / "poses.csv").string();
  const CsvTable t = readTable(file, {"image", "x", "y", "z", "qw", "qx", "qy", "qz"});
  std::vector<FileIssue> issues;
  std::map<std::string, Pose> poses;
  const int image_column = t.column("image");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    double v[7];
    int k = 0;
    for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) v[k++] = cell(t, r, c, file, issues);
    const std::string image = static_cast<size_t>(image_column) < t.rows[r].size() ? t.rows[r][static_cast<size_t>(image_column)] : "";
    const int line = static_cast<int>(r) + 2;
    if (image.empty()) issues.push_back({file, line, "image", "missing"});
    else if (std::error_code ec; !fs::is_regular_file(fs::path(dir) / image, ec))
      issues.push_back({file, line, "image", "'" + image.substr(0, 200) + "' is not in " + dir});
    const double qn = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (std::isfinite(qn) && std::abs(qn - 1) > 1e-3) issues.push_back({file, line, "qw,qx,qy,qz", "is not a unit quaternion (norm " + std::to_string(qn) + ")"});
    if (!issues.empty()) continue;
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    p.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
    poses[stem(image)] = p;
  }
  if (!issues.empty()) throw FileError(issues);
  RobotMarkerFolder out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string image = t.rows[r][static_cast<size_t>(image_column)];
    const std::string path = (fs::path(dir) / image).string();
    cv::Mat grey;
    try {
      grey = readImageFile(path, cv::IMREAD_GRAYSCALE);
    } catch (const FileError& e) {
      out.rejected.push_back(e.issues().front().toString());
      continue;
    }
    if (out.image_size.area() == 0) out.image_size = grey.size();
    if (grey.size() != out.image_size) {
      out.rejected.push_back(path + ": is " + sizeText(grey.size()) + ", the other images " + sizeText(out.image_size));
      continue;
    }
    const Pose& hand = poses[stem(image)];
    auto corners = detectBoard(grey, marker);
    if (!corners && search) {
      if (const auto region = search(hand)) corners = detectBoard(grey, marker, 0, *region);
    }
    if (!corners) {
      out.rejected.push_back(path + ": no " + marker.sizeText() + " marker found" + (search ? " (also where the first fit predicts it)" : ""));
      continue;
    }
    out.names.push_back(stem(image));
    out.samples.push_back({hand, std::move(*corners)});
  }
  return out;
}

std::vector<ZoomSetting> loadZoomSettings(const std::string& dir) {
  const std::string file = (fs::path(dir) / "settings.csv").string();
  const CsvTable t = readTable(file, {"zoom", "focus", "folder"});
  std::vector<FileIssue> issues;
  std::vector<ZoomSetting> out;
  const int folder_column = t.column("folder");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const int line = static_cast<int>(r) + 2;
    ZoomSetting s;
    s.zoom = cell(t, r, "zoom", file, issues);
    s.focus = cell(t, r, "focus", file, issues);
    for (const auto& [name, v] : {std::pair<const char*, double>{"zoom", s.zoom}, {"focus", s.focus}})
      if (std::isfinite(v) && (v < 0 || v > 1)) issues.push_back({file, line, name, "must lie in 0..1, is " + std::to_string(v)});
    const std::string folder = static_cast<size_t>(folder_column) < t.rows[r].size() ? t.rows[r][static_cast<size_t>(folder_column)] : "";
    s.folder = (fs::path(dir) / folder).string();
    std::error_code ec;
    if (folder.empty() || !fs::is_directory(s.folder, ec)) issues.push_back({file, line, "folder", "'" + folder.substr(0, 200) + "' is not a folder in " + dir});
    out.push_back(s);
  }
  if (!issues.empty()) throw FileError(issues);
  return out;
}

std::optional<FocusSweeps> loadFocusSweeps(const std::string& dir) {
  const std::string file = (fs::path(dir) / "focus_sweeps.csv").string();
  if (!fs::exists(file)) return std::nullopt;
  const CsvTable t = readTable(file, {"distance", "zoom", "focus", "sharpness"});
  std::vector<FileIssue> issues;
  FocusSweeps out;
  std::vector<int> first_line;  // of each sweep
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const int line = static_cast<int>(r) + 2;
    const double distance = cell(t, r, "distance", file, issues), zoom = cell(t, r, "zoom", file, issues),
                 focus = cell(t, r, "focus", file, issues), sharpness = cell(t, r, "sharpness", file, issues);
    if (!std::isfinite(distance) || !std::isfinite(zoom) || !std::isfinite(focus) || !std::isfinite(sharpness)) continue;
    if (distance <= 0) issues.push_back({file, line, "distance", "must be positive (m), is " + std::to_string(distance)});
    else if (out.distance == 0) out.distance = distance;
    else if (std::abs(distance - out.distance) > 1e-9)
      issues.push_back({file, line, "distance", "differs from the first row's " + std::to_string(out.distance) + " (one table, one distance)"});
    for (const auto& [name, v] : {std::pair<const char*, double>{"zoom", zoom}, {"focus", focus}})
      if (v < 0 || v > 1) issues.push_back({file, line, name, "must lie in 0..1, is " + std::to_string(v)});
    if (sharpness < 0) issues.push_back({file, line, "sharpness", "must not be negative, is " + std::to_string(sharpness)});
    if (out.sweeps.empty() || out.sweeps.back().zoom != zoom) {
      out.sweeps.push_back({zoom, {}, {}});
      first_line.push_back(line);
    } else if (focus <= out.sweeps.back().focus.back()) {
      issues.push_back({file, line, "focus", "not above the row before's (a sweep's rows in increasing focus)"});
    }
    out.sweeps.back().focus.push_back(focus);
    out.sweeps.back().sharpness.push_back(sharpness);
  }
  for (size_t i = 0; i < out.sweeps.size(); ++i)
    if (out.sweeps[i].focus.size() < 3)
      issues.push_back({file, first_line[i], "focus", "the sweep at zoom " + std::to_string(out.sweeps[i].zoom) + " has fewer than 3 rows"});
  if (out.sweeps.empty() && issues.empty()) issues.push_back({file, 2, "", "no sweeps"});
  if (!issues.empty()) throw FileError(issues);
  return out;
}


}  // namespace gazelab
