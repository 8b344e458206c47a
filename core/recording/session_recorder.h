#pragma once
// Records a lab's session: after each advance of the lab, grabs every device as a real pipeline
// would and writes its samples (Kinect frames, tilt, robot and head states, the head's images),
// the devices' events (the robot's speech, a device lost and back, dropped frames) and how each
// device's clock was mapped onto the session's (streams/clock_kinect.csv); the backend's own
// part (the simulator's truth) through the lab's truth recorder. Optionally also writes the
// Kinect stream as a fakenect dump. Long work in the COLMAP way: a progress callback and a
// stop check.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "devices/samples.h"

namespace gazelab {

class FakenectDumpWriter;
class HeadControlLoop;
class Lab;
class SessionAnnotator;
class SessionWriter;

struct RecordOptions {
  double seconds = 10.0;
  std::string out_dir;
  std::string participant = "P00";
  bool head_cameras = true;  // also record the active head's two cameras (every 2nd frame)
  // Keep the active head on the face (pan, tilt, vergence, zoom and focus) as the live pipeline
  // does (control/head_control_loop.h), each cycle in streams/head_control.csv.
  bool follow_face = true;
  std::string color_format = "jpg";
  // Also write the Kinect's frames as a fakenect dump in this folder (empty: none).
  std::string fakenect_dump;
  // Why the recording ended when should_stop asked it to: session_end's detail after
  // "aborted: ". Empty: "stopped".
  std::function<std::string()> stop_reason;
  // Called before each advance of the lab with its time (s): a simulated scenario's script.
  std::function<void(double lab_seconds)> before_frame;
};

struct RecordSummary {
  std::int64_t kinect_frames = 0;
  std::int64_t head_frames = 0;
  std::int64_t device_events = 0;  // lost, back, dropped frames
  double lab_seconds = 0;
  double wall_seconds = 0;
  std::string status;
};

// One session's recording, frame by frame, for whoever advances the lab (recordSession below,
// or a protocol run): declares the streams, then after each advance writes every device's
// samples and events, and the truth.
class FrameRecorder {
 public:
  FrameRecorder(Lab& lab, SessionWriter& writer, const RecordOptions& options);
  ~FrameRecorder();
  void recordFrame();  // after the lab has been advanced one Kinect period
  const RecordSummary& summary() const { return summary_; }
  // The newest frames recorded, for a live view (the head's cameras: 0 left, 1 right).
  const std::optional<RgbdFrame>& lastKinectFrame() const { return last_kinect_; }
  const std::optional<ImageFrame>& lastHeadImage(int which) const { return last_head_[which]; }
  // The head's control loop, when the recording drives the head (who is in control, the lens).
  const HeadControlLoop* headControl() const { return control_.get(); }

 private:
  void kinectFrame(RgbdFrame&& frame);
  void writeHeadControl();
  Lab& lab_;
  SessionWriter& writer_;
  RecordOptions options_;
  std::unique_ptr<SessionAnnotator> truth_;
  std::unique_ptr<HeadControlLoop> control_;
  std::unique_ptr<FakenectDumpWriter> dump_;
  RecordSummary summary_;
  std::int64_t frame_ = 0;
  bool kinect_clock_ = false;
  bool head_clock_ = false;
  bool robot_clock_ = false;
  TimestampNs last_robot_stamp_ = 0;   // as the head's: a robot whose readings stopped writes no row
  TimestampNs last_head_stamp_ = 0;   // a head whose readings stopped writes no row: the gap shows
  std::optional<RgbdFrame> last_kinect_;
  bool kinect_new_ = false;  // last_kinect_ arrived in this frame
  std::optional<ImageFrame> last_head_[2];
};

// Records `options.seconds` of the lab into a new session folder. The session's source is "sim"
// when no device is real, else "devices".
RecordSummary recordSession(Lab& lab, const RecordOptions& options, const std::function<void(double fraction)>& progress = {},
                            const std::function<bool()>& should_stop = {});

}  // namespace gazelab
