#pragma once
// gazelab-cli's command line: --key value options, --flags and positional words.
#include <map>
#include <string>
#include <vector>

#include "config/lab_config.h"

namespace gazelab::cli {

struct Args {
  std::map<std::string, std::string> options;
  std::vector<std::string> positional;
  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& fallback = {}) const {
    auto it = options.find(k);
    return it == options.end() ? fallback : it->second;
  }
};

// --key value and --flag; flags listed in `flags` (and --help) take no value.
Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& flags);
// Throws naming the first option that `verb` does not know and the nearest one it does
// ("sim: unknown option --secnds; did you mean --seconds?"). --help is always known.
void refuseUnknownOptions(const Args& a, const std::string& verb, const std::vector<std::string>& known);
// The option as a number, or `fallback` when absent; throws naming the option when malformed.
double number(const Args& a, const std::string& key, double fallback);
LabConfig loadLab(const Args& a);
// --bias-deg LO,HI: the participant's gaze bias magnitude range instead of the lab file's.
void applyBiasOption(const Args& a, LabConfig& lab);

// The verbs, each printing its own --help.
int cmdSim(const Args& a);
int cmdDemo(const Args& a);
int cmdCheckLab(const Args& a);
int cmdRecord(const Args& a);
int cmdBench(const Args& a);
int cmdCalibrate(const Args& a);
int cmdSkin(const Args& a);
int cmdEvaluate(const Args& a);
int cmdTrack(const Args& a);
int cmdFace(const Args& a);
int cmdRun(const Args& a);
int cmdVfoa(const Args& a);
int cmdPlot(const Args& a);
int benchRun(const Args& a);  // bench run

}  // namespace gazelab::cli
