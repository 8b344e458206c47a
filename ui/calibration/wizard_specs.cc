#include "wizard_specs.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "calibration/calibration_file.h"
#include "calibration/camera_calibration.h"
#include "calibration/focus_table.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/robot_marker.h"
#include "calibration/robot_marker_poses.h"
#include "calibration/stereo_calibration.h"
#include "calibration/view_coverage.h"
#include "calibration/zoom_lens_fit.h"

namespace gazelab {

// The wizards' texts, under one translation context.
class WizardTexts {
  Q_DECLARE_TR_FUNCTIONS(gazelab::WizardTexts)
};

namespace {

std::vector<PlanarView> planar(const std::vector<WizardView>& views, const BoardSpec& board, size_t channel = 0) {
  std::vector<PlanarView> out;
  for (const auto& v : views)
    if (channel < v.corners.size() && !v.corners[channel].empty()) out.push_back({board.objectPoints(), v.corners[channel]});
  return out;
}

CalibrationFileNotes notes(const BoardSpec& board, const std::vector<WizardView>& views) {
  CalibrationFileNotes n;
  n.board = board.sizeText() + ", " + std::to_string(board.square) + " m";
  for (const auto& v : views) n.views.push_back(v.name.toStdString());
  return n;
}

QString cameraText(const QString& label, const CameraModel& m) {
  return QString("%1  fx %2  fy %3  cx %4  cy %5\n%6  k1 %7  k2 %8  p1 %9  p2 %10  k3 %11\n")
      .arg(label, -8)
      .arg(m.fx, 0, 'f', 2)
      .arg(m.fy, 0, 'f', 2)
      .arg(m.cx, 0, 'f', 2)
      .arg(m.cy, 0, 'f', 2)
      .arg("", -8)
      .arg(m.k1, 0, 'f', 4)
      .arg(m.k2, 0, 'f', 4)
      .arg(m.p1, 0, 'f', 5)
      .arg(m.p2, 0, 'f', 5)
      .arg(m.k3, 0, 'f', 4);
}

QString poseText(const QString& label, const Pose& p) {
  const Eigen::AngleAxisd aa(p.linear());
  return QString("%1  %2 deg about (%3 %4 %5), t (%6 %7 %8) m\n")
      .arg(label, -8)
      .arg(rad2deg(aa.angle()), 0, 'f', 3)
      .arg(aa.axis().x(), 0, 'f', 3)
      .arg(aa.axis().y(), 0, 'f', 3)
      .arg(aa.axis().z(), 0, 'f', 3)
      .arg(p.translation().x(), 0, 'f', 4)
      .arg(p.translation().y(), 0, 'f', 4)
      .arg(p.translation().z(), 0, 'f', 4);
}

BoardSpec board9x6(double square) {
  BoardSpec b;
  b.square = square;
  return b;
}

AssistantRequest assistantFor(const BoardSpec& b, AssistantRequest::Facing facing) {
  AssistantRequest r;
  r.facing = facing;
  r.holder.board.cols = b.cols + 1;
  r.holder.board.rows = b.rows + 1;
  r.holder.board.square = b.square;
  return r;
}

// Drives Baxter through the planned poses: move, wait until the arm has settled, look.
class RobotMarkerDriver : public WizardDriver {
 public:
  RobotMarkerDriver(std::vector<MarkerHandPose> poses, int wanted, cv::Size image) : poses_(std::move(poses)), wanted_(wanted), image_(image) {}

  void start(LabRunner&) override { phase_ = Phase::Move; }

  Step step(LabRunner& lab, const LabSnapshot& s, const BoardDetection* fresh) override {
    if (k_ >= poses_.size() || captured_ >= wanted_) {
      if (phase_ != Phase::Done) {
        lab.command([](Robot& r, ActiveHead&) {
          r.moveArm(Arm::Left, kBaxterNeutral, 0.5);
          r.moveArm(Arm::Right, kBaxterNeutral, 0.5);
        });
        phase_ = Phase::Done;
      }
      return Step::Done;
    }
    const MarkerHandPose& p = poses_[k_];
    switch (phase_) {
      case Phase::Move: {
        const Arm other = p.arm == Arm::Left ? Arm::Right : Arm::Left;
        lab.command([p, other](Robot& r, ActiveHead&) {
          r.moveArm(other, kBaxterNeutral, 0.8);
          r.moveArm(p.arm, p.joints, 0.8);
        });
        phase_ = Phase::Settle;
        commanded_at_ = s.sim_time;
        settled_since_ = -1;
        return Step::Wait;
      }
      case Phase::Settle:
        if (s.sim_time - commanded_at_ < 0.3) return Step::Wait;
        if (s.sim_time - commanded_at_ > 20) {  // never settled: skip the pose
          ++k_;
          ++missed_;
          phase_ = Phase::Move;
          return Step::Wait;
        }
        if (s.robot.moving) {
          settled_since_ = -1;
        } else if (settled_since_ < 0) {
          settled_since_ = s.sim_time;
        } else if (s.sim_time - settled_since_ > 0.3) {
          phase_ = Phase::Look;
          look_after_ = s.frame;
        }
        return Step::Wait;
      case Phase::Look:
        if (!fresh || fresh->snapshot.frame <= look_after_) return Step::Wait;
        if (!fresh->corners[0] && ++look_ < kLooks) {
          look_after_ = s.frame;  // look again, wider, on a frame taken from now on
          return Step::Wait;
        }
        look_ = 0;
        arm_ = p.arm;
        ++k_;
        phase_ = Phase::Move;
        ++captured_;  // undone by missed()
        return Step::Capture;
      case Phase::Done:
        return Step::Done;
    }
    return Step::Wait;
  }

  // Where the plan predicts the marker, then twice as wide, then the whole image: the plan's
  // camera and mount are nominal, and a tilted marker is found only in a tight region.
  std::optional<cv::Rect> searchRegion() const override {
    if (k_ >= poses_.size() || look_ + 1 >= kLooks) return std::nullopt;
    return markerSearchRegion(poses_[k_].predicted, image_, 90 << look_);
  }
  void annotate(WizardView& v, const LabSnapshot& s) const override { v.base_from_hand = s.endpoint[static_cast<int>(arm_)]; }
  void missed() override {
    --captured_;
    ++missed_;
  }
  QString status() const override {
    if (phase_ == Phase::Done) return WizardTexts::tr("Pose set done: %1 captured, %2 without the marker in view.").arg(captured_).arg(missed_);
    const char* what = phase_ == Phase::Look ? QT_TRANSLATE_NOOP("gazelab::WizardTexts", "looking for the marker")
                       : phase_ == Phase::Settle ? QT_TRANSLATE_NOOP("gazelab::WizardTexts", "moving")
                                                 : QT_TRANSLATE_NOOP("gazelab::WizardTexts", "next pose");
    return WizardTexts::tr("Pose %1 of %2: %3. %4 captured, %5 without the marker in view.")
        .arg(k_ + 1)
        .arg(poses_.size())
        .arg(WizardTexts::tr(what))
        .arg(captured_)
        .arg(missed_);
  }
  void stop(LabRunner& lab) override {
    lab.command([](Robot& r, ActiveHead&) { r.stop(); });
  }

 private:
  enum class Phase { Move, Settle, Look, Done };
  static constexpr int kLooks = 3;
  std::vector<MarkerHandPose> poses_;
  int wanted_;
  cv::Size image_;
  size_t k_ = 0;
  Phase phase_ = Phase::Move;
  double commanded_at_ = 0, settled_since_ = -1;
  std::int64_t look_after_ = 0;
  int look_ = 0;  // looks at this pose so far
  Arm arm_ = Arm::Right;
  int captured_ = 0, missed_ = 0;
};

// Commands the head towards `target` joint angles (velocity within its limits); true once there,
// with the head stopped.
bool driveHeadTo(LabRunner& lab, const LabSnapshot& s, const std::array<double, 4>& target) {
  std::array<double, 4> v{};
  double worst = 0;
  for (size_t j = 0; j < 4; ++j) {
    const double e = target[j] - s.head.position[j];
    worst = std::max(worst, std::abs(e));
    v[j] = std::clamp(4.0 * e, -1.5, 1.5);
  }
  const bool there = worst <= 0.0005;
  if (there) v = {0, 0, 0, 0};
  lab.command([v](Robot&, ActiveHead& h) { h.commandVelocity(v); });
  return there;
}

// Willson's procedure on the head's left camera, in two passes over the zoom settings. First the
// focus table: at each zoom the assistant holds the board square-on at the table's distance
// and the focus is swept, each image's sharpness measured over the board. Then the calibration
// views: at each zoom, the focus from the table's line, a view whenever the assistant holds the
// board still at a new place.
class ZoomDriver : public WizardDriver {
 public:
  ZoomDriver(const LabConfig& lab, int settings, int per_setting, std::shared_ptr<std::optional<FocusTable>> table)
      : lab_(lab), settings_(settings), per_setting_(per_setting), table_(std::move(table)) {}

  void start(LabRunner&) override { phase_ = Phase::Point; }

  Step step(LabRunner& lab, const LabSnapshot& s, const BoardDetection* fresh) override {
    if (phase_ == Phase::Done) return Step::Done;
    if (phase_ == Phase::Point) {
      // Turned to its left, where the lab is open; the other joints at zero.
      if (!driveHeadTo(lab, s, {1.45, 0, 0, 0})) return Step::Wait;
      setting_ = 0;
      startSweep(lab, s);
      return Step::Wait;
    }
    const double zoom = zoomAt(setting_);
    if (phase_ == Phase::SweepRegion) {
      // The board's outline at the nominal focus, or the image's centre if it is not found.
      const bool found = fresh && fresh->still && fresh->corners[0] && fresh->snapshot.sim_time > phase_from_ + 0.3;
      if (!found && s.sim_time < phase_from_ + 3) return Step::Wait;
      region_ = sweepRegion(s.headImage(0).size(), found ? &*fresh->corners[0] : nullptr);
      sweep_ = {zoom, {}, {}};
      setFocus(lab, s, 0);
      phase_ = Phase::Sweep;
      return Step::Wait;
    }
    if (phase_ == Phase::Sweep) {
      const double focus = sweep_focus_[sweep_.focus.size()];
      if (s.frame <= commanded_frame_ || s.headImage(0).empty() || std::abs(s.head.focus[0] - focus) > 1e-9 || std::abs(s.head.zoom[0] - zoom) > 1e-9)
        return Step::Wait;
      sweep_.focus.push_back(focus);
      sweep_.sharpness.push_back(imageSharpness(s.headImage(0), region_));
      if (sweep_.focus.size() < sweep_focus_.size()) {
        setFocus(lab, s, sweep_.focus.size());
        return Step::Wait;
      }
      sweeps_.push_back(sweep_);
      if (++setting_ < settings_) {
        startSweep(lab, s);
        return Step::Wait;
      }
      try {
        *table_ = fitFocusTable(kDistance, sweeps_);
      } catch (const CalibrationError& e) {
        table_error_ = QString::fromStdString(e.what());  // the nominal focus law stands in
      }
      setting_ = 0;
      startCollect(lab, s);
      return Step::Wait;
    }
    // Collect.
    if (s.sim_time - phase_from_ > 45) {  // the board never showed enough: next setting
      ++skipped_;
      nextCollect(lab, s);
      return Step::Wait;
    }
    if (!fresh || !fresh->still || !fresh->corners[0] || std::abs(fresh->snapshot.head.zoom[0] - zoom) > 1e-9 ||
        fresh->snapshot.sim_time < phase_from_ + 0.2)
      return Step::Wait;
    const ViewPlace place = viewPlace(*fresh->corners[0], board_, channelImage(fresh->snapshot, WizardChannel::HeadLeft).size());
    if (!isNovel(place, places_, 0.05)) return Step::Wait;
    places_.push_back(place);
    if (static_cast<int>(places_.size()) >= per_setting_) nextCollect(lab, s);
    return Step::Capture;
  }

  void annotate(WizardView& v, const LabSnapshot& s) const override {
    v.zoom = s.head.zoom[0];
    v.focus = s.head.focus[0];
  }
  QString status() const override {
    const QString table = *table_ ? WizardTexts::tr("Focus table for %1 m: focus = %2 %3 zoom. ").arg(kDistance, 0, 'f', 2).arg((*table_)->a, 0, 'f', 3)
                                        .arg((*table_)->b, 0, 'f', 3)
                                  : table_error_.isEmpty() ? QString() : WizardTexts::tr("No focus table (%1): the nominal focus law is used. ").arg(table_error_);
    if (phase_ == Phase::Done) return table + WizardTexts::tr("All lens settings done (%1 skipped).").arg(skipped_);
    if (phase_ == Phase::Point) return WizardTexts::tr("Pointing the head to the open side of the lab.");
    if (phase_ == Phase::SweepRegion || phase_ == Phase::Sweep)
      return WizardTexts::tr("Focus sweep %1 of %2 (zoom %3): hold the board square-on, %4 m from the camera.")
          .arg(setting_ + 1).arg(settings_).arg(zoomAt(setting_), 0, 'f', 2).arg(kDistance, 0, 'f', 2);
    return table + WizardTexts::tr("Lens setting %1 of %2 (zoom %3): %4 of %5 views").arg(setting_ + 1).arg(settings_).arg(zoomAt(setting_), 0, 'f', 2)
        .arg(places_.size()).arg(per_setting_);
  }
  void stop(LabRunner& lab) override {
    lab.setAssistant(std::nullopt);
    lab.command([](Robot&, ActiveHead& h) { h.stop(); });
  }

 private:
  static constexpr double kDistance = kFocusTableDistance;
  double zoomAt(int setting) const { return setting / (settings_ - 1.0); }

  static void setLens(LabRunner& lab, double zoom, double focus) {
    lab.command([zoom, focus](Robot&, ActiveHead& h) { h.setZoomFocus(HeadCamera::Left, zoom, focus); });
  }
  void setFocus(LabRunner& lab, const LabSnapshot& s, size_t k) {
    setLens(lab, zoomAt(setting_), sweep_focus_[k]);
    commanded_frame_ = s.frame;
  }
  // The assistant facing the left camera with `holder`'s board; a seed per setting and pass.
  AssistantRequest assistant(const BoardHolderOptions& holder, std::uint64_t seed_base) const {
    AssistantRequest a;
    a.facing = AssistantRequest::Facing::HeadLeft;
    a.seed = seed_base + static_cast<std::uint64_t>(setting_);
    a.holder = holder;
    return a;
  }
  void startSweep(LabRunner& lab, const LabSnapshot& s) {
    const double zoom = zoomAt(setting_), focus = lab_.active_head.focusFor(zoom, kDistance);
    setLens(lab, zoom, focus);
    BoardHolderOptions h;
    h.board = zoomViewHolder(lab_.active_head, zoom, focus).board;  // the zoom calibration's board
    h.near = h.far = kDistance;
    h.spread_x = h.spread_y = 0;
    h.max_tilt_deg = h.max_roll_deg = 0;
    h.hold_s = 1e6;  // still for the whole sweep
    lab.setAssistant(assistant(h, 200));
    phase_ = Phase::SweepRegion;
    phase_from_ = s.sim_time;
  }
  void startCollect(LabRunner& lab, const LabSnapshot& s) {
    const double zoom = zoomAt(setting_);
    const double focus = *table_ ? (*table_)->focusAt(zoom) : lab_.active_head.focusFor(zoom, kDistance);
    setLens(lab, zoom, focus);
    AssistantRequest a = assistant(zoomViewHolder(lab_.active_head, zoom, focus), 100);
    BoardHolderOptions& h = a.holder;
    h.hold_s = 0.7;
    h.move_s = 0.5;
    lab.setAssistant(a);
    places_.clear();
    phase_ = Phase::Collect;
    phase_from_ = s.sim_time;
  }
  void nextCollect(LabRunner& lab, const LabSnapshot& s) {
    if (++setting_ < settings_) {
      startCollect(lab, s);
      return;
    }
    lab.setAssistant(std::nullopt);
    lab.command([](Robot&, ActiveHead& h) { h.stop(); });
    phase_ = Phase::Done;
  }

  enum class Phase { Point, SweepRegion, Sweep, Collect, Done };
  const std::vector<double> sweep_focus_ = focusSweepSettings();  // each sweep's settings
  LabConfig lab_;
  int settings_, per_setting_;
  std::shared_ptr<std::optional<FocusTable>> table_;  // shared with the solve, which saves it
  QString table_error_;
  int setting_ = 0, skipped_ = 0;
  Phase phase_ = Phase::Point;
  double phase_from_ = 0;
  std::int64_t commanded_frame_ = 0;
  cv::Rect region_;
  FocusSweep sweep_;
  std::vector<FocusSweep> sweeps_;
  std::vector<ViewPlace> places_;
  BoardSpec board_ = board9x6(0.02);
};

// Sets the head's pair up (straight ahead, verging on the board's span, wide zoom) and takes a
// view each time the assistant holds the board still at a new place in both cameras.
class StereoDriver : public WizardDriver {
 public:
  StereoDriver(const BoardSpec& board, int wanted, double vergence, double focus)
      : board_(board), wanted_(wanted), vergence_(vergence), focus_(focus) {}
  void start(LabRunner& lab) override {
    lab.command([f = focus_](Robot&, ActiveHead& h) {
      h.setZoomFocus(HeadCamera::Left, 0.1, f);
      h.setZoomFocus(HeadCamera::Right, 0.1, f);
    });
  }
  Step step(LabRunner& lab, const LabSnapshot& s, const BoardDetection* fresh) override {
    if (static_cast<int>(places_.size()) >= wanted_) return Step::Done;
    if (!ready_) {
      ready_ = driveHeadTo(lab, s, {0, 0, vergence_, -vergence_});
      ready_at_ = s.sim_time;
      return Step::Wait;
    }
    if (!fresh || !fresh->still || !fresh->corners[0] || !fresh->corners[1] || fresh->snapshot.sim_time < ready_at_ + 0.3) return Step::Wait;
    const ViewPlace place = viewPlace(*fresh->corners[0], board_, channelImage(fresh->snapshot, WizardChannel::HeadLeft).size());
    if (!isNovel(place, places_, 0.05)) return Step::Wait;
    places_.push_back(place);
    return Step::Capture;
  }
  void annotate(WizardView& v, const LabSnapshot& s) const override {
    v.vergence[0] = s.head.position[2];
    v.vergence[1] = s.head.position[3];
  }
  QString status() const override {
    if (!ready_) return WizardTexts::tr("Setting the head up: straight ahead, verging, wide zoom.");
    return WizardTexts::tr("%1 of %2 views: a view is taken when the board is held still at a new place in both cameras.")
        .arg(places_.size())
        .arg(wanted_);
  }
  void stop(LabRunner& lab) override {
    lab.command([](Robot&, ActiveHead& h) { h.stop(); });
  }

 private:
  BoardSpec board_;
  int wanted_;
  double vergence_, focus_;
  bool ready_ = false;
  double ready_at_ = 0;
  std::vector<ViewPlace> places_;
};

}  // namespace

cv::Mat channelImage(const LabSnapshot& s, WizardChannel c) {
  switch (c) {
    case WizardChannel::KinectColor: return s.color_raw;
    case WizardChannel::KinectIr: return s.ir_raw;
    case WizardChannel::HeadLeft: return s.headImage(0);
    case WizardChannel::HeadRight: return s.headImage(1);
  }
  return {};
}

QString channelName(WizardChannel c) {
  switch (c) {
    case WizardChannel::KinectColor: return WizardTexts::tr("Kinect colour");
    case WizardChannel::KinectIr: return WizardTexts::tr("Kinect IR");
    case WizardChannel::HeadLeft: return WizardTexts::tr("Active head, left camera");
    case WizardChannel::HeadRight: return WizardTexts::tr("Active head, right camera");
  }
  return {};
}

WizardSpec cameraWizard(const LabConfig&, WizardChannel camera) {
  WizardSpec spec;
  const bool kinect = camera == WizardChannel::KinectColor;
  spec.title = WizardTexts::tr("Camera intrinsics: %1").arg(channelName(camera));
  spec.instructions = WizardTexts::tr("Hold the 9x6 board (40 mm squares) in front of the camera: near and far, in every part of the image, "
                         "tilted left, right, up and down. Press Space to capture a view when the corners are drawn. "
                         "Every fifth view is held out of the fit to check it.");
  spec.channels = {camera};
  spec.board = board9x6(0.04);
  spec.min_views = 12;
  spec.assistant = assistantFor(spec.board, kinect                              ? AssistantRequest::Facing::Kinect
                                            : camera == WizardChannel::HeadLeft ? AssistantRequest::Facing::HeadLeft
                                                                                : AssistantRequest::Facing::HeadRight);
  spec.default_file = kinect ? "kinect_color.yaml" : camera == WizardChannel::HeadLeft ? "head_left.yaml" : "head_right.yaml";
  const BoardSpec board = spec.board;
  spec.solve = [board](const std::vector<WizardView>& fit, const std::vector<WizardView>& held, const SolveProgress& progress) {
    CameraCalibrationOptions o;
    o.progress = [&](int iteration, double cost) {
      return progress(-1, WizardTexts::tr("Iteration %1, cost %2").arg(iteration).arg(cost, 0, 'g', 5));
    };
    const CameraCalibration c = calibrateCamera(planar(fit, board), fit.front().images[0].size(), o);
    WizardSolution s;
    s.errors = c.per_view_rms;
    const auto held_views = planar(held, board);
    if (!held_views.empty()) s.held_out_rms = heldOutRms(c.camera, held_views);
    s.summary = WizardTexts::tr("RMS %1 px over %2 views\n\n").arg(c.rms, 0, 'f', 4).arg(fit.size()) + cameraText(WizardTexts::tr("camera"), c.camera) +
                WizardTexts::tr("\none sigma: fx %1, fy %2, cx %3, cy %4 px")
                    .arg(c.stddev[0], 0, 'f', 3)
                    .arg(c.stddev[1], 0, 'f', 3)
                    .arg(c.stddev[2], 0, 'f', 3)
                    .arg(c.stddev[3], 0, 'f', 3);
    const CalibrationFileNotes n = notes(board, fit);
    s.save = [c, n](const std::string& path) { saveCameraCalibration(path, c, n); };
    return s;
  };
  return spec;
}

WizardSpec rgbdWizard(const LabConfig& lab) {
  WizardSpec spec;
  spec.title = WizardTexts::tr("Kinect colour and depth (RGB-D)");
  spec.instructions = WizardTexts::tr("Hold the board in front of the Kinect at 0.5-1 m, tilted in every direction, so that the depth "
                         "camera sees its plane. Press Space to capture: the colour image, the raw disparity and the IR image "
                         "(projector covered) are taken together.");
  spec.channels = {WizardChannel::KinectColor, WizardChannel::KinectIr};
  spec.optional_channel = {false, true};
  spec.board = board9x6(0.04);
  spec.min_views = 15;
  spec.ir = true;
  spec.assistant = assistantFor(spec.board, AssistantRequest::Facing::Kinect);
  spec.default_file = "kinect_rgbd.yaml";
  spec.lab_key = "rgbd";
  const BoardSpec board = spec.board;
  RgbdCalibrationOptions factory;
  factory.depth_start = lab.kinect.depth;
  factory.depth_to_color_start = poseFromXyzRpy(lab.kinect.depth_to_color_translation, {0, 0, 0});
  factory.disparity_start = lab.kinect.disparity;
  spec.solve = [board, factory](const std::vector<WizardView>& fit, const std::vector<WizardView>& held, const SolveProgress& progress) {
    std::vector<RgbdView> views;
    for (const auto& v : fit) {
      RgbdView r;
      r.color = {board.objectPoints(), v.corners[0]};
      r.disparity = v.disparity;
      if (v.corners.size() > 1 && !v.corners[1].empty()) r.ir = {board.objectPoints(), v.corners[1]};
      views.push_back(std::move(r));
    }
    RgbdCalibrationOptions o = factory;
    o.progress = [&](int round, double cost) {
      return progress(static_cast<double>(round) / o.max_rounds, WizardTexts::tr("Round %1 (at most %2), cost %3").arg(round).arg(o.max_rounds).arg(cost, 0, 'g', 5));
    };
    const RgbdCalibration r = calibrateRgbd(views, fit.front().images[0].size(), o);
    WizardSolution s;
    const auto held_views = planar(held, board);
    if (!held_views.empty()) s.held_out_rms = heldOutRms(r.color, held_views);
    s.summary = WizardTexts::tr("colour RMS %1 px, IR RMS %2 px over %3 views\n\n").arg(r.color_rms, 0, 'f', 4).arg(r.ir_rms, 0, 'f', 4).arg(fit.size()) +
                cameraText(WizardTexts::tr("colour"), r.color) + cameraText(WizardTexts::tr("depth"), r.depth) + poseText(WizardTexts::tr("c<-d"), r.depth_to_color) +
                WizardTexts::tr("\ndisparity: c0 %1  c1 %2  alpha1 %3\nresidual %4 with Ddelta, %5 without (disparity units)")
                    .arg(r.disparity.c0, 0, 'f', 5)
                    .arg(r.disparity.c1, 0, 'g', 6)
                    .arg(r.disparity.alpha1, 0, 'g', 4)
                    .arg(r.disparity_rms, 0, 'f', 3)
                    .arg(r.disparity_rms_before, 0, 'f', 3);
    // Per view: the colour corners' error under the fitted colour camera.
    for (const auto& v : fit) s.errors.push_back(heldOutRms(r.color, {PlanarView{board.objectPoints(), v.corners[0]}}));
    const CalibrationFileNotes n = notes(board, fit);
    s.save = [r, n](const std::string& path) { saveRgbdCalibration(path, r, n); };
    return s;
  };
  return spec;
}

WizardSpec robotMarkerWizard(const LabConfig& lab, const CameraModel& camera) {
  WizardSpec spec;
  spec.title = WizardTexts::tr("Robot–camera (marker on Baxter's hand)");
  spec.instructions = WizardTexts::tr("Baxter moves its hands through a pose set planned in front of the Kinect; at each pose the marker "
                         "(3x3 corners, 15 mm squares) is found and the hand's pose read. Keep clear of the arms. "
                         "Every fifth pose is held out of the fit.");
  spec.channels = {WizardChannel::KinectColor};
  BoardSpec marker;
  marker.cols = marker.rows = 3;
  marker.square = 0.015;
  spec.board = marker;
  spec.min_views = 12;
  spec.show_coverage = false;
  spec.default_file = "robot_marker.yaml";
  spec.lab_key = "robot_marker";
  const Pose camera_nominal = cameraLookAt(lab.kinect.position, lab.kinect.look_at);
  const Pose mount = poseFromXyzRpy(lab.hand_marker_offset, lab.hand_marker_rpy);
  const std::string urdf = robotUrdfPath(lab);
  auto kinematics = std::make_shared<BaxterKinematics>(urdf);
  spec.driver = [kinematics, camera, camera_nominal, mount] {
    MarkerPosePlanOptions plan;
    plan.count = 30;
    return std::unique_ptr<WizardDriver>(new RobotMarkerDriver(planMarkerPoses(*kinematics, camera, camera_nominal, mount, plan), 20,
                                                               {camera.width, camera.height}));
  };
  spec.solve = [marker, camera](const std::vector<WizardView>& fit, const std::vector<WizardView>& held, const SolveProgress& progress) {
    progress(-1, WizardTexts::tr("Fitting the robot's base and the marker's mount…"));
    std::vector<RobotMarkerSample> samples;
    for (const auto& v : fit) samples.push_back({v.base_from_hand, v.corners[0]});
    const RobotMarkerCalibration r = calibrateRobotMarker(camera, marker, samples);
    WizardSolution s;
    s.errors = r.per_sample_rms;
    // Held out: where the fit puts the marker's centre against where it was seen.
    double sum = 0;
    int n = 0;
    for (const auto& v : held) {
      cv::Point2f seen(0, 0);
      for (const auto& c : v.corners[0]) seen += c;
      seen *= 1.0f / static_cast<float>(v.corners[0].size());
      if (const auto px = camera.project(r.camera_from_base * (v.base_from_hand * r.marker_centre_in_hand))) {
        sum += (px->x() - seen.x) * (px->x() - seen.x) + (px->y() - seen.y) * (px->y() - seen.y);
        ++n;
      }
    }
    if (n > 0) {
      s.held_out_rms = std::sqrt(sum / n);
      s.held_out = WizardTexts::tr("Held-out check: the marker's centre lands %1 px from where it was seen, over %2 poses kept out of the fit.")
                       .arg(s.held_out_rms, 0, 'f', 3)
                       .arg(n);
    }
    s.summary = WizardTexts::tr("RMS %1 px over %2 poses (closed form on the centres: %3 mm)\n\n").arg(r.rms, 0, 'f', 4).arg(fit.size()).arg(1e3 * r.closed_form_position_rms, 0, 'f', 2) +
                poseText(WizardTexts::tr("cam<-base"), r.camera_from_base) + poseText(WizardTexts::tr("hand<-mk"), r.hand_from_marker);
    const CalibrationFileNotes nt = notes(marker, fit);
    s.save = [r, nt](const std::string& path) { saveRobotMarkerCalibration(path, r, nt); };
    return s;
  };
  return spec;
}

WizardSpec zoomWizard(const LabConfig& lab, int settings, int views_per_setting) {
  WizardSpec spec;
  spec.title = WizardTexts::tr("Active head zoom-lens tables");
  spec.instructions = WizardTexts::tr("The head turns to the open side of the lab and steps its left camera's zoom through %1 settings "
                         "twice. First the focus table: at each zoom, hold the board (9x6, 20 mm squares) square-on and still, "
                         "1.2 m from the camera, while the focus is swept. Then, at each zoom with the table's focus, hold the "
                         "board still at %2 places. Each setting is calibrated, then every intrinsic is fitted to Eq. 1.")
                         .arg(settings)
                         .arg(views_per_setting);
  spec.channels = {WizardChannel::HeadLeft};
  spec.board = board9x6(0.02);
  spec.min_views = 7 * 3;
  spec.hold_out_every = 0;
  spec.show_coverage = false;
  spec.default_file = "head_left_zoom.yaml";
  spec.lab_key = "zoom_left";
  auto measured_table = std::make_shared<std::optional<FocusTable>>();  // the driver's sweeps, saved by the solve
  spec.driver = [lab, settings, views_per_setting, measured_table] {
    return std::unique_ptr<WizardDriver>(new ZoomDriver(lab, settings, views_per_setting, measured_table));
  };
  const BoardSpec board = spec.board;
  spec.solve = [board, measured_table](const std::vector<WizardView>& fit, const std::vector<WizardView>&, const SolveProgress& progress) {
    std::map<std::pair<double, double>, std::vector<WizardView>> by_setting;
    for (const auto& v : fit) by_setting[{v.zoom, v.focus}].push_back(v);
    std::vector<ZoomCalibrationSample> samples;
    WizardSolution s;
    QString table;
    int k = 0;
    for (const auto& [setting, views] : by_setting) {
      if (!progress(static_cast<double>(k++) / (by_setting.size() + 1), WizardTexts::tr("Calibrating zoom %1").arg(setting.first, 0, 'f', 2)))
        throw CalibrationError("stopped");
      CameraCalibration c;
      try {
        CameraCalibrationOptions options;
        options.zero_tangential_distortion = true;  // Eq. 1's lens model: radial distortion only
        c = calibrateCamera(planar(views, board), views.front().images[0].size(), options);
      } catch (const CalibrationError& e) {
        throw CalibrationError("zoom " + std::to_string(setting.first) + ": " + e.what());
      }
      samples.push_back({setting.first, setting.second, c.camera});
      s.errors.insert(s.errors.end(), c.per_view_rms.begin(), c.per_view_rms.end());
      table += QString("zoom %1 focus %2  %3 views  RMS %4  fx %5\n")
                   .arg(setting.first, 0, 'f', 2)
                   .arg(setting.second, 0, 'f', 2)
                   .arg(views.size())
                   .arg(c.rms, 0, 'f', 3)
                   .arg(c.camera.fx, 0, 'f', 1);
    }
    const ZoomLensFit f = fitZoomLens(samples);
    s.summary = table + WizardTexts::tr("\nEq. 1 fit: rank %1, residual fx %2 px, ox %3 px, oy %4 px").arg(f.rank).arg(f.residual_rms[0], 0, 'f', 3)
                            .arg(f.residual_rms[2], 0, 'f', 3).arg(f.residual_rms[3], 0, 'f', 3);
    s.held_out = WizardTexts::tr("Held-out check: leaving each setting out, fx is predicted within %1% (worst).").arg(100 * f.leave_one_out_fx_max, 0, 'f', 2);
    s.held_out_rms = f.leave_one_out_fx_max;
    const std::optional<FocusTable> focus_table = *measured_table;
    if (focus_table)
      s.summary = WizardTexts::tr("Focus table for %1 m: focus = %2 %3 zoom, %4 RMS about the line.\n").arg(focus_table->distance, 0, 'f', 2)
                      .arg(focus_table->a, 0, 'f', 4).arg(focus_table->b, 0, 'f', 4).arg(focus_table->residual_rms, 0, 'f', 4) + s.summary;
    s.save = [f, samples, focus_table](const std::string& path) { saveZoomLensFit(path, f, samples, focus_table); };
    return s;
  };
  return spec;
}

WizardSpec stereoWizard(const LabConfig& lab, int views) {
  WizardSpec spec;
  spec.title = WizardTexts::tr("Active head stereo pair");
  spec.instructions = WizardTexts::tr("The head looks straight ahead with its cameras verging and zoomed out. Hold the board (9x6, "
                                      "40 mm squares) 0.7-2 m in front of it, above the table, still at one place after another: a "
                                      "view is taken when both cameras see it. Every fifth view is held out of the fit.");
  spec.channels = {WizardChannel::HeadLeft, WizardChannel::HeadRight};
  spec.board = board9x6(0.04);
  spec.min_views = 12;
  spec.default_file = "head_stereo.yaml";
  spec.lab_key = "stereo";
  AssistantRequest a = assistantFor(spec.board, AssistantRequest::Facing::HeadPair);
  a.holder.near = 0.7;
  a.holder.far = 2.0;
  a.holder.spread_x = 0.18;
  a.holder.spread_y = 0.1;
  a.holder.offset_y = -0.15;  // above the table
  a.holder.max_tilt_deg = 35;
  a.holder.hold_s = 0.8;
  a.holder.move_s = 0.6;
  spec.assistant = a;
  const BoardSpec board = spec.board;
  const double focus = lab.active_head.focusFor(0.1, 1.2);  // the nominal focus for the boards' span
  spec.driver = [board, views, focus] { return std::unique_ptr<WizardDriver>(new StereoDriver(board, views, kStereoVergence, focus)); };
  spec.solve = [board](const std::vector<WizardView>& fit, const std::vector<WizardView>& held, const SolveProgress& progress) {
    progress(-1, WizardTexts::tr("Calibrating each camera, then the pair…"));
    const std::vector<PlanarView> left = planar(fit, board, 0), right = planar(fit, board, 1);
    const cv::Size size = fit.front().images[0].size();
    const CameraModel l = calibrateCamera(left, size).camera, r = calibrateCamera(right, size).camera;
    StereoCalibrationOptions o;
    o.progress = [&](int iteration, double cost) {
      return progress(-1, WizardTexts::tr("Iteration %1, cost %2").arg(iteration).arg(cost, 0, 'g', 5));
    };
    StereoCalibration st = calibrateStereo(left, right, l, r, o);
    // The joints held still through the capture: their mean is the reference of Eq. 3-5.
    std::array<double, 2> vergence = {0, 0};
    for (const WizardView& v : fit)
      for (int k = 0; k < 2; ++k) vergence[static_cast<size_t>(k)] += v.vergence[k] / static_cast<double>(fit.size());
    st.vergence_reference = vergence;
    WizardSolution s;
    s.errors = st.per_view_rms;
    const auto hl = planar(held, board, 0), hr = planar(held, board, 1);
    if (!hl.empty()) {
      const double a = heldOutRms(st.left_camera, hl), b = heldOutRms(st.right_camera, hr);
      s.held_out_rms = std::sqrt(0.5 * (a * a + b * b));
    }
    s.summary = WizardTexts::tr("RMS %1 px over %2 pairs\n\n").arg(st.rms, 0, 'f', 4).arg(fit.size()) + cameraText(WizardTexts::tr("left"), st.left_camera) +
                cameraText(WizardTexts::tr("right"), st.right_camera) + poseText(WizardTexts::tr("r<-l"), st.right_from_left) +
                WizardTexts::tr("\nbaseline %1 mm; one sigma %2 deg, %3 mm")
                    .arg(1e3 * st.right_from_left.translation().norm(), 0, 'f', 2)
                    .arg(st.rotation_sd_deg, 0, 'f', 4)
                    .arg(1e3 * st.translation_sd_m, 0, 'f', 3) +
                WizardTexts::tr("\nvergence joints %1, %2 deg (the reference of Atienza & Zelinsky Eq. 3-5)")
                    .arg(rad2deg(vergence[0]), 0, 'f', 3)
                    .arg(rad2deg(vergence[1]), 0, 'f', 3);
    const CalibrationFileNotes n = notes(board, fit);
    s.save = [st, n](const std::string& path) { saveStereoCalibration(path, st, n); };
    return s;
  };
  return spec;
}

}  // namespace gazelab
