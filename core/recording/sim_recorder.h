#pragma once
// Records a session of the simulated lab: steps the lab at the Kinect's frame rate, grabs every
// device as a real pipeline would, and writes device streams, events and (apart, under truth/)
// the ground truth. Long work in the COLMAP way: a progress callback and a stop check.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "config/lab_config.h"
#include "devices/samples.h"

namespace gazelab {

class FaceFollowLoop;
class SessionWriter;
class SimLab;

struct SimRecordOptions {
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::string out_dir;
  std::string participant = "P00";
  bool head_cameras = true;  // also record the active head's two cameras (every 2nd frame)
  // Keep the active head on the face (pan, tilt, vergence, zoom and focus), driven by the
  // skin-colour face in the Kinect's frames, as the live pipeline does.
  bool follow_face = true;
  std::string color_format = "jpg";
  // Why the recording ended when should_stop asked it to: session_end's detail after
  // "aborted: ". Empty: "stopped".
  std::function<std::string()> stop_reason;
};

struct SimRecordSummary {
  std::int64_t kinect_frames = 0;
  std::int64_t head_frames = 0;
  std::int64_t events = 0;
  double sim_seconds = 0;
  double wall_seconds = 0;
  std::string status;
  double mean_saccade_amplitude_deg = 0;
  int saccades = 0;
};

// One simulated session's recording, frame by frame, for whoever steps the lab (a free session
// below, or the experiment sequencer): declares the streams, then after each lab step writes
// every device's sample, the speech and goal events, and the truth.
class SimFrameRecorder {
 public:
  SimFrameRecorder(SimLab& lab, SessionWriter& writer, const SimRecordOptions& options);
  ~SimFrameRecorder();
  void recordFrame();  // after the lab has been stepped one Kinect period
  const SimRecordSummary& summary() const { return summary_; }
  // The newest frames recorded, for a live view (the head's cameras: 0 left, 1 right).
  const std::optional<RgbdFrame>& lastKinectFrame() const { return last_kinect_; }
  const std::optional<ImageFrame>& lastHeadImage(int which) const { return last_head_[which]; }

 private:
  SimLab& lab_;
  SessionWriter& writer_;
  SimRecordOptions options_;
  std::unique_ptr<FaceFollowLoop> follower_;
  SimRecordSummary summary_;
  std::string last_goal_;
  size_t speech_seen_ = 0;
  std::int64_t frame_ = 0;
  std::optional<RgbdFrame> last_kinect_;
  std::optional<ImageFrame> last_head_[2];
};

SimRecordSummary recordSimSession(const LabConfig& lab, const SimRecordOptions& options,
                                  const std::function<void(double fraction)>& progress = {},
                                  const std::function<bool()>& should_stop = {});

}  // namespace gazelab
