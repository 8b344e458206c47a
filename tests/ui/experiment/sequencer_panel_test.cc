// QtTest under Xvfb: an operator runs protocols on the live simulated lab through the
// Experiment panel, pressing Space as a person watching the participant would, and Esc to stop.
// The sessions are then read back as any session is: complete, with every step, the fixation
// windows in the participant's order, and the participant looking where the windows say.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QtTest/QtTest>

#include <filesystem>
#include <map>
#include <sstream>

#include "analysis/protocol_evaluation.h"
#include "attention/bias_correction.h"
#include "lab/lab_targets.h"
#include "devices/baxter_kinematics.h"
#include "config/lab_config.h"
#include "experiment/sequencer_panel.h"
#include "main_window.h"
#include "recording/session_reader.h"
#include "tracking/live_gaze_tracker.h"

using namespace gazelab;

namespace {

// The keys are the main window's shortcuts: it must be the active window (Xvfb has no window
// manager to make it so).
bool activate(QWidget& w) {
  if (!QTest::qWaitForWindowExposed(&w)) return false;
  w.activateWindow();
  QApplication::setActiveWindow(&w);
  return QTest::qWaitFor([&] { return w.isActiveWindow(); }, 5000);
}

// How long the operator waits, on the lab's clock, before pressing Space: the simulated
// operator's delays (protocol_run.h), as a person would watch for them.
double operatorDelay(KeyWait w) {
  const SimOperatorOptions o;
  switch (w) {
    case KeyWait::Fixation: return o.fixation_s;
    case KeyWait::Answer: return o.answer_s;
    case KeyWait::Placement: return o.placement_s;
    case KeyWait::Arrival: return o.arrival_s + 2.5;  // the walk itself: the panel does not say when they stopped
    case KeyWait::Prompt: return o.prompt_s;
    case KeyWait::Annotation: return 8.0;
    case KeyWait::None: break;
  }
  return 1e9;
}

struct OperatorLog {
  int keys = 0;
  int retries = 0;  // keys pressed again after the first was lost (another window took the focus)
  int fixation_waits_seen = 0;
  int current_marked = 0;             // fixation waits whose step the list marked as current
  int asked_points = 0;               // fixation waits with the asked target in the 3D view
  std::vector<std::string> fixated;   // targets, in the order they were asked for
};

// Fills the form, starts the protocol and presses Space until it ends (or `stop_after_s` of lab
// time has passed, when it presses Esc).
OperatorLog operate(MainWindow& w, const QString& protocol, const QString& id, int seed, const QString& sessions, bool head_cameras, bool fast,
                    double stop_after_s = -1) {
  SequencerPanel* p = w.sequencerPanel();
  OperatorLog log;
  auto* idEdit = p->findChild<QLineEdit*>("participant_id");
  idEdit->clear();
  QTest::keyClicks(idEdit, id);
  p->findChild<QCheckBox*>("consent")->setChecked(true);
  auto* combo = p->findChild<QComboBox*>("protocol");
  int at = -1;
  for (int i = 0; i < combo->count(); ++i)
    if (QFileInfo(combo->itemData(i).toString()).completeBaseName() == protocol) at = i;
  if (at < 0) {
    qWarning("no protocol %s in the panel's list", qPrintable(protocol));
    return log;
  }
  combo->setCurrentIndex(at);
  p->findChild<QSpinBox*>("seed")->setValue(seed);
  p->findChild<QLineEdit*>("sessions_dir")->setText(sessions);
  p->findChild<QCheckBox*>("head_cameras")->setChecked(head_cameras);
  p->findChild<QCheckBox*>("fast")->setChecked(fast);
  QTest::mouseClick(p->findChild<QPushButton*>("start"), Qt::LeftButton);
  if (!p->plan()) {
    qWarning("refused: %s", qPrintable(p->message()));
    return log;
  }
  const ProtocolPlan plan = *p->plan();
  // Where the fixations' targets are: the lab file's places, with the plan's placements.
  LabConfig placed = w.lab().lab();
  for (const PlannedStep& s : plan.steps)
    for (const auto& [object, marker] : s.placements) placeObjectOnMarker(placed, object, marker);
  const BaxterKinematics kinematics(robotUrdfPath(placed));
  auto* steps = p->findChild<QListWidget*>("steps");
  // The keys go to the main window's shortcuts, which need it active: where the test shares its
  // X display with another (xvfb-run -a can race), a key may be lost, and the operator, seeing
  // nothing happen, clicks the window and presses again.
  auto press = [&](Qt::Key k) {
    if (!w.isActiveWindow()) activate(w);
    QTest::keyClick(&w, k);
  };
  std::map<std::pair<int, int>, double> pressed;  // (step, wait) answered, and when (lab clock)
  const auto wall0 = std::chrono::steady_clock::now();
  double stopped_at = -1;
  while (std::chrono::steady_clock::now() - wall0 < std::chrono::minutes(12)) {
    QTest::qWait(30);
    const ProtocolStatus& st = p->status();
    if (st.run > 0 && !st.running && !st.result.empty() && !p->running()) break;
    if (!st.running) continue;
    if (stop_after_s >= 0 && st.elapsed_s >= stop_after_s && (stopped_at < 0 || st.elapsed_s - stopped_at > 2.0)) {
      if (stopped_at >= 0) ++log.retries;
      press(Qt::Key_Escape);
      stopped_at = st.elapsed_s;
      continue;
    }
    // In an annotate step the operator marks the actions as they see them: 1 pick, 2 place.
    if (st.waiting == KeyWait::Annotation && st.waited_s >= 2.0 && !pressed.count({st.step, -1})) {
      pressed[{st.step, -1}] = st.elapsed_s;
      press(Qt::Key_1);
      press(Qt::Key_2);
      log.keys += 2;
    }
    if (st.waiting == KeyWait::None || st.waited_s < operatorDelay(st.waiting)) continue;
    const auto key = std::make_pair(st.step, static_cast<int>(st.waiting));
    if (const auto it = pressed.find(key); it != pressed.end()) {
      if (st.elapsed_s - it->second < 2.0) continue;  // the lab has not caught up with the key yet
      ++log.retries;  // still waiting 2 s after Space: the key was lost
      it->second = st.elapsed_s;
      press(Qt::Key_Space);
      continue;
    }
    pressed[key] = st.elapsed_s;
    if (st.waiting == KeyWait::Fixation) {
      ++log.fixation_waits_seen;
      log.fixated.push_back(plan.steps[static_cast<size_t>(st.step)].target);
      const QListWidgetItem* item = steps->item(st.step);
      if (item && item->text().startsWith(QString::fromUtf8("▶")) && item->font().bold()) ++log.current_marked;
      const auto truth = labTargetPoint(placed, kinematics, RobotPosture{}, plan.steps[static_cast<size_t>(st.step)].target);
      if (st.asked_point && truth && (*st.asked_point - *truth).norm() < 0.02) ++log.asked_points;
      // For a person to look at: the window while the first fixation is held (the dock's attention line).
      if (const QByteArray shots = qgetenv("GAZELAB_TEST_SCREENSHOTS"); !shots.isEmpty() && log.fixation_waits_seen == 1)
        w.grab().save(QDir(QString(shots)).filePath("sequencer_" + protocol + "_fixation.png"));
    }
    press(Qt::Key_Space);
    ++log.keys;
  }
  return log;
}

}  // namespace

namespace {

namespace fs = std::filesystem;


// The share of the truth's frames inside the session's fixation windows that look at the
// window's target, and how many frames that is.
std::pair<double, int> onTargetInWindows(const std::string& dir) {
  const SessionReader r(dir);
  const CsvTable truth = r.stream("truth/ground_truth.csv");
  const int t_ns = truth.column("t_ns"), target = truth.column("target");
  int in = 0, on = 0;
  for (const GazeWindow& win : readGazeWindows(dir)) {
    if (win.kind != "fixation") continue;
    for (const auto& row : truth.rows) {
      const long long t = std::stoll(row[static_cast<size_t>(t_ns)]);
      if (t < win.from || t > win.to) continue;
      ++in;
      on += row[static_cast<size_t>(target)] == win.target;
    }
  }
  return {in ? static_cast<double>(on) / in : 0.0, in};
}

int countEvents(const std::string& dir, const std::string& kind, const std::string& detail_prefix = {}) {
  const CsvTable ev = SessionReader(dir).stream("streams/events.csv");
  const int k = ev.column("kind"), d = ev.column("detail");
  int n = 0;
  for (const auto& row : ev.rows)
    n += row[static_cast<size_t>(k)] == kind && row[static_cast<size_t>(d)].rfind(detail_prefix, 0) == 0;
  return n;
}

}  // namespace

class SequencerPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // E2 in real time with the head's cameras, as an operator runs it: five markers in the
  // participant's order, Space after each fixation has been held for 3 s.
  void runsE2PressingKeysAsAnOperator() {
    QTemporaryDir sessions;
    // P07's gaze profile, saved by an earlier gaze calibration: the run applies it to the live gaze.
    const QString profiles = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles";
    QDir().mkpath(profiles);
    GazeProfile profile;
    profile.participant = "P07";
    profile.method = "lmeds";
    profile.bias.pan = deg2rad(-4.0);
    profile.bias.tilt = deg2rad(2.5);
    profile.bias.frames = profile.bias.inliers = 300;
    saveGazeProfile((profiles + "/P07.gaze").toStdString(), profile);
    MainWindow w(LabConfig::load(defaultLabFilePath()), 5);
    w.show();
    QVERIFY(activate(w));
    QVERIFY(!w.gazeTracker().bias());
    const OperatorLog log = operate(w, "E2", "P07", 7, sessions.path(), true, false);
    QVERIFY(w.gazeTracker().bias().has_value());
    QVERIFY(std::abs(w.gazeTracker().bias()->pan - deg2rad(-4.0)) < 1e-9);
    SequencerPanel* p = w.sequencerPanel();
    QVERIFY2(p->status().result == "finished", p->status().result.c_str());
    QVERIFY2(p->message().contains("finished"), qPrintable(p->message()));
    const std::string dir = p->sessionDirectory().toStdString();
    QVERIFY(fs::exists(fs::path(dir) / "session.json"));
    QCOMPARE(SessionReader(dir).metadata("status"), std::string("complete"));
    // The plan's order is the participant's (a balanced Latin square row); the windows follow it.
    std::vector<std::string> planned;
    for (const PlannedStep& s : p->plan()->steps)
      if (s.action == StepAction::Fixate) planned.push_back(s.target);
    QCOMPARE(planned.size(), size_t(5));
    QCOMPARE(log.fixated, planned);
    std::vector<std::string> windows;
    for (const GazeWindow& win : readGazeWindows(dir))
      if (win.kind == "fixation") windows.push_back(win.target);
    QCOMPARE(windows, planned);
    QCOMPARE(countEvents(dir, "key", "next fixation"), 5);
    QCOMPARE(countEvents(dir, "step_end"), static_cast<int>(p->plan()->steps.size()));
    const auto [share, frames] = onTargetInWindows(dir);
    std::printf("E2 through the panel: %d keys (%d pressed again), %d frames in the windows, %.1f%% on the window's target; the live gaze held %d of 5 "
                "fixations; %lld Kinect frames\n",
                log.keys, log.retries, frames, 100 * share, p->fixationsAccepted(), static_cast<long long>(p->status().kinect_frames));
    QVERIFY(frames > 5 * 40);
    QVERIFY(share >= 0.85);
    // The dock's attention line: the live focus on the asked marker while it was asked, from the
    // instruction on (the participant's latency and saccade included), beside the gaze ray's own
    // target on the same samples.
    const SequencerPanel::AskedCounts asked = p->focusOnAskedTarget();
    std::printf("while a marker was asked: the live focus on it in %d of %d samples, the gaze ray's target in %d\n", asked.focus, asked.samples, asked.ray);
    QVERIFY(asked.samples > 100);
    QVERIFY(asked.focus >= 0.5 * asked.samples);
    // The panel marked each fixation's step as the current one, and the 3D view had its target.
    QCOMPARE(log.current_marked, 5);
    QCOMPARE(log.asked_points, 5);
    QVERIFY(fs::exists(fs::path(dir) / "head_left"));
  }

  // Esc mid-protocol: the robot stops, the session is complete up to then and says "aborted".
  void escapeStopsAndKeepsTheSession() {
    QTemporaryDir sessions;
    MainWindow w(LabConfig::load(defaultLabFilePath()), 5);
    w.show();
    QVERIFY(activate(w));
    w.gazeTracker().setBias(GazeBias{});  // the last participant's correction
    operate(w, "E1", "P08", 3, sessions.path(), false, true, 12.0);
    QVERIFY2(!w.gazeTracker().bias(), "P08 has no profile: not another participant's");
    SequencerPanel* p = w.sequencerPanel();
    QCOMPARE(p->status().result, std::string("aborted by the operator"));
    QVERIFY2(p->message().contains("aborted"), qPrintable(p->message()));
    const std::string dir = p->sessionDirectory().toStdString();
    const SessionReader r(dir);
    QCOMPARE(r.metadata("status"), std::string("aborted"));
    QCOMPARE(countEvents(dir, "key", "stop"), 1);
    QCOMPARE(countEvents(dir, "protocol_end", "aborted"), 1);
    QVERIFY(p->status().step < static_cast<int>(p->plan()->steps.size()));
    // Every frame the session lists is there.
    QVERIFY(r.kinectFrameCount() >= 12 * 30 - 2);
    QCOMPARE(static_cast<std::int64_t>(r.kinectFrameCount()), p->status().kinect_frames);
    const RgbdFrame last = r.kinectFrame(r.kinectFrameCount() - 1);
    QVERIFY(!last.color.empty() && !last.disparity.empty());
    QVERIFY(!w.lab().snapshot().robot.moving);
    // The form is back for the next participant.
    QVERIFY(p->findChild<QPushButton*>("start")->isVisible());
  }

  // A bad protocol file or a name for an ID is refused before anything is written.
  void refusesABadProtocolOrAName() {
    QTemporaryDir sessions;
    MainWindow w(LabConfig::load(defaultLabFilePath()), 5);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SequencerPanel* p = w.sequencerPanel();
    p->findChild<QLineEdit*>("sessions_dir")->setText(sessions.path());
    auto* id = p->findChild<QLineEdit*>("participant_id");
    QTest::keyClicks(id, "Jane Doe");
    QCOMPARE(id->text(), QString("JaneDoe"));  // the space is refused as typed
    p->findChild<QCheckBox*>("consent")->setChecked(true);
    QVERIFY(!p->start());
    QVERIFY2(p->message().contains("id"), qPrintable(p->message()));
    id->setText("P09");
    p->findChild<QCheckBox*>("consent")->setChecked(false);
    QVERIFY(!p->start());
    QVERIFY2(p->message().contains("consent"), qPrintable(p->message()));
    p->findChild<QCheckBox*>("consent")->setChecked(true);
    auto* combo = p->findChild<QComboBox*>("protocol");
    combo->addItem("bad", QString(GAZELAB_TESTS_DIR "/app/bad.protocol"));
    combo->setCurrentIndex(combo->count() - 1);
    QVERIFY(!p->start());
    QVERIFY2(p->message().contains("bad.protocol:10: [step wave] action") && p->message().contains("bad.protocol:16: [step hold] hold"),
             qPrintable(p->message()));
    QVERIFY(!p->running());
    QVERIFY(fs::is_empty(sessions.path().toStdString()));
  }

  // Every protocol runs end to end through the panel (as fast as the lab runs, the Kinect alone).
  void eachProtocolRunsInTheGui_data() {
    QTest::addColumn<QString>("protocol");
    for (const char* p : {"E1", "E3", "E4", "E5"}) QTest::newRow(p) << QString(p);
  }
  void eachProtocolRunsInTheGui() {
    QFETCH(QString, protocol);
    QTemporaryDir sessions;
    MainWindow w(LabConfig::load(defaultLabFilePath()), 5);
    w.show();
    QVERIFY(activate(w));
    const OperatorLog log = operate(w, protocol, "P11", 11, sessions.path(), false, true);
    SequencerPanel* p = w.sequencerPanel();
    QVERIFY2(p->status().result == "finished", p->status().result.c_str());
    const std::string dir = p->sessionDirectory().toStdString();
    QCOMPARE(SessionReader(dir).metadata("status"), std::string("complete"));
    QCOMPARE(countEvents(dir, "step_end"), static_cast<int>(p->plan()->steps.size()));
    const auto [share, frames] = onTargetInWindows(dir);
    std::printf("%s through the panel: %zu steps, %d keys, %lld frames; %d frames in fixation windows, %.1f%% on target\n",
                qPrintable(protocol), p->plan()->steps.size(), log.keys, static_cast<long long>(p->status().kinect_frames), frames,
                100 * share);
    if (protocol == "E1" || protocol == "E3") {
      QVERIFY(frames > 100);
      QVERIFY(share >= 0.85);
    }
    if (protocol == "E3") QCOMPARE(countEvents(dir, "object_placement"), 5);
    if (protocol == "E4") {
      QCOMPARE(countEvents(dir, "answer"), 5);
      QCOMPARE(countEvents(dir, "key", "next arrival"), 5);
    }
    if (protocol == "E5") {
      QCOMPARE(countEvents(dir, "annotation", "pick"), 1);
      QCOMPARE(countEvents(dir, "annotation", "place"), 1);
    }
  }

  // E1 through the panel on resources/labs/ros-serial.lab: Baxter over a real ROS master (the
  // simulated Baxter's node) and the head over its emulated serial lines, the face follower
  // driving them. scripts/run-ros-serial.sh --exec starts the devices around this test and
  // names the lab it made in GAZELAB_LAB (ctest's ui.SequencerPanel.runsE1OnRosAndSerialDevices).
  void runsE1OnRosAndSerialDevices() {
    const QByteArray lab = qgetenv("GAZELAB_LAB"), out = qgetenv("GAZELAB_OUT");
    if (lab.isEmpty() || out.isEmpty()) QSKIP("started by scripts/run-ros-serial.sh --exec, which sets GAZELAB_LAB and GAZELAB_OUT");
    fs::create_directories(out.toStdString());
    MainWindow w(LabConfig::load(lab.toStdString()), 5);
    w.show();
    QVERIFY(activate(w));
    auto connected = [&](const std::string& device) {
      for (const LabDevice& d : w.lab().snapshot().devices)
        if (d.name == device) return d.status.connected && !d.status.fault;
      return false;
    };
    QVERIFY2(QTest::qWaitFor([&] { return connected("robot") && connected("active_head"); }, 30000), "the robot or the head never connected");
    const OperatorLog log = operate(w, "E1", "P12", 12, QString(out), true, false);
    SequencerPanel* p = w.sequencerPanel();
    QVERIFY2(p->status().result == "finished", p->status().result.c_str());
    const std::string dir = p->sessionDirectory().toStdString();
    const SessionReader r(dir);
    QCOMPARE(r.metadata("status"), std::string("complete"));
    QCOMPARE(r.metadata("source"), std::string("devices"));
    QCOMPARE(countEvents(dir, "step_end"), static_cast<int>(p->plan()->steps.size()));
    const CsvTable robot = r.stream("streams/robot_state.csv"), head = r.stream("streams/active_head.csv");
    const CsvTable robot_clock = r.stream("streams/clock_robot.csv"), head_clock = r.stream("streams/clock_active_head.csv");
    // The robot's readings over ROS at the Kinect's frames, the head's over its serial line.
    const double seconds = toSeconds(std::stoll(robot.rows.back()[0]) - std::stoll(robot.rows.front()[0]));
    std::printf("E1 through the panel over ROS and serial lines: %zu steps, %d keys, %lld Kinect frames; %zu robot readings and %zu head readings over %.1f s; "
                "%zu and %zu clock samples\n",
                p->plan()->steps.size(), log.keys, static_cast<long long>(p->status().kinect_frames), robot.rows.size(), head.rows.size(), seconds,
                robot_clock.rows.size(), head_clock.rows.size());
    QVERIFY(robot.rows.size() > 20 * seconds);
    QVERIFY(head.rows.size() > 20 * seconds);
    QVERIFY(robot_clock.rows.size() > 50 * seconds);
    // The arm moved: E1's hand left neutral.
    double moved = 0;
    for (const auto& row : robot.rows) moved = std::max(moved, std::abs(std::stod(row[2]) - kBaxterNeutral[1]));
    QVERIFY2(moved > 0.05, qPrintable(QString::number(moved)));
    if (const QByteArray shots = qgetenv("GAZELAB_TEST_SCREENSHOTS"); !shots.isEmpty())
      w.grab().save(QDir(QString(shots)).filePath("sequencer_E1_ros_serial.png"));
  }
};

QTEST_MAIN(SequencerPanelTest)
#include "sequencer_panel_test.moc"
