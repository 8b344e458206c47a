// gazelab-cli sim, demo and check-lab: the simulated lab and lab files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cli/cli_args.h"
#include "recording/sim_recorder.h"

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

}  // namespace

int cmdSim(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli sim --seconds N --seed S --out DIR [--lab FILE] [--participant ID] [--no-head-cameras] [--png]\n"
              "  records N seconds of the simulated lab into DIR (a new folder): Kinect RGB + disparity,\n"
              "  robot and head states, events, and the ground truth under DIR/truth/.");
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
  const LabConfig lab = loadLab(a);
  const SimRecordSummary s = recordSimSession(lab, o, [](double f) {
    std::fprintf(stderr, "\rrecording %3.0f%%", 100 * f);
  });
  std::fprintf(stderr, "\n");
  printSummary(s, o.out_dir);
  return s.status == "complete" ? 0 : 1;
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
