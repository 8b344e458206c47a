#pragma once
// A lab: the devices its lab file names, each driven by the backend its section's `backend`
// key says (devices/backends.h: sim, freenect, serial, none; the simulated lab by default), on one
// session clock, with the lab's calibration files loaded (lab/lab_calibrations.h).
//
// A lab whose devices are all simulated runs as fast as it is advanced, on the simulator's own
// clock. A lab with a real device runs in real time: its clock is the steady clock from the
// moment the lab opened, advance() waits for it, and the simulated devices (a real Kinect
// beside the simulated robot and head is a valid lab) are stepped to keep up. What only the
// simulator has (its world, its participant, its truth) is reached through sim(), null when
// nothing is simulated; recording and protocol runs use the device interfaces alone.
//
// Refuses, as a FileError naming the lab file's line and key: a backend this build lacks, a
// calibration file that does not load.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/lab_config.h"
#include "devices/samples.h"
#include "util/clock.h"

namespace gazelab {

class ActiveHead;
class Camera;
class RgbdCamera;
class Robot;
class SessionAnnotator;
class SessionWriter;
class SimLab;
struct LabCalibrations;

struct LabDevice {
  std::string name;     // kinect, robot, active_head
  std::string backend;  // sim, freenect, ...
  DeviceStatus status;
};

class Lab {
 public:
  Lab(const LabConfig& config, std::uint64_t seed);
  ~Lab();
  Lab(const Lab&) = delete;
  Lab& operator=(const Lab&) = delete;

  const LabConfig& config() const { return config_; }
  std::uint64_t seed() const { return seed_; }
  // Each null when the lab has no such device (its backend is `none`).
  RgbdCamera* kinect() { return kinect_; }
  Robot* robot() { return robot_; }
  ActiveHead* activeHead() { return head_; }
  std::vector<LabDevice> devices() const;
  const LabCalibrations& calibrations() const { return *calibrations_; }

  bool realtime() const { return realtime_; }
  const Clock& clock() const { return *clock_; }
  TimestampNs now() const { return clock_->now(); }
  // Advances the lab by `seconds`: a simulated lab steps its world; a real-time lab waits until
  // its clock has reached the new time, then steps its simulated devices to it.
  void advance(double seconds);

  SimLab* sim() { return sim_.get(); }
  const SimLab* sim() const { return sim_.get(); }
  // Whether the Kinect is the simulator's: only then is the simulator's truth the truth of the
  // Kinect's images (a real Kinect's are not of the simulated participant).
  bool kinectSimulated() const;
  // The simulator's truth recorder, when the Kinect is simulated; null otherwise.
  std::unique_ptr<SessionAnnotator> truthRecorder(SessionWriter& writer);

 private:
  LabConfig config_;
  std::uint64_t seed_;
  std::unique_ptr<LabCalibrations> calibrations_;
  std::unique_ptr<SimLab> sim_;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<RgbdCamera> real_kinect_;
  std::unique_ptr<ActiveHead> real_head_;
  std::unique_ptr<Robot> real_robot_;
  std::unique_ptr<Camera> head_cameras_[2];  // a real head's VideoCapture cameras
  RgbdCamera* kinect_ = nullptr;
  Robot* robot_ = nullptr;
  ActiveHead* head_ = nullptr;
  bool realtime_ = false;
  TimestampNs target_ = 0;  // where advance() has brought the lab's time
};

}  // namespace gazelab
