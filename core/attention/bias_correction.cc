#include "attention/bias_correction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// Rousseeuw's reweighting threshold: 2.5 robust sigmas from the least median of squares `med2`
// of n residuals of a p-parameter model.
double inlierLimit(double med2, size_t n, int p) {
  const double sigma = 1.4826 * (1.0 + 5.0 / std::max(1.0, static_cast<double>(n) - p)) * std::sqrt(med2);
  return std::max(2.5 * sigma, 1e-9);
}

// The spread of one angle: from its 10th to its 90th percentile (most frames may be on one
// target, the robot's face, and the others still span the room).
double spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() * 9 / 10] - v[v.size() / 10];
}

// u = a g + w per angle, least median of squares over candidates from pairs of frames, then
// least squares over the inliers.
GazeBias estimateAffineBias(const std::vector<BiasFrame>& frames) {
  const size_t n = frames.size();
  std::vector<Eigen::Vector2d> g, u;
  for (const BiasFrame& f : frames) {
    const Eigen::Vector2d gi = panTiltFromDirection(f.measured), ui = panTiltFromDirection(f.target);
    g.push_back(gi);
    u.push_back({gi.x() + wrapAngle(ui.x() - gi.x()), ui.y()});  // pan unwrapped next to the measurement
  }
  bool free_gain[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<double> v;
    for (const auto& x : u) v.push_back(x[k]);
    free_gain[k] = n >= 4 && spread(v) >= deg2rad(10.0);
  }
  struct Model {
    Eigen::Vector2d a{1, 1}, w{0, 0};
    Eigen::Vector2d operator()(const Eigen::Vector2d& x) const { return a.cwiseProduct(x) + w; }
  };
  // Candidates: a pair of frames fixes each free angle's line; a fixed angle's offset is the
  // pair's mean. Pairs closer than 10 deg, or giving a gain outside [0.4, 2.5], fix nothing:
  // when most frames look at one target (the robot's face), any line through that cluster has
  // a small median residual, and a pair from within it would set the gain by its noise.
  const double min_apart = deg2rad(10.0);
  std::vector<double> r2(n);
  double best = 1e300;
  Model model;
  const size_t trials = std::min<size_t>(600, n * (n - 1) / 2 + 1);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;  // a fixed sequence: the same frames give the same fit
  auto next = [&]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<size_t>(state % n);
  };
  for (size_t t = 0; t < trials; ++t) {
    const size_t i = next(), j = next();
    if (i == j && n > 1) continue;
    Model m;
    bool ok = true;
    for (int k = 0; k < 2 && ok; ++k) {
      if (free_gain[k]) {
        const double dg = g[j][k] - g[i][k];
        if (std::abs(dg) < min_apart) ok = false;
        else m.a[k] = (u[j][k] - u[i][k]) / dg;
        ok = ok && m.a[k] >= 0.4 && m.a[k] <= 2.5;
      }
      m.w[k] = 0.5 * (u[i][k] + u[j][k] - m.a[k] * (g[i][k] + g[j][k]));
    }
    if (!ok) continue;
    for (size_t f = 0; f < n; ++f) r2[f] = (u[f] - m(g[f])).squaredNorm();
    const double med = medianOf(r2);
    if (med < best) {
      best = med;
      model = m;
    }
  }
  if (best >= 1e300) {  // no pair fixed a model: the offset alone
    for (int k = 0; k < 2; ++k) free_gain[k] = false;
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (size_t f = 0; f < n; ++f) s += u[f] - g[f];
    model.w = s / static_cast<double>(n);
    for (size_t f = 0; f < n; ++f) r2[f] = (u[f] - model(g[f])).squaredNorm();
    best = medianOf(r2);
  }
  const double limit = inlierLimit(best, n, 2 + free_gain[0] + free_gain[1]);
  GazeBias b;
  b.frames = static_cast<int>(n);
  b.inliers = 0;
  Eigen::Vector2d sg = Eigen::Vector2d::Zero(), su = Eigen::Vector2d::Zero(), sgg = Eigen::Vector2d::Zero(), sgu = Eigen::Vector2d::Zero();
  for (size_t f = 0; f < n; ++f) {
    if ((u[f] - model(g[f])).norm() > limit) continue;
    ++b.inliers;
    sg += g[f];
    su += u[f];
    sgg += g[f].cwiseProduct(g[f]);
    sgu += g[f].cwiseProduct(u[f]);
  }
  if (b.inliers > 0) {
    const double m = b.inliers;
    for (int k = 0; k < 2; ++k) {
      const double var = sgg[k] - sg[k] * sg[k] / m;
      if (free_gain[k] && var > 1e-12) model.a[k] = std::clamp((sgu[k] - sg[k] * su[k] / m) / var, 0.4, 2.5);
      model.w[k] = (su[k] - model.a[k] * sg[k]) / m;
    }
  }
  b.gain_pan = model.a.x();
  b.gain_tilt = model.a.y();
  b.pan = model.w.x();
  b.tilt = model.w.y();
  return b;
}

GazeBias estimateConstantBias(const std::vector<BiasFrame>& frames, BiasMethod method);

// How well a method predicts frames it was not fitted on: the frames (in time order) cut into
// five stretches, each held out once, corrected by the method fitted on the others. In each
// held-out stretch every target counts alike (its frames' median angular error; frames whose
// targets lie within 2 deg are one target), so that the one target most frames look at does not
// hide the others; the medians are averaged over targets and stretches. The median, because a
// calibration set may hold frames that look elsewhere.
double heldOutError(const std::vector<BiasFrame>& frames, BiasMethod method) {
  const size_t n = frames.size(), folds = 5;
  double sum = 0;
  int used = 0;
  for (size_t f = 0; f < folds; ++f) {
    const size_t lo = f * n / folds, hi = (f + 1) * n / folds;
    std::vector<BiasFrame> fit;
    for (size_t i = 0; i < n; ++i)
      if (i < lo || i >= hi) fit.push_back(frames[i]);
    if (hi <= lo || fit.size() < 4) continue;
    const GazeBias b = method == BiasMethod::Affine ? estimateAffineBias(fit) : estimateConstantBias(fit, method);
    std::vector<Eigen::Vector3d> targets;
    std::vector<std::vector<double>> errors;
    for (size_t i = lo; i < hi; ++i) {
      size_t g = 0;
      while (g < targets.size() && angleBetween(targets[g], frames[i].target) > deg2rad(2.0)) ++g;
      if (g == targets.size()) {
        targets.push_back(frames[i].target);
        errors.emplace_back();
      }
      errors[g].push_back(angleBetween(correctGaze(frames[i].measured, b), frames[i].target));
    }
    for (const auto& e : errors) {
      sum += medianOf(e);
      ++used;
    }
  }
  return used ? sum / used : 1e300;
}

// The head-to-gaze model (seed 001 Eq. 2) from the frames with a reference: the eyes in the head
// (the target's direction there) against the head's turn from the reference (the reference's
// direction in the head, mirrored), a line per angle fitted as the affine bias is, robust to
// frames that look elsewhere or whose head still lags its gaze. Too few frames: not fitted.
HeadGazeModel estimateHeadGazeModel(const std::vector<BiasFrame>& frames) {
  std::vector<BiasFrame> turns;
  for (const BiasFrame& f : frames) {
    if (!f.reference) continue;
    const Eigen::Vector2d r = panTiltFromDirection(*f.reference);
    turns.push_back({directionFromPanTilt(-r.x(), -r.y()), f.target, std::nullopt});
  }
  HeadGazeModel m;
  if (turns.size() < 20) return m;
  const GazeBias line = estimateAffineBias(turns);
  m.gain_pan = line.gain_pan;
  m.gain_tilt = line.gain_tilt;
  m.pan = line.pan;
  m.tilt = line.tilt;
  m.frames = line.frames;
  m.inliers = line.inliers;
  return m;
}

}  // namespace

const char* biasMethodName(BiasMethod m) {
  switch (m) {
    case BiasMethod::Mean: return "mean";
    case BiasMethod::Median: return "median";
    case BiasMethod::LMedS: return "lmeds";
    case BiasMethod::Affine: return "affine";
  }
  return "?";
}

std::optional<BiasMethod> biasMethodFromName(const std::string& name) {
  for (BiasMethod m : kBiasMethods)
    if (name == biasMethodName(m)) return m;
  return std::nullopt;
}

GazeBias estimateGazeBias(const std::vector<BiasFrame>& frames, BiasMethod method) {
  if (frames.empty()) throw std::invalid_argument("gaze bias: no calibration frames");
  GazeBias b;
  if (method != BiasMethod::Affine) {
    b = estimateConstantBias(frames, method);
  } else {
    // The gains only where they predict held-out stretches of the calibration better than LMedS's
    // constant bias: a set whose other targets are few (most frames on the robot's face) can fit
    // gains that its test frames do not bear out.
    b = estimateAffineBias(frames);
    if (frames.size() >= 20 && (b.gain_pan != 1.0 || b.gain_tilt != 1.0) &&
        heldOutError(frames, BiasMethod::Affine) >= heldOutError(frames, BiasMethod::LMedS))
      b = estimateConstantBias(frames, BiasMethod::LMedS);
  }
  b.head = estimateHeadGazeModel(frames);
  return b;
}

namespace {

GazeBias estimateConstantBias(const std::vector<BiasFrame>& frames, BiasMethod method) {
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
    const double limit = inlierLimit(best, n, 2);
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

}  // namespace

Eigen::Vector3d correctGaze(const Eigen::Vector3d& measured_in_head, const GazeBias& bias) {
  const Eigen::Vector2d g = panTiltFromDirection(measured_in_head);
  return directionFromPanTilt(bias.gain_pan * g.x() + bias.pan, bias.gain_tilt * g.y() + bias.tilt);
}

Eigen::Vector3d correctGaze(const Pose& head_pose, const Eigen::Vector3d& measured_lab, const GazeBias& bias) {
  return head_pose.linear() * correctGaze(head_pose.linear().transpose() * measured_lab, bias);
}

BiasFrame biasFrame(const Pose& head_pose, const Ray& gaze, const Eigen::Vector3d& target, const std::optional<Eigen::Vector3d>& reference) {
  const Eigen::Matrix3d Rt = head_pose.linear().transpose();
  BiasFrame f{Rt * gaze.direction, Rt * (target - gaze.origin).normalized(), std::nullopt};
  if (reference) f.reference = Rt * (*reference - head_pose.translation()).normalized();
  return f;
}

Eigen::Vector3d standInGaze(const Pose& head_pose, const Eigen::Vector3d& reference, const HeadGazeModel& model) {
  if (!model.fitted()) return head_pose.linear().col(0);
  const Eigen::Vector2d r = panTiltFromDirection(head_pose.linear().transpose() * (reference - head_pose.translation()));
  const double limit = deg2rad(40.0);
  const double pan = std::clamp(-model.gain_pan * r.x() + model.pan, -limit, limit);
  const double tilt = std::clamp(-model.gain_tilt * r.y() + model.tilt, -limit, limit);
  return head_pose.linear() * directionFromPanTilt(pan, tilt);
}

double meanGazeErrorDeg(const std::vector<BiasFrame>& frames, const std::optional<GazeBias>& bias) {
  if (frames.empty()) return 0;
  double sum = 0;
  for (const BiasFrame& f : frames) sum += rad2deg(angleBetween(bias ? correctGaze(f.measured, *bias) : f.measured, f.target));
  return sum / static_cast<double>(frames.size());
}

double medianGazeErrorDeg(const std::vector<BiasFrame>& frames, const std::optional<GazeBias>& bias) {
  if (frames.empty()) return 0;
  std::vector<double> e;
  for (const BiasFrame& f : frames) e.push_back(rad2deg(angleBetween(bias ? correctGaze(f.measured, *bias) : f.measured, f.target)));
  std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
  return e[e.size() / 2];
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
                  "# GazeLab gaze calibration profile (seed 001 Eq. 55: corrected = gain * measured + bias, per angle, head frame)\n"
                  "[gaze_profile]\nparticipant = %s\nmethod = %s\nbias_pan_deg = %.6f\nbias_tilt_deg = %.6f\ngain_pan = %.6f\ngain_tilt = %.6f\n"
                  "frames = %d\ninliers = %d\n",
                  p.participant.c_str(), p.method.c_str(), rad2deg(p.bias.pan), rad2deg(p.bias.tilt), p.bias.gain_pan, p.bias.gain_tilt, p.bias.frames,
                  p.bias.inliers);
    out << buf;
    if (p.bias.head.fitted()) {
      // The head-to-gaze model for the samples whose gaze is the head pose's.
      std::snprintf(buf, sizeof buf, "head_gain_pan = %.6f\nhead_gain_tilt = %.6f\nhead_pan_deg = %.6f\nhead_tilt_deg = %.6f\nhead_frames = %d\nhead_inliers = %d\n",
                    p.bias.head.gain_pan, p.bias.head.gain_tilt, rad2deg(p.bias.head.pan), rad2deg(p.bias.head.tilt), p.bias.head.frames,
                    p.bias.head.inliers);
      out << buf;
    }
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
  p.method = r.word("method", {"mean", "median", "lmeds", "affine", "speaker-mean", "speaker-median", "speaker-lmeds", "speaker-affine"});
  p.bias.pan = deg2rad(r.number("bias_pan_deg", std::nullopt, -90, 90));
  p.bias.tilt = deg2rad(r.number("bias_tilt_deg", std::nullopt, -90, 90));
  // Profiles written before the affine method have no gains: theirs is 1.
  p.bias.gain_pan = r.number("gain_pan", 1.0, 0.4, 2.5);
  p.bias.gain_tilt = r.number("gain_tilt", 1.0, 0.4, 2.5);
  p.bias.frames = r.integer("frames", std::nullopt, 1);
  p.bias.inliers = r.integer("inliers", std::nullopt, 0, p.bias.frames);
  // Profiles without a head-to-gaze model leave the head's forward axis standing in as it is;
  // one of its keys asks for all of them.
  const char* head_keys[] = {"head_frames", "head_inliers", "head_gain_pan", "head_gain_tilt", "head_pan_deg", "head_tilt_deg"};
  if (std::any_of(std::begin(head_keys), std::end(head_keys), [&](const char* k) { return r.has(k); })) {
    HeadGazeModel& h = p.bias.head;
    h.frames = r.integer("head_frames", std::nullopt, 1);
    h.inliers = r.integer("head_inliers", std::nullopt, 0, h.frames);
    h.gain_pan = r.number("head_gain_pan", std::nullopt, 0.4, 2.5);
    h.gain_tilt = r.number("head_gain_tilt", std::nullopt, 0.4, 2.5);
    h.pan = deg2rad(r.number("head_pan_deg", std::nullopt, -40, 40));
    h.tilt = deg2rad(r.number("head_tilt_deg", std::nullopt, -40, 40));
  }
  r.finish();
  if (!issues.empty()) throw FileError(issues);
  return p;
}

}  // namespace gazelab
