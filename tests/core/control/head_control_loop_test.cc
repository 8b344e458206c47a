#include "control/head_control_loop.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "devices/camera.h"
#include "devices/head_limits.h"
#include "devices/rgbd_camera.h"
#include "lab/lab.h"
#include "sim/sim_lab.h"
#include "sim/walking_run.h"

namespace gazelab {
namespace {

// The live pipeline's cycle on a simulated lab: a Kinect frame each period, the head's two
// images every second one, one control cycle after each; `each` sees every cycle (with the
// head's state it was computed from) and may change the world before the next.
struct ControlRun {
  Lab lab;
  HeadControlLoop loop;
  std::vector<DeviceEvent> events;
  explicit ControlRun(std::uint64_t seed, const LabConfig& config = LabConfig::load(defaultLabFilePath()))
      : lab(config, seed), loop(lab.config(), lab.calibrations()) {}

  void run(double seconds, const std::function<void(double t, const ActiveHeadState& before, const HeadControlCycle&)>& each = {},
           bool frames = true, const std::function<void(double t)>& before_advance = {}) {
    const double period = 1.0 / lab.config().kinect.frame_rate;
    const int n = static_cast<int>(std::lround(seconds / period));
    ActiveHead& head = *lab.activeHead();
    for (int i = 0; i < n; ++i) {
      if (before_advance) before_advance(toSeconds(lab.now()));
      lab.advance(period);
      std::optional<RgbdFrame> kinect;
      std::optional<ImageFrame> left, right;
      if (frames) {
        kinect = lab.kinect()->grab();
        if (frame_ % 2 == 0) {
          left = head.camera(HeadCamera::Left)->grab();
          right = head.camera(HeadCamera::Right)->grab();
        }
      }
      ++frame_;
      const ActiveHeadState before = head.state();
      loop.cycle(head, lab.now(), kinect ? &*kinect : nullptr, left ? &*left : nullptr, right ? &*right : nullptr);
      for (DeviceEvent& e : loop.takeEvents()) events.push_back(std::move(e));
      for (const HeadControlCycle& c : loop.takeCycles())
        if (each) each(toSeconds(lab.now()), before, c);
    }
  }
  // How far (px) the participant's eyes lie from camera k's centre, from the simulator's truth.
  double offCentre(int k) {
    SimLab& sim = *lab.sim();
    const CameraModel cam = sim.activeHeadCameraModel(k);
    const auto px = cam.project(sim.activeHeadCameraPose(k).inverse() * sim.participantState().cyclopeanEye(sim.participantTraits()));
    return px ? std::hypot(px->x() - cam.cx, px->y() - cam.cy) : 1e9;
  }
  int frame_ = 0;
};

std::vector<DeviceEvent> ofKind(const std::vector<DeviceEvent>& events, const std::string& kind) {
  std::vector<DeviceEvent> out;
  for (const DeviceEvent& e : events)
    if (e.kind == kind) out.push_back(e);
  return out;
}

// Every command the loop sent keeps the head's limits: speed, one acceleration step from the
// last command, and room to brake before each joint's range ends.
void expectWithinLimits(const ActiveHeadConfig& hc, const ActiveHeadState& before, const HeadControlCycle& c, std::array<double, 4>& last, double dt) {
  const auto limits = headJointLimits(hc);
  for (size_t j = 0; j < 4; ++j) {
    const double v = c.velocity[j];
    EXPECT_LE(std::abs(v), hc.max_velocity + 1e-12);
    EXPECT_LE(std::abs(v - last[j]), hc.max_acceleration * dt + 1e-9) << "joint " << j;
    const double room = v > 0 ? limits[j].y() - before.position[j] : before.position[j] - limits[j].x();
    EXPECT_LE(v * v, 2 * hc.max_acceleration * std::max(room, 0.0) + 1e-9) << "joint " << j;
  }
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_GE(c.zoom[k], 0.0);
    EXPECT_LE(c.zoom[k], 1.0);
    EXPECT_GE(c.focus[k], 0.0);
    EXPECT_LE(c.focus[k], 1.0);
  }
  last = c.velocity;
}

// A card before the eyes for 0.5 s: the tracker loses the face's eyes and the skin-colour
// follower takes the head within 60 ms and one frame; when the card goes, the tracker takes it
// back. Both hand-overs are events with their times; the tracker keeps the eyes within 10% of
// the image's width of both cameras' centres, the skin follower within the image's middle half;
// every command keeps the head's limits.
TEST(HeadControlLoop, AnOcclusionOfTheEyesHandsControlToTheSkinFollowerAndBack) {
  ControlRun r(11);
  const ActiveHeadConfig& hc = r.lab.config().active_head;
  std::array<double, 4> last{};
  double last_t = 0;
  int cycles = 0, tracker = 0, centred = 0, looked = 0;
  double worst_skin = 0;  // px, the farthest the eyes went from a camera's centre under the skin follower
  auto check = [&](double t, const ActiveHeadState& before, const HeadControlCycle& c) {
    expectWithinLimits(hc, before, c, last, t - last_t);
    last_t = t;
    ++cycles;
    if (c.controller == HeadController::Tracker) ++tracker;
    const double off = std::max(r.offCentre(0), r.offCentre(1));
    if (c.controller == HeadController::SkinFollower) worst_skin = std::max(worst_skin, off);
    if (t > 2.0 && c.controller == HeadController::Tracker) {  // after the head has found the face
      ++looked;
      if (off < 0.1 * hc.width) ++centred;

    }
  };
  r.run(3.0, check);
  ASSERT_EQ(r.loop.controller(), HeadController::Tracker) << "the tracker drives the head on a seated participant";
  const double covered = toSeconds(r.lab.now());
  r.lab.sim()->setEyesCovered(true);
  r.run(0.5, check);
  r.lab.sim()->setEyesCovered(false);
  const double uncovered = toSeconds(r.lab.now());
  r.run(1.5, check);
  std::printf("%d cycles, the tracker in control on %d; the eyes within 10%% of both cameras' centres on %d of its %d after 2 s; "
              "under the skin follower at most %.0f px off\n", cycles, tracker, centred, looked, worst_skin);
  for (const DeviceEvent& e : ofKind(r.events, "control_handover")) std::printf("  %.3f s  %s\n", toSeconds(e.stamp), e.detail.c_str());

  const double frame = 1.0 / r.lab.config().kinect.frame_rate;
  std::optional<double> to_skin, back;
  for (const DeviceEvent& e : ofKind(r.events, "control_handover")) {
    const double t = toSeconds(e.stamp);
    if (!to_skin && t >= covered && e.detail.rfind("tracker -> skin follower", 0) == 0) to_skin = t;
    if (to_skin && !back && t > *to_skin && e.detail.rfind("skin follower -> tracker", 0) == 0) back = t;
  }
  ASSERT_TRUE(to_skin) << "no hand-over to the skin follower";
  EXPECT_LE(*to_skin - covered, 0.060 + frame + 1e-6);
  ASSERT_TRUE(back) << "no hand-over back to the tracker";
  EXPECT_GE(*back, uncovered - 1e-6) << "the tracker came back while the card was up";
  EXPECT_LE(*back - uncovered, 0.5);
  EXPECT_EQ(r.loop.controller(), HeadController::Tracker);
  EXPECT_GE(centred, 0.95 * looked);
  // The skin follower aims at the skin patch's eyes' level, which the card moves: the eyes stay
  // within the middle half of the image.
  EXPECT_LT(worst_skin, 0.25 * hc.width);
}

// No frame for 100 ms: the head halts (zero velocity, one event), and moves again with the
// next frame. A latched head gets no command at all until the operator re-arms it.
TEST(HeadControlLoop, TheWatchdogHaltsTheHeadAndALatchedHeadGetsNoCommands) {
  ControlRun r(12);
  r.run(1.5);
  ActiveHead& head = *r.lab.activeHead();
  std::vector<HeadControlCycle> blind;
  r.run(0.3, [&](double, const ActiveHeadState&, const HeadControlCycle& c) { blind.push_back(c); }, false);
  ASSERT_EQ(ofKind(r.events, "head_watchdog").size(), 1u);
  EXPECT_NE(ofKind(r.events, "head_watchdog")[0].detail.find("the head halts"), std::string::npos);
  int halted = 0;
  for (const HeadControlCycle& c : blind) {
    if (!c.halted) continue;
    ++halted;
    for (double v : c.velocity) EXPECT_LE(std::abs(v), std::abs(blind.front().velocity[0]) + 3.0);  // braking, not speeding up
  }
  EXPECT_GE(halted, 5);
  ASSERT_TRUE(blind.back().halted);
  for (double v : blind.back().velocity) EXPECT_EQ(v, 0.0) << "at rest after 0.3 s at the acceleration limit";
  r.run(0.2);
  ASSERT_EQ(ofKind(r.events, "head_watchdog").size(), 2u);
  EXPECT_NE(ofKind(r.events, "head_watchdog")[1].detail.find("frames again"), std::string::npos);

  head.stop();
  std::vector<HeadControlCycle> held;
  const ActiveHeadState at_stop = head.state();
  r.run(0.5, [&](double, const ActiveHeadState&, const HeadControlCycle& c) { held.push_back(c); });
  for (const HeadControlCycle& c : held) {
    EXPECT_TRUE(c.latched);
    for (double v : c.velocity) EXPECT_EQ(v, 0.0);
  }
  const ActiveHeadState after = head.state();
  for (size_t j = 0; j < 4; ++j) EXPECT_NEAR(after.position[j], at_stop.position[j], 0.3 * 0.3) << "it only braked";
  EXPECT_EQ(head.rearm(), "");
  r.run(0.2);
  EXPECT_FALSE(r.loop.lastCycle()->latched);
}

// Atienza & Zelinsky's Fig. 9 run (sim/walking_run.h): a person steps in to 0.5 m from the head,
// back to 3 m and in again, turns to the screen and back, and sits down. The eyes stay within
// 10% of the image's width of each camera's centre on at least 95% of the frames; the zoom and
// the vergence follow the distance (zoomed in and verged less at 3 m than at 0.5 m). In the
// seed's table mode too, where the zoom rests only on its five positions.
class Fig9 : public ::testing::TestWithParam<const char*> {};

TEST_P(Fig9, FollowsAPersonWalkingToAndFromTheHead) {
  LabConfig lab = WalkingRun::lab(LabConfig::load(defaultLabFilePath()));
  lab.head_control.zoom_mode = GetParam();
  const bool table = lab.head_control.zoom_mode == "table";
  int zoom_resting = 0, zoom_on_table = 0;
  double last_zoom = -1;
  ControlRun r(21, lab);
  WalkingRun walk(lab);
  const ActiveHeadConfig& hc = lab.active_head;
  struct Phase {
    int frames = 0, centred = 0, tracker = 0;
    double distance = 0, zoom = 0, vergence = 0, worst = 0;
  };
  std::map<std::string, Phase> phases;
  std::vector<std::string> order;
  int frames = 0, centred = 0;
  std::array<double, 4> last{};
  double last_t = 0;
  r.run(walk.seconds(), [&](double t, const ActiveHeadState& before, const HeadControlCycle& c) {
        expectWithinLimits(hc, before, c, last, t - last_t);
        last_t = t;
        const std::string name = walk.phase(t);
        if (!phases.count(name)) order.push_back(name);
        Phase& p = phases[name];
        const double off = std::max(r.offCentre(0), r.offCentre(1));
        const bool in = off < 0.1 * hc.width;
        ++p.frames;
        p.centred += in;
        p.tracker += c.controller == HeadController::Tracker;
        p.worst = std::max(p.worst, off);
        const SimLab& sim = *r.lab.sim();
        p.distance += (sim.participantState().cyclopeanEye(sim.participantTraits()) - hc.position).norm();
        p.zoom += c.zoom[0];
        if (c.zoom[0] == last_zoom) {
          ++zoom_resting;
          zoom_on_table += std::count(lab.head_control.zoom_positions.begin(), lab.head_control.zoom_positions.end(), c.zoom[0]) > 0;
        }
        last_zoom = c.zoom[0];
        p.vergence += before.position[3] - before.position[2];
        if (t > 1.0) {  // after the head has found the face
          ++frames;
          centred += in;
        }
      }, true, [&](double t) { walk.apply(*r.lab.sim(), t); });
  std::printf("%-24s %6s %8s %8s %6s %10s %11s\n", "phase", "frames", "centred", "tracker", "zoom", "vergence", "distance");
  for (const std::string& name : order) {
    const Phase& p = phases[name];
    std::printf("%-24s %6d %7.0f%% %7.0f%% %6.2f %7.3f rad %9.2f m  (at most %.0f px off)\n", name.c_str(), p.frames, 100.0 * p.centred / p.frames,
                100.0 * p.tracker / p.frames, p.zoom / p.frames, p.vergence / p.frames, p.distance / p.frames, p.worst);
  }
  std::printf("the eyes within 10%% of both cameras' centres on %d of %d frames (%.1f%%)\n", centred, frames, 100.0 * centred / frames);
  for (const DeviceEvent& e : ofKind(r.events, "control_handover")) std::printf("  %.3f s  %s\n", toSeconds(e.stamp), e.detail.c_str());
  EXPECT_GE(centred, 0.95 * frames);
  const Phase& near = phases["stepping in to 0.5 m"];
  const Phase& far = phases["stepping back to 3 m"];
  EXPECT_GT(far.zoom / far.frames, near.zoom / near.frames);
  EXPECT_LT(far.vergence / far.frames, near.vergence / near.frames);
  std::printf("%s zoom: at rest on %d cycles, %d of them on a table position\n", GetParam(), zoom_resting, zoom_on_table);
  if (table) EXPECT_EQ(zoom_on_table, zoom_resting) << "in table mode the zoom rests on the table's positions alone";
}

INSTANTIATE_TEST_SUITE_P(HeadControlLoop, Fig9, ::testing::Values("continuous", "table"));

}  // namespace
}  // namespace gazelab
