#pragma once
// A whole file read into memory, for the readers of GazeLab's text formats (lab and protocol
// files, calibration files, CSV streams): refused as a FileError naming the path when it cannot
// be opened or is larger than the reader allows, before anything is parsed.
#include <cstdint>
#include <string>

namespace gazelab {

// `what`: what the file should be, for the message ("a lab or protocol file").
std::string readTextFile(const std::string& path, std::uintmax_t max_bytes, const std::string& what);

}  // namespace gazelab
