// libFuzzer target: the lab file reader (config/lab_config.h).
#include "config/lab_config.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = gazelab::fuzz::writeInput(data, size, "fuzz.lab");
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::LabConfig::load(p); });
  return 0;
}
