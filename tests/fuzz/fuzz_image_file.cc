// libFuzzer target: image files (recording/image_file.h), their headers judged before decoding.
#include <opencv2/imgcodecs.hpp>

#include "fuzz_input.h"
#include "recording/image_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = gazelab::fuzz::writeInput(data, size, "fuzz.img");
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::readImageFile(p, cv::IMREAD_UNCHANGED); });
  return 0;
}
