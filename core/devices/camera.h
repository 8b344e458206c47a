#pragma once
// A colour camera: Baxter's head camera, or one of the active head's zoom cameras.
#include <optional>

#include "camera/camera_model.h"
#include "devices/samples.h"

namespace gazelab {

class Camera {
 public:
  virtual ~Camera() = default;
  virtual DeviceStatus status() const = 0;
  virtual std::optional<ImageFrame> grab() = 0;
  virtual CameraModel nominalModel() const = 0;
};

}  // namespace gazelab
