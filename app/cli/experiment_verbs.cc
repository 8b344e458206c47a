// gazelab-cli run: a protocol (experiments/E1..E5) end to end on a lab (simulated by default).
#include <atomic>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "cli/progress_line.h"
#include "experiment/protocol.h"
#include "experiment/protocol_run.h"

namespace gazelab::cli {

int cmdRun(const Args& a) {
  if (a.has("help") || a.positional.empty()) {
    std::puts("usage: gazelab-cli run PROTOCOL --lab sim|FILE --participant ID --seed S --out DIR [--realtime]\n"
              "                      [--age N] [--sex female|male|other] [--glasses] [--handedness right|left|both] [--number N]\n"
              "                      [--no-head-cameras] [--png] [--bias-deg LO,HI]\n"
              "  runs PROTOCOL (E1..E5 from experiments/, or a .protocol file) end to end on a lab: `sim` is the\n"
              "  default simulated lab, FILE a lab file whose devices may be real (docs/lab-file.md), as --lab-file FILE\n"
              "  and records the session into DIR (a new folder), with every step's start and end, the\n"
              "  fixation and pursuit windows and the calibration windows as events. The participant ID is\n"
              "  a pseudonymous code (such as P07), never a name; running records their consent. --number\n"
              "  is the counterbalancing row (default: the ID's digits). A simulated lab runs as fast as it steps\n"
              "  unless --realtime; a lab with a real device runs in real time. A bad protocol file is refused\n"
              "  before anything is written. A real head held after a fault (its line lost, a servo in error)\n"
              "  moves again when the operator types r and Enter.");
    return a.has("help") ? 0 : 2;
  }
  if (!a.has("out")) throw std::runtime_error("run: --out DIR is required");
  if (!a.has("participant")) throw std::runtime_error("run: --participant ID is required (a pseudonymous code such as P07)");
  const Protocol protocol = loadProtocol(protocolFilePath(a.positional[0]));
  ParticipantRecord p;
  p.id = a.get("participant");
  p.age = static_cast<int>(number(a, "age", 0));
  p.sex = a.get("sex", "undisclosed");
  p.glasses = a.has("glasses");
  p.handedness = a.get("handedness", "undisclosed");
  p.consent = true;
  p.number = static_cast<int>(number(a, "number", participantNumberFromId(p.id)));
  if (const std::string problem = p.problem(); !problem.empty()) throw std::runtime_error("run: " + problem);
  ProtocolRunOptions o;
  o.seed = static_cast<std::uint64_t>(number(a, "seed", 1));
  o.out_dir = a.get("out");
  o.realtime = a.has("realtime");
  o.head_cameras = !a.has("no-head-cameras");
  o.color_format = a.has("png") ? "png" : "jpg";
  Args lab_args = a;
  if (a.get("lab", "sim") == "sim") lab_args.options.erase("lab");
  if (a.has("lab-file")) lab_args.options["lab"] = a.get("lab-file");
  LabConfig lab = loadLab(lab_args);
  applyBiasOption(a, lab);
  o.stop_reason = interruptReason;
  // The operator's re-arm of a head held after a fault or a stop: a line `r` on stdin.
  static std::atomic<bool> rearm{false};
  std::thread([] {
    for (std::string line; std::getline(std::cin, line);)
      if (line == "r") rearm = true;
  }).detach();
  o.rearm_requested = [] { return rearm.exchange(false); };
  ProgressLine progress("running");
  const ProtocolRunSummary s = runProtocol(lab, protocol, p, o, [&](double f) { progress.update(f); }, interrupted);
  progress.finish();
  std::printf("protocol     %s (%s), participant %s, seed %llu\n", protocol.name.c_str(), protocol.title.c_str(), p.id.c_str(),
              static_cast<unsigned long long>(o.seed));
  std::printf("status       %s (%d of %d steps)\n", s.status.c_str(), s.steps_done, s.steps);
  std::printf("session      %.1f s on the session clock, %lld Kinect frames, run in %.1f s (%.0f%% of real time)\nwrote        %s\n", s.sim_seconds,
              static_cast<long long>(s.kinect_frames), s.wall_seconds, s.sim_seconds > 0 ? 100 * s.wall_seconds / s.sim_seconds : 0.0, o.out_dir.c_str());
  if (interrupted()) std::fprintf(stderr, "gazelab-cli: run: %s; %s is closed, marked aborted\n", interruptReason().c_str(), o.out_dir.c_str());
  return exitStatusAfterInterrupt(s.status == "finished" ? 0 : 1);
}

int benchRun(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench run [PROTOCOL] [--seed S] [--no-head-cameras]\n"
              "  times a protocol (default E1) run as fast as possible on the simulated lab, recorded into a\n"
              "  temporary folder (deleted after): the wall-clock time against the session's duration. First\n"
              "  with the Kinect, as seed 001 (section 8.7) records E1, against the floor of 10%; then also\n"
              "  with the active head's two cameras (seed 000's system), unless --no-head-cameras.");
    return 0;
  }
  const std::string name = a.positional.size() > 1 ? a.positional[1] : "E1";
  const Protocol protocol = loadProtocol(protocolFilePath(name));
  const LabConfig lab = loadLab(a);
  ParticipantRecord p;
  p.id = "B01";
  p.consent = true;
  p.number = 1;
  auto timeRun = [&](bool head_cameras) {
    ProtocolRunOptions o;
    o.seed = static_cast<std::uint64_t>(number(a, "seed", 1));
    o.head_cameras = head_cameras;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gazelab_bench_run_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    o.out_dir = dir.string();
    const ProtocolRunSummary s = runProtocol(lab, protocol, p, o);
    std::filesystem::remove_all(dir);
    return s;
  };
  auto ratio = [](const ProtocolRunSummary& s) { return s.sim_seconds > 0 ? s.wall_seconds / s.sim_seconds : 0.0; };
  auto msPerFrame = [](const ProtocolRunSummary& s) { return s.kinect_frames ? 1e3 * s.wall_seconds / s.kinect_frames : 0.0; };
  const ProtocolRunSummary kinect = timeRun(false);
  std::printf("protocol     %s (%d steps, %s)\n", name.c_str(), kinect.steps, kinect.status.c_str());
  std::printf("session      %.1f s on the session clock, %lld Kinect frames\n", kinect.sim_seconds, static_cast<long long>(kinect.kinect_frames));
  std::printf("Kinect       %5.1f s of wall clock: %5.1f%% of real time, %.1f ms per frame (floor 10%%: %s)\n", kinect.wall_seconds, 100 * ratio(kinect),
              msPerFrame(kinect), ratio(kinect) < 0.10 ? "met" : "NOT met");
  bool finished = kinect.status == "finished";
  if (!a.has("no-head-cameras")) {
    const ProtocolRunSummary both = timeRun(true);
    std::printf("+ head cams  %5.1f s of wall clock: %5.1f%% of real time, %.1f ms per frame (the active head's two cameras too)\n",
                both.wall_seconds, 100 * ratio(both), msPerFrame(both));
    finished = finished && both.status == "finished";
  }
  return finished ? 0 : 1;
}

}  // namespace gazelab::cli
