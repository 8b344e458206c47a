#include "analysis/protocol_evaluation.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis/session_tracking.h"
#include "attention/gaze_target.h"
#include "recording/session_reader.h"
#include "util/json_text.h"

namespace gazelab {

std::vector<GazeWindow> readGazeWindows(const std::string& dir) {
  const std::string file = dir + "/streams/events.csv";
  const CsvTable ev = readCsv(file);
  const int kind = ev.column("kind"), detail = ev.column("detail");
  if (kind < 0 || detail < 0) throw std::runtime_error(file + ": needs the columns kind and detail");
  std::vector<GazeWindow> out;
  const TimestampNs trim = fromSeconds(0.6);
  for (size_t i = 0; i < ev.rows.size(); ++i) {
    const std::string& k = ev.rows[i][static_cast<size_t>(kind)];
    std::istringstream d(ev.rows[i][static_cast<size_t>(detail)]);
    GazeWindow w;
    long long from = 0, to = 0;
    if (k == "fixation_window" || k == "pursuit_window") {
      w.kind = k == "fixation_window" ? "fixation" : "pursuit";
      d >> w.target >> from >> to;
    } else if (k == "answer") {
      // The participant answers facing the robot; the answer's ends are trimmed as a hold's.
      w.kind = "answer";
      w.target = "robot_face";
      d >> from >> to;
      from += trim;
      to -= trim;
    } else {
      continue;
    }
    if (d.fail()) throw std::runtime_error(file + ":" + std::to_string(i + 2) + ": a " + k + " event needs its target (if any), start and end");
    w.from = from;
    w.to = to;
    if (w.to > w.from) out.push_back(w);
  }
  return out;
}

namespace {

struct WindowFrame {
  Pose head = Pose::Identity();
  Ray gaze;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  const std::string* target_name = nullptr;
  const std::vector<NamedTarget>* targets = nullptr;
};

struct Window {
  GazeWindow w;
  std::string protocol, participant;
  std::vector<WindowFrame> frames;
};

using Frames = std::vector<const WindowFrame*>;

std::vector<BiasFrame> biasFrames(const Frames& f) {
  std::vector<BiasFrame> out;
  for (const WindowFrame* x : f) out.push_back(biasFrame(x->head, x->gaze, x->target));
  return out;
}

// Each method fitted on every pair's training frames and tested on its test frames, pooled.
std::vector<MethodScore> score(const std::vector<std::pair<Frames, Frames>>& splits, const std::vector<double>& tau_deg) {
  std::vector<std::string> names = {"none"};
  for (BiasMethod m : kBiasMethods) names.push_back(biasMethodName(m));
  std::vector<MethodScore> out;
  for (size_t mi = 0; mi < names.size(); ++mi) {
    MethodScore s;
    s.method = names[mi];
    std::vector<double> errors;
    std::vector<int> correct(tau_deg.size(), 0);
    for (const auto& [train, test] : splits) {
      if (train.empty() || test.empty()) continue;
      std::optional<GazeBias> bias;
      if (mi > 0) bias = estimateGazeBias(biasFrames(train), kBiasMethods[mi - 1]);
      for (const WindowFrame* f : test) {
        const Eigen::Vector3d dir = bias ? correctGaze(f->head, f->gaze.direction, *bias) : f->gaze.direction;
        errors.push_back(rad2deg(angleBetween(dir, (f->target - f->gaze.origin).normalized())));
        // The looked-at target (Eq. 18) is the window's, within tau.
        const auto best = nearestTarget({f->gaze.origin, dir}, *f->targets);
        for (size_t k = 0; k < tau_deg.size(); ++k) {
          const bool on = best && rad2deg(best->angle) < tau_deg[k] && best->name == *f->target_name;
          correct[k] += on;
        }
      }
    }
    s.frames = static_cast<int>(errors.size());
    if (!errors.empty()) {
      double sum = 0;
      for (double e : errors) sum += e;
      s.mean_deg = sum / errors.size();
      std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
      s.median_deg = errors[errors.size() / 2];
    }
    for (int c : correct) s.accuracy.push_back(s.frames ? static_cast<double>(c) / s.frames : 0.0);
    out.push_back(s);
  }
  return out;
}

Frames framesOf(const std::vector<const Window*>& windows) {
  Frames f;
  for (const Window* w : windows)
    for (const WindowFrame& x : w->frames) f.push_back(&x);
  return f;
}

bool isTable(const std::string& target) { return target.rfind("marker:", 0) == 0 || target.rfind("object:", 0) == 0; }

}  // namespace

ProtocolEvaluation evaluateProtocolSessions(const std::vector<std::string>& dirs, const ProtocolEvaluationOptions& o) {
  ProtocolEvaluation e;
  e.sessions = dirs;
  e.tau_deg = o.tau_deg;
  std::vector<TrackedSession> tracked;
  tracked.reserve(dirs.size());
  std::vector<Window> windows;
  for (size_t si = 0; si < dirs.size(); ++si) {
    const std::string& dir = dirs[si];
    const SessionReader reader(dir);
    const std::string protocol = reader.metadata("protocol"), participant = reader.metadata("participant");
    if (protocol.empty()) {
      e.notes.push_back(dir + ": not a protocol session (session.json names no protocol); left out");
      continue;
    }
    SessionTrackingOptions to;
    to.chart_file = o.chart_file;
    to.rgbd_calibration = o.rgbd_calibration;
    to.use_head_cameras = o.use_head_cameras;
    to.tau_deg = o.tau_deg.size() > 1 ? o.tau_deg[1] : 10.0;
    if (o.progress) to.progress = [&, dir](double f) { o.progress(dir, f); };
    tracked.push_back(trackRecordedSession(dir, to));
    const TrackedSession& t = tracked.back();
    for (const GazeWindow& gw : readGazeWindows(dir)) {
      Window w{gw, protocol, participant, {}};
      for (size_t i = 0; i < t.samples.size(); ++i) {
        const GazeSample& s = t.samples[i];
        if (s.stamp < gw.from || s.stamp > gw.to || s.source != GazeSource::Eyes) continue;
        const auto p = t.targetPoint(i, gw.target);
        if (!p) continue;
        w.frames.push_back({s.head_pose, s.gaze, *p, nullptr, &t.targets[i]});
      }
      windows.push_back(std::move(w));
    }
  }
  for (Window& w : windows)  // the names live in the windows, which no longer move
    for (WindowFrame& f : w.frames) f.target_name = &w.w.target;

  std::map<std::string, std::vector<const Window*>> by_participant;
  for (const Window& w : windows) by_participant[w.participant].push_back(&w);
  for (const auto& entry : by_participant) {
    // Named, not structured bindings: the lambda below captures them (clang 14 cannot).
    const std::string& participant = entry.first;
    const std::vector<const Window*>& ws = entry.second;
    auto add = [&](const std::string& test, const std::vector<std::pair<Frames, Frames>>& splits) {
      EvaluationRow r;
      r.participant = participant;
      r.test = test;
      for (const auto& [train, tst] : splits) {
        r.train_frames += static_cast<int>(train.size());
        r.test_frames += static_cast<int>(tst.size());
      }
      if (r.test_frames == 0 || r.train_frames == 0) {
        e.notes.push_back(participant + ": " + test + ": no frames to " + (r.train_frames == 0 ? "calibrate on" : "test on"));
        return;
      }
      r.methods = score(splits, o.tau_deg);
      e.rows.push_back(r);
    };
    // n-fold cross-validation within each protocol: its windows in contiguous folds.
    std::map<std::string, std::vector<const Window*>> by_protocol;
    for (const Window* w : ws) by_protocol[w->protocol].push_back(w);
    for (const auto& [protocol, pw] : by_protocol) {
      const int folds = std::min<int>(o.folds, static_cast<int>(pw.size()));
      if (folds < 2) {
        e.notes.push_back(participant + ": " + protocol + ": fewer than 2 windows, no cross-validation");
        continue;
      }
      std::vector<std::pair<Frames, Frames>> splits(static_cast<size_t>(folds));
      for (size_t j = 0; j < pw.size(); ++j) {
        const size_t fold = j * static_cast<size_t>(folds) / pw.size();
        for (size_t k = 0; k < splits.size(); ++k) {
          Frames& into = k == fold ? splits[k].second : splits[k].first;
          for (const WindowFrame& x : pw[j]->frames) into.push_back(&x);
        }
      }
      add(protocol + " " + std::to_string(folds) + "-fold", splits);
    }
    // The cross-condition tests, each way.
    auto cross = [&](const std::string& q, const std::string& a_name, const std::function<bool(const Window&)>& a, const std::string& b_name,
                     const std::function<bool(const Window&)>& b) {
      std::vector<const Window*> wa, wb;
      for (const Window* w : ws) {
        if (a(*w)) wa.push_back(w);
        if (b(*w)) wb.push_back(w);
      }
      const Frames fa = framesOf(wa), fb = framesOf(wb);
      if (fa.empty() && fb.empty()) return;
      add(q + " " + a_name + " -> " + b_name, {{fa, fb}});
      add(q + " " + b_name + " -> " + a_name, {{fb, fa}});
    };
    cross("Q1", "fixation", [](const Window& w) { return w.protocol == "E1" && w.w.kind == "fixation"; }, "pursuit",
          [](const Window& w) { return w.protocol == "E1" && w.w.kind == "pursuit"; });
    cross("Q2", "point", [](const Window& w) { return w.w.target.rfind("marker:", 0) == 0; }, "object",
          [](const Window& w) { return w.w.target.rfind("object:", 0) == 0; });
    cross("Q3", "vertical", [](const Window& w) { return w.w.kind != "answer" && !isTable(w.w.target); }, "horizontal",
          [](const Window& w) { return isTable(w.w.target); });
    cross("Q4", "seated", [](const Window& w) { return w.protocol != "E4" && w.w.kind != "answer"; }, "moving",
          [](const Window& w) { return w.protocol == "E4"; });
  }
  return e;
}

std::string protocolEvaluationTable(const ProtocolEvaluation& e) {
  std::string out;
  char buf[512];
  for (const std::string& n : e.notes) out += "note         " + n + "\n";
  std::string last;
  for (const EvaluationRow& r : e.rows) {
    if (r.participant != last) {
      std::snprintf(buf, sizeof buf, "participant  %s\n%-34s %-7s %6s %6s %9s %10s", r.participant.c_str(), "test", "method", "train", "frames", "mean_err",
                    "median_err");
      out += buf;
      for (double t : e.tau_deg) {
        std::snprintf(buf, sizeof buf, "  acc@%-3.0f", t);
        out += buf;
      }
      out += "\n";
      last = r.participant;
    }
    for (const MethodScore& m : r.methods) {
      std::snprintf(buf, sizeof buf, "%-34s %-7s %6d %6d %9.2f %10.2f", r.test.c_str(), m.method.c_str(), r.train_frames, m.frames, m.mean_deg, m.median_deg);
      out += buf;
      for (double a : m.accuracy) {
        std::snprintf(buf, sizeof buf, "  %7.2f", a);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

std::string protocolEvaluationCsv(const ProtocolEvaluation& e) {
  std::string out = "participant,test,method,train_frames,test_frames,mean_err_deg,median_err_deg";
  for (double t : e.tau_deg) out += ",acc_" + std::to_string(static_cast<int>(t));
  out += "\n";
  char buf[256];
  for (const EvaluationRow& r : e.rows)
    for (const MethodScore& m : r.methods) {
      std::snprintf(buf, sizeof buf, "%s,\"%s\",%s,%d,%d,%.4f,%.4f", r.participant.c_str(), r.test.c_str(), m.method.c_str(), r.train_frames, m.frames,
                    m.mean_deg, m.median_deg);
      out += buf;
      for (double a : m.accuracy) {
        std::snprintf(buf, sizeof buf, ",%.4f", a);
        out += buf;
      }
      out += "\n";
    }
  return out;
}

std::string protocolEvaluationJson(const ProtocolEvaluation& e) {
  std::string out = "{\n  \"sessions\": [";
  for (size_t i = 0; i < e.sessions.size(); ++i) out += (i ? ", " : "") + jsonQuoted(e.sessions[i]);
  out += "],\n  \"tau_deg\": [";
  for (size_t i = 0; i < e.tau_deg.size(); ++i) out += (i ? ", " : "") + std::to_string(e.tau_deg[i]);
  out += "],\n  \"notes\": [";
  for (size_t i = 0; i < e.notes.size(); ++i) out += (i ? ", " : "") + jsonQuoted(e.notes[i]);
  out += "],\n  \"rows\": [\n";
  char buf[256];
  for (size_t i = 0; i < e.rows.size(); ++i) {
    const EvaluationRow& r = e.rows[i];
    out += "    {\"participant\": " + jsonQuoted(r.participant) + ", \"test\": " + jsonQuoted(r.test) + ", \"train_frames\": " + std::to_string(r.train_frames) +
           ", \"methods\": [";
    for (size_t j = 0; j < r.methods.size(); ++j) {
      const MethodScore& m = r.methods[j];
      std::snprintf(buf, sizeof buf, "%s{\"method\": \"%s\", \"frames\": %d, \"mean_err_deg\": %.4f, \"median_err_deg\": %.4f, \"accuracy\": [", j ? ", " : "",
                    m.method.c_str(), m.frames, m.mean_deg, m.median_deg);
      out += buf;
      for (size_t k = 0; k < m.accuracy.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%s%.4f", k ? ", " : "", m.accuracy[k]);
        out += buf;
      }
      out += "]}";
    }
    out += std::string("]}") + (i + 1 < e.rows.size() ? "," : "") + "\n";
  }
  return out + "  ]\n}\n";
}

void writeProtocolEvaluationPlot(const ProtocolEvaluation& e, const std::string& path) {
  // One group of bars per test (rows in order), one bar per method; the y axis in degrees.
  const int group_w = 120, margin_l = 70, margin_b = 230, margin_t = 50, plot_h = 360;
  const int groups = std::max<int>(1, static_cast<int>(e.rows.size()));
  cv::Mat img(margin_t + plot_h + margin_b, margin_l + groups * group_w + 180, CV_8UC3, cv::Scalar(255, 255, 255));
  double top = 1;
  for (const EvaluationRow& r : e.rows)
    for (const MethodScore& m : r.methods) top = std::max(top, m.mean_deg);
  top = std::ceil(top / 5.0) * 5.0;
  const cv::Scalar colours[] = {{120, 120, 120}, {200, 140, 40}, {60, 170, 60}, {40, 60, 200}, {170, 60, 170}};
  const cv::Point origin(margin_l, margin_t + plot_h);
  cv::putText(img, "Mean angular error of the gaze against the window's target (deg), per test and method", {10, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (double y = 0; y <= top + 1e-9; y += 5) {
    const int py = origin.y - static_cast<int>(y / top * plot_h);
    cv::line(img, {margin_l, py}, {img.cols - 170, py}, cv::Scalar(225, 225, 225), 1);
    cv::putText(img, std::to_string(static_cast<int>(y)), {margin_l - 35, py + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (size_t g = 0; g < e.rows.size(); ++g) {
    const EvaluationRow& r = e.rows[g];
    const int x0 = margin_l + static_cast<int>(g) * group_w + 10;
    const int bar = (group_w - 20) / std::max<int>(1, static_cast<int>(r.methods.size()));
    for (size_t m = 0; m < r.methods.size(); ++m) {
      const int h = static_cast<int>(r.methods[m].mean_deg / top * plot_h);
      cv::rectangle(img, {x0 + static_cast<int>(m) * bar, origin.y - h}, {x0 + static_cast<int>(m + 1) * bar - 2, origin.y}, colours[m % 5], cv::FILLED);
    }
    // The test's name, turned to read upwards under its bars.
    cv::Mat label(22, margin_b - 10, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, r.participant + " " + r.test, {2, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::Mat turned;
    cv::rotate(label, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    turned.copyTo(img(cv::Rect(x0 + group_w / 2 - 16, origin.y + 6, turned.cols, turned.rows)));
  }
  cv::line(img, origin, {img.cols - 170, origin.y}, cv::Scalar(0, 0, 0), 1);
  if (!e.rows.empty())
    for (size_t m = 0; m < e.rows.front().methods.size(); ++m) {
      const int y = margin_t + 20 + static_cast<int>(m) * 24;
      cv::rectangle(img, {img.cols - 150, y - 12}, {img.cols - 134, y + 2}, colours[m % 5], cv::FILLED);
      cv::putText(img, e.rows.front().methods[m].method, {img.cols - 126, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write the report's plot");
}

}  // namespace gazelab
