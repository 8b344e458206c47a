// libFuzzer target: the calibration file readers (calibration/calibration_file.h), the RGB-D
// one, which reads the camera file's keys too.
#include "calibration/calibration_file.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/stereo_calibration.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = gazelab::fuzz::writeInput(data, size, "fuzz.yaml");
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::loadRgbdCalibration(p); });
  gazelab::fuzz::readOrRefuse(path, [](const std::string& p) { gazelab::loadStereoCalibration(p); });
  return 0;
}
