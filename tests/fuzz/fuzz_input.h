#pragma once
// What every fuzz target shares: the fuzzer's bytes as a file of the reader's kind (the readers
// take paths), and the rule that a refusal is a std::exception whose message names that file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace gazelab::fuzz {

inline std::string writeInput(const std::uint8_t* data, size_t size, const std::string& name) {
  const std::string path = "/tmp/gazelab-fuzz-" + std::to_string(::getpid()) + "-" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `read(path)`; a refusal that does not name the file is a finding (abort).
template <typename Read>
void readOrRefuse(const std::string& path, Read&& read) {
  try {
    read(path);
  } catch (const std::exception& e) {
    if (std::string(e.what()).find(path.substr(path.rfind('/') + 1)) == std::string::npos) {
      std::fprintf(stderr, "refused without naming the file: %.400s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace gazelab::fuzz
