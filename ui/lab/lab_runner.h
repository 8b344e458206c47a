#pragma once
// Runs the simulated lab on its own thread in real time and publishes the latest frames and
// state; the UI takes a snapshot at display rate and never blocks the pipeline.
#include <QImage>
#include <QObject>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "config/lab_config.h"
#include "devices/samples.h"
#include "geometry/pose.h"

namespace gazelab {

class SimLab;

struct LabSnapshot {
  std::int64_t frame = 0;
  double sim_time = 0;
  double kinect_fps = 0;
  QImage kinect_color, kinect_depth, head_left, head_right, robot_camera;
  std::vector<DeviceStatus> devices;
  // 3D scene state
  Pose head_pose = Pose::Identity();
  Ray gaze;
  std::string target;
  std::vector<Eigen::Vector3d> arm_points[2];
  Pose kinect_pose = Pose::Identity(), head_camera_pose[2];
};

class LabRunner : public QObject {
  Q_OBJECT
 public:
  LabRunner(const LabConfig& lab, std::uint64_t seed, QObject* parent = nullptr);
  ~LabRunner() override;

  void start();
  void stop();
  LabSnapshot snapshot() const;
  const LabConfig& lab() const { return lab_; }

 private:
  void run();
  LabConfig lab_;
  std::uint64_t seed_;
  std::unique_ptr<SimLab> sim_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;
  LabSnapshot latest_;
};

QImage toQImage(const cv::Mat& bgr);
QImage disparityToColorMap(const cv::Mat& disparity);

}  // namespace gazelab
