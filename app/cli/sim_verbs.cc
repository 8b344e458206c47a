// gazelab-cli sim, demo and check-lab: the simulated lab and lab files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "cli/progress_line.h"
#include "recording/sim_recorder.h"
#include "sim/calibration_capture.h"

namespace gazelab::cli {

namespace {

void printSummary(const SimRecordSummary& s, const std::string& dir) {
  std::printf("session      %s\n", dir.c_str());
  std::printf("status       %s\n", s.status.c_str());
  std::printf("simulated    %.2f s in %.2f s wall (%.1fx real time)\n", s.sim_seconds, s.wall_seconds,
              s.wall_seconds > 0 ? s.sim_seconds / s.wall_seconds : 0.0);
  std::printf("kinect       %lld frames (RGB + 11-bit disparity)\n", static_cast<long long>(s.kinect_frames));
  std::printf("active head  %lld frames (left + right)\n", static_cast<long long>(s.head_frames));
  std::printf("saccades     %d (mean amplitude %.1f deg)\n", s.saccades, s.mean_saccade_amplitude_deg);
}

int simCapture(const Args& a) {
  if (a.has("help") || a.positional.size() < 2) {
    std::puts("usage: gazelab-cli sim capture KIND --out DIR [--seed S] [--views N] [--settings N] [--focus-distance M]\n"
              "                              [--lab FILE]\n"
              "  records a calibration capture on the simulated lab into DIR, the folder `gazelab-cli calibrate KIND`\n"
              "  reads. KIND: camera (the Kinect's colour camera), stereo (the active head's pair), rgbd (Kinect\n"
              "  colour, raw disparity and IR), zoom (the head's left camera at N lens settings, default 9) or\n"
              "  robot-marker (Baxter's hand marker seen by the Kinect at planned hand poses). N views per camera\n"
              "  (default 20). For zoom, a focus sweep per setting first, with the board at M metres (default 1.2),\n"
              "  gives the focus table (DIR/focus_sweeps.csv) the views are taken at. The simulator's true values\n"
              "  go to DIR/truth.yaml, for evaluation only.");
    return a.has("help") ? 0 : 2;
  }
  if (!a.has("out")) throw std::runtime_error("sim capture: --out DIR is required");
  SimCaptureOptions o;
  try {
    o.kind = parseCaptureKind(a.positional[1]);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("sim capture: ") + e.what());
  }
  o.out_dir = a.get("out");
  o.seed = static_cast<std::uint64_t>(number(a, "seed", 1));
  o.views = static_cast<int>(number(a, "views", 20));
  o.zoom_settings = static_cast<int>(number(a, "settings", 9));
  o.focus_distance = number(a, "focus-distance", kFocusTableDistance);
  if (!(o.focus_distance >= 0.5 && o.focus_distance <= 5)) throw std::runtime_error("sim capture: --focus-distance must lie in 0.5..5 m");
  if (o.views < 1 || o.views > 500) throw std::runtime_error("sim capture: --views must lie in 1..500");
  if (o.zoom_settings < 7 || o.zoom_settings > 50) throw std::runtime_error("sim capture: --settings must lie in 7..50 (Eq. 1 has six terms)");
  ProgressLine progress("capturing");
  o.progress = [&](double f) { progress.update(f); };
  const SimCaptureSummary s = captureSimulated(loadLab(a), o);
  progress.finish();
  std::printf("capture      %s (%s)\n", o.out_dir.c_str(), a.positional[1].c_str());
  std::printf("views        %d kept of %d tried\n", s.views, s.attempts);
  std::printf("board        %s (pass as --board and --square)\n", s.board.c_str());
  return s.views > 0 ? 0 : 1;
}

}  // namespace

int cmdSim(const Args& a) {
  if (!a.positional.empty() && a.positional[0] == "capture") return simCapture(a);
  if (a.has("help")) {
    std::puts("usage: gazelab-cli sim --seconds N --seed S --out DIR [--lab FILE] [--participant ID] [--no-head-cameras] [--fixed-head]\n"
              "                      [--bias-deg LO,HI] [--png]\n"
              "  records N seconds of the simulated lab into DIR (a new folder): Kinect RGB + disparity,\n"
              "  robot and head states, events, and the ground truth under DIR/truth/. The active head\n"
              "  follows the face unless --fixed-head; --bias-deg draws the participant's gaze bias\n"
              "  magnitude from LO..HI degrees instead of the lab file's range.");
    return 0;
  }
  if (!a.has("out")) throw std::runtime_error("sim: --out DIR is required");
  SimRecordOptions o;
  o.seconds = number(a, "seconds", 10);
  if (o.seconds <= 0 || o.seconds > 3600) throw std::runtime_error("--seconds must lie in (0, 3600]");
  o.seed = static_cast<std::uint64_t>(number(a, "seed", 1));
  o.out_dir = a.get("out");
  o.participant = a.get("participant", "P00");
  o.head_cameras = !a.has("no-head-cameras");
  o.color_format = a.has("png") ? "png" : "jpg";
  o.follow_face = !a.has("fixed-head");
  LabConfig lab = loadLab(a);
  applyBiasOption(a, lab);
  o.stop_reason = interruptReason;
  ProgressLine progress("recording");
  const SimRecordSummary s = recordSimSession(lab, o, [&](double f) { progress.update(f); }, interrupted);
  progress.finish();
  printSummary(s, o.out_dir);
  if (interrupted()) std::fprintf(stderr, "gazelab-cli: sim: %s; %s is closed, marked aborted\n", interruptReason().c_str(), o.out_dir.c_str());
  return exitStatusAfterInterrupt(s.status == "complete" ? 0 : 1);
}

int cmdDemo(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli demo [--seconds N] [--seed S] [--out DIR]\n  records a short simulated session (default 5 s) and prints its summary.");
    return 0;
  }
  Args b = a;
  if (!b.has("out")) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("gazelab-demo-" + std::to_string(std::chrono::system_clock::now().time_since_epoch().count()));
    b.options["out"] = dir.string();
  }
  if (!b.has("seconds")) b.options["seconds"] = "5";
  return cmdSim(b);
}

int cmdCheckLab(const Args& a) {
  if (a.has("help") || a.positional.empty()) {
    std::puts("usage: gazelab-cli check-lab FILE\n  validates a lab file; every problem is reported with its line and field.");
    return a.has("help") ? 0 : 2;
  }
  const LabConfig lab = LabConfig::load(a.positional[0]);
  std::printf("%s: ok\n  %s\n  %zu markers, %zu objects, %zu floor spots, participant %s\n", a.positional[0].c_str(), lab.name.c_str(),
              lab.markers.size(), lab.objects.size(), lab.floor_spots.size(), lab.participant.mode.c_str());
  return 0;
}

}  // namespace gazelab::cli
