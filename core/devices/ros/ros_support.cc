#include "devices/ros/ros_support.h"

#include <map>
#include <mutex>

#include <opencv2/imgproc.hpp>
#include <ros/ros.h>

namespace gazelab {

void initRosOnce(const std::string& master, const std::string& ip, const std::string& name) {
  static std::once_flag once;
  std::call_once(once, [&] {
    std::map<std::string, std::string> remappings;
    if (!master.empty()) remappings["__master"] = master;
    if (!ip.empty()) remappings["__ip"] = ip;
    ros::init(remappings, name, ros::init_options::AnonymousName | ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
    // A master that is down fails a call within half a second instead of retrying forever.
    ros::master::setRetryTimeout(ros::WallDuration(0.5));
  });
}


cv::Mat bgrImageOf(const sensor_msgs::Image& msg, std::string* why) {
  const int channels = msg.encoding == "bgr8" || msg.encoding == "rgb8" ? 3 : msg.encoding == "mono8" ? 1 : 0;
  if (channels == 0) {
    *why = "encoding '" + msg.encoding + "' (bgr8, rgb8 or mono8 are read)";
    return {};
  }
  if (msg.width == 0 || msg.height == 0 || msg.step < msg.width * channels || msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height) {
    *why = "a " + std::to_string(msg.width) + "x" + std::to_string(msg.height) + " image whose " + std::to_string(msg.data.size()) +
           " bytes do not fill its rows";
    return {};
  }
  const cv::Mat view(static_cast<int>(msg.height), static_cast<int>(msg.width), channels == 3 ? CV_8UC3 : CV_8UC1,
                     const_cast<std::uint8_t*>(msg.data.data()), msg.step);
  cv::Mat out;
  if (msg.encoding == "bgr8") out = view.clone();
  else if (msg.encoding == "rgb8") cv::cvtColor(view, out, cv::COLOR_RGB2BGR);
  else cv::cvtColor(view, out, cv::COLOR_GRAY2BGR);
  return out;
}

sensor_msgs::Image imageMessageOf(const cv::Mat& bgr) {
  sensor_msgs::Image m;
  m.height = static_cast<std::uint32_t>(bgr.rows);
  m.width = static_cast<std::uint32_t>(bgr.cols);
  m.encoding = "bgr8";
  m.step = static_cast<std::uint32_t>(bgr.cols * 3);
  m.data.resize(static_cast<std::size_t>(m.step) * m.height);
  cv::Mat dst(bgr.rows, bgr.cols, CV_8UC3, m.data.data(), m.step);
  if (bgr.type() == CV_8UC3) bgr.copyTo(dst);
  else if (bgr.type() == CV_8UC1) cv::cvtColor(bgr, dst, cv::COLOR_GRAY2BGR);
  else if (bgr.type() == CV_8UC4) cv::cvtColor(bgr, dst, cv::COLOR_BGRA2BGR);
  return m;
}

}  // namespace gazelab
