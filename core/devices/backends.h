#pragma once
// The device backends GazeLab knows, and those this build has. Every build has `sim` (the
// simulated lab) and `none` (the lab has no such device); `freenect` needs libfreenect at build
// time, `ros` roscpp, `serial` the serial head driver. `device`: kinect, robot or active_head.
#include <string>
#include <vector>

namespace gazelab {

std::vector<std::string> knownBackends(const std::string& device);
std::vector<std::string> builtBackends(const std::string& device);
// Why `backend` cannot drive `device` in this build ("" when it can): names it and lists the
// backends this build has.
std::string backendProblem(const std::string& device, const std::string& backend);

}  // namespace gazelab
