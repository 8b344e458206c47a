#include "tracking/gaze_tracker.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "attention/gaze_events.h"
#include "error_slope.h"
#include "sim/sim_lab.h"

namespace gazelab {
namespace {

struct TrackerErrors {
  std::vector<double> origin_mm, origin_forward_mm, gaze_deg, head_deg;
  int frames = 0, eyes = 0;
  std::map<std::string, int> reasons;
  Eigen::Vector3d origin_head = Eigen::Vector3d::Zero();  // summed error in the head frame, mm
  std::vector<double> true_pan, pan_error;  // the eyes' optical axes' pan in the true head frame and the gaze's error in it, deg
  std::vector<double> true_tilt, tilt_error;  // the same for the tilt
};

// The Kinect's true calibration, as a perfect calibration would give it.
RgbdCalibration trueKinectCalibration(const SimLab& lab) {
  RgbdCalibration kinect;
  kinect.color = lab.kinectTruth().color;
  kinect.depth = lab.kinectTruth().depth;
  kinect.depth_to_color = lab.kinectTruth().depth_to_color;
  kinect.disparity = lab.kinectTruth().disparity;
  return kinect;
}

// One moment of the lab as the tracker gets it: the active head aimed at the eyes and zoomed in,
// the Kinect's frame, and, when `head` is given, both head cameras' frames.
void renderAimed(SimLab& lab, RgbdFrame& kinect, ActiveHeadFrames* head) {
  lab.aimActiveHead(lab.participantState().cyclopeanEye(lab.participantTraits()), 0.7);
  lab.renderKinect(kinect);
  if (!head) return;
  head->state = lab.activeHead().state();
  lab.renderHeadCamera(0, head->left);
  lab.renderHeadCamera(1, head->right);
}

// The participant fixating each target in turn (1.2 s to get there, then five frames 0.1 s
// apart): for each frame of an open-eyed fixation, the active head aimed at the eyes and zoomed
// in, and the Kinect's and the head's images of that moment given to `frame`.
template <typename Frame>
void eachFixationFrame(SimLab& lab, const std::vector<std::string>& targets, Frame&& frame) {
  for (const std::string& target : targets) {
    lab.setGazeGoal(target);
    lab.step(1.2);
    for (int k = 0; k < 5; ++k) {
      lab.step(0.1);
      const GroundTruth gt = lab.groundTruth();
      if (gt.event != GazeEvent::Fixation || gt.eyelid < 1.0) continue;
      RgbdFrame f;
      ActiveHeadFrames h;
      renderAimed(lab, f, &h);
      frame(f, h);
    }
  }
}

// One sample against the simulated participant's truth: how far its eyeball centres and gaze are
// from the truth (the optical axes' mean, which is what the eyes show; the personal bias is the
// calibration's to remove).
void addSample(TrackerErrors& e, const SimLab& lab, const GazeSample& s) {
  const ParticipantState& st = lab.participantState();
  const ParticipantTraits& tr = lab.participantTraits();
  ++e.frames;
  if (s.source != GazeSource::Eyes) {
    ++e.reasons[s.reason.empty() ? std::string("confidence ") + std::to_string(s.confidence).substr(0, 4) : s.reason];
    return;
  }
  ++e.eyes;
  const Eigen::Vector3d forward = st.headPose().linear().col(0);
  const Eigen::Vector3d d = s.gaze.origin - st.cyclopeanEye(tr);
  e.origin_mm.push_back(1e3 * d.norm());
  e.origin_forward_mm.push_back(1e3 * d.dot(forward));
  const Eigen::Vector3d dh = st.headPose().linear().transpose() * d;
  e.origin_head += 1e3 * dh;
  const Eigen::Vector3d optical = (st.opticalAxis(tr, 0) + st.opticalAxis(tr, 1)).normalized();
  e.gaze_deg.push_back(rad2deg(angleBetween(s.gaze.direction, optical)));
  const Eigen::Matrix3d to_head = st.headPose().linear().transpose();
  const Eigen::Vector2d truth = panTiltFromDirection(to_head * optical), seen = panTiltFromDirection(to_head * s.gaze.direction);
  e.true_pan.push_back(rad2deg(truth.x()));
  e.pan_error.push_back(rad2deg(seen.x() - truth.x()));
  e.true_tilt.push_back(rad2deg(truth.y()));
  e.tilt_error.push_back(rad2deg(seen.y() - truth.y()));
  e.head_deg.push_back(rad2deg(angleBetween(s.head_pose.linear().col(0), forward)));
}

// The simulated participant fixating targets; the tracker on the Kinect and the active head
// (pointed at the face by the harness, zoomed in) with the true Kinect calibration.
TrackerErrors track(std::uint64_t seed, const GazeTrackerOptions& options = {},
                    const std::vector<std::string>& targets = {"robot_face", "marker:m1", "marker:m2", "marker:m4", "object:mug", "object:ball"}) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, seed);
  lab.setFreeViewing(false);
  GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), options, &cfg.active_head);
  TrackerErrors e;
  eachFixationFrame(lab, targets, [&](const RgbdFrame& f, ActiveHeadFrames& h) { addSample(e, lab, tracker.process(f, &h)); });
  return e;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

// A patch of a sphere (radius 8 cm, 1 mm depth noise) that lies to one side of the query point:
// the plane's normal is the patch's mean normal, degrees off the normal at the point; the
// quadric's tangent plane has the point's own normal.
TEST(FaceTangentPlane, GivesTheSurfacesNormalAtThePointNotTheRegionsMean) {
  const Eigen::Vector3d centre(0.0, 0.0, 1.2);
  const double radius = 0.08;
  std::vector<Eigen::Vector3d> points;
  unsigned seed = 7;
  auto noise = [&] { seed = seed * 1103515245u + 12345u; return (static_cast<int>((seed >> 8) % 2001) - 1000) * 1e-6; };
  for (double x = -0.005; x <= 0.055; x += 0.002)
    for (double y = -0.03; y <= 0.03; y += 0.002)
      points.emplace_back(x, y, centre.z() - std::sqrt(radius * radius - x * x - y * y) + noise());
  const std::optional<FacePlane> plane = fitFacePlane(points);
  ASSERT_TRUE(plane);
  const Eigen::Vector3d at(0.0, 0.0, centre.z() - radius);
  const Eigen::Vector3d truth = (at - centre).normalized();  // towards the camera
  const std::optional<FacePlane> tangent = faceTangentPlane(points, *plane, at + 0.004 * plane->normal);
  ASSERT_TRUE(tangent);
  const double plane_deg = rad2deg(angleBetween(plane->normal, truth)), tangent_deg = rad2deg(angleBetween(tangent->normal, truth));
  std::printf("normal at the point: plane %.2f deg off, tangent plane %.2f deg off; its point %.2f mm off\n", plane_deg, tangent_deg,
              1e3 * (tangent->point - at).norm());
  EXPECT_GT(plane_deg, 10.0);
  EXPECT_LT(tangent_deg, 1.0);
  EXPECT_LT((tangent->point - at).norm(), 0.001);
}

TEST(GazeTracker, PlacesTheEyeballsAndFollowsTheOpticalAxes) {
  // Seeds 4 and 5 are darker participants, whose skin the default chart hardly takes: the
  // tracker finds them with the published colours and then their own chart. Their eyes are
  // harder (less contrast between iris, lids and skin): measured 73% of frames and 5.3 deg, 100%
  // and 7.2 deg, held to lower floors than seeds 1-3's.
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    const bool darker = seed >= 4;
    const TrackerErrors e = track(seed);
    std::printf("seed %d: gaze from the eyes in %d of %d frames; eyeball centres %.1f mm from the truth (%.1f mm along the head's forward axis), "
                "head's forward axis %.2f deg, gaze %.2f deg from the optical axes (mean)\n",
                int(seed), e.eyes, e.frames, mean(e.origin_mm), mean(e.origin_forward_mm), mean(e.head_deg), mean(e.gaze_deg));
    for (const auto& [r, n] : e.reasons) std::printf("  no eyes: %d x %s\n", n, r.c_str());
    if (e.eyes) std::printf("  eyeball centres' mean error in the head frame (forward, left, up): %.1f %.1f %.1f mm\n", e.origin_head.x() / e.eyes, e.origin_head.y() / e.eyes, e.origin_head.z() / e.eyes);
    EXPECT_GE(e.eyes, (darker ? 0.65 : 0.8) * e.frames);
    EXPECT_LT(mean(e.origin_mm), 15.0);
    EXPECT_LT(mean(e.head_deg), 8.0);
    EXPECT_LT(mean(e.gaze_deg), darker ? 8.5 : 7.0);
  }
}

// The slope of the gaze's error against the eyes' own pan or tilt (true head frame), with the
// corners placed as the tracker places them (`placed`'s options) and with `on_plane`'s.
struct Gains {
  double placed = 0, on_plane = 0;
  size_t samples = 0;
};
Gains errorSlopes(std::uint64_t seed, const GazeTrackerOptions& on_plane, bool tilt, const GazeTrackerOptions& placed = {}) {
  const TrackerErrors e = track(seed, placed), flat = track(seed, on_plane);
  auto of = [&](const TrackerErrors& t) { return tilt ? slope(t.true_tilt, t.tilt_error) : slope(t.true_pan, t.pan_error); };
  return {of(e), of(flat), e.true_pan.size()};
}

// The head's cameras see the face from 20-30 deg aside, and the head turns with the gaze. Eye
// corners put on the eye's plane, in front of where they are, slide across the face with that
// angle, and the eyeball's centre with them: the eyes' pan then grows with the head's angle to the
// camera, a gain a constant bias correction cannot undo. Placed at their depth, the error in pan
// does not grow with the eyes' angle.
TEST(GazeTracker, TheEyesPanHasNoGainFromTheHeadsAngleToTheCameras) {
  GazeTrackerOptions on_plane;
  on_plane.eyeball.corners_behind = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Gains g = errorSlopes(seed, on_plane, false);
    ASSERT_GE(g.samples, 15u);
    std::printf("seed %d: the pan error's slope against the eyes' pan %.2f (%zu samples; %.2f with the corners on the eye's plane)\n", int(seed),
                g.placed, g.samples, g.on_plane);
    EXPECT_LT(std::abs(g.placed), 0.15);
    EXPECT_GT(g.on_plane, 0.2) << "the corners on the eye's plane no longer give the gain this test is about";
  }
}

// The head's cameras look up at the face from 10-36 deg below its forward axis, the more the
// higher the participant looks (at the robot's face, against the table). The eye's corners lie
// behind the eye's plane; put on it, they sit too low by their depth times the tangent of that
// angle, and the eyeball's centre with them, so that the eyes' tilt gains. With their height
// taken at (part of) their depth, the tilt error grows less with the eyes' tilt.
TEST(GazeTracker, TheEyesTiltGainsLessWithTheCornersHeightAtTheirDepth) {
  // At the average iris, in both: a measured iris changes the tilt's gain too (the test after).
  GazeTrackerOptions placed, on_plane;
  placed.iris.enabled = false;
  on_plane = placed;
  on_plane.eyeball.corners_behind_for_height = 0;
  for (std::uint64_t seed : {1, 12, 13}) {
    const Gains g = errorSlopes(seed, on_plane, true, placed);
    ASSERT_GE(g.samples, 15u);
    std::printf("seed %d: the tilt error's slope against the eyes' tilt %.2f (%zu samples; %.2f with the corners' height on the eye's plane)\n",
                int(seed), g.placed, g.samples, g.on_plane);
    EXPECT_LT(std::abs(g.placed), 0.25);
    EXPECT_LT(g.placed, g.on_plane - 0.07);
    EXPECT_GT(g.on_plane, 0.15) << "the corners' height on the eye's plane no longer gives the gain this test is about";
  }
}

// Turned towards the robot's face, the participant is seen by a head camera from below and
// aside: the eye on the camera's far side is seen from the nose's side, its outer corner at the
// face's silhouette, found short of it, and its eyeball placed too high. Left out of that camera,
// the gaze on the robot's face and the screen comes from the eyes seen well.
TEST(GazeTracker, AnEyeSeenFromTheNosesSideFarOffTheFacesAxisIsLeftOut) {
  GazeTrackerOptions every_eye;
  every_eye.max_nasal_view_deg = 180;
  for (std::uint64_t seed : {3, 8, 12}) {
    const TrackerErrors e = track(seed, {}, {"robot_face", "screen"}), all = track(seed, every_eye, {"robot_face", "screen"});
    ASSERT_GE(e.eyes, 8) << "seed " << seed;
    std::printf("seed %d, looking at the robot and the screen: gaze %.2f deg from the optical axes (%d of %d frames), %.2f with every eye read (%d)\n",
                int(seed), mean(e.gaze_deg), e.eyes, e.frames, mean(all.gaze_deg), all.eyes);
    EXPECT_GE(e.eyes, all.eyes - 1) << "seed " << seed;
    EXPECT_LT(mean(e.gaze_deg), mean(all.gaze_deg) - 0.5) << "seed " << seed;
  }
}

// Participants' irises differ (the simulated ones 5.5-6.5 mm); the eye model's disc of the
// average 6 mm reads a smaller iris's gaze too low as the eyes look down, where the lower lid
// hides the iris's lower part. Fixating the table's markers first, the tracker measures the
// participant's iris; then, at the objects on the table and the robot's face, the gaze's tilt
// error grows less with the eyes' tilt than at the average's radius, on the participants with
// the smallest irises (seeds 12, 6: 5.52 and 5.69 mm), and the participant with a large one
// (seed 2: 6.30 mm) is measured larger than them.
TEST(GazeTracker, MeasuresTheParticipantsIrisWhereTheEyesLookDown) {
  LabConfig cfg = LabConfig::load(defaultLabFilePath());
  // Without the midline effect: its lagging heads turn the eyes further in the head between the
  // markers, and seed 6's iris then reads 5.88 mm (truth 5.69) with no gain in the tilt's slope
  // (docs/tracking.md); this test is about the lower lid, not about eccentric eyes.
  cfg.participant.midline = Eigen::Vector2d(0, 0);
  GazeTrackerOptions average;
  average.iris.enabled = false;
  std::map<std::uint64_t, double> measured;
  for (std::uint64_t seed : {12, 6, 2}) {
    double slopes[2] = {0, 0};
    size_t samples = 0;
    for (const bool measure : {true, false}) {
      SimLab lab(cfg, seed);
      lab.setFreeViewing(false);
      GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), measure ? GazeTrackerOptions{} : average,
                          &cfg.active_head);
      eachFixationFrame(lab, {"marker:m1", "marker:m2", "marker:m3", "marker:m4", "marker:m5", "marker:m1", "marker:m3"},
                        [&](const RgbdFrame& f, ActiveHeadFrames& h) { tracker.process(f, &h); });
      if (measure) {
        measured[seed] = tracker.irisRadius().estimate();
        std::printf("seed %d: iris measured %.2f mm from %d readings (truth %.2f mm)\n", int(seed), 1e3 * measured[seed], tracker.irisRadius().readings(),
                    1e3 * lab.participantTraits().iris_radius);
        EXPECT_GE(tracker.irisRadius().readings(), 40) << "seed " << seed;
      }
      TrackerErrors e;
      eachFixationFrame(lab, {"robot_face", "object:mug", "object:ball", "robot_face", "object:box_tall", "screen"},
                        [&](const RgbdFrame& f, ActiveHeadFrames& h) { addSample(e, lab, tracker.process(f, &h)); });
      slopes[measure ? 0 : 1] = slope(e.true_tilt, e.tilt_error);
      samples = e.true_tilt.size();
    }
    std::printf("seed %d: the tilt error's slope against the eyes' tilt %.2f with the iris measured, %.2f at the average's (%zu samples)\n", int(seed),
                slopes[0], slopes[1], samples);
    ASSERT_GE(samples, 15u);
    if (seed != 2) {
      EXPECT_LT(measured[seed], 5.85e-3) << "seed " << seed;
      // Measured: -0.07 against 0.18 on seed 12, 0.13 against 0.18 on seed 6.
      EXPECT_LT(std::abs(slopes[0]), std::abs(slopes[1]) - (seed == 12 ? 0.1 : 0.03)) << "seed " << seed;
    }
  }
  EXPECT_GT(measured[2], std::max(measured[12], measured[6]) + 0.3e-3);
}

// The share of a seated session's frames (the skin-coloured poster in view) whose skin-colour face
// has IoU >= 0.5 with the truth's face box.
double faceFoundShare(std::uint64_t seed, const GazeTrackerOptions& options) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, seed);
  GazeTracker tracker(ChromaChart::defaultChart(), nominalRgbdCalibration(cfg.kinect), lab.kinectColorPose(), options);
  int frames = 0, found = 0;
  for (int i = 0; i < 90; ++i) {
    lab.step(1.0 / 15);
    const cv::Rect2d truth = lab.groundTruth().face_box;
    RgbdFrame f;
    lab.renderKinect(f);
    const GazeSample s = tracker.process(f);
    if (truth.area() <= 0) continue;
    ++frames;
    const cv::Rect2d face(s.face);
    const double inter = (face & truth).area();
    found += face.area() > 0 && inter / (face.area() + truth.area() - inter) >= 0.5;
  }
  return frames ? static_cast<double>(found) / frames : 0.0;
}

// Darker participants (seeds 4-6): the lab's default chart, from one pale face, hardly takes
// their skin; the published colours find the face, and the participant's own chart, trained on
// its cheeks once its eyes are seen, keeps it whole against the poster and the robot's red arms.
TEST(GazeTracker, FindsDarkerFacesWithTheParticipantsOwnChart) {
  GazeTrackerOptions lab_chart_only;
  lab_chart_only.own_chart.frames = 0;
  lab_chart_only.own_chart.search_published_skin = false;
  for (std::uint64_t seed : {4, 5, 6, 1}) {
    const double own = faceFoundShare(seed, {}), lab_only = faceFoundShare(seed, lab_chart_only);
    std::printf("seed %d: face found (IoU >= 0.5) in %.0f%% of frames with its own chart, %.0f%% with the lab's chart alone\n", int(seed), 100 * own,
                100 * lab_only);
    EXPECT_GE(own, 0.95) << "seed " << seed;
    if (seed != 1) EXPECT_LT(lab_only, 0.5) << "seed " << seed << " is no longer a participant the default chart misses";
  }
}

// The active head's cameras lose the eyes when the lids close, and when something comes between
// them and the face (Baxter's arm, reaching across). Only the first is a blink: a camera that
// does not see skin about the eyes has not seen them closed. A painted red block over both head
// images stands in for the arm; the participant's real blinks must still be seen as closed lids.
TEST(GazeTracker, AnArmBeforeTheHeadCamerasIsNoBlink) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  GazeTrackerOptions no_skin_check;
  no_skin_check.closed_lids_min_skin = 0;
  for (const bool check : {true, false}) {
    SimLab lab(cfg, 1);
    lab.setFreeViewing(false);
    GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), check ? GazeTrackerOptions{} : no_skin_check, &cfg.active_head);
    lab.setGazeGoal("robot_face");
    lab.step(1.2);
    int blink_frames = 0, blinks_seen = 0, covered = 0, covered_closed = 0;
    for (int i = 0; i < 600 && (blink_frames < 4 || covered < 10); ++i) {
      lab.step(1.0 / 30);
      RgbdFrame f;
      ActiveHeadFrames h;
      renderAimed(lab, f, &h);
      const double eyelid = lab.groundTruth().eyelid;
      const bool cover = eyelid >= 1.0 && i % 15 == 7;
      if (cover)
        for (ImageFrame* img : {&h.left, &h.right}) img->image.setTo(cv::Scalar(35, 30, 150));
      const GazeSample s = tracker.process(f, &h);
      if (cover) {
        ++covered;
        covered_closed += s.lids_closed;
      } else if (eyelid <= 0.25) {
        ++blink_frames;
        blinks_seen += s.lids_closed;
      }
    }
    std::printf("skin check %s: covered head images taken for closed lids in %d of %d frames; closed lids seen in %d of %d frames of blinks\n",
                check ? "on" : "off", covered_closed, covered, blinks_seen, blink_frames);
    ASSERT_GE(covered, 10);
    ASSERT_GE(blink_frames, 2);
    if (check) {
      EXPECT_EQ(covered_closed, 0);
      EXPECT_GE(blinks_seen, 0.5 * blink_frames);
    } else {
      EXPECT_GE(covered_closed, covered / 2) << "without the skin check, covered images should look like closed lids";
    }
  }
}

// The head's cameras run at half the Kinect's rate (15 Hz in a recording), and a blink of
// 0.1-0.2 s shows them the lids closed in one frame, seldom two. In the Kinect's frame after it,
// without the head's images, the lids they saw closed are closed still, whether or not the
// Kinect's 10-pixel eyes are found (they are lost as the lids lower): the blink then has the two
// closed samples it needs. Participant 2 looking about for 24 s, the head's images given with
// every other Kinect frame, as a session has them (measured: 3 of 3 closed, 2 of 3 before the
// lids were held where the Kinect lost the eyes).
TEST(GazeTracker, LidsTheHeadCamerasSawClosedAreClosedUntilTheirNextFrame) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  SimLab lab(cfg, 2);
  lab.setFreeViewing(false);
  GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), {}, &cfg.active_head);
  std::vector<GazeSample> samples;
  std::vector<bool> head_saw_closed;
  const std::vector<std::string> targets = {"robot_face", "marker:m1", "robot_face", "screen"};
  for (int i = 0; i < 720; ++i) {
    if (i % 180 == 0) lab.setGazeGoal(targets[static_cast<size_t>(i / 180)]);
    lab.step(1.0 / 30);
    RgbdFrame f;
    ActiveHeadFrames h;
    const bool with_head = i % 2 == 0;
    renderAimed(lab, f, with_head ? &h : nullptr);
    samples.push_back(tracker.process(f, with_head ? &h : nullptr));
    // The head's cameras saw the face and no open eye in it.
    head_saw_closed.push_back(with_head && samples.back().lids_closed && samples.back().has_head_pose);
  }
  int after_closed = 0, still_closed = 0;
  for (size_t i = 1; i < samples.size(); i += 2)
    if (head_saw_closed[i - 1]) {
      ++after_closed;
      still_closed += samples[i].lids_closed;
    }
  const std::vector<GazeEvent> events = classifyGazeEvents(samples);
  std::printf("the head's cameras saw the lids closed in %d frames; the Kinect's frame after each says closed in %d; %ld samples are blinks\n",
              after_closed, still_closed, static_cast<long>(std::count(events.begin(), events.end(), GazeEvent::Blink)));
  ASSERT_GE(after_closed, 3);
  EXPECT_EQ(still_closed, after_closed);
}

// An arm before one head camera, and before one eye in the other (the face turned from a camera
// hides its far eye the same way): with no pair of eyes in either image, the eye that shows is
// read alone where the head pose expects an eye. Its gaze follows that eye's optical axis; with
// the lone eye's tolerance at zero the head's cameras give nothing and the Kinect's 10-pixel
// eyes are all there is. Participant 1, fixating six targets in turn; frames with a head pose.
TEST(GazeTracker, AnEyeTheOtherCannotBeSeenWithIsReadAlone) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  GazeTrackerOptions no_lone_eye;
  no_lone_eye.lone_eye_tolerance = 0;
  for (const bool lone : {true, false}) {
    SimLab lab(cfg, 1);
    lab.setFreeViewing(false);
    GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), lone ? GazeTrackerOptions{} : no_lone_eye, &cfg.active_head);
    int frames = 0, from_head = 0;
    std::vector<double> err, between_mm, origin_mm;  // the last two: from the truth's point between the eyes
    eachFixationFrame(lab, {"robot_face", "marker:m1", "marker:m2", "marker:m4", "object:mug", "screen"}, [&](const RgbdFrame& f, ActiveHeadFrames& h) {
      const ParticipantState& st = lab.participantState();
      const ParticipantTraits& tr = lab.participantTraits();
      h.right.image.setTo(cv::Scalar(35, 30, 150));
      // The left eye covered in the left image: from between the eyes to the image's edge.
      const CameraModel model = lab.activeHeadCameraModel(0);
      const Pose to_camera = lab.activeHeadCameraPose(0).inverse();
      const auto right_eye = model.project(to_camera * st.eyeCenter(tr, 0)), left_eye = model.project(to_camera * st.eyeCenter(tr, 1));
      ASSERT_TRUE(right_eye && left_eye);
      const double x0 = 0.5 * (right_eye->x() + left_eye->x()), y = left_eye->y();
      cv::rectangle(h.left.image, cv::Rect(cvRound(x0), cvRound(y - 25), h.left.image.cols, 50), cv::Scalar(35, 30, 150), cv::FILLED);
      const GazeSample s = tracker.process(f, &h);
      if (!s.has_head_pose) return;  // the Kinect lost the eyes too (looking down): no face to look for eyes in
      ++frames;
      if (s.source != GazeSource::Eyes || s.eyes_camera != "head") return;
      ++from_head;
      err.push_back(rad2deg(angleBetween(s.gaze.direction, st.opticalAxis(tr, 0))));
      if (s.between_eyes) {
        between_mm.push_back(1e3 * (*s.between_eyes - st.cyclopeanEye(tr)).norm());
        origin_mm.push_back(1e3 * (s.gaze.origin - st.cyclopeanEye(tr)).norm());
      }
    });
    std::sort(err.begin(), err.end());
    const double median = err.empty() ? 0 : err[err.size() / 2];
    auto medianOf = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : v[v.size() / 2];
    };
    const double between_median = medianOf(between_mm), origin_median = medianOf(origin_mm);
    std::printf("lone eyes %s: gaze from the head's cameras in %d of %d frames, median error against the seen eye's optical axis %.2f deg; "
                "the point between the eyes in %zu, median %.1f mm from the truth's (the seen eye's centre %.1f mm)\n",
                lone ? "on" : "off", from_head, frames, median, between_mm.size(), between_median, origin_median);
    ASSERT_GE(frames, 20);
    if (lone) {
      EXPECT_GE(from_head, 0.9 * frames);
      EXPECT_LT(median, 5.0);
      // The seen eye's centre is half the eyes' distance (about 32 mm) from between them; the
      // point between them has the eyeball centres' own error (their depth, mostly).
      EXPECT_GE(between_mm.size(), 0.9 * from_head);
      EXPECT_LT(between_median, 0.4 * origin_median);
    } else {
      EXPECT_EQ(from_head, 0);
    }
  }
}


// The Kinect's eyes hidden (painted over with the cheek's colour, as when the far eye is
// foreshortened or the lids lower) from the moment the participant turns from the robot's face to
// the screen: the head's two cameras, which see the eyes larger, move the Kinect's last head pose
// as they see the head turn, and read the eyes with it; with the tie to the stereo pair off the
// last pose stands in for 0.3 s only, and the turn is not followed. Participant 9, whose head
// turns 25 deg; the head cameras' frames of the 1.5 s after the turn begins.
TEST(GazeTracker, WithoutTheKinectsEyesTheHeadsStereoPairMovesTheLastHeadPose) {
  const LabConfig cfg = LabConfig::load(defaultLabFilePath());
  GazeTrackerOptions no_tie;
  no_tie.max_stereo_tie_age_s = 0;
  for (const bool tie : {true, false}) {
    SimLab lab(cfg, 9);
    lab.setFreeViewing(false);
    GazeTracker tracker(ChromaChart::defaultChart(), trueKinectCalibration(lab), lab.kinectColorPose(), tie ? GazeTrackerOptions{} : no_tie, &cfg.active_head);
    const CameraModel kinect = lab.kinectTruth().color;
    const Pose to_kinect = lab.kinectColorPose().inverse();
    lab.setGazeGoal("robot_face");
    int frames = 0, from_stereo = 0, from_eyes = 0;
    std::vector<double> head_err, held_err;  // the sample's head pose and the Kinect's last against the truth, deg
    Eigen::Vector3d last_kinect_forward = Eigen::Vector3d::Zero();
    for (int i = 0; i < 150; ++i) {
      const bool hidden = i >= 105;
      if (i == 105) lab.setGazeGoal("screen");
      lab.step(1.0 / 30);
      const ParticipantState& st = lab.participantState();
      const ParticipantTraits& tr = lab.participantTraits();
      RgbdFrame f;
      ActiveHeadFrames h;
      const bool with_head = i % 2 == 0;
      renderAimed(lab, f, with_head ? &h : nullptr);
      if (hidden) {
        const auto r = kinect.project(to_kinect * st.eyeCenter(tr, 0)), l = kinect.project(to_kinect * st.eyeCenter(tr, 1));
        ASSERT_TRUE(r && l);
        const cv::Point a(cvRound(std::min(r->x(), l->x())) - 9, cvRound(std::min(r->y(), l->y())) - 6);
        const cv::Point b(cvRound(std::max(r->x(), l->x())) + 9, cvRound(std::max(r->y(), l->y())) + 6);
        const cv::Vec3b cheek = f.color.at<cv::Vec3b>(b.y + 4, cvRound(r->x()));
        cv::rectangle(f.color, cv::Rect(a, b), cv::Scalar(cheek[0], cheek[1], cheek[2]), cv::FILLED);
      }
      const GazeSample s = tracker.process(f, with_head ? &h : nullptr);
      if (!hidden) {
        if (s.has_head_pose && !s.head_from_stereo) last_kinect_forward = s.head_pose.linear().col(0);
        continue;
      }
      EXPECT_NE(s.eyes_camera, "kinect");
      if (!with_head || lab.groundTruth().event == GazeEvent::Blink) continue;
      ++frames;
      from_eyes += s.source == GazeSource::Eyes;
      const Eigen::Vector3d forward = st.headPose().linear().col(0);
      held_err.push_back(rad2deg(angleBetween(last_kinect_forward, forward)));
      if (!s.head_from_stereo) continue;
      ++from_stereo;
      head_err.push_back(rad2deg(angleBetween(s.head_pose.linear().col(0), forward)));
    }
    std::printf("tie %s: of %d head frames with the Kinect's eyes hidden, %d have gaze from the eyes, %d the stereo pair's head pose, "
                "mean error %.1f deg (the Kinect's last pose %.1f deg off)\n",
                tie ? "on" : "off", frames, from_eyes, from_stereo, mean(head_err), mean(held_err));
    ASSERT_GE(frames, 18);
    if (tie) {
      EXPECT_GE(from_stereo, 0.8 * frames);
      EXPECT_GE(from_eyes, 0.8 * frames);
      EXPECT_LT(mean(head_err), 0.5 * mean(held_err));
    } else {
      EXPECT_EQ(from_stereo, 0);
      EXPECT_LE(from_eyes, 0.3 * frames);
    }
  }
}

}  // namespace
}  // namespace gazelab
