#include "cli/progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace gazelab::cli {

ProgressLine::ProgressLine(std::string label) : label_(std::move(label)), terminal_(isatty(STDERR_FILENO) == 1) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(double fraction, const std::string& detail) {
  const std::lock_guard<std::mutex> lock(mutex_);
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  const std::string tail = detail.empty() ? "" : "  " + detail;
  if (terminal_) {
    std::fprintf(stderr, "\r%s %3.0f%%%s   ", label_.c_str(), 100 * fraction, tail.c_str());
    open_ = true;
    return;
  }
  const int tenths = static_cast<int>(std::floor(10 * fraction + 1e-9));
  if (tenths <= tenths_) return;
  tenths_ = tenths;
  std::fprintf(stderr, "%s %3d%%%s\n", label_.c_str(), 10 * tenths, tail.c_str());
}

void ProgressLine::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (open_) std::fputc('\n', stderr);
  open_ = false;
  tenths_ = -1;
}

}  // namespace gazelab::cli
