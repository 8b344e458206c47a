#include "cli/cli_args.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace gazelab::cli {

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

void applyBiasOption(const Args& a, LabConfig& lab) {
  if (!a.has("bias-deg")) return;
  double lo = 0, hi = 0;
  if (std::sscanf(a.get("bias-deg").c_str(), "%lf,%lf", &lo, &hi) != 2 || lo < 0 || hi < lo || hi > 45)
    throw std::runtime_error("--bias-deg: LO,HI degrees with 0 <= LO <= HI <= 45 is needed, not '" + a.get("bias-deg") + "'");
  lab.participant.bias_deg = Eigen::Vector2d(lo, hi);
}

}  // namespace gazelab::cli
