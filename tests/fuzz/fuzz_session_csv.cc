// libFuzzer target: the session's CSV reader (recording/session_reader.h).
#include "fuzz_input.h"
#include "recording/session_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = gazelab::fuzz::writeInput(data, size, "fuzz.csv");
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::readCsv(p); });
  return 0;
}
