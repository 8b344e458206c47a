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

namespace {

size_t editDistance(const std::string& x, const std::string& y) {
  std::vector<size_t> row(y.size() + 1);
  for (size_t j = 0; j <= y.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= x.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= y.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (x[i - 1] == y[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[y.size()];
}

}  // namespace

void refuseUnknownOptions(const Args& a, const std::string& verb, const std::vector<std::string>& known) {
  for (const auto& [key, value] : a.options) {
    if (key == "help" || std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string message = verb + ": unknown option --" + key;
    if (known.empty()) throw std::runtime_error(message + "; " + verb + " takes no options (see --help)");
    const auto nearest = std::min_element(known.begin(), known.end(), [&](const std::string& x, const std::string& y) {
      return editDistance(key, x) < editDistance(key, y);
    });
    if (editDistance(key, *nearest) <= std::max<size_t>(2, key.size() / 3)) message += "; did you mean --" + *nearest + "?";
    else {
      message += "; it knows";
      for (const auto& k : known) message += " --" + k;
    }
    throw std::runtime_error(message);
  }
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
