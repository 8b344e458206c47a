// gazelab-cli sim, demo, record and check-lab: the simulated lab, any lab's devices, lab files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "cli/progress_line.h"
#include "devices/backends.h"
#include "lab/lab.h"
#include "sim/group_session.h"
#include "lab/lab_calibrations.h"
#include "recording/session_recorder.h"
#include "experiment/calibration_capture.h"
#include "sim/sim_lab.h"
#include "sim/walking_run.h"

namespace gazelab::cli {

namespace {

void printSummary(const RecordSummary& s, const std::string& dir, Lab& lab) {
  std::printf("session      %s\n", dir.c_str());
  std::printf("status       %s\n", s.status.c_str());
  std::printf("%s    %.2f s in %.2f s wall (%.1fx real time)\n", lab.realtime() ? "recorded " : "simulated", s.lab_seconds, s.wall_seconds,
              s.wall_seconds > 0 ? s.lab_seconds / s.wall_seconds : 0.0);
  std::printf("kinect       %lld frames (RGB + 11-bit disparity)\n", static_cast<long long>(s.kinect_frames));
  std::printf("active head  %lld frames (left + right)\n", static_cast<long long>(s.head_frames));
  for (const LabDevice& d : lab.devices())
    std::printf("  %-11s %-8s %s%s\n", d.name.c_str(), d.backend.c_str(), d.status.connected ? "connected" : "not connected",
                d.status.message.empty() ? "" : (", " + d.status.message).c_str());
  if (s.device_events) std::printf("devices      %lld events (lost, back, dropped): see events.csv\n", static_cast<long long>(s.device_events));
  if (const SimLab* sim = lab.sim(); sim && !lab.realtime()) {
    double sum = 0;
    for (const auto& sac : sim->participant().saccades()) sum += sac.amplitude_deg;
    const auto n = sim->participant().saccades().size();
    std::printf("saccades     %zu (mean amplitude %.1f deg)\n", n, n ? sum / static_cast<double>(n) : 0.0);
  }
}

RecordOptions recordOptions(const Args& a) {
  RecordOptions o;
  o.seconds = number(a, "seconds", 10);
  if (o.seconds <= 0 || o.seconds > 3600) throw std::runtime_error("--seconds must lie in (0, 3600]");
  o.out_dir = a.get("out");
  o.participant = a.get("participant", "P00");
  o.head_cameras = !a.has("no-head-cameras");
  o.color_format = a.has("png") ? "png" : "jpg";
  o.follow_face = !a.has("fixed-head");
  o.fakenect_dump = a.get("fakenect", "");
  o.stop_reason = interruptReason;
  return o;
}

int record(const char* verb, Lab& lab, const RecordOptions& o) {
  ProgressLine progress("recording");
  const RecordSummary s = recordSession(lab, o, [&](double f) { progress.update(f); }, interrupted);
  progress.finish();
  printSummary(s, o.out_dir, lab);
  if (!o.fakenect_dump.empty()) std::printf("fakenect     %s (%lld frames)\n", o.fakenect_dump.c_str(), static_cast<long long>(s.kinect_frames));
  if (interrupted()) std::fprintf(stderr, "gazelab-cli: %s: %s; %s is closed, marked aborted\n", verb, interruptReason().c_str(), o.out_dir.c_str());
  return exitStatusAfterInterrupt(s.status == "complete" ? 0 : 1);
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
  if (s.vergence) std::printf("vergence     %.4f,%.4f (pass as --vergence-deg)\n", rad2deg((*s.vergence)[0]), rad2deg((*s.vergence)[1]));
  return s.views > 0 ? 0 : 1;
}

}  // namespace

int simGroup(const Args& a) {
  if (a.has("help") || !a.has("out")) {
    std::puts("usage: gazelab-cli sim group --out DIR [--people N] [--seconds S] [--seed S] [--objects N] [--moving] [--walker] [--rate HZ]\n"
              "  N people (default 3) with a robot, as a head-pose tracker on the robot's camera reports them\n"
              "  (x right, y down, z forward; the robot at the origin): DIR/tracks.csv and DIR/targets.csv for\n"
              "  `gazelab-cli vfoa --up 0,-1,0`, DIR/speech.csv (who speaks to whom, `vfoa --speech`), and the truth, DIR/truth/focus.csv (`vfoa --truth`) and\n"
              "  DIR/truth/people.yaml. --moving: bodies turn and step; --walker: someone walks past.");
    return a.has("help") ? 0 : 2;
  }
  GroupSessionOptions o;
  o.people = static_cast<int>(number(a, "people", o.people));
  o.seconds = number(a, "seconds", o.seconds);
  o.objects = static_cast<int>(number(a, "objects", o.objects));
  o.rate_hz = number(a, "rate", o.rate_hz);
  o.seed = static_cast<std::uint64_t>(number(a, "seed", 1));
  o.moving = a.has("moving");
  o.walker = a.has("walker");
  const GroupSession s = simulateGroupSession(o);
  writeGroupSession(s, a.get("out"));
  std::printf("group        %s: %zu people%s, %zu targets, %zu rows over %.0f s, %zu speaking turns\n", a.get("out").c_str(), s.people.size(),
              o.walker ? " (one walks past)" : "", s.targets.size(), s.rows.size(), o.seconds, s.speech.size());
  return 0;
}

// Seed 000 Fig. 9's run (sim/walking_run.h), recorded.
int simWalk(const Args& a) {
  if (a.has("help") || !a.has("out")) {
    std::puts("usage: gazelab-cli sim walk --out DIR [--seed S] [--lab FILE] [--no-head-cameras] [--png]\n"
              "  records Atienza & Zelinsky's Fig. 9 run on the simulated lab (19 s): a person stands 1.2 m before the\n"
              "  active head, steps in to 0.5 m, back to 3 m and in again facing the head, turns to the screen and back,\n"
              "  and sits down; the head on a stand at their face's height. `gazelab-cli plot head DIR` draws the\n"
              "  distance, zoom and vergence over time.");
    return a.has("help") ? 0 : 2;
  }
  LabConfig config = WalkingRun::lab(loadLab(a));
  config.kinect.backend = config.robot_backend = config.active_head.backend = DeviceBackend{};
  Lab lab(config, static_cast<std::uint64_t>(number(a, "seed", 1)));
  WalkingRun walk(config);
  Args b = a;
  b.options["seconds"] = std::to_string(walk.seconds());
  RecordOptions o = recordOptions(b);
  o.before_frame = [&](double t) { walk.apply(*lab.sim(), t); };
  return record("sim walk", lab, o);
}

int cmdSim(const Args& a) {
  if (!a.positional.empty() && a.positional[0] == "capture") return simCapture(a);
  if (!a.positional.empty() && a.positional[0] == "walk") return simWalk(a);
  if (!a.positional.empty() && a.positional[0] == "group") return simGroup(a);
  if (a.has("help")) {
    std::puts("usage: gazelab-cli sim --seconds N --seed S --out DIR [--lab FILE] [--participant ID] [--no-head-cameras] [--fixed-head]\n"
              "                      [--bias-deg LO,HI] [--remarks-every LO,HI] [--png] [--fakenect DUMP]\n"
              "  records N seconds of the simulated lab into DIR (a new folder): Kinect RGB + disparity,\n"
              "  robot and head states, events, and the ground truth under DIR/truth/. The active head\n"
              "  follows the face unless --fixed-head; --bias-deg draws the participant's gaze bias\n"
              "  magnitude from LO..HI degrees instead of the lab file's range. --remarks-every: the robot says\n"
              "  something every LO..HI seconds, and the participant may turn to it (the lab file's [robot]\n"
              "  remarks_every_s; the speaker-based calibration of `evaluate` needs them). --fakenect also writes the\n"
              "  Kinect's stream as a fakenect dump in DUMP, which any libfreenect program replays under\n"
              "  `fakenect DUMP PROGRAM` (docs/session-format.md).");
    return 0;
  }
  if (!a.has("out")) throw std::runtime_error("sim: --out DIR is required");
  const RecordOptions o = recordOptions(a);
  LabConfig config = loadLab(a);
  applyBiasOption(a, config);
  if (a.has("remarks-every")) {
    double lo = 0, hi = 0;
    char end = 0;
    if (std::sscanf(a.get("remarks-every").c_str(), "%lf,%lf%c", &lo, &hi, &end) != 2 || !(lo > 0) || hi < lo || hi > 600)
      throw std::runtime_error("--remarks-every: LO,HI seconds with 0 < LO <= HI <= 600 is needed, not '" + a.get("remarks-every") + "'");
    config.robot_remarks_every_s = Eigen::Vector2d(lo, hi);
  }
  // Every device simulated, whatever backends the lab file names.
  config.kinect.backend = config.robot_backend = config.active_head.backend = DeviceBackend{};
  Lab lab(config, static_cast<std::uint64_t>(number(a, "seed", 1)));
  return record("sim", lab, o);
}

int cmdRecord(const Args& a) {
  if (a.has("help") || !a.has("lab") || !a.has("out")) {
    std::puts("usage: gazelab-cli record --lab FILE --seconds N --out DIR [--seed S] [--participant ID] [--no-head-cameras]\n"
              "                         [--fixed-head] [--png] [--fakenect DUMP]\n"
              "  records N seconds of whatever devices the lab file names (each with its backend: the\n"
              "  simulated lab's, a Kinect through libfreenect, ...) into DIR, a new session folder. A lab\n"
              "  with a real device records in real time; a device that is missing or lost is a status and\n"
              "  an event, and the rest of the lab records on. Under `fakenect DUMP gazelab-cli record ...`\n"
              "  a libfreenect Kinect replays DUMP.");
    return a.has("help") ? 0 : 2;
  }
  const RecordOptions o = recordOptions(a);
  LabConfig config = loadLab(a);
  Lab lab(config, static_cast<std::uint64_t>(number(a, "seed", 1)));
  return record("record", lab, o);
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
  // Its calibration files, each loaded as the lab would load them.
  if (std::vector<FileIssue> issues = labCalibrationProblems(lab); !issues.empty()) throw FileError(std::move(issues));
  std::printf("%s: ok\n  %s\n  %zu markers, %zu objects, %zu floor spots, participant %s\n", a.positional[0].c_str(), lab.name.c_str(),
              lab.markers.size(), lab.objects.size(), lab.floor_spots.size(), lab.participant.mode.c_str());
  std::printf("  kinect %s, robot %s, active head %s (this build has: kinect %s)\n", lab.kinect.backend.name.c_str(), lab.robot_backend.name.c_str(),
              lab.active_head.backend.name.c_str(), [] {
                std::string s;
                for (const auto& b : builtBackends("kinect")) s += (s.empty() ? "" : ", ") + b;
                return s;
              }().c_str());
  const LabCalibrationFiles& c = lab.calibrations;
  for (const auto& [key, f] : {std::pair{"rgbd", &c.rgbd}, {"robot_marker", &c.robot_marker}, {"stereo", &c.stereo}, {"zoom_left", &c.zoom_left},
                               {"zoom_right", &c.zoom_right}})
    if (!f->path.empty()) std::printf("  calibration %s: %s (loads)\n", key, f->path.c_str());
  return 0;
}

}  // namespace gazelab::cli
