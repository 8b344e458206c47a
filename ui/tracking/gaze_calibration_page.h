#pragma once
// A participant's gaze calibration (seed 001 §3-4): collect the live gaze while the participant
// looks at known targets, fit the bias (mean, median or LMedS) on the first 60% of the frames
// and show the error before and after on the rest, then save the profile (fitted on all frames)
// and apply it to the live gaze. The participant is named by a pseudonymous ID only.
#include <QDialog>
#include <optional>
#include <vector>

#include "attention/bias_correction.h"
#include "tracking/live_gaze_tracker.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace gazelab {

class GazeCalibrationPage : public QDialog {
  Q_OBJECT
 public:
  GazeCalibrationPage(LiveGazeTracker& tracker, const QString& profile_dir, QWidget* parent = nullptr);

  // The live samples as they come (the main window forwards them).
  void addSamples(const std::vector<LiveGaze>& samples);

  enum class State { Idle, Collecting, Computed, Saved };
  State state() const { return state_; }
  int collectedFrames() const { return static_cast<int>(frames_.size()); }
  double errorBeforeDeg() const { return before_deg_; }
  double errorAfterDeg() const { return after_deg_; }
  const std::optional<GazeProfile>& profile() const { return profile_; }
  QString savedPath() const { return saved_path_; }

  QLineEdit* participantEdit() const { return participant_; }
  QSpinBox* secondsBox() const { return seconds_; }

 private:
  void collect();
  void compute();
  void save();

  LiveGazeTracker& tracker_;
  QLineEdit *participant_, *file_;
  QComboBox* method_;
  QSpinBox* seconds_;
  QProgressBar* progress_;
  QPushButton *collect_, *save_;
  QLabel *status_, *result_;
  State state_ = State::Idle;
  double start_time_ = -1, collect_until_ = 0;
  std::vector<BiasFrame> frames_;
  double before_deg_ = 0, after_deg_ = 0;
  std::optional<GazeProfile> profile_;
  QString saved_path_;
};

}  // namespace gazelab
