#pragma once
// What GazeLab's ROS nodes share: sensor_msgs/Image to and from OpenCV (the face screen and the
// head camera: bgr8, rgb8 and mono8 in; bgr8 out), and roscpp's one initialisation. An image of another encoding, or whose data does not fill its rows, is
// refused (an empty Mat, and `why` says what it was).
#include <string>

#include <opencv2/core/mat.hpp>
#include <sensor_msgs/Image.h>

namespace gazelab {

cv::Mat bgrImageOf(const sensor_msgs::Image& msg, std::string* why);
sensor_msgs::Image imageMessageOf(const cv::Mat& bgr);
// Once per process: ros::init with the lab's master and address ("" keeps the environment's).
void initRosOnce(const std::string& master, const std::string& ip, const std::string& name);

}  // namespace gazelab
