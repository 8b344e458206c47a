#pragma once
// The robot's sentences spoken aloud through espeak-ng (Debian's espeak-ng) when it is installed,
// for a protocol run in real time: the participant hears what the sequencer has the robot say.
// Without espeak-ng nothing is spoken and nothing fails; the session's speech events are the
// same either way. Sentences go to the program as one argument, never through a shell.
#include <string>
#include <sys/types.h>
#include <vector>

namespace gazelab {

class SpeechSynth {
 public:
  // `program`: the synthesiser, found on PATH; `voice`: espeak-ng's -v.
  explicit SpeechSynth(std::string program = "espeak-ng", std::string voice = "en");
  ~SpeechSynth();  // waits for the sentences still being spoken
  SpeechSynth(const SpeechSynth&) = delete;
  SpeechSynth& operator=(const SpeechSynth&) = delete;

  bool available() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  // Starts speaking and returns at once; false when there is no synthesiser or it cannot start.
  bool say(const std::string& sentence);

 private:
  void reap(bool wait);
  std::string path_, voice_;
  std::vector<pid_t> children_;
};

}  // namespace gazelab
