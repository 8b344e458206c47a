// gazelab-cli bench: the simulated lab's frame rate, the camera calibration's solve time against
// OpenCV's on the same corners, skin-colour face detection's, the whole gaze pipeline's and the
// real-image (dlib landmark) pipeline's time per frame.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/board.h"
#include "calibration/camera_calibration.h"
#include "cli/cli_args.h"
#include "config/key_value_file.h"
#include "control/behaviour_arbiter.h"
#include "control/head_servo.h"
#include "control/lens_control.h"
#include "devices/active_head_kinematics.h"
#include "devices/head_limits.h"
#include "devices/rgbd_camera.h"
#include "sim/sim_lab.h"
#include "tracking/gaze_tracker.h"
#include "tracking/landmark_gaze_tracker.h"
#include "tracking/skin_face_detector.h"
#include "vfoa/vfoa_group.h"
#include "vfoa/vfoa_model.h"

namespace gazelab::cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

int benchSim(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench [sim] [--frames N] [--repeats R] [--seed S]\n"
              "  times the simulated lab: step + Kinect RGB + disparity at 640x480 on one thread. The same\n"
              "  seeded sequence of N frames (default 300, 10 s of lab) is replayed R times (default 7). The figure is\n"
              "  the fastest replay: other processes only ever slow a replay down, so the fastest is the\n"
              "  closest to what the code costs; the median and the slowest show how busy the machine was.");
    return 0;
  }
  const int frames = static_cast<int>(number(a, "frames", 300));
  const int repeats = std::max(1, static_cast<int>(number(a, "repeats", 7)));
  cv::setNumThreads(0);  // one core: OpenCV's own worker threads would share the work
  const LabConfig lab = loadLab(a);
  const double period = 1.0 / lab.kinect.frame_rate;
  struct Replay {
    double step_s = 0, render_s = 0;
    double total() const { return step_s + render_s; }
  };
  std::vector<Replay> replays;
  long long checksum = 0;
  for (int r = 0; r < repeats; ++r) {
    SimLab sim(lab, static_cast<std::uint64_t>(number(a, "seed", 1)));
    // Warm-up: the static lab's render caches are built on the first frame.
    sim.step(period);
    sim.kinect().grab();
    Replay rep;
    checksum = 0;
    for (int i = 0; i < frames; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      sim.step(period);
      const auto t1 = std::chrono::steady_clock::now();
      auto f = sim.kinect().grab();
      const auto t2 = std::chrono::steady_clock::now();
      rep.step_s += std::chrono::duration<double>(t1 - t0).count();
      rep.render_s += std::chrono::duration<double>(t2 - t1).count();
      checksum += f->disparity.at<std::uint16_t>(240, 320);
    }
    replays.push_back(rep);
  }
  std::sort(replays.begin(), replays.end(), [](const Replay& x, const Replay& y) { return x.total() < y.total(); });
  const Replay& best = replays.front();
  auto msPerFrame = [&](double s) { return 1e3 * s / frames; };
  const double fps = 1e3 / msPerFrame(best.total());
  std::printf("simulated lab benchmark (one thread, %d frames x %d replays, checksum %lld)\n", frames, repeats, checksum);
  std::printf("  lab step (1/30 s of dynamics)   %7.3f ms/frame\n", msPerFrame(best.step_s));
  std::printf("  Kinect RGB + disparity 640x480  %7.3f ms/frame\n", msPerFrame(best.render_s));
  std::printf("  total (fastest replay)          %7.3f ms/frame = %.1f frames/s   [median %.3f, slowest %.3f ms/frame]\n",
              msPerFrame(best.total()), fps, msPerFrame(replays[replays.size() / 2].total()), msPerFrame(replays.back().total()));
  std::printf("  ratio to the 120 frames/s floor  %.2fx (%s)\n", fps / 120.0, fps >= 120.0 ? "meets the floor" : "BELOW the floor");
  return 0;
}

int benchCalibration(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench calibration [--images DIR] [--repeats R]\n"
              "  times GazeLab's camera calibration (closed form + Ceres, with covariance) and OpenCV's\n"
              "  calibrateCamera on the same corners of OpenCV's sample images left01..left14 (9x6, 25 mm,\n"
              "  fixed aspect ratio), R times each (default 20), and prints the median times and their ratio.");
    return 0;
  }
  const std::string dir = a.get("images", GAZELAB_OPENCV_SAMPLES_DIR);
  const int repeats = std::max(1, static_cast<int>(number(a, "repeats", 20)));
  const BoardSpec board = BoardSpec::parse("9x6", 0.025);
  const FolderViews folder = loadBoardViews(dir, board, "left[0-9][0-9].jpg", 11);
  std::vector<PlanarView> views;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : folder.views) {
    views.push_back({board.objectPoints(), v.corners});
    object.push_back(board.objectPoints());
    image.push_back(v.corners);
  }
  if (views.size() < 3) throw std::runtime_error("bench calibration: fewer than 3 board views in " + dir);
  cv::setNumThreads(0);
  CameraCalibrationOptions options;
  options.fix_aspect_ratio = true;
  std::vector<double> ours, theirs;
  double our_rms = 0, their_rms = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    our_rms = calibrateCamera(views, folder.image_size, options).rms;
    const auto t1 = Clock::now();
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
    std::vector<cv::Mat> rv, tv;
    their_rms = cv::calibrateCamera(object, image, folder.image_size, K, D, rv, tv, cv::CALIB_FIX_ASPECT_RATIO);
    const auto t2 = Clock::now();
    ours.push_back(seconds(t0, t1));
    theirs.push_back(seconds(t1, t2));
  }
  std::sort(ours.begin(), ours.end());
  std::sort(theirs.begin(), theirs.end());
  const double o = ours[ours.size() / 2], t = theirs[theirs.size() / 2];
  std::printf("camera calibration benchmark (%zu views of OpenCV's samples, one thread, median of %d)\n", views.size(), repeats);
  std::printf("  GazeLab (Zhang + Ceres + covariance)  %8.2f ms   RMS %.5f px\n", 1e3 * o, our_rms);
  std::printf("  OpenCV calibrateCamera                %8.2f ms   RMS %.5f px\n", 1e3 * t, their_rms);
  std::printf("  ratio GazeLab / OpenCV                %8.2fx\n", o / t);
  return 0;
}

// The real-image pipeline on a real photograph shrunk into a 640x480 frame: dlib's detection, and
// the whole per-frame pipeline while following (landmarks from the last box, head pose, eyes,
// pupils, gaze), as a webcam's frames would be tracked.
int benchFace(const Args& a) {
  if (a.has("help") || a.positional.size() != 2) {
    std::puts("usage: gazelab-cli bench face PHOTO [--frames N]\n"
              "  times the real-image pipeline (dlib's face detector and 68 landmarks, head pose, eyes, pupils,\n"
              "  gaze) on PHOTO placed in a 640x480 frame, one thread: a detection, and a followed frame\n"
              "  (landmarks from the last box), each the median of N runs (default 30).");
    return a.has("help") ? 0 : 2;
  }
  if (!FaceLandmarkDetector::available()) throw std::runtime_error("bench face: GazeLab was built without dlib");
  const cv::Mat photo = cv::imread(a.positional[1], cv::IMREAD_COLOR);
  if (photo.empty()) throw FileError({{a.positional[1], 0, "", "is not a readable image"}});
  const int runs = std::max(1, static_cast<int>(number(a, "frames", 30)));
  cv::setNumThreads(0);
  const double scale = std::min(640.0 / photo.cols, 480.0 / photo.rows);
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)), shrunk;
  cv::resize(photo, shrunk, cv::Size(), scale, scale, cv::INTER_AREA);
  shrunk.copyTo(frame(cv::Rect((640 - shrunk.cols) / 2, (480 - shrunk.rows) / 2, shrunk.cols, shrunk.rows)));
  const FaceLandmarkDetector detector;
  const CameraModel camera = nominalPhotoCamera(640, 480);
  std::vector<double> detect, follow;
  int eyes = 0;
  for (int r = 0; r < runs; ++r) {
    LandmarkGazeTracker tracker(detector, camera);
    auto t0 = Clock::now();
    tracker.process(frame, 1);
    detect.push_back(seconds(t0, Clock::now()));
    t0 = Clock::now();
    const GazeSample s = tracker.process(frame, 2);
    follow.push_back(seconds(t0, Clock::now()));
    eyes += s.source == GazeSource::Eyes;
  }
  std::sort(detect.begin(), detect.end());
  std::sort(follow.begin(), follow.end());
  std::printf("real-image pipeline benchmark (%s in 640x480, one thread, median of %d)\n", a.positional[1].c_str(), runs);
  std::printf("  detecting (dlib HOG + landmarks + pose + eyes)  %7.2f ms\n", 1e3 * detect[detect.size() / 2]);
  std::printf("  following (landmarks from the last box + ...)   %7.2f ms  (gaze from the eyes in %d%%)  ratio to the 8 ms floor %.2f\n",
              1e3 * follow[follow.size() / 2], 100 * eyes / runs, 1e3 * follow[follow.size() / 2] / 8.0);
  return 0;
}

int benchSkin(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench skin [--frames N] [--seed S]\n"
              "  times skin-colour face detection (default chart, every 4th pixel) on N simulated Kinect\n"
              "  frames (default 60) at 640x480 and halved to 320x240, one thread, each frame 20 times; prints\n"
              "  the median and fastest time per frame against the 1 ms floor at 320x240.");
    return 0;
  }
  const int frames = std::max(1, static_cast<int>(number(a, "frames", 60)));
  cv::setNumThreads(0);
  SimLab sim(loadLab(a), static_cast<std::uint64_t>(number(a, "seed", 1)));
  std::vector<cv::Mat> full, half;
  for (int i = 0; i < frames; ++i) {
    sim.step(0.25);
    RgbdFrame f;
    sim.renderKinect(f);
    full.push_back(f.color);
    cv::Mat h;
    cv::resize(f.color, h, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    half.push_back(h);
  }
  const SkinFaceDetector detector(ChromaChart::defaultChart());
  std::printf("skin-colour face detection benchmark (%d simulated frames, every 4th pixel, one thread)\n", frames);
  for (const auto* set : {&half, &full}) {
    std::vector<double> per_frame;
    int found = 0;
    for (const cv::Mat& image : *set) {
      const auto t0 = Clock::now();
      for (int r = 0; r < 20; ++r) found += detector.detect(image).has_value();
      per_frame.push_back(seconds(t0, Clock::now()) / 20);
    }
    std::sort(per_frame.begin(), per_frame.end());
    std::printf("  %dx%d  median %.3f ms  fastest %.3f ms per frame  (face found in %d%% of runs)\n", set->front().cols, set->front().rows,
                1e3 * per_frame[per_frame.size() / 2], 1e3 * per_frame.front(), 100 * found / (20 * frames));
    if (set == &half) std::printf("  ratio to the 1 ms floor at 320x240: %.2f\n", 1e3 * per_frame[per_frame.size() / 2]);
  }
  return 0;
}

int benchGaze(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench gaze [--frames N] [--seed S] [--no-dlib]\n"
              "  times the whole tracking pipeline per frame on one thread: skin-colour face, eye and mouth\n"
              "  features, registered depth, face plane and head pose, and the eye model fits, on N simulated\n"
              "  Kinect frames at 640x480 (default 60), alone and with the active head's two 320x240 images\n"
              "  (the head held on the face, zoomed in). Prints the median, mean and fastest time per frame against\n"
              "  the 8 ms floor (twice seed 000's 60 Hz) and the 4 ms aim; the mean holds dlib's searches for a\n"
              "  real face (every 15th frame while none is found), which the simulated faces never give; --no-dlib:\n"
              "  skin colour alone.");
    return 0;
  }
  const int frames = std::max(1, static_cast<int>(number(a, "frames", 60)));
  cv::setNumThreads(0);
  const LabConfig lab = loadLab(a);
  SimLab sim(lab, static_cast<std::uint64_t>(number(a, "seed", 1)));
  std::vector<RgbdFrame> kinect;
  std::vector<ActiveHeadFrames> head;
  for (int i = 0; i < frames; ++i) {
    sim.step(0.25);
    // The bench's harness points the head at the face (the recorder's follower does it live).
    sim.aimActiveHead(sim.participantState().cyclopeanEye(sim.participantTraits()), 0.7);
    RgbdFrame f;
    sim.renderKinect(f);
    kinect.push_back(f);
    ActiveHeadFrames h;
    h.state = sim.activeHead().state();
    sim.renderHeadCamera(0, h.left);
    sim.renderHeadCamera(1, h.right);
    h.left.stamp = h.right.stamp = f.stamp;
    head.push_back(h);
  }
  std::printf("gaze tracking benchmark (%d simulated frames, one thread)\n", frames);
  for (bool with_head : {false, true}) {
    GazeTrackerOptions go;
    go.dlib_faces = !a.has("no-dlib");
    GazeTracker tracker(ChromaChart::defaultChart(), nominalRgbdCalibration(lab.kinect), cameraLookAt(lab.kinect.position, lab.kinect.look_at), go,
                        with_head ? &lab.active_head : nullptr);
    std::vector<double> per_frame;
    int eyes = 0;
    for (int r = 0; r < 3; ++r)
      for (size_t i = 0; i < kinect.size(); ++i) {
        const auto t0 = Clock::now();
        const GazeSample g = tracker.process(kinect[i], with_head ? &head[i] : nullptr);
        per_frame.push_back(seconds(t0, Clock::now()));
        eyes += g.source == GazeSource::Eyes;
      }
    double sum = 0;
    for (double t : per_frame) sum += t;
    std::sort(per_frame.begin(), per_frame.end());
    const double median = 1e3 * per_frame[per_frame.size() / 2], mean = 1e3 * sum / static_cast<double>(per_frame.size());
    std::printf("  %-34s median %.2f ms  mean %.2f ms  fastest %.2f ms per frame  (gaze from the eyes in %d%%)  ratio to the 8 ms floor %.2f (mean %.2f)\n",
                with_head ? "Kinect 640x480 + head 2x320x240" : "Kinect 640x480", median, mean, 1e3 * per_frame.front(),
                100 * eyes / static_cast<int>(per_frame.size()), median / 8.0, mean / 8.0);
  }
  return 0;
}

}  // namespace

int benchVfoa(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench vfoa [--minutes M] [--seed S]\n"
              "  times the attention models on one core: 3 people, each with 10 targets (8 fixed, the 2 others)\n"
              "  and unfocused, M minutes at 30 Hz (default 10) of head poses drawn around the targets. Online:\n"
              "  the forward filter (lag 0 and 15 frames), in frames of all 3 people per second, against the\n"
              "  100,000 floor; offline: Viterbi over the whole session, against the 100 ms floor.");
    return 0;
  }
  const double minutes = number(a, "minutes", 10);
  if (!(minutes > 0 && minutes <= 120)) throw std::runtime_error("bench vfoa: --minutes must lie in 0..120");
  const int frames = static_cast<int>(minutes * 60 * 30), people = 3, targets = 10;
  std::mt19937 rng(static_cast<std::uint32_t>(number(a, "seed", 1)));
  std::uniform_real_distribution<double> pan(-1.2, 1.2), tilt(-0.4, 0.3);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<std::vector<VfoaObservation>> tracks(people);
  for (int p = 0; p < people; ++p) {
    std::vector<ViewAngles> where(targets);
    for (auto& w : where) w = {pan(rng), tilt(rng)};
    int focus = 0;
    for (int k = 0; k < frames; ++k) {
      if (k % 45 == 0) focus = static_cast<int>(rng() % targets);
      VfoaObservation o;
      o.t = k / 30.0;
      o.head = ViewAngles{0.6 * where[static_cast<size_t>(focus)].pan + noise(rng), 0.4 * where[static_cast<size_t>(focus)].tilt + noise(rng)};
      o.targets.assign(where.begin(), where.end());
      tracks[static_cast<size_t>(p)].push_back(std::move(o));
    }
  }
  std::vector<std::string> names;
  for (int k = 0; k < targets; ++k) names.push_back("t" + std::to_string(k));
  std::printf("attention models benchmark: %d people, %d targets and unfocused each, %.0f min at 30 Hz (%d frames), one thread\n", people,
              targets, minutes, frames);
  for (VfoaMapping m : {VfoaMapping::Baseline, VfoaMapping::G1, VfoaMapping::G2, VfoaMapping::G3}) {
    const VfoaModel model(names, paperVfoaOptions(m));
    for (int lag : {0, 15}) {
      const auto t0 = Clock::now();
      long decided = 0;
      for (const auto& track : tracks) decided += static_cast<long>(model.filterTrack(track, lag).size());
      const double s = seconds(t0, Clock::now());
      std::printf("  %-8s online, lag %2d:  %9.0f frames/s (3 people each)  ratio to the 100,000 floor: %.2f\n", vfoaMappingName(m), lag,
                  frames / s, frames / s / 1e5);
      if (decided != static_cast<long>(people) * frames) throw std::runtime_error("bench vfoa: the filter decided " + std::to_string(decided) + " frames");
    }
    const auto t0 = Clock::now();
    for (const auto& track : tracks) model.decode(track);
    const double s = seconds(t0, Clock::now());
    std::printf("  %-8s offline Viterbi: %7.1f ms for the session (3 people)  ratio to the 100 ms floor: %.2f\n", vfoaMappingName(m), 1e3 * s, 1e3 * s / 100);
  }
  // The people together (Masse et al.'s coupled transitions): 8 fixed targets and the 3 people,
  // each person's own state absent from their frames.
  std::vector<std::string> group_names(names.begin(), names.begin() + 8);
  for (int p = 0; p < people; ++p) group_names.push_back("person" + std::to_string(p));
  auto group_tracks = tracks;
  for (int p = 0; p < people; ++p)
    for (auto& o : group_tracks[static_cast<size_t>(p)]) {
      o.targets.resize(8 + people);
      for (int k = 0; k < people; ++k) o.targets[static_cast<size_t>(8 + k)] = o.targets[static_cast<size_t>(k)];
      o.targets[static_cast<size_t>(8 + p)].reset();
    }
  for (VfoaMapping m : {VfoaMapping::G1, VfoaMapping::G3}) {
    const VfoaModel model(group_names, paperVfoaOptions(m));
    const VfoaGroupModel group(model, 8, people, VfoaGroupOptions{});
    auto t0 = Clock::now();
    const auto online = group.filterLabels(group_tracks, 0);
    double s = seconds(t0, Clock::now());
    if (online.size() != static_cast<size_t>(people) || online[0].size() != static_cast<size_t>(frames)) throw std::runtime_error("bench vfoa: the group filter lost frames");
    std::printf("  %-8s together, online:  %9.0f frames/s (3 people each)  ratio to the 100,000 floor: %.2f\n", vfoaMappingName(m), frames / s, frames / s / 1e5);
    t0 = Clock::now();
    group.decode(group_tracks);
    s = seconds(t0, Clock::now());
    std::printf("  %-8s together, offline: %7.1f ms for the session (3 people)  ratio to the 100 ms floor: %.2f\n", vfoaMappingName(m), 1e3 * s, 1e3 * s / 100);
  }
  return 0;
}

// One joint's step response: rise time (10% to 90% of the step), overshoot past the step's end
// (% of the step) and settling time (within 2% of the step, for good).
struct StepResponse {
  double rise_s = -1, overshoot = 0, settle_s = -1;
};
StepResponse stepResponse(const std::vector<std::pair<double, double>>& trace, double from, double to) {
  StepResponse r;
  const double step = to - from;
  double t10 = -1, t90 = -1;
  for (const auto& [t, q] : trace) {
    const double share = (q - from) / step;
    if (t10 < 0 && share >= 0.1) t10 = t;
    if (t90 < 0 && share >= 0.9) t90 = t;
    r.overshoot = std::max(r.overshoot, 100 * (share - 1));
  }
  if (t10 >= 0 && t90 >= 0) r.rise_s = t90 - t10;
  for (size_t i = trace.size(); i-- > 0;)
    if (std::abs(trace[i].second - to) > 0.02 * std::abs(step)) {
      if (i + 1 < trace.size()) r.settle_s = trace[i + 1].first;
      break;
    } else if (i == 0) {
      r.settle_s = 0;
    }
  return r;
}

int benchHead(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench head [--lab FILE] [--repeats R]\n"
              "  the active head's control (control/head_servo.h, lens_control.h): each joint's step response on the\n"
              "  simulated head (its velocity and acceleration limits, 30 Hz control cycles), under the tracker's 3D law\n"
              "  and under the skin-colour follower's image law (Eq. 2, PI on gamma; the face projected by the simulated\n"
              "  cameras), and the zoom's; then the time of one control step (arbitration, four joints, zoom and focus,\n"
              "  the limits) against the 0.1 ms floor, the fastest of R runs of 100,000 steps.");
    return 0;
  }
  const LabConfig lab = loadLab(a);
  const ActiveHeadConfig& hc = lab.active_head;
  const ActiveHeadCalibration calibration = ActiveHeadCalibration::nominal(hc);
  const double period = 1.0 / lab.kinect.frame_rate, seconds_run = 3.0;
  const Eigen::Vector3d seat(lab.participant.seat.x(), lab.participant.seat.y(), lab.participant.seat_eye_height);
  std::printf("active head step responses: %.0f Hz control cycles on the simulated head (max %.1f rad/s, %.0f rad/s^2)\n", 1 / period,
              hc.max_velocity, hc.max_acceleration);
  std::printf("  %-44s %10s %10s %10s\n", "joint, law, step", "rise (s)", "overshoot", "settle (s)");
  // A face moves at once from `from` to `to`; the law (tracker or image) drives the head for 3 s.
  auto run = [&](const char* name, const Eigen::Vector3d& from, const Eigen::Vector3d& to, bool image, int joint) {
    // The simulated head's own dynamics (its speed and acceleration limits), driven at 30 Hz.
    SimLab sim(lab, 1);
    sim.aimActiveHead(from, 0.5);
    ActiveHead& head = sim.activeHead();
    HeadServo servo(hc);
    std::array<double, 4> last{};
    std::vector<std::pair<double, double>> trace;
    for (double t = 0; t < seconds_run; t += period) {
      const ActiveHeadState measured = head.state();
      std::array<double, 4> want{};
      if (image) {
        std::optional<HeadServo::FaceInImage> faces[2];
        for (int k = 0; k < 2; ++k) {
          const CameraModel cam = sim.activeHeadCameraModel(k);
          if (const auto px = cam.project(sim.activeHeadCameraPose(k).inverse() * to)) faces[k] = HeadServo::FaceInImage{{px->x(), px->y()}, cam};
        }
        want = servo.fromImages(measured, faces, std::nullopt, period);
      } else {
        want = servo.towardsPoint(measured, to);
      }
      last = limitHeadVelocity(hc, measured.position, want, last, period);
      head.commandVelocity(last);
      sim.step(period);
      trace.emplace_back(t + period, head.state().position[static_cast<size_t>(joint)]);
    }
    const double q0 = activeHeadLookAt(hc, from)[static_cast<size_t>(joint)];
    const StepResponse r = stepResponse(trace, q0, trace.back().second);
    std::printf("  %-44s %10.3f %9.1f%% %10.3f   (%+.3f rad)\n", name, r.rise_s, r.overshoot, r.settle_s, trace.back().second - q0);
  };
  const Eigen::Vector3d right = seat + Eigen::Vector3d(0, -0.35, 0), up = seat + Eigen::Vector3d(0, 0, 0.2);
  const Eigen::Vector3d near = hc.position + 0.8 * (seat - hc.position).normalized();
  run("pan, tracker (P speed), 0.35 m sideways", seat, right, false, 0);
  run("tilt, tracker (P speed), 0.2 m up", seat, up, false, 1);
  run("right vergence, tracker (alpha/2), nearer", seat, near, false, 3);
  run("pan, skin follower (PI on gamma), sideways", seat, right, true, 0);
  run("tilt, skin follower (Eq. 2), 0.2 m up", seat, up, true, 1);
  run("right vergence, skin follower (Eq. 2), nearer", seat, near, true, 3);
  {
    const LensControl lens(hc, calibration);
    ActiveHeadState st;
    st.zoom = {lens.zoomFor(0, 1.2), lens.zoomFor(1, 1.2)};
    st.focus = {0.5, 0.5};
    const double z0 = st.zoom[0];
    std::vector<std::pair<double, double>> trace;
    for (double t = 0; t < seconds_run; t += period) {
      std::array<double, 2> zoom, focus;
      lens.update(st, {0.7, 0.7}, period, zoom, focus);
      st.zoom = zoom;
      st.focus = focus;
      trace.emplace_back(t + period, zoom[0]);
    }
    const StepResponse r = stepResponse(trace, z0, trace.back().second);
    std::printf("  %-44s %10.3f %9.1f%% %10.3f   (%+.3f)\n", "zoom, the face from 1.2 m to 0.7 m", r.rise_s, r.overshoot, r.settle_s, trace.back().second - z0);
  }
  // The control step's cost, without the tracking that feeds it.
  const int repeats = std::max(1, static_cast<int>(number(a, "repeats", 5))), steps = 100000;
  double best[2] = {1e9, 1e9};
  double sink = 0;
  for (int r = 0; r < repeats; ++r)
    for (int image = 0; image < 2; ++image) {
      BehaviourArbiter arbiter;
      HeadServo servo(hc);
      const LensControl lens(hc, calibration);
      ActiveHeadState st;
      st.position = activeHeadLookAt(hc, seat);
      st.zoom = st.focus = {0.5, 0.5};
      std::array<double, 4> last{};
      const CameraModel cam = calibration.camera(0, 0.5, 0.5, hc);
      const auto t0 = Clock::now();
      for (int i = 0; i < steps; ++i) {
        const TimestampNs now = fromSeconds(i * period);
        const Eigen::Vector3d face = seat + Eigen::Vector3d(0, 0.05 * std::sin(i * 0.01), 0);
        std::array<double, 4> want;
        if (image) {
          arbiter.skinOutput(now);
          std::optional<HeadServo::FaceInImage> faces[2] = {HeadServo::FaceInImage{{cam.cx + 3 * std::sin(i * 0.01), cam.cy}, cam},
                                                            HeadServo::FaceInImage{{cam.cx - 2, cam.cy + 1}, cam}};
          arbiter.decide(now);
          want = servo.fromImages(st, faces, 1.2, period);
        } else {
          arbiter.trackerOutput(now);
          arbiter.decide(now);
          want = servo.towardsPoint(st, face);
        }
        last = limitHeadVelocity(hc, st.position, want, last, period);
        std::array<double, 2> zoom, focus;
        lens.update(st, {1.2 + 0.01 * std::sin(i * 0.1), 1.2}, period, zoom, focus);
        st.zoom = zoom;
        st.focus = focus;
        sink += last[0] + zoom[0];
      }
      best[image] = std::min(best[image], seconds(t0, Clock::now()) / steps);
    }
  std::printf("control step (arbitration, four joints, zoom and focus, limits), fastest of %d x %d:\n", repeats, steps);
  std::printf("  tracker's 3D law:  %.2f us per cycle  ratio to the 0.1 ms floor: %.4f\n", 1e6 * best[0], best[0] / 1e-4);
  std::printf("  image law (Eq. 2, PI on gamma):  %.2f us per cycle  ratio to the 0.1 ms floor: %.4f\n", 1e6 * best[1], best[1] / 1e-4);
  if (!std::isfinite(sink)) throw std::runtime_error("bench head: the commands are not finite");
  return 0;
}

int cmdBench(const Args& a) {
  const std::string what = a.positional.empty() ? "sim" : a.positional[0];
  if (what == "sim") return benchSim(a);
  if (what == "calibration") return benchCalibration(a);
  if (what == "skin") return benchSkin(a);
  if (what == "face") return benchFace(a);
  if (what == "gaze") return benchGaze(a);
  if (what == "run") return benchRun(a);
  if (what == "vfoa") return benchVfoa(a);
  if (what == "head") return benchHead(a);
  throw std::runtime_error("bench: unknown subject '" + what + "' (sim, calibration, skin, gaze, face, run, vfoa or head)");
}

}  // namespace gazelab::cli
