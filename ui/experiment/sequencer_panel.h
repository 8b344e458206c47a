#pragma once
// The experiment sequencer panel (seed 001 §8): the participant's record, the protocol and its
// seed, then the run itself: the steps with the current one marked, elapsed time and progress,
// what the step waits for, the live gaze's hold on the asked target, and a large Next (Space)
// and Stop (Esc). Pause (P) stops the robot; Resume starts the step again. Keys 1-9 annotate in
// an annotate step. The protocol runs on the lab runner's thread; this panel only queues keys.
#include <QWidget>
#include <optional>
#include <vector>

#include "experiment/fixation_acceptance.h"
#include "experiment/protocol_plan.h"
#include "lab/lab_runner.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QScrollArea;
class QPushButton;
class QShortcut;
class QSpinBox;

namespace gazelab {

struct LiveGaze;

class SequencerPanel : public QWidget {
  Q_OBJECT
 public:
  SequencerPanel(LabRunner& runner, QWidget* parent = nullptr);

  // From the main window at display rate: the lab's newest state and the live gaze's samples.
  void showSnapshot(const LabSnapshot& s);
  void addSamples(const std::vector<LiveGaze>& fresh);

  // The Start button: checks the participant, reads and plans the protocol, and starts it. On a
  // refusal, false, with the reason (file, line, field) in the message line.
  bool start();
  // The operator's Stop of the run (Esc, the Stop button), as the sequencer's Stop key.
  void stopProtocol();
  bool running() const { return status_.running; }
  const ProtocolStatus& status() const { return status_; }
  const std::optional<ProtocolPlan>& plan() const { return plan_; }
  QString sessionDirectory() const { return session_dir_; }
  QString message() const;
  // The live gaze's hold on the asked target, as the panel shows it.
  const FixationAcceptance& fixation() const { return fixation_; }
  // Fixations the live gaze held long enough (one per asked target and step) in this run.
  int fixationsAccepted() const { return accepted_count_; }
  // Of this run's live samples while a target was asked: how many had a focus (the attention
  // model's), how many of those were on the asked target, and how many of those had the asked
  // target as the gaze ray's own (the nearest-target rule).
  struct AskedCounts {
    int samples = 0, focus = 0, ray = 0;
  };
  AskedCounts focusOnAskedTarget() const { return asked_; }

 signals:
  void objectPlaced(const QString& object, const QString& marker);  // for the live gaze's targets
  void protocolStarted(const QString& participant);

 private:
  void refuse(const QString& why);
  void setRunning(bool on);
  void showStep(int step);
  void key(OperatorKey k, int label = 0);
  QString waitText() const;

  LabRunner& runner_;
  QLineEdit *id_, *sessions_dir_;
  QSpinBox *age_, *number_, *seed_;
  QComboBox *sex_, *handedness_, *protocol_;
  QCheckBox *glasses_, *consent_, *head_cameras_, *fast_;
  QPushButton *start_, *next_, *pause_, *stop_;
  QWidget* form_ = nullptr;
  QScrollArea* setup_ = nullptr;
  QLabel *message_, *elapsed_, *waiting_, *gaze_, *focus_;
  QListWidget* steps_;
  QProgressBar* progress_;
  std::vector<QShortcut*> run_keys_;

  std::optional<ProtocolPlan> plan_;
  QString session_dir_;
  std::int64_t run_ = 0;  // the runner's run this panel started
  ProtocolStatus status_;
  int shown_step_ = -1;
  FixationAcceptance fixation_;
  int fixation_step_ = -1;
  bool fixation_counted_ = false;
  int accepted_count_ = 0;
  AskedCounts asked_;
};

}  // namespace gazelab
