#include "devices/speech_synth.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

namespace fs = std::filesystem;

// A stand-in synthesiser that writes the arguments it was given, one per line.
fs::path fakeSynth(const fs::path& dir) {
  const fs::path script = dir / "fake-espeak";
  std::ofstream(script) << "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> \"" << (dir / "said.txt").string() << "\"\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

TEST(SpeechSynth, PassesTheSentenceAsOneArgumentWithoutAShell) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_speech_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    SpeechSynth speech(fakeSynth(dir).string(), "en");
    ASSERT_TRUE(speech.available());
    EXPECT_TRUE(speech.say("Please, fix my right hand; $(touch pwned) and `id`"));
  }  // waits for it
  std::ifstream in(dir / "said.txt");
  std::stringstream said;
  said << in.rdbuf();
  EXPECT_EQ(said.str(), "-v\nen\n--\nPlease, fix my right hand; $(touch pwned) and `id`\n");
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists("pwned"));
  fs::remove_all(dir);
}

TEST(SpeechSynth, WithoutASynthesiserNothingIsSpokenAndNothingFails) {
  SpeechSynth speech("gazelab-no-such-synthesiser");
  EXPECT_FALSE(speech.available());
  EXPECT_FALSE(speech.say("Hello"));
}

}  // namespace
}  // namespace gazelab
