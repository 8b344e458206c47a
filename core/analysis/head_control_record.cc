#include "analysis/head_control_record.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "devices/head_limits.h"
#include "geometry/pose.h"
#include "recording/session_reader.h"

namespace gazelab {

namespace {

HeadController controllerNamed(const std::string& name, const std::string& file, int line) {
  for (HeadController c : {HeadController::None, HeadController::Tracker, HeadController::SkinFollower})
    if (name == headControllerName(c)) return c;
  throw FileError({{file, line, "controller", "'" + name + "' is none of none, tracker, skin follower"}});
}

// The table's numeric column `name`, row by row; "" reads as NaN where `empty_ok`.
std::vector<double> numbers(const CsvTable& table, const std::string& file, const std::string& name, bool empty_ok = false) {
  const int c = table.column(name);
  if (c < 0) throw FileError({{file, 1, name, "the column is missing"}});
  std::vector<double> out;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const std::string& cell = table.rows[i][static_cast<size_t>(c)];
    if (cell.empty() && empty_ok) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    try {
      size_t used = 0;
      const double v = std::stod(cell, &used);
      if (used != cell.size() || !std::isfinite(v)) throw std::invalid_argument(cell);
      out.push_back(v);
    } catch (const std::logic_error&) {
      throw FileError({{file, table.lines[i], name, "'" + cell + "' is not a number"}});
    }
  }
  return out;
}

}  // namespace

HeadControlRecord readHeadControlRecord(const std::string& dir) {
  const std::string file = dir + "/streams/head_control.csv";
  if (!std::filesystem::exists(file))
    throw FileError({{file, 0, "", "the session has no head control record (recorded with --fixed-head, without the active head, or before it was written)"}});
  const CsvTable table = readCsv(file);
  HeadControlRecord r;
  const std::vector<double> t = numbers(table, file, "t_ns");
  const int ctl = table.column("controller");
  if (ctl < 0) throw FileError({{file, 1, "controller", "the column is missing"}});
  r.distance = numbers(table, file, "distance_m", true);
  r.zoom_left = numbers(table, file, "zoom_left");
  r.zoom_right = numbers(table, file, "zoom_right");
  r.focus_left = numbers(table, file, "focus_left");
  r.focus_right = numbers(table, file, "focus_right");
  {
    const char* names[4] = {"v_pan", "v_tilt", "v_vergence_left", "v_vergence_right"};
    std::vector<double> v[4];
    for (int j = 0; j < 4; ++j) v[j] = numbers(table, file, names[j]);
    for (size_t i = 0; i < v[0].size(); ++i) r.velocity.push_back({v[0][i], v[1][i], v[2][i], v[3][i]});
  }
  const double t0 = t.empty() ? 0 : t.front();
  for (size_t i = 0; i < t.size(); ++i) {
    r.t.push_back((t[i] - t0) * 1e-9);
    r.controller.push_back(controllerNamed(table.rows[i][static_cast<size_t>(ctl)], file, table.lines[i]));
    if (i > 0) {
      r.seconds[static_cast<int>(r.controller[i - 1])] += r.t[i] - r.t[i - 1];
      if (r.controller[i] != r.controller[i - 1]) ++r.handovers;
    }
  }
  const std::string head_file = dir + "/streams/active_head.csv";
  const CsvTable head = readCsv(head_file);
  const std::vector<double> ht = numbers(head, head_file, "t_ns"), pan = numbers(head, head_file, "pan"), tilt = numbers(head, head_file, "tilt"),
                            left = numbers(head, head_file, "vergence_left"), right = numbers(head, head_file, "vergence_right");
  for (size_t i = 0; i < ht.size(); ++i) {
    r.vergence_t.push_back((ht[i] - t0) * 1e-9);
    r.vergence.push_back(right[i] - left[i]);
    r.position.push_back({pan[i], tilt[i], left[i], right[i]});
  }
  return r;
}

std::vector<std::string> headCommandsBeyondLimits(const HeadControlRecord& r, const ActiveHeadConfig& hc) {
  std::vector<std::string> out;
  const std::array<Eigen::Vector2d, 4> range = headJointLimits(hc);
  auto say = [&](double t, const std::string& what) {
    char at[32];
    std::snprintf(at, sizeof at, "%.3f s: ", t);
    out.push_back(at + what);
  };
  size_t reading = 0;  // the head's last reading at or before the command
  std::array<double, 4> last{};
  for (size_t i = 0; i < r.t.size(); ++i) {
    while (reading + 1 < r.vergence_t.size() && r.vergence_t[reading + 1] <= r.t[i] + 1e-9) ++reading;
    const double dt = i > 0 ? r.t[i] - r.t[i - 1] : 0.0;
    for (size_t j = 0; j < 4; ++j) {
      const double v = r.velocity[i][j];
      if (std::abs(v) > hc.max_velocity + 1e-9) say(r.t[i], std::string(headJointName(j)) + " at " + std::to_string(v) + " rad/s, over the speed limit");
      if (std::abs(v - last[j]) > hc.max_acceleration * dt + 1e-6) say(r.t[i], std::string(headJointName(j)) + " changed by more than one acceleration step");
      if (!r.position.empty()) {
        const double q = r.position[reading][j];
        const double room = v > 0 ? range[j].y() - q : q - range[j].x();
        if (v * v > 2 * hc.max_acceleration * std::max(room, 0.0) + 1e-6) say(r.t[i], std::string(headJointName(j)) + " too fast to brake before its range ends");
      }
    }
    last = r.velocity[i];
    for (double x : {r.zoom_left[i], r.zoom_right[i], r.focus_left[i], r.focus_right[i]})
      if (x < 0 || x > 1) say(r.t[i], "a zoom or focus outside 0..1");
  }
  return out;
}

namespace {

struct Series {
  const std::vector<double>* t;
  const std::vector<double>* y;
  cv::Scalar colour;
  std::string name;
};

cv::Mat plot(const std::string& title, const std::string& unit, const std::vector<Series>& series, const HeadControlRecord& r, int width, int height) {
  const int left = 70, right = 20, top = 34, band = 14, bottom = 44 + band;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, t_end = 0;
  for (const Series& s : series)
    for (size_t i = 0; i < s.y->size(); ++i)
      if (std::isfinite((*s.y)[i])) {
        lo = std::min(lo, (*s.y)[i]);
        hi = std::max(hi, (*s.y)[i]);
        t_end = std::max(t_end, (*s.t)[i]);
      }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-6) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  t_end = std::max(t_end, r.t.empty() ? 1.0 : r.t.back());
  const int pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double t, double y) { return cv::Point(left + static_cast<int>(t / t_end * pw), top + static_cast<int>((hi - y) / (hi - lo) * ph)); };
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  cv::putText(img, title + " (" + unit + ")", {left, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, black, 1, cv::LINE_AA);
  for (int i = 0; i <= 4; ++i) {
    const double y = lo + (hi - lo) * i / 4;
    const int py = px(0, y).y;
    cv::line(img, {left, py}, {left + pw, py}, grid, 1);
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", y);
    cv::putText(img, label, {4, py + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  const double step = t_end > 40 ? 10 : t_end > 10 ? 2 : 1;
  for (double t = 0; t <= t_end + 1e-9; t += step) {
    const int x = px(t, lo).x;
    cv::line(img, {x, top}, {x, top + ph}, grid, 1);
    char label[32];
    std::snprintf(label, sizeof label, "%g", t);
    cv::putText(img, label, {x - 6, top + ph + band + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  cv::putText(img, "time (s)", {left + pw / 2 - 30, height - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.42, black, 1, cv::LINE_AA);
  cv::rectangle(img, {left, top}, {left + pw, top + ph}, black, 1);
  for (const Series& s : series) {
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() > 1) cv::polylines(img, run, false, s.colour, 2, cv::LINE_AA);
      run.clear();
    };
    for (size_t i = 0; i < s.y->size(); ++i) {
      if (!std::isfinite((*s.y)[i])) {
        flush();
        continue;
      }
      run.push_back(px((*s.t)[i], (*s.y)[i]));
    }
    flush();
  }
  // Who drove the head: a band under the plot.
  const cv::Scalar colour[3] = {{200, 200, 200}, {80, 170, 60}, {40, 140, 230}};
  for (size_t i = 0; i + 1 < r.t.size(); ++i)
    cv::rectangle(img, {px(r.t[i], lo).x, top + ph + 3}, {std::max(px(r.t[i + 1], lo).x, px(r.t[i], lo).x + 1), top + ph + 3 + band},
                  colour[static_cast<int>(r.controller[i])], cv::FILLED);
  int x = left + pw - 10;
  for (int c = 2; c >= 0; --c) {
    const std::string name = headControllerName(static_cast<HeadController>(c));
    const int w = static_cast<int>(name.size()) * 8 + 22;
    x -= w;
    cv::rectangle(img, {x, 10}, {x + 12, 22}, colour[c], cv::FILLED);
    cv::putText(img, name, {x + 16, 21}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  for (size_t s = 0; s < series.size() && series.size() > 1; ++s) {
    const int y = top + 14 + static_cast<int>(s) * 16;
    cv::line(img, {left + 8, y - 4}, {left + 28, y - 4}, series[s].colour, 2);
    cv::putText(img, series[s].name, {left + 32, y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace

std::vector<std::pair<std::string, cv::Mat>> headControlPlots(const HeadControlRecord& r, int width, int height) {
  std::vector<double> vergence_deg;
  for (double v : r.vergence) vergence_deg.push_back(rad2deg(v));
  return {{"distance", plot("The face's distance from the head", "m", {{&r.t, &r.distance, {160, 60, 40}, "distance"}}, r, width, height)},
          {"zoom", plot("Zoom", "0 wide .. 1 tele", {{&r.t, &r.zoom_left, {160, 60, 40}, "left"}, {&r.t, &r.zoom_right, {40, 60, 200}, "right"}}, r, width, height)},
          {"vergence", plot("Vergence, the angle between the cameras' axes", "deg", {{&r.vergence_t, &vergence_deg, {40, 120, 40}, "vergence"}}, r, width, height)}};
}

}  // namespace gazelab
