#include "devices/backends.h"

#include <algorithm>

namespace gazelab {

namespace {

bool built(const std::string& backend) {
  if (backend == "sim" || backend == "none" || backend == "serial") return true;
#ifdef GAZELAB_HAVE_FREENECT
  if (backend == "freenect") return true;
#endif
#ifdef GAZELAB_HAVE_ROS
  if (backend == "ros") return true;
#endif
  return false;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::vector<std::string> knownBackends(const std::string& device) {
  if (device == "kinect") return {"sim", "freenect", "none"};
  if (device == "robot") return {"sim", "ros", "none"};
  if (device == "active_head") return {"sim", "serial", "none"};
  return {};
}

std::vector<std::string> builtBackends(const std::string& device) {
  std::vector<std::string> out;
  for (const auto& b : knownBackends(device))
    if (built(b)) out.push_back(b);
  return out;
}

std::string backendProblem(const std::string& device, const std::string& backend) {
  const auto known = knownBackends(device);
  if (std::find(known.begin(), known.end(), backend) == known.end())
    return "'" + backend + "' is not a " + device + " backend GazeLab knows; this build has: " + joined(builtBackends(device));
  if (!built(backend)) {
    const char* needs = backend == "freenect" ? " (it needs libfreenect-dev at build time)"
                        : backend == "ros"    ? " (it needs roscpp at build time)"
                                              : " (not built yet)";
    return "this build has no '" + backend + "' " + device + " backend" + needs + "; it has: " + joined(builtBackends(device));
  }
  return "";
}

}  // namespace gazelab
