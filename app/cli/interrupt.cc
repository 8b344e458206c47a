#include "cli/interrupt.h"

#include <atomic>
#include <csignal>

#include <unistd.h>

namespace gazelab::cli {

namespace {

std::atomic<int> g_signal{0};

extern "C" void onInterrupt(int signal) {
  if (g_signal.exchange(signal) != 0) _exit(128 + signal);  // the second: at once
  static const char kSaid[] = "\ngazelab-cli: stopping at the next step (again to end at once)\n";
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kSaid, sizeof kSaid - 1);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() { return g_signal.load() != 0; }

std::string interruptReason() {
  switch (g_signal.load()) {
    case 0: return "";
    case SIGINT: return "interrupted by SIGINT (Ctrl-C)";
    case SIGTERM: return "interrupted by SIGTERM";
    default: return "interrupted by signal " + std::to_string(g_signal.load());
  }
}

int exitStatusAfterInterrupt(int otherwise) { return g_signal.load() ? 128 + g_signal.load() : otherwise; }

}  // namespace gazelab::cli
