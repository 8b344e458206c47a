#pragma once
// A Kinect v1 through libfreenect's asynchronous API (Debian's libfreenect-dev): 640x480 RGB
// and 11-bit raw disparity at 30 Hz on libfreenect's own thread, each depth frame paired with
// the colour frame of the same moment by their device timestamps (60 MHz ticks, within half a
// frame), mapped onto the session clock (devices/device_clock.h); the tilt motor (clamped to
// +-27 degrees), the LED and the accelerometer. The device is the one with the lab file's serial
// number, or the first.
//
// No device: the status says "no Kinect found" and the backend keeps looking, every second at
// first and every 8 s after a while.
// A device lost mid-stream (libfreenect reports an error, or no frame for two seconds): a
// device_lost event, and the same search until it delivers frames again (device_back). Frames
// wait in a queue of three seconds for grab(); when the caller falls further behind, the
// oldest are dropped and counted in a frames_dropped event. Under Debian's fakenect the same
// code replays a recorded dump; the dump's end is a lost device.
#include <memory>
#include <string>

#include "config/lab_config.h"
#include "devices/rgbd_camera.h"
#include "util/clock.h"

namespace gazelab {

class FreenectKinect final : public RgbdCamera {
 public:
  // `clock`: the session clock, which stamps each frame's arrival; it must outlive this.
  FreenectKinect(const KinectConfig& config, const Clock& clock);
  ~FreenectKinect() override;
  FreenectKinect(const FreenectKinect&) = delete;
  FreenectKinect& operator=(const FreenectKinect&) = delete;

  DeviceStatus status() const override;
  std::optional<RgbdFrame> grab() override;
  CameraModel nominalColorModel() const override { return config_.color; }
  CameraModel nominalDepthModel() const override { return config_.depth; }
  void setTilt(double degrees) override;
  TiltState tiltState() const override;
  std::vector<DeviceEvent> takeEvents() override;
  std::vector<DeviceClockSample> takeClockSamples() override;

  enum class Led { Off = 0, Green = 1, Red = 2, Yellow = 3, BlinkGreen = 4, BlinkRedYellow = 6 };
  void setLed(Led led);

 private:
  struct Impl;
  KinectConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazelab
