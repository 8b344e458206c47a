#pragma once
// What devices deliver: timestamped samples on the one session clock (util/clock.h).
#include <array>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "util/clock.h"

namespace gazelab {

struct DeviceStatus {
  std::string name;
  bool connected = false;
  bool fault = false;
  std::string message;     // what is wrong, when fault
  double frame_rate = 0;   // measured, Hz
};

// What happened to a device, for the session's events.csv: "device_lost" (the detail says
// why), "device_back", "frames_dropped".
struct DeviceEvent {
  TimestampNs stamp = 0;
  std::string kind;
  std::string detail;
};

struct ImageFrame {
  TimestampNs stamp = 0;
  std::int64_t index = 0;
  cv::Mat image;  // CV_8UC3, BGR (OpenCV's order)
};

struct RgbdFrame {
  TimestampNs stamp = 0;
  std::int64_t index = 0;
  cv::Mat color;      // 640x480 CV_8UC3 BGR
  cv::Mat disparity;  // 640x480 CV_16UC1, raw 11-bit Kinect disparity; 2047 = no reading
};

// The Kinect's motor and accelerometer (freenect_raw_tilt_state).
struct TiltState {
  TimestampNs stamp = 0;
  double tilt_deg = 0;
  Eigen::Vector3d accelerometer = Eigen::Vector3d(0, 9.81, 0);  // m/s^2 in the device frame
  bool moving = false;
};

}  // namespace gazelab
