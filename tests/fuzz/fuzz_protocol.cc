// libFuzzer target: the protocol reader (experiment/protocol.h).
#include "experiment/protocol.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = gazelab::fuzz::writeInput(data, size, "fuzz.protocol");
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::loadProtocol(p); });
  return 0;
}
