// gazelab-cli plot: a session's figures as PNG files.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "analysis/head_control_record.h"
#include "cli/cli_args.h"
#include "config/lab_config.h"
#include "recording/session_reader.h"

namespace gazelab::cli {

int cmdPlot(const Args& a) {
  if (a.has("help") || a.positional.size() != 2 || a.positional[0] != "head" || !a.has("out")) {
    std::puts("usage: gazelab-cli plot head SESSION --out DIR [--lab FILE]\n"
              "  the active head's control over a session, as Atienza & Zelinsky's Fig. 9 plots it: the face's distance\n"
              "  from the head, each camera's zoom and the vergence angle over time, over a band showing who drove the\n"
              "  head (the tracker, the skin-colour follower or nobody); DIR/head_distance.png, head_zoom.png and\n"
              "  head_vergence.png, and a summary on stdout, with every command checked against the head's limits (the\n"
              "  lab file's: --lab, else the one the session names, else the default lab).");
    return a.has("help") ? 0 : 2;
  }
  const std::string session = a.positional[1], out = a.get("out");
  const HeadControlRecord r = readHeadControlRecord(session);
  std::filesystem::create_directories(out);
  for (const auto& [name, image] : headControlPlots(r)) {
    const std::string path = out + "/head_" + name + ".png";
    if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot be written");
    std::printf("wrote %s\n", path.c_str());
  }
  const double total = r.seconds[0] + r.seconds[1] + r.seconds[2];
  std::printf("%zu control cycles over %.1f s: the tracker drove %.1f%%, the skin-colour follower %.1f%%, nobody %.1f%%; %d hand-overs\n", r.t.size(),
              total, total > 0 ? 100 * r.seconds[1] / total : 0.0, total > 0 ? 100 * r.seconds[2] / total : 0.0, total > 0 ? 100 * r.seconds[0] / total : 0.0,
              r.handovers);
  LabConfig lab;
  const std::string named = SessionReader(session).metadata("lab_file");
  if (a.has("lab")) lab = loadLab(a);
  else lab = LabConfig::load(!named.empty() && std::filesystem::exists(named) ? named : defaultLabFilePath());
  const std::vector<std::string> beyond = headCommandsBeyondLimits(r, lab.active_head);
  std::printf("%zu of %zu commands beyond the head's limits (%s)\n", beyond.size(), r.t.size(), lab.source_file.c_str());
  for (size_t i = 0; i < beyond.size() && i < 10; ++i) std::printf("  %s\n", beyond[i].c_str());
  return beyond.empty() ? 0 : 1;
}

}  // namespace gazelab::cli
