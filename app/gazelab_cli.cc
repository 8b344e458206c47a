// gazelab-cli: the headless workstation. Verbs: sim, check-lab, bench, demo.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "config/key_value_file.h"
#include "config/lab_config.h"
#include "devices/rgbd_camera.h"
#include "recording/sim_recorder.h"
#include "sim/sim_lab.h"

namespace {

using namespace gazelab;

const char* kUsage = R"(gazelab-cli: GazeLab's headless workstation

usage: gazelab-cli VERB [options]     gazelab-cli VERB --help for a verb's options

verbs:
  sim        record a session of the simulated lab
  demo       record a short simulated session into a temporary folder and summarise it
  check-lab  validate a lab file and list what it holds
  bench      measure the simulated lab's frame rate (Kinect RGB + disparity, 640x480, one core)
)";

struct Args {
  std::map<std::string, std::string> options;
  std::vector<std::string> positional;
  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& fallback = {}) const {
    auto it = options.find(k);
    return it == options.end() ? fallback : it->second;
  }
};

// --key value and --flag; flags listed in `flags` take no value.
Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& flags) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) == 0) {
      const std::string key = s.substr(2);
      if (std::find(flags.begin(), flags.end(), key) != flags.end() || key == "help") a.options[key] = "1";
      else if (i + 1 < argc) a.options[key] = argv[++i];
      else throw std::runtime_error("option --" + key + " needs a value");
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

double number(const Args& a, const std::string& key, double fallback) {
  if (!a.has(key)) return fallback;
  char* end = nullptr;
  const double v = std::strtod(a.get(key).c_str(), &end);
  if (end == a.get(key).c_str() || *end) throw std::runtime_error("--" + key + ": '" + a.get(key) + "' is not a number");
  return v;
}

LabConfig loadLab(const Args& a) { return LabConfig::load(a.get("lab", defaultLabFilePath())); }

void printSummary(const SimRecordSummary& s, const std::string& dir) {
  std::printf("session      %s\n", dir.c_str());
  std::printf("status       %s\n", s.status.c_str());
  std::printf("simulated    %.2f s in %.2f s wall (%.1fx real time)\n", s.sim_seconds, s.wall_seconds,
              s.wall_seconds > 0 ? s.sim_seconds / s.wall_seconds : 0.0);
  std::printf("kinect       %lld frames (RGB + 11-bit disparity)\n", static_cast<long long>(s.kinect_frames));
  std::printf("active head  %lld frames (left + right)\n", static_cast<long long>(s.head_frames));
  std::printf("saccades     %d (mean amplitude %.1f deg)\n", s.saccades, s.mean_saccade_amplitude_deg);
}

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

int cmdBench(const Args& a) {
  if (a.has("help")) {
    std::puts("usage: gazelab-cli bench [--frames N] [--repeats R] [--seed S]\n"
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    std::fputs(kUsage, stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string verb = argv[1];
  try {
    const Args a = parseArgs(argc, argv, 2, {"no-head-cameras", "png"});
    if (verb == "sim") return cmdSim(a);
    if (verb == "demo") return cmdDemo(a);
    if (verb == "check-lab") return cmdCheckLab(a);
    if (verb == "bench") return cmdBench(a);
    std::fprintf(stderr, "gazelab-cli: unknown verb '%s'\n\n%s", verb.c_str(), kUsage);
    return 2;
  } catch (const gazelab::FileError& e) {
    std::fprintf(stderr, "gazelab-cli: the file was refused:\n%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab-cli: %s\n", e.what());
    return 1;
  }
}
