#include "attention/bias_correction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "config/key_value_file.h"

namespace gazelab {

namespace {

// u - g as (pan, tilt), pan wrapped.
Eigen::Vector2d residualAngles(const BiasFrame& f) {
  const Eigen::Vector2d g = panTiltFromDirection(f.measured), u = panTiltFromDirection(f.target);
  return {wrapAngle(u.x() - g.x()), u.y() - g.y()};
}

double medianOf(std::vector<double> v) {
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  if (v.size() % 2) return v[m];
  const double hi = v[m];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<long>(m)));
}

Eigen::Vector2d meanOf(const std::vector<Eigen::Vector2d>& d) {
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (const auto& x : d) s += x;
  return s / static_cast<double>(d.size());
}

}  // namespace

const char* biasMethodName(BiasMethod m) {
  switch (m) {
    case BiasMethod::Mean: return "mean";
    case BiasMethod::Median: return "median";
    case BiasMethod::LMedS: return "lmeds";
  }
  return "?";
}

std::optional<BiasMethod> biasMethodFromName(const std::string& name) {
  for (BiasMethod m : {BiasMethod::Mean, BiasMethod::Median, BiasMethod::LMedS})
    if (name == biasMethodName(m)) return m;
  return std::nullopt;
}

GazeBias estimateGazeBias(const std::vector<BiasFrame>& frames, BiasMethod method) {
  if (frames.empty()) throw std::invalid_argument("gaze bias: no calibration frames");
  std::vector<Eigen::Vector2d> d;
  d.reserve(frames.size());
  for (const BiasFrame& f : frames) d.push_back(residualAngles(f));
  GazeBias b;
  b.frames = static_cast<int>(frames.size());
  b.inliers = b.frames;
  Eigen::Vector2d w = Eigen::Vector2d::Zero();
  if (method == BiasMethod::Mean) {
    w = meanOf(d);
  } else if (method == BiasMethod::Median) {
    std::vector<double> p, t;
    for (const auto& x : d) {
      p.push_back(x.x());
      t.push_back(x.y());
    }
    w = {medianOf(p), medianOf(t)};
  } else {
    // Each frame's own offset is a candidate (the model has two parameters and one frame fixes
    // both); the candidate with the least median squared residual wins. Frames are spread
    // evenly when there are many, so the cost stays at 400 candidates.
    const size_t n = d.size();
    const size_t stride = std::max<size_t>(1, n / 400);
    double best = 1e300;
    std::vector<double> r2(n);
    for (size_t c = 0; c < n; c += stride) {
      for (size_t i = 0; i < n; ++i) r2[i] = (d[i] - d[c]).squaredNorm();
      const double med = medianOf(r2);
      if (med < best) {
        best = med;
        w = d[c];
      }
    }
    // Rousseeuw's reweighting: least squares over the frames within 2.5 robust sigmas.
    const double sigma = 1.4826 * (1.0 + 5.0 / std::max<double>(1.0, double(n) - 2.0)) * std::sqrt(best);
    const double limit = std::max(2.5 * sigma, 1e-9);
    std::vector<Eigen::Vector2d> kept;
    for (const auto& x : d)
      if ((x - w).norm() <= limit) kept.push_back(x);
    if (!kept.empty()) w = meanOf(kept);
    b.inliers = static_cast<int>(kept.size());
  }
  b.pan = w.x();
  b.tilt = w.y();
  return b;
}

Eigen::Vector3d correctGaze(const Eigen::Vector3d& measured_in_head, const GazeBias& bias) {
  const Eigen::Vector2d g = panTiltFromDirection(measured_in_head);
  return directionFromPanTilt(g.x() + bias.pan, g.y() + bias.tilt);
}

Eigen::Vector3d correctGaze(const Pose& head_pose, const Eigen::Vector3d& measured_lab, const GazeBias& bias) {
  return head_pose.linear() * correctGaze(head_pose.linear().transpose() * measured_lab, bias);
}

BiasFrame biasFrame(const Pose& head_pose, const Ray& gaze, const Eigen::Vector3d& target) {
  const Eigen::Matrix3d Rt = head_pose.linear().transpose();
  return {Rt * gaze.direction, Rt * (target - gaze.origin).normalized()};
}

double meanGazeErrorDeg(const std::vector<BiasFrame>& frames, const std::optional<GazeBias>& bias) {
  if (frames.empty()) return 0;
  double sum = 0;
  for (const BiasFrame& f : frames) sum += rad2deg(angleBetween(bias ? correctGaze(f.measured, *bias) : f.measured, f.target));
  return sum / static_cast<double>(frames.size());
}

std::vector<std::pair<std::int64_t, std::int64_t>> speakerWindows(const std::vector<std::int64_t>& onsets,
                                                                  const SpeakerWindowOptions& o) {
  std::vector<std::pair<std::int64_t, std::int64_t>> w;
  for (const std::int64_t t : onsets)
    w.emplace_back(t + static_cast<std::int64_t>(o.start_s * 1e9), t + static_cast<std::int64_t>(o.end_s * 1e9));
  return w;
}

void saveGazeProfile(const std::string& path, const GazeProfile& p) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "# GazeLab gaze calibration profile (seed 001 Eq. 55: corrected = measured + bias, head frame)\n"
                  "[gaze_profile]\nparticipant = %s\nmethod = %s\nbias_pan_deg = %.6f\nbias_tilt_deg = %.6f\nframes = %d\ninliers = %d\n",
                  p.participant.c_str(), p.method.c_str(), rad2deg(p.bias.pan), rad2deg(p.bias.tilt), p.bias.frames, p.bias.inliers);
    out << buf;
    if (!out.flush()) throw FileError({{path, 0, "", "cannot be written"}});
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw FileError({{path, 0, "", "cannot be written: " + ec.message()}});
  }
}

GazeProfile loadGazeProfile(const std::string& path) {
  const KeyValueDocument doc = KeyValueDocument::load(path);
  std::vector<FileIssue> issues;
  const auto sections = doc.sectionsOfType("gaze_profile");
  if (sections.size() != 1) throw FileError({{path, 0, "[gaze_profile]", "must appear exactly once"}});
  SectionReader r(doc, *sections.front(), issues);
  GazeProfile p;
  p.participant = r.text("participant");
  p.method = r.word("method", {"mean", "median", "lmeds", "speaker-mean", "speaker-median", "speaker-lmeds"});
  p.bias.pan = deg2rad(r.number("bias_pan_deg", std::nullopt, -90, 90));
  p.bias.tilt = deg2rad(r.number("bias_tilt_deg", std::nullopt, -90, 90));
  p.bias.frames = r.integer("frames", std::nullopt, 1);
  p.bias.inliers = r.integer("inliers", std::nullopt, 0, p.bias.frames);
  r.finish();
  if (!issues.empty()) throw FileError(issues);
  return p;
}

}  // namespace gazelab
