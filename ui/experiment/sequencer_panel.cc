#include "experiment/sequencer_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "config/key_value_file.h"
#include "devices/baxter_kinematics.h"
#include "experiment/participant_record.h"
#include "experiment/protocol.h"
#include "tracking/live_gaze_tracker.h"

namespace gazelab {

namespace {

// How long the live gaze must stay on an asked target for the panel to call it held, where the
// step does not say (wait_fixation's min_s).
constexpr double kHeldFixationS = 1.0;

QString q(const std::string& s) { return QString::fromStdString(s); }

QPushButton* bigButton(const QString& text, const QString& name, const QString& color) {
  auto* b = new QPushButton(text);
  b->setObjectName(name);
  b->setMinimumHeight(48);
  QFont f = b->font();
  f.setPointSizeF(f.pointSizeF() * 1.5);
  f.setBold(true);
  b->setFont(f);
  b->setStyleSheet(QString("QPushButton:enabled { background: %1; color: white; }").arg(color));
  return b;
}

}  // namespace

SequencerPanel::SequencerPanel(LabRunner& runner, QWidget* parent) : QWidget(parent), runner_(runner) {
  setObjectName("sequencer_panel");
  auto* layout = new QVBoxLayout(this);

  form_ = new QWidget;
  auto* form_layout = new QVBoxLayout(form_);
  form_layout->setContentsMargins(0, 0, 0, 0);
  auto* who = new QGroupBox(tr("Participant"));
  auto* pf = new QFormLayout(who);
  id_ = new QLineEdit;
  id_->setObjectName("participant_id");
  id_->setPlaceholderText(tr("a code such as P07, never a name"));
  id_->setValidator(new QRegularExpressionValidator(QRegularExpression("[A-Za-z0-9_-]{0,16}"), id_));
  age_ = new QSpinBox;
  age_->setObjectName("age");
  age_->setRange(0, 120);
  age_->setSpecialValueText(tr("not given"));
  sex_ = new QComboBox;
  sex_->setObjectName("sex");
  static const char* const kSexes[] = {QT_TR_NOOP("undisclosed"), QT_TR_NOOP("female"), QT_TR_NOOP("male"), QT_TR_NOOP("other")};
  for (const char* v : kSexes) sex_->addItem(tr(v), QString(v));
  glasses_ = new QCheckBox(tr("Wears glasses"));
  glasses_->setObjectName("glasses");
  handedness_ = new QComboBox;
  handedness_->setObjectName("handedness");
  static const char* const kHands[] = {QT_TR_NOOP("undisclosed"), QT_TR_NOOP("right"), QT_TR_NOOP("left"), QT_TR_NOOP("both")};
  for (const char* v : kHands) handedness_->addItem(tr(v), QString(v));
  number_ = new QSpinBox;
  number_->setObjectName("number");
  number_->setRange(0, 9999);
  number_->setSpecialValueText(tr("from the ID"));
  number_->setToolTip(tr("The row of the counterbalanced orders"));
  consent_ = new QCheckBox(tr("Informed consent given"));
  consent_->setObjectName("consent");
  pf->addRow(tr("ID"), id_);
  pf->addRow(tr("Age"), age_);
  pf->addRow(tr("Sex"), sex_);
  pf->addRow(QString(), glasses_);
  pf->addRow(tr("Handedness"), handedness_);
  pf->addRow(tr("Number"), number_);
  pf->addRow(QString(), consent_);
  form_layout->addWidget(who);

  auto* what = new QGroupBox(tr("Protocol"));
  auto* wf = new QFormLayout(what);
  protocol_ = new QComboBox;
  protocol_->setObjectName("protocol");
  // A protocol's title may be long: the dock stays narrow, the list shows it in full.
  protocol_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  protocol_->setMinimumContentsLength(10);
  const QDir dir(q(experimentsDirectory()));
  for (const QFileInfo& f : dir.entryInfoList({"*.protocol"}, QDir::Files, QDir::Name)) {
    QString label = f.completeBaseName();
    try {
      label += QString::fromUtf8(" — ") + q(loadProtocol(f.filePath().toStdString()).title);
    } catch (const FileError&) {
      label += tr(" (cannot be read)");
    }
    protocol_->addItem(label, f.filePath());
  }
  auto* open = new QPushButton(tr("Other file…"));
  connect(open, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Protocol file"), q(experimentsDirectory()), tr("Protocols (*.protocol)"));
    if (f.isEmpty()) return;
    protocol_->addItem(QFileInfo(f).fileName(), f);
    protocol_->setCurrentIndex(protocol_->count() - 1);
  });
  auto* prow = new QHBoxLayout;
  prow->addWidget(protocol_, 1);
  prow->addWidget(open);
  wf->addRow(tr("Protocol"), prow);
  seed_ = new QSpinBox;
  seed_->setObjectName("seed");
  seed_->setRange(0, 1000000);
  seed_->setSpecialValueText(tr("the participant's number"));
  seed_->setToolTip(tr("The randomisation seed (random points, random orders) and the simulated lab's"));
  wf->addRow(tr("Seed"), seed_);
  sessions_dir_ = new QLineEdit(QSettings().value("experiment/sessions_dir",
                                                  QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/sessions").toString());
  sessions_dir_->setObjectName("sessions_dir");
  wf->addRow(tr("Sessions in"), sessions_dir_);
  head_cameras_ = new QCheckBox(tr("Record the head's cameras"));
  head_cameras_->setToolTip(tr("Record the active head's two cameras too (slower than the Kinect alone)"));
  head_cameras_->setObjectName("head_cameras");
  head_cameras_->setChecked(true);
  fast_ = new QCheckBox(tr("Fast (not real time)"));
  fast_->setToolTip(tr("As fast as the simulated lab runs, not paced to the wall clock"));
  fast_->setObjectName("fast");
  wf->addRow(QString(), head_cameras_);
  wf->addRow(QString(), fast_);
  form_layout->addWidget(what);
  start_ = new QPushButton(tr("Start the protocol"));
  start_->setObjectName("start");
  connect(start_, &QPushButton::clicked, this, [this] { start(); });
  form_layout->addWidget(start_);
  // The set-up scrolls, and hides while a protocol runs, so that the run's view has the room.
  setup_ = new QScrollArea;
  setup_->setObjectName("setup");
  setup_->setWidget(form_);
  setup_->setWidgetResizable(true);
  setup_->setFrameShape(QFrame::NoFrame);
  setup_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  layout->addWidget(setup_, 2);

  message_ = new QLabel;
  message_->setObjectName("message");
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  steps_ = new QListWidget;
  steps_->setObjectName("steps");
  steps_->setSelectionMode(QAbstractItemView::NoSelection);
  steps_->setFocusPolicy(Qt::NoFocus);
  steps_->setMinimumHeight(110);
  layout->addWidget(steps_, 3);
  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(90);
  progress_->setTextVisible(false);
  elapsed_ = new QLabel;
  elapsed_->setObjectName("elapsed");
  auto* progress_row = new QHBoxLayout;
  progress_row->addWidget(progress_);
  progress_row->addWidget(elapsed_, 1);
  layout->addLayout(progress_row);
  waiting_ = new QLabel;
  waiting_->setObjectName("waiting");
  waiting_->setWordWrap(true);
  QFont wf_font = waiting_->font();
  wf_font.setPointSizeF(wf_font.pointSizeF() * 1.25);
  wf_font.setBold(true);
  waiting_->setFont(wf_font);
  layout->addWidget(waiting_);
  gaze_ = new QLabel;
  gaze_->setObjectName("gaze");
  gaze_->setWordWrap(true);
  layout->addWidget(gaze_);
  focus_ = new QLabel;
  focus_->setObjectName("focus");
  focus_->setWordWrap(true);
  layout->addWidget(focus_);

  next_ = bigButton(tr("Next (Space)"), "next", "#2e7d32");
  stop_ = bigButton(tr("Stop (Esc)"), "stop", "#c62828");
  pause_ = new QPushButton(tr("Pause (P)"));
  pause_->setObjectName("pause");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(next_, 2);
  buttons->addWidget(pause_, 1);
  buttons->addWidget(stop_, 2);
  layout->addLayout(buttons);
  connect(next_, &QPushButton::clicked, this, [this] { key(OperatorKey::Next); });
  connect(stop_, &QPushButton::clicked, this, [this] { key(OperatorKey::Stop); });
  connect(pause_, &QPushButton::clicked, this, [this] { key(status_.state == SequencerState::Paused ? OperatorKey::Resume : OperatorKey::Pause); });
  // The keys work wherever the focus is in the main window, while a protocol runs. Esc is the
  // main window's: it stops every motor and this panel's run (stopProtocol).
  auto shortcut = [this](const QKeySequence& k, std::function<void()> f) {
    auto* s = new QShortcut(k, this);
    s->setContext(Qt::WindowShortcut);
    connect(s, &QShortcut::activated, this, std::move(f));
    run_keys_.push_back(s);
  };
  shortcut(Qt::Key_Space, [this] { key(OperatorKey::Next); });
  shortcut(Qt::Key_P, [this] { pause_->click(); });
  for (int n = 1; n <= 9; ++n) shortcut(Qt::Key_0 + n, [this, n] { key(OperatorKey::Label, n); });
  setRunning(false);
}

QString SequencerPanel::message() const { return message_->text(); }

void SequencerPanel::refuse(const QString& why) {
  message_->setStyleSheet("color: #c62828;");
  message_->setText(why);
}

void SequencerPanel::setRunning(bool on) {
  form_->setEnabled(!on);
  setup_->setVisible(!on);
  steps_->setVisible(plan_.has_value());
  for (QWidget* w : {static_cast<QWidget*>(progress_), static_cast<QWidget*>(elapsed_), static_cast<QWidget*>(waiting_), static_cast<QWidget*>(gaze_),
                     static_cast<QWidget*>(focus_)})
    w->setVisible(on);
  next_->setEnabled(on);
  stop_->setEnabled(on);
  pause_->setEnabled(on);
  for (QShortcut* s : run_keys_) s->setEnabled(on);
}

bool SequencerPanel::start() {
  if (status_.running || (run_ > 0 && status_.run < run_)) return false;  // one protocol at a time
  ParticipantRecord p;
  p.id = id_->text().toStdString();
  p.age = age_->value();
  p.sex = sex_->currentData().toString().toStdString();
  p.glasses = glasses_->isChecked();
  p.handedness = handedness_->currentData().toString().toStdString();
  p.consent = consent_->isChecked();
  p.number = number_->value() > 0 ? number_->value() : participantNumberFromId(p.id);
  if (const std::string problem = p.problem(); !problem.empty()) {
    refuse(tr("The participant cannot start a session: %1").arg(q(problem)));
    return false;
  }
  const QString file = protocol_->currentData().toString();
  if (file.isEmpty()) {
    refuse(tr("No protocol file is chosen (%1 holds none).").arg(q(experimentsDirectory())));
    return false;
  }
  const LabConfig& lab = runner_.lab();
  const std::uint64_t seed = seed_->value() > 0 ? static_cast<std::uint64_t>(seed_->value()) : static_cast<std::uint64_t>(std::max(1, p.number));
  ProtocolRequest r;
  try {
    r.protocol = loadProtocol(file.toStdString());
    const BaxterKinematics kinematics(robotUrdfPath(lab));
    r.plan = planProtocol(r.protocol, lab, kinematics, seed, p.number);
  } catch (const FileError& e) {
    refuse(tr("The protocol is refused:\n%1").arg(q(e.what())));
    return false;
  }
  const QString parent = sessions_dir_->text().trimmed();
  if (parent.isEmpty() || !QDir().mkpath(parent)) {
    refuse(tr("The sessions folder %1 cannot be made.").arg(parent));
    return false;
  }
  QSettings().setValue("experiment/sessions_dir", parent);
  const QString base = QString("%1/%2-%3-s%4-%5")
                           .arg(parent, q(r.plan.protocol), q(p.id))
                           .arg(seed)
                           .arg(QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
  session_dir_ = base;
  for (int n = 2; QFileInfo::exists(session_dir_); ++n) session_dir_ = base + "-" + QString::number(n);
  r.participant = p;
  r.options.seed = seed;
  r.options.out_dir = session_dir_.toStdString();
  r.options.head_cameras = head_cameras_->isChecked();
  r.realtime = !fast_->isChecked();
  plan_ = r.plan;
  gaze_->clear();
  focus_->clear();
  asked_ = {};
  steps_->clear();
  for (const PlannedStep& s : plan_->steps) steps_->addItem(q(s.label));
  shown_step_ = -1;
  fixation_step_ = -1;
  accepted_count_ = 0;
  fixation_.reset({}, kHeldFixationS);
  run_ = status_.run + 1;
  runner_.startProtocol(std::move(r));
  message_->setStyleSheet({});
  // One line while it runs: the folder's name (its path in the tool tip).
  message_->setText(tr("%1 for %2, seed %3, into %4").arg(q(plan_->protocol), q(p.id)).arg(seed).arg(QFileInfo(session_dir_).fileName()));
  message_->setToolTip(session_dir_);
  setRunning(true);
  status_ = {};
  status_.run = run_ - 1;
  emit protocolStarted(q(p.id));
  return true;
}

void SequencerPanel::stopProtocol() { key(OperatorKey::Stop); }

void SequencerPanel::key(OperatorKey k, int label) {
  if (!status_.running && status_.run != run_) {
    // Started, not yet running on the lab's thread: only Stop waits for it.
    if (k != OperatorKey::Stop) return;
  } else if (!status_.running) {
    return;
  }
  runner_.protocolKey(k, label);
}

void SequencerPanel::showStep(int step) {
  for (int i = 0; i < steps_->count(); ++i) {
    QListWidgetItem* item = steps_->item(i);
    const QString label = q(plan_->steps[static_cast<size_t>(i)].label);
    QFont f = item->font();
    f.setBold(i == step);
    item->setFont(f);
    if (i < step) {
      item->setText(QString::fromUtf8("✓  ") + label);
      item->setForeground(QColor(120, 120, 120));
    } else if (i == step) {
      item->setText(QString::fromUtf8("▶  ") + label);
      item->setForeground(QColor(25, 118, 210));
    } else {
      item->setText(QString::fromUtf8("    ") + label);
      item->setForeground(palette().text().color());
    }
  }
  if (step >= 0 && step < steps_->count()) steps_->scrollToItem(steps_->item(step));
}

QString SequencerPanel::waitText() const {
  if (status_.state == SequencerState::Paused) return tr("Paused: the robot is stopped. Resume (P) starts this step again.");
  if (!plan_ || status_.step >= static_cast<int>(plan_->steps.size())) return {};
  const PlannedStep& s = plan_->steps[static_cast<size_t>(status_.step)];
  const QString waited = tr(" (%1 s)").arg(status_.waited_s, 0, 'f', 1);
  switch (status_.waiting) {
    case KeyWait::None: return tr("Running: %1").arg(q(s.label));
    case KeyWait::Fixation:
      return tr("Fixation on %1: press Space when the participant has held it").arg(q(s.target)) + waited;
    case KeyWait::Answer: return tr("The participant answers: press Space when they have finished") + waited;
    case KeyWait::Arrival: return tr("Walking to %1: press Space when the participant has arrived").arg(q(s.spot)) + waited;
    case KeyWait::Placement: {
      QStringList where;
      for (const auto& [object, marker] : s.placements) where << tr("%1 on %2").arg(q(object), q(marker));
      return tr("Place the objects: %1; then press Space").arg(where.join(", ")) + waited;
    }
    case KeyWait::Prompt: return (s.text.empty() ? tr("Waiting for the operator") : q(s.text)) + tr(": press Space") + waited;
    case KeyWait::Annotation: {
      QStringList keys;
      for (size_t i = 0; i < s.labels.size(); ++i) keys << QString("%1 %2").arg(i + 1).arg(q(s.labels[i]));
      return tr("Annotate with the keys %1; Space ends the step").arg(keys.join(", ")) + waited;
    }
  }
  return {};
}

void SequencerPanel::showSnapshot(const LabSnapshot& snap) {
  if (run_ == 0 || snap.protocol.run < run_) return;  // not begun on the lab's thread yet
  const bool was_running = status_.running || status_.run < run_;
  status_ = snap.protocol;
  if (!plan_) return;
  const int n = static_cast<int>(plan_->steps.size());
  if (status_.step != shown_step_) {
    // Entering a placement: the live gaze's targets move with the objects.
    for (int i = std::max(shown_step_ + 1, 0); i <= std::min(status_.step, n - 1); ++i)
      for (const auto& [object, marker] : plan_->steps[static_cast<size_t>(i)].placements) emit objectPlaced(q(object), q(marker));
    shown_step_ = status_.step;
    showStep(status_.step);
  }
  progress_->setValue(static_cast<int>(1000 * status_.progress));
  elapsed_->setText(tr("step %1 of %2 · %3 s · total %4 s · %5 frames")
                        .arg(std::min(status_.step + 1, n))
                        .arg(n)
                        .arg(status_.step_s, 0, 'f', 1)
                        .arg(status_.elapsed_s, 0, 'f', 1)
                        .arg(status_.kinect_frames));
  // The live hold starts again with each step and each new instruction.
  const double min_s = status_.step < n && plan_->steps[static_cast<size_t>(status_.step)].action == StepAction::WaitFixation
                           ? plan_->steps[static_cast<size_t>(status_.step)].min_s
                           : kHeldFixationS;
  const std::string asked = status_.asked_target == "free" ? std::string() : status_.asked_target;
  if (status_.step != fixation_step_ || asked != fixation_.target()) {
    fixation_.reset(asked, min_s);
    fixation_step_ = status_.step;
    fixation_counted_ = false;
  }
  if (status_.running) {
    waiting_->setText(waitText());
    message_->setToolTip(session_dir_ + "\n" + (status_.spoken ? tr("The robot's sentences are spoken aloud (espeak-ng).")
                                                               : tr("The robot's sentences are not spoken aloud (espeak-ng is not installed, or the run is not in real time).")));
    return;
  }
  if (!was_running) return;
  // The run ended.
  setRunning(false);
  waiting_->clear();
  showStep(status_.state == SequencerState::Finished ? n : status_.step);
  if (status_.result == "finished") {
    message_->setStyleSheet("color: #2e7d32;");
    message_->setText(tr("%1 finished: %2 steps, %3 frames; the session is in %4")
                          .arg(q(plan_->protocol))
                          .arg(n)
                          .arg(status_.kinect_frames)
                          .arg(session_dir_));
  } else if (status_.state == SequencerState::Ready) {
    refuse(tr("The protocol could not start: %1").arg(q(status_.result)));
  } else {
    refuse(tr("%1 aborted at step %2 (%3); the session up to then is in %4")
               .arg(q(plan_->protocol))
               .arg(status_.step + 1)
               .arg(q(status_.result))
               .arg(session_dir_));
  }
}

void SequencerPanel::addSamples(const std::vector<LiveGaze>& fresh) {
  if (!status_.running || fresh.empty()) return;
  for (const LiveGaze& g : fresh) {
    runner_.protocolGaze(g.sample);  // for wait_fixation
    fixation_.add(g.sample);
    if (!fixation_.target().empty() && g.focus_probability > 0) {
      ++asked_.samples;
      asked_.focus += g.focus == fixation_.target();
      asked_.ray += g.sample.target == fixation_.target();
    }
  }
  // The attention model's focus, and whether it is what the step asks for.
  const LiveGaze& newest = fresh.back();
  QString focus = tr("Attention: %1 (%2%)").arg(q(newest.focus)).arg(qRound(100 * newest.focus_probability));
  if (!fixation_.target().empty())
    focus += newest.focus == fixation_.target() ? QString::fromUtf8(" · ✓ ") + tr("the asked target")
                                                : QString::fromUtf8(" · ") + tr("not the asked target (%1)").arg(q(fixation_.target()));
  focus_->setText(focus);
  if (fixation_.accepted() && !fixation_counted_) {
    fixation_counted_ = true;
    ++accepted_count_;
  }
  const GazeSample& last = fresh.back().sample;
  QString text;
  if (!last.hasGaze()) text = tr("Live gaze: none (%1)").arg(q(last.reason));
  else text = tr("Live gaze on %1").arg(last.target.empty() ? tr("no target") : q(last.target));
  if (!fixation_.target().empty()) {
    if (fixation_.accepted()) {
      text += QString::fromUtf8(" · ✓ ") + tr("%1 held: accepted").arg(q(fixation_.target()));
      gaze_->setStyleSheet("color: #2e7d32;");
    } else {
      text += tr(" · holding %1 for %2 s").arg(q(fixation_.target())).arg(fixation_.heldSeconds(), 0, 'f', 1);
      gaze_->setStyleSheet("color: #ef6c00;");
    }
  } else {
    gaze_->setStyleSheet({});
  }
  gaze_->setText(text);
}

}  // namespace gazelab
