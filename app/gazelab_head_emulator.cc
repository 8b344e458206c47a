// gazelab-head-emulator: the active head's serial devices, emulated on pseudo-terminals, for a
// lab whose head backend is `serial` with no head attached (docs/serial-head.md). It makes
// DIR/servos (the Dynamixel chain: pan, tilt, left and right vergence) and DIR/cameras (two VISCA
// block cameras in a daisy chain), links that follow the emulated lines as udev's do, and runs
// until SIGINT or SIGTERM. Faults on demand: SIGUSR1 unplugs the servo line and SIGUSR2 plugs it
// in again; --unplug-at S --unplug-for S does the same on a schedule.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "devices/serial/emulator_runner.h"
#include "devices/serial/servo_chain_emulator.h"
#include "devices/serial/visca_camera_emulator.h"

namespace {

volatile std::sig_atomic_t g_quit = 0, g_unplug = 0, g_plug = 0;

void usage() {
  std::puts(
      "usage: gazelab-head-emulator --dir DIR [--servo-ids 1,2,3,4] [--cameras 2] [--unplug-at S --unplug-for S]\n"
      "  Emulates the serial head's servo chain at DIR/servos and its VISCA cameras at DIR/cameras,\n"
      "  until SIGINT or SIGTERM. SIGUSR1 unplugs the servo line, SIGUSR2 plugs it in again.");
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  std::vector<std::uint8_t> ids{1, 2, 3, 4};
  int cameras = 2;
  double unplug_at = -1, unplug_for = 0;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "gazelab-head-emulator: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--dir") dir = value();
    else if (a == "--servo-ids") {
      ids.clear();
      std::stringstream in(value());
      for (std::string id; std::getline(in, id, ',');) ids.push_back(static_cast<std::uint8_t>(std::stoi(id)));
    } else if (a == "--cameras") cameras = std::stoi(value());
    else if (a == "--unplug-at") unplug_at = std::stod(value());
    else if (a == "--unplug-for") unplug_for = std::stod(value());
    else if (a == "--help" || a == "-h") return usage(), 0;
    else {
      std::fprintf(stderr, "gazelab-head-emulator: unknown option %s\n", a.c_str());
      usage();
      return 2;
    }
  }
  if (dir.empty() || ids.size() != 4 || cameras < 2 || cameras > 7) {
    usage();
    return 2;
  }
  try {
    std::filesystem::create_directories(dir);
    gazelab::EmulatorRunner<gazelab::ServoChainEmulator> servos(dir + "/servos", ids);
    gazelab::EmulatorRunner<gazelab::ViscaCameraEmulator> chain(dir + "/cameras", cameras);
    std::signal(SIGINT, [](int) { g_quit = 1; });
    std::signal(SIGTERM, [](int) { g_quit = 1; });
    std::signal(SIGUSR1, [](int) { g_unplug = 1; });
    std::signal(SIGUSR2, [](int) { g_plug = 1; });
    std::printf("gazelab-head-emulator: servos %s, cameras %s\n", servos.link().c_str(), chain.link().c_str());
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    bool scheduled_out = false, scheduled_back = false;
    while (!g_quit) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (unplug_at >= 0 && !scheduled_out && t >= unplug_at) scheduled_out = g_unplug = 1;
      if (scheduled_out && !scheduled_back && t >= unplug_at + unplug_for) scheduled_back = g_plug = 1;
      if (g_unplug) {
        g_unplug = 0;
        servos.unplug();
        std::printf("gazelab-head-emulator: servo line unplugged at %.3f s\n", t);
        std::fflush(stdout);
      }
      if (g_plug) {
        g_plug = 0;
        servos.plugIn();
        std::printf("gazelab-head-emulator: servo line plugged in at %.3f s\n", t);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab-head-emulator: %s\n", e.what());
    return 1;
  }
  return 0;
}
