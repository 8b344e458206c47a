#pragma once
// An active stereo head (seed 000 §2): pan, tilt and the vergence of a left and a right zoom
// camera. Joint commands are velocity commands, bounded by the head's velocity and acceleration
// limits and its joint ranges; stop() brings every joint to rest at its acceleration limit.
#include <array>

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
  virtual Camera* camera(HeadCamera which) = 0;
};

}  // namespace gazelab
