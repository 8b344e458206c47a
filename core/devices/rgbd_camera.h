#pragma once
// An RGB-D camera: a Kinect v1 (640x480 colour and 11-bit raw disparity at 30 Hz, a tilt motor
// and an accelerometer), real through libfreenect or simulated.
#include <optional>
#include <vector>

#include "camera/camera_model.h"
#include "devices/device_clock.h"
#include "devices/samples.h"

namespace gazelab {

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  virtual DeviceStatus status() const = 0;
  // The next frame; nothing when the device has none (disconnected, end of a replay).
  virtual std::optional<RgbdFrame> grab() = 0;
  // The nominal (factory) models; calibration estimates the true ones.
  virtual CameraModel nominalColorModel() const = 0;
  virtual CameraModel nominalDepthModel() const = 0;
  virtual void setTilt(double degrees) = 0;  // clamped to the motor's +-27 degrees
  virtual TiltState tiltState() const = 0;
  // What happened since the last call (lost, back, dropped frames); a device that cannot be
  // lost has nothing to say.
  virtual std::vector<DeviceEvent> takeEvents() { return {}; }
  // How the device's own timestamps were mapped onto the session clock since the last call
  // (nothing for a device stamped on the session clock already).
  virtual std::vector<DeviceClockSample> takeClockSamples() { return {}; }
};

}  // namespace gazelab
