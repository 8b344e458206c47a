#include "devices/speech_synth.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

extern char** environ;

namespace gazelab {

namespace {

std::string findOnPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : std::string();
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

}  // namespace

SpeechSynth::SpeechSynth(std::string program, std::string voice) : path_(findOnPath(program)), voice_(std::move(voice)) {}

SpeechSynth::~SpeechSynth() { reap(true); }

void SpeechSynth::reap(bool wait) {
  for (auto it = children_.begin(); it != children_.end();) {
    int status = 0;
    if (waitpid(*it, &status, wait ? 0 : WNOHANG) != 0) it = children_.erase(it);
    else ++it;
  }
}

bool SpeechSynth::say(const std::string& sentence) {
  reap(false);
  if (path_.empty() || sentence.empty()) return false;
  std::string v = voice_, dashes = "--", program = path_, flag = "-v";
  std::string text = sentence;
  char* argv[] = {program.data(), flag.data(), v.data(), dashes.data(), text.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, path_.c_str(), nullptr, nullptr, argv, environ) != 0) return false;
  children_.push_back(pid);
  return true;
}

}  // namespace gazelab
