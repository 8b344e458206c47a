#pragma once
// An active stereo head (seed 000 §2): pan, tilt and the vergence of a left and a right zoom
// camera. Joint commands are velocity commands, bounded by the head's velocity and acceleration
// limits and its joint ranges; stop() brings every joint to rest at its acceleration limit and
// latches: velocity commands are then ignored until rearm(). A real head latches the same way on
// a fault (its line lost, a servo in error), and rearm() is the operator's: it clears the
// latch once the fault is gone, and says why not when it is not.
#include <array>
#include <string>
#include <vector>

#include "devices/device_clock.h"
#include "devices/samples.h"

namespace gazelab {

class Camera;

enum class HeadJoint { Pan = 0, Tilt = 1, LeftVergence = 2, RightVergence = 3 };
enum class HeadCamera { Left = 0, Right = 1 };

struct ActiveHeadState {
  TimestampNs stamp = 0;
  std::array<double, 4> position{};  // rad, indexed by HeadJoint
  std::array<double, 4> velocity{};  // rad/s
  std::array<double, 2> zoom{};      // 0 (wide) .. 1 (tele), per camera
  std::array<double, 2> focus{};     // 0 (near) .. 1 (far), per camera
};

// The head's two images of one moment and its joints, zoom and focus then.
struct ActiveHeadFrames {
  ActiveHeadState state;
  ImageFrame left, right;
};

class ActiveHead {
 public:
  virtual ~ActiveHead() = default;
  virtual DeviceStatus status() const = 0;
  virtual ActiveHeadState state() const = 0;
  virtual void commandVelocity(const std::array<double, 4>& velocity) = 0;
  virtual void setZoomFocus(HeadCamera camera, double zoom, double focus) = 0;
  virtual void stop() = 0;
  // "" when the head moves again on commands; otherwise why it cannot yet.
  virtual std::string rearm() = 0;
  virtual bool latched() const = 0;
  virtual Camera* camera(HeadCamera which) = 0;
  // Since the last call, for the session: device_lost / device_back events, and the joint
  // readings' clock mapping (a real head's own tick counter onto the session clock).
  virtual std::vector<DeviceEvent> takeEvents() { return {}; }
  virtual std::vector<DeviceClockSample> takeClockSamples() { return {}; }
};

}  // namespace gazelab
