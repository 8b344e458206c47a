// gazelab-cli skin: the skin chroma chart (train one from skin samples) and skin-colour face
// detection on images; gazelab-cli face: landmarks, head pose and gaze in real photographs;
// gazelab-cli track: the tracking pipeline on a recorded session.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "recording/image_file.h"
#include "config/key_value_file.h"
#include "tracking/chroma_chart.h"
#include "tracking/skin_face_detector.h"
#include "analysis/gaze_evaluation.h"
#include "attention/gaze_events.h"
#include "recording/session_reader.h"
#include "tracking/gaze_overlay.h"
#include "tracking/gaze_tracker.h"
#include "util/atomic_file.h"
#include "tracking/landmark_gaze_tracker.h"

namespace gazelab::cli {

namespace {

// "FILE" or "FILE@x,y,w,h".
std::pair<std::string, cv::Rect> sampleSpec(const std::string& word) {
  const size_t at = word.rfind('@');
  if (at == std::string::npos) return {word, cv::Rect()};
  cv::Rect r;
  if (std::sscanf(word.c_str() + at + 1, "%d,%d,%d,%d", &r.x, &r.y, &r.width, &r.height) != 4 || r.width <= 0 || r.height <= 0)
    throw std::runtime_error("skin chart: '" + word + "': the region after @ must be x,y,width,height in pixels");
  return {word.substr(0, at), r};
}

cv::Mat readColour(const std::string& file) { return readImageFile(file, cv::IMREAD_COLOR); }

std::vector<double> numberList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string cell; std::getline(ss, cell, ',');) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (end == cell.c_str() || *end != '\0' || !(v > 0 && v <= 1)) throw std::runtime_error("--" + option + ": '" + cell + "' is not a share in (0, 1]");
    out.push_back(v);
  }
  if (out.empty()) throw std::runtime_error("--" + option + ": no values");
  return out;
}

int skinChart(const Args& a) {
  if (a.has("help") || (a.positional.size() < 2 && !a.has("published")) || !a.has("out")) {
    std::puts("usage: gazelab-cli skin chart [SAMPLE...] [--published COLOURS.csv [--exposures E,...]] --out CHART.png [--sigma BINS]\n"
              "  builds the skin chroma chart of seed 000 §3 from skin samples: SAMPLE is an image, or\n"
              "  IMAGE@x,y,w,h for a region of it that is skin only. Their CIE Lab a and b are accumulated,\n"
              "  convolved with a Gaussian of BINS (default 2.5) and normalised; written as a 16-bit PNG.\n"
              "  --published adds one chart per published skin colour (source,L,a,b,sd_L,sd_a,sd_b rows,\n"
              "  e.g. resources/tracking/skin_colours.csv), its colours seen at each exposure (shares of the\n"
              "  measuring light, default 0.25,0.5,1); the charts are united by their maximum.");
    return a.has("help") ? 0 : 2;
  }
  const double sigma = number(a, "sigma", 2.5);
  std::vector<ChromaChart> charts;
  size_t pixels = 0;
  if (a.positional.size() > 1) {
    ChromaChart chart;
    for (size_t i = 1; i < a.positional.size(); ++i) {
      const auto [file, region] = sampleSpec(a.positional[i]);
      const cv::Mat image = readColour(file);
      if (region.area() > 0 && (region & cv::Rect(0, 0, image.cols, image.rows)) != region)
        throw FileError({{file, 0, "", "the region " + a.positional[i].substr(file.size() + 1) + " reaches outside the image"}});
      chart.accumulate(image, region);
    }
    chart.finish(sigma);
    pixels = chart.samples();
    charts.push_back(chart);
  }
  size_t published = 0;
  if (a.has("published")) {
    const std::vector<double> exposures = numberList("exposures", a.has("exposures") ? a.get("exposures") : "0.25,0.5,1");
    const auto measurements = loadSkinColourMeasurements(a.get("published"));
    for (size_t i = 0; i < measurements.size(); ++i) {
      ChromaChart chart;
      chart.accumulate(skinColourSamples(measurements[i], exposures, 3000, i + 1));
      chart.finish(sigma);
      charts.push_back(chart);
    }
    published = measurements.size();
  }
  const ChromaChart chart = ChromaChart::unite(charts);
  chart.save(a.get("out"));
  std::printf("chart        %zu skin pixels from %zu samples, %zu published skin colours\nwrote        %s\n", pixels,
              a.positional.size() - 1, published, a.get("out").c_str());
  return 0;
}

int skinDetect(const Args& a) {
  if (a.has("help") || a.positional.size() < 2) {
    std::puts("usage: gazelab-cli skin detect IMAGE... [--chart CHART.png] [--threshold P] [--step N] [--mask OUT.png]\n"
              "  finds the face in each image as the largest face-shaped patch of skin (seed 000 §3) and\n"
              "  prints its box (x y width height) and centre; default chart: resources/tracking/skin_chart.png.\n"
              "  --mask writes the last image's sampled skin pixels (white) for a look at what the chart takes.");
    return a.has("help") ? 0 : 2;
  }
  const ChromaChart chart = a.has("chart") ? ChromaChart::load(a.get("chart")) : ChromaChart::defaultChart();
  SkinFaceOptions o;
  o.threshold = number(a, "threshold", o.threshold);
  o.step = static_cast<int>(number(a, "step", o.step));
  if (!(o.threshold > 0 && o.threshold <= 1) || o.step < 1 || o.step > 32)
    throw std::runtime_error("skin detect: --threshold must lie in (0, 1] and --step in 1..32");
  const SkinFaceDetector detector(chart, o);
  int found = 0;
  for (size_t i = 1; i < a.positional.size(); ++i) {
    const cv::Mat image = readColour(a.positional[i]);
    const auto face = detector.detect(image);
    if (a.has("mask") && i + 1 == a.positional.size() && !cv::imwrite(a.get("mask"), detector.skinMask(image)))
      throw FileError({{a.get("mask"), 0, "", "cannot be written"}});
    if (face) {
      ++found;
      std::printf("%s  face %d %d %d %d  centre %.1f %.1f  fill %.2f\n", a.positional[i].c_str(), face->box.x, face->box.y, face->box.width,
                  face->box.height, face->centre.x, face->centre.y, face->fill);
    } else {
      std::printf("%s  no face: no face-shaped patch of skin\n", a.positional[i].c_str());
    }
  }
  return found > 0 ? 0 : 1;
}

}  // namespace

int cmdTrack(const Args& a) {
  if (a.has("help") || a.positional.size() != 1) {
    std::puts("usage: gazelab-cli track SESSION [--out GAZE.csv] [--overlay DIR] [--from N] [--to N] [--chart CHART.png] [--rgbd RGBD.yaml] [--kinect-only]\n"
              "  runs the tracking pipeline (face, eyes, head pose, gaze) on a session's Kinect frames and writes\n"
              "  one gaze sample per frame: t_ns, source (eyes, head, none), which camera's image the eyes were read in, whether\n"
              "  they are held from the head's last frame, whether the head pose was moved by the head's stereo pair, reason, confidence, lids closed, event\n"
              "  (fixation, saccade, pursuit, blink), the skin-colour face's box, head position and forward axis, gaze origin and direction (lab frame). The eyes are read in the active head's images\n"
              "  where the session has them, unless --kinect-only. --overlay writes each frame with what was found.");
    return a.has("help") ? 0 : 2;
  }
  const std::string dir = a.positional[0];
  SessionTrackingOptions o;
  o.chart_file = a.get("chart");
  o.rgbd_calibration = a.get("rgbd");
  o.use_head_cameras = !a.has("kinect-only");
  o.from = static_cast<size_t>(number(a, "from", 0));
  if (a.has("to")) o.to = static_cast<size_t>(number(a, "to", 0));
  o.smooth_fixations_s = 0;  // each sample as tracked
  // Written whole or not at all: a refused session leaves a good GAZE.csv as it was.
  std::optional<AtomicFile> file;
  if (a.has("out")) file.emplace(a.get("out"));
  std::FILE* out = file ? file->stream() : stdout;
  if (a.has("overlay")) std::filesystem::create_directories(a.get("overlay"));
  Pose camera_to_lab = Pose::Identity();
  CameraModel color;
  bool have_setup = false;
  o.on_frame = [&](size_t i, const RgbdFrame& frame, const GazeSample& s) {
    if (!a.has("overlay")) return;
    if (!have_setup) {
      const SessionTrackingSetup setup = sessionTrackingSetup(dir, o.chart_file, o.rgbd_calibration);
      camera_to_lab = setup.camera_to_lab;
      color = setup.kinect.color;
      have_setup = true;
    }
    cv::Mat view = frame.color.clone();
    drawGazeOverlay(view, s, color, camera_to_lab);
    char name[32];
    std::snprintf(name, sizeof name, "/%06zu.png", i);
    if (!cv::imwrite(a.get("overlay") + name, view)) throw FileError({{a.get("overlay") + name, 0, "", "cannot be written"}});
  };
  o.should_stop = interrupted;
  const TrackedSession tracked = trackRecordedSession(dir, o);
  if (interrupted()) {
    std::fprintf(stderr, "gazelab-cli: track: %s after %zu frames; %s\n", interruptReason().c_str(), tracked.samples.size(),
                 file ? (a.get("out") + " was not written").c_str() : "the rows above are all");
    return exitStatusAfterInterrupt(1);
  }
  for (const auto& note : tracked.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  const std::vector<GazeSample>& samples = tracked.samples;
  const std::vector<GazeEvent>& events = tracked.events;
  int with_gaze = 0;
  for (const GazeSample& s : samples) with_gaze += s.hasGaze();
  std::fputs("t_ns,source,eyes_camera,eyes_held,head_stereo,reason,confidence,lids_closed,event,face_x,face_y,face_w,face_h,head_x,head_y,head_z,head_fx,head_fy,head_fz,gaze_ox,gaze_oy,gaze_oz,gaze_dx,gaze_dy,gaze_dz\n", out);
  for (size_t i = 0; i < samples.size(); ++i) {
    const GazeSample& s = samples[i];
    const Eigen::Vector3d hp = s.head_pose.translation(), hf = s.head_pose.linear().col(0);
    std::fprintf(out, "%lld,%s,%s,%d,%d,\"%s\",%.3f,%d,%s,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f\n", static_cast<long long>(s.stamp),
                 gazeSourceName(s.source), s.eyes_camera.c_str(), s.eyes_held ? 1 : 0, s.head_from_stereo ? 1 : 0, s.reason.c_str(), s.confidence, s.lids_closed ? 1 : 0, gazeEventName(events[i]), s.face.x, s.face.y, s.face.width, s.face.height, hp.x(), hp.y(),
                 hp.z(), hf.x(), hf.y(), hf.z(), s.gaze.origin.x(), s.gaze.origin.y(), s.gaze.origin.z(), s.gaze.direction.x(), s.gaze.direction.y(),
                 s.gaze.direction.z());
  }
  if (file) {
    file->commit();
    std::printf("tracked      %zu frames, %d with gaze\nwrote        %s\n", samples.size(), with_gaze, a.get("out").c_str());
  }
  return 0;
}

// Where a camera-frame direction points, in degrees: right of the camera's axis seen from the
// camera (as the image's x), and up.
std::pair<double, double> rightUpDeg(const Eigen::Vector3d& d) {
  return {rad2deg(std::atan2(d.x(), -d.z())), rad2deg(std::atan2(-d.y(), std::hypot(d.x(), d.z())))};
}

int cmdFace(const Args& a) {
  if (a.has("help") || a.positional.empty()) {
    std::puts("usage: gazelab-cli face IMAGE... [--fov DEG] [--upsample N] [--model FILE] [--overlay DIR]\n"
              "  finds the face in each real photograph with dlib's detector and 68 landmarks, and prints its\n"
              "  box, the skin-colour face's overlap with it, the head pose from the landmarks and a generic\n"
              "  face (solvePnP), each eye (open or shut, its pupil) and the gaze: its source, confidence and\n"
              "  angle from the camera. The lens is taken as a pinhole of DEG horizontal field (default 53);\n"
              "  --upsample 1 finds faces half as large; --overlay writes each image with what was found.");
    return a.has("help") ? 0 : 2;
  }
  if (!FaceLandmarkDetector::available())
    throw std::runtime_error("face: GazeLab was built without dlib (install Debian's libdlib-dev and libdlib-data, then rebuild)");
  const FaceLandmarkDetector detector(a.has("model") ? a.get("model") : FaceLandmarkDetector::defaultModelFile());
  const SkinFaceDetector skin(ChromaChart::defaultChart());
  const double fov = number(a, "fov", 53.0);
  LandmarkGazeOptions o;
  o.upsample = static_cast<int>(number(a, "upsample", 0));
  if (!(fov > 5 && fov < 170) || o.upsample < 0 || o.upsample > 2) throw std::runtime_error("face: --fov must lie in (5, 170) and --upsample in 0..2");
  if (a.has("overlay")) std::filesystem::create_directories(a.get("overlay"));
  int found = 0;
  for (const std::string& file : a.positional) {
    const cv::Mat image = readColour(file);
    CameraModel camera = nominalPhotoCamera(image.cols, image.rows);
    camera.fx = camera.fy = 0.5 * image.cols / std::tan(deg2rad(0.5 * fov));
    LandmarkGazeTracker tracker(detector, camera, Pose::Identity(), o);  // photographs are not a sequence
    const GazeSample s = tracker.process(image);
    std::printf("%s\n", file.c_str());
    if (!tracker.landmarks()) {
      std::printf("  no face: %s\n", s.reason.c_str());
    } else {
      ++found;
      const FaceLandmarks& lm = *tracker.landmarks();
      std::printf("  face         %d %d %d %d (dlib, score %.2f)\n", lm.box.x, lm.box.y, lm.box.width, lm.box.height, lm.score);
      if (const auto sf = skin.detect(image)) {
        const double inter = (cv::Rect2d(sf->box) & cv::Rect2d(lm.box)).area();
        std::printf("  skin colour  %d %d %d %d, IoU %.2f with dlib's\n", sf->box.x, sf->box.y, sf->box.width, sf->box.height,
                    inter / (sf->box.area() + lm.box.area() - inter));
      } else {
        std::printf("  skin colour  no face-shaped patch of skin\n");
      }
      const LandmarkHeadPose& pose = tracker.headPose();
      const auto [yaw, pitch] = rightUpDeg(pose.head_to_camera.linear().col(0));
      std::printf("  head pose    facing %.1f deg right, %.1f deg up of the camera, %.2f m away (a generic face's size), landmarks %.1f px from the model\n",
                  yaw, pitch, pose.head_to_camera.translation().norm(), pose.rms_px);
      for (int k = 0; k < 2; ++k)
        if (s.iris[k].x >= 0) std::printf("  %s eye    open, pupil %.1f %.1f\n", k == 0 ? "right" : "left ", s.iris[k].x, s.iris[k].y);
        else std::printf("  %s eye    shut (no sclera between the lids)\n", k == 0 ? "right" : "left ");
      if (s.hasGaze()) {
        const auto [gr, gu] = rightUpDeg(s.gaze.direction);
        std::printf("  gaze         %s, confidence %.2f: %.1f deg right, %.1f deg up; %.1f deg from the camera\n", gazeSourceName(s.source), s.confidence, gr, gu,
                    rad2deg(angleBetween(s.gaze.direction, -s.gaze.origin)));
      } else {
        std::printf("  gaze         none: %s\n", s.reason.c_str());
      }
    }
    if (a.has("overlay")) {
      cv::Mat view = image.clone();
      drawGazeOverlay(view, s, camera, Pose::Identity());
      const std::string out = a.get("overlay") + "/" + std::filesystem::path(file).stem().string() + ".png";
      if (!cv::imwrite(out, view)) throw FileError({{out, 0, "", "cannot be written"}});
    }
  }
  return found > 0 ? 0 : 1;
}

int cmdSkin(const Args& a) {
  if (!a.positional.empty() && a.positional[0] == "chart") return skinChart(a);
  if (!a.positional.empty() && a.positional[0] == "detect") return skinDetect(a);
  std::puts("usage: gazelab-cli skin chart|detect ... (skin chart --help, skin detect --help)");
  return a.has("help") ? 0 : 2;
}

}  // namespace gazelab::cli
