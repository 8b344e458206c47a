#include "lab/lab.h"

#include <chrono>
#include <thread>

#include "devices/active_head.h"
#include "devices/backends.h"
#include "devices/camera.h"
#include "devices/rgbd_camera.h"
#include "devices/robot.h"
#include "devices/serial/serial_active_head.h"
#include "devices/video/video_capture_camera.h"
#include "lab/lab_calibrations.h"
#include "sim/sim_lab.h"
#include "sim/sim_truth_recorder.h"
#ifdef GAZELAB_HAVE_FREENECT
#include "devices/freenect/freenect_kinect.h"
#endif
#ifdef GAZELAB_HAVE_ROS
#include "devices/ros/ros_baxter.h"
#endif

namespace gazelab {

namespace {

// The steady clock from the moment the lab opened: a real-time lab's session clock.
class ElapsedClock final : public Clock {
 public:
  ElapsedClock() : start_(std::chrono::steady_clock::now()) {}
  TimestampNs now() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// The simulator's clock, for a lab that runs as fast as it is advanced.
class SimClock final : public Clock {
 public:
  explicit SimClock(const SimLab& sim) : sim_(sim) {}
  TimestampNs now() const override { return sim_.now(); }

 private:
  const SimLab& sim_;
};

// A lab with no device at all that moves on its own: its clock is advance()'s.
class AdvancedClock final : public Clock {
 public:
  explicit AdvancedClock(const TimestampNs& t) : t_(t) {}
  TimestampNs now() const override { return t_; }

 private:
  const TimestampNs& t_;
};

}  // namespace

Lab::Lab(const LabConfig& config, std::uint64_t seed) : config_(config), seed_(seed) {
  // A backend this build lacks was refused when the lab file was read; a LabConfig made in code
  // is checked here too.
  std::vector<FileIssue> issues;
  auto check = [&](const char* device, const DeviceBackend& b) {
    if (std::string problem = backendProblem(device, b.name); !problem.empty())
      issues.push_back({config.source_file, b.line, std::string(device) + ".backend", problem});
  };
  check("kinect", config.kinect.backend);
  check("robot", config.robot_backend);
  check("active_head", config.active_head.backend);
  for (FileIssue& i : labCalibrationProblems(config)) issues.push_back(std::move(i));
  if (!issues.empty()) throw FileError(std::move(issues));
  calibrations_ = std::make_unique<LabCalibrations>(loadLabCalibrations(config));

  const std::string& kb = config.kinect.backend.name;
  const std::string& rb = config.robot_backend.name;
  const std::string& hb = config.active_head.backend.name;
  const SerialHeadConfig& sh = config.active_head.serial;
  const bool head_images_simulated = hb == "serial" && (sh.camera_source[0] == "sim" || sh.camera_source[1] == "sim");
  if (kb == "sim" || rb == "sim" || hb == "sim" || head_images_simulated) sim_ = std::make_unique<SimLab>(config, seed);
  realtime_ = (kb != "sim" && kb != "none") || (rb != "sim" && rb != "none") || (hb != "sim" && hb != "none");
  if (realtime_) clock_ = std::make_unique<ElapsedClock>();
  else if (sim_) clock_ = std::make_unique<SimClock>(*sim_);
  else clock_ = std::make_unique<AdvancedClock>(target_);

  if (kb == "sim") kinect_ = &sim_->kinect();
#ifdef GAZELAB_HAVE_FREENECT
  if (kb == "freenect") {
    real_kinect_ = std::make_unique<FreenectKinect>(config.kinect, *clock_);
    kinect_ = real_kinect_.get();
  }
#endif
  if (rb == "sim") robot_ = &sim_->robot();
#ifdef GAZELAB_HAVE_ROS
  if (rb == "ros") {
    real_robot_ = std::make_unique<RosBaxter>(config_, *clock_);
    robot_ = real_robot_.get();
  }
#endif
  if (hb == "sim") head_ = &sim_->activeHead();
  if (hb == "serial") {
    std::array<Camera*, 2> cameras{};
    for (int k = 0; k < 2; ++k) {
      const HeadCamera which = k == 0 ? HeadCamera::Left : HeadCamera::Right;
      if (sh.camera_source[k] == "sim") {
        cameras[k] = sim_->activeHead().camera(which);
        continue;
      }
      const ActiveHeadConfig& hc = config_.active_head;
      head_cameras_[k] = std::make_unique<VideoCaptureCamera>(
          std::string("Head camera ") + (k == 0 ? "left" : "right"), sh.camera_source[k], hc.width, hc.height, sh.camera_rate, *clock_,
          [this, k, &hc] {
            const ActiveHeadState s = head_->state();
            return hc.lens.at(s.zoom[k], s.focus[k], hc.width, hc.height);
          });
      cameras[k] = head_cameras_[k].get();
    }
    real_head_ = std::make_unique<SerialActiveHead>(config_.active_head, *clock_, cameras);
    head_ = real_head_.get();
  }
}

Lab::~Lab() = default;

std::vector<LabDevice> Lab::devices() const {
  std::vector<LabDevice> out;
  if (kinect_) out.push_back({"kinect", config_.kinect.backend.name, kinect_->status()});
  if (robot_) out.push_back({"robot", config_.robot_backend.name, robot_->status()});
  if (head_) out.push_back({"active_head", config_.active_head.backend.name, head_->status()});
  return out;
}

void Lab::advance(double seconds) {
  target_ += fromSeconds(seconds);
  if (realtime_) {
    const TimestampNs wait = target_ - clock_->now();
    if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
    // The simulated devices follow the real time, however late this call came.
    if (sim_) {
      const TimestampNs behind = clock_->now() - sim_->now();
      if (behind >= kNsPerSecond / 1000) sim_->step(toSeconds(behind));
      // Simulated cameras on a real head see from where the real head is, and a real robot
      // stands in the simulated world where it really is.
      if (real_head_) sim_->mountHeadOn(real_head_->state());
      if (real_robot_) sim_->mountRobotOn(real_robot_->state());
    }
  } else if (sim_) {
    sim_->step(seconds);
  }
}

bool Lab::kinectSimulated() const { return sim_ && kinect_ == &sim_->kinect(); }

std::unique_ptr<SessionAnnotator> Lab::truthRecorder(SessionWriter& writer) {
  if (!kinectSimulated()) return nullptr;
  return std::make_unique<SimTruthRecorder>(*sim_, writer);
}

}  // namespace gazelab
