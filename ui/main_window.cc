#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QDateTime>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QShortcut>
#include <QToolBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QVBoxLayout>
#include <QTableWidget>
#include <QTimer>

#include "attention/bias_correction.h"
#include "calibration/calibration_file.h"
#include "calibration/calibration_wizard.h"
#include "calibration/wizard_specs.h"
#include "config/key_value_file.h"
#include "config/lab_config.h"
#include "experiment/sequencer_panel.h"
#include "i18n/language.h"
#include "lab/lab_calibrations.h"
#include "lab/head_panel.h"
#include "lab/lab_runner.h"
#include "tracking/gaze_calibration_page.h"
#include "tracking/gaze_overlay.h"
#include "tracking/gaze_panel.h"
#include "tracking/live_gaze_tracker.h"
#include "tracking/vfoa_timeline.h"
#include "tracking/vfoa_tracks_dialog.h"
#include "tracking/registered_depth.h"
#include "views/image_view.h"
#include "views/scene_view.h"

namespace gazelab {

namespace {

// Where Participant > Gaze calibration saves each participant's profile, as ID.gaze.
QString gazeProfilesDirectory() { return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles"; }

}  // namespace

MainWindow::MainWindow(const LabConfig& lab, std::uint64_t seed, QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("GazeLab — %1").arg(QString::fromStdString(lab.name)));
  setObjectName("MainWindow");
  runner_ = std::make_unique<LabRunner>(lab, seed);

  // The 3D view with the attention strip under it.
  auto* centre = new QWidget(this);
  auto* centre_layout = new QVBoxLayout(centre);
  centre_layout->setContentsMargins(0, 0, 0, 0);
  centre_layout->setSpacing(0);
  scene_ = new SceneView(lab, centre);
  vfoa_ = new VfoaTimeline(centre);
  centre_layout->addWidget(scene_, 1);
  centre_layout->addWidget(vfoa_);
  setCentralWidget(centre);

  kinect_ = new ImageView(tr("Kinect colour: waiting for frames"));
  depth_ = new ImageView(tr("Kinect depth: waiting for frames"));
  head_left_ = new ImageView(tr("Active head, left camera"));
  head_right_ = new ImageView(tr("Active head, right camera"));
  robot_cam_ = new ImageView(tr("Baxter's head camera"));
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* reload = file->addAction(tr("&Reload lab"), this, [this] { reloadLab(QString::fromStdString(runner_->lab().source_file)); });
  reload->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  QMenu* view_menu = menuBar()->addMenu(tr("&View"));
  QDockWidget* const docks[] = {
      addImageDock(tr("Kinect colour"), "dock_kinect_color", kinect_, Qt::LeftDockWidgetArea),
      addImageDock(tr("Kinect depth"), "dock_kinect_depth", depth_, Qt::LeftDockWidgetArea),
      addImageDock(tr("Active head left"), "dock_head_left", head_left_, Qt::RightDockWidgetArea),
      addImageDock(tr("Active head right"), "dock_head_right", head_right_, Qt::RightDockWidgetArea),
      addImageDock(tr("Baxter head camera"), "dock_robot_camera", robot_cam_, Qt::RightDockWidgetArea),
  };
  // The live gaze, on the lab's RGB-D calibration ([calibrations] in its lab file), else the
  // newest one the wizard saved, else the Kinect's factory values; the Kinect's pose and the
  // head's lenses are the lab's calibrations' where it has them.
  QString rgbd_note = tr("Kinect factory calibration");
  RgbdCalibration rgbd = nominalRgbdCalibration(lab.kinect);
  bool factory = true;
  const LabCalibrations& calibrations = runner_->calibrations();
  if (calibrations.rgbd) {
    rgbd = *calibrations.rgbd;
    rgbd_note = tr("RGB-D calibration %1 (the lab file's)").arg(QString::fromStdString(lab.calibrations.rgbd.path));
    factory = false;
  } else if (const QString f = QSettings().value("calibration/kinect_rgbd.yaml").toString(); !f.isEmpty() && QFileInfo::exists(f)) {
    try {
      rgbd = loadRgbdCalibration(f.toStdString());
      rgbd_note = tr("RGB-D calibration %1").arg(f);
      factory = false;
    } catch (const FileError& e) {
      rgbd_note = tr("Kinect factory calibration (%1 cannot be read: %2)").arg(f, e.what());
    }
  }
  color_camera_ = rgbd.color;
  color_to_lab_ = calibrations.kinectPose(lab.kinect);
  const ActiveHeadCalibration head = calibrations.activeHead(lab.active_head);
  gaze_ = std::make_unique<LiveGazeTracker>(lab, rgbd, color_to_lab_, 10.0, &head);
  gaze_panel_ = new GazePanel(this);
  gaze_panel_->setCalibrationNote(rgbd_note, factory);
  auto* gaze_dock = new QDockWidget(tr("Gaze"), this);
  gaze_dock->setObjectName("dock_gaze");
  gaze_dock->setWidget(gaze_panel_);
  addDockWidget(Qt::BottomDockWidgetArea, gaze_dock);

  status_ = new QTableWidget(0, 5);
  status_->setHorizontalHeaderLabels({tr("Device"), tr("Backend"), tr("Connected"), tr("Fault"), tr("Rate (Hz)")});
  status_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  status_->verticalHeader()->hide();
  status_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // A real head holds after a fault (its line lost, a servo in error) until the operator re-arms it.
  rearm_head_ = new QPushButton(tr("Re-arm the head"));
  rearm_head_->setToolTip(tr("The active head is held after a fault or a stop: let it move again"));
  rearm_head_->setEnabled(false);
  connect(rearm_head_, &QPushButton::clicked, this, [this] { runner_->rearmHead(); });
  auto* devices = new QWidget;
  auto* devices_layout = new QVBoxLayout(devices);
  devices_layout->setContentsMargins(0, 0, 0, 0);
  devices_layout->addWidget(status_);
  devices_layout->addWidget(rearm_head_, 0, Qt::AlignLeft);
  auto* status_dock = new QDockWidget(tr("Devices"), this);
  status_dock->setObjectName("dock_devices");
  status_dock->setWidget(devices);
  addDockWidget(Qt::BottomDockWidgetArea, status_dock);
  // The active head: who drives it, its joints and lens, the jog, Stop and Re-arm, Fig. 9's plots.
  head_panel_ = new HeadPanel(*runner_, this);
  auto* head_dock = new QDockWidget(tr("Active head"), this);
  head_dock->setObjectName("dock_active_head");
  // In a scroll area: the dock may be shorter than the panel without holding the window taller.
  auto* head_scroll = new QScrollArea;
  head_scroll->setWidget(head_panel_);
  head_scroll->setWidgetResizable(true);
  head_scroll->setFrameShape(QFrame::NoFrame);
  head_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  head_scroll->setMinimumWidth(head_panel_->minimumSizeHint().width() + 20);
  head_dock->setWidget(head_scroll);
  addDockWidget(Qt::BottomDockWidgetArea, head_dock);
  connect(head_panel_, &HeadPanel::stopRequested, this, &MainWindow::stopAllMotors);
  connect(head_panel_, &HeadPanel::rearmRequested, this, [this] { runner_->rearmHead(); });
  // The Stop is always in view, and Esc works wherever the focus is in the window.
  auto* safety = addToolBar(tr("Safety"));
  safety->setObjectName("toolbar_safety");
  safety->setMovable(false);
  auto* stop_all = new QPushButton(tr("Stop all motors (Esc)"), this);
  stop_all->setObjectName("stop_all_motors");
  stop_all->setToolTip(tr("Halts the active head and the robot at once; the head stays held until it is re-armed"));
  stop_all->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; padding: 4px 14px; }");
  connect(stop_all, &QPushButton::clicked, this, &MainWindow::stopAllMotors);
  safety->addWidget(stop_all);
  toolbar_rearm_ = new QPushButton(tr("Re-arm"), this);
  toolbar_rearm_->setObjectName("toolbar_rearm");
  toolbar_rearm_->setEnabled(false);
  connect(toolbar_rearm_, &QPushButton::clicked, this, [this] { runner_->rearmHead(); });
  safety->addWidget(toolbar_rearm_);
  auto* escape = new QShortcut(Qt::Key_Escape, this);
  escape->setContext(Qt::WindowShortcut);
  connect(escape, &QShortcut::activated, this, &MainWindow::stopAllMotors);
  // The experiment sequencer, beside the head's cameras.
  sequencer_ = new SequencerPanel(*runner_, this);
  auto* sequencer_dock = new QDockWidget(tr("Experiment"), this);
  sequencer_dock->setObjectName("dock_experiment");
  sequencer_dock->setWidget(sequencer_);
  addDockWidget(Qt::RightDockWidgetArea, sequencer_dock);
  tabifyDockWidget(docks[3], docks[4]);  // the head's right camera and Baxter's share a place
  docks[3]->raise();
  // The right column runs to the bottom: the panel needs the height more than the plots.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({docks[2], docks[3], sequencer_dock}, {160, 160, 600}, Qt::Vertical);
  // A new participant's live gaze: the lab's objects back in place, and their own bias
  // correction (Participant > Gaze calibration saved it under their ID), or none.
  connect(sequencer_, &SequencerPanel::protocolStarted, this, [this](const QString& participant) {
    gaze_->resetObjects();
    const QString file = gazeProfilesDirectory() + "/" + participant + ".gaze";
    std::optional<GazeBias> bias;
    QString note = tr("No gaze profile for %1: the live gaze is not corrected.").arg(participant);
    if (QFileInfo::exists(file)) {
      try {
        bias = loadGazeProfile(file.toStdString()).bias;
        note = tr("Gaze profile %1 applied to the live gaze.").arg(file);
      } catch (const FileError& e) {
        note = tr("The gaze profile %1 cannot be read (%2): the live gaze is not corrected.").arg(file, e.what());
      }
    }
    gaze_->setBias(bias);
    statusBar()->showMessage(note, 15000);
  });
  connect(sequencer_, &SequencerPanel::objectPlaced, this,
          [this](const QString& object, const QString& marker) { gaze_->placeObject(object.toStdString(), marker.toStdString()); });
  for (QDockWidget* d : docks) view_menu->addAction(d->toggleViewAction());
  view_menu->addAction(status_dock->toggleViewAction());
  view_menu->addAction(gaze_dock->toggleViewAction());
  view_menu->addAction(sequencer_dock->toggleViewAction());
  view_menu->addAction(head_dock->toggleViewAction());
  QMenu* experiment = menuBar()->addMenu(tr("&Experiment"));
  QAction* run_protocol = experiment->addAction(tr("&Run a protocol…"), this, [sequencer_dock] {
    sequencer_dock->show();
    sequencer_dock->raise();
  });
  run_protocol->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  experiment->addAction(tr("&Attention in head-pose tracks…"), this, [this] { openVfoaTracks(); });
  QMenu* calibrate = menuBar()->addMenu(tr("&Calibrate"));
  const std::pair<QString, Calibration> wizards[] = {
      {tr("1. Camera intrinsics: Kinect colour…"), Calibration::KinectIntrinsics},
      {tr("2. Kinect colour and depth (RGB-D)…"), Calibration::Rgbd},
      {tr("3. Robot–camera (marker on Baxter's hand)…"), Calibration::RobotMarker},
      {tr("Camera intrinsics: active head left…"), Calibration::HeadLeftIntrinsics},
      {tr("Camera intrinsics: active head right…"), Calibration::HeadRightIntrinsics},
      {tr("Active head stereo pair…"), Calibration::HeadStereo},
      {tr("Active head zoom-lens tables…"), Calibration::Zoom},
  };
  for (const auto& [label, which] : wizards) calibrate->addAction(label, this, [this, which = which] { openCalibration(which); });
  QMenu* participant = menuBar()->addMenu(tr("&Participant"));
  participant->addAction(tr("&Gaze calibration…"), this, [this] { openGazeCalibration(); });
  QMenu* settings_menu = menuBar()->addMenu(tr("&Settings"));
  QMenu* language_menu = settings_menu->addMenu(tr("&Language"));
  auto* languages = new QActionGroup(this);
  const std::pair<QString, QString> choices[] = {{"", tr("System default")}, {"en", "English"}, {"fr", QString::fromUtf8("Français")}};
  for (const auto& [code, label] : choices) {
    QAction* a = language_menu->addAction(label);
    a->setCheckable(true);
    a->setChecked(code == chosenLanguage());
    a->setData(code);
    languages->addAction(a);
  }
  connect(languages, &QActionGroup::triggered, this, [this](QAction* a) {
    setChosenLanguage(a->data().toString());
    QMessageBox::information(this, tr("Language"), tr("The new language takes effect the next time GazeLab starts."));
  });
  // The live attention model (Sheikhi & Odobez's mappings), kept between runs.
  QMenu* vfoa_menu = settings_menu->addMenu(tr("&Attention model"));
  auto* mappings = new QActionGroup(this);
  VfoaMapping saved = VfoaMapping::G1;
  try {
    saved = parseVfoaMapping(QSettings().value("vfoa/model", "g1").toString().toStdString());
  } catch (const std::invalid_argument&) {  // a settings file edited by hand: the default
  }
  VfoaOptions vfoa = paperVfoaOptions(saved);
  vfoa.use_eyes = QSettings().value("vfoa/eyes", true).toBool();
  const std::pair<VfoaMapping, QString> kinds[] = {{VfoaMapping::Baseline, tr("Baseline (fixed reference)")},
                                                   {VfoaMapping::G1, tr("G1 (the reference follows the body)")},
                                                   {VfoaMapping::G2, tr("G2 (G1 with the midline effect)")},
                                                   {VfoaMapping::G3, tr("G3 (G1 with gaze shifts)")}};
  for (const auto& [kind, label] : kinds) {
    QAction* a = vfoa_menu->addAction(label);
    a->setCheckable(true);
    a->setChecked(kind == vfoa.mapping);
    a->setData(QString(vfoaMappingName(kind)));
    mappings->addAction(a);
  }
  vfoa_menu->addSeparator();
  QAction* eyes = vfoa_menu->addAction(tr("Use the eyes where they are read"));
  eyes->setCheckable(true);
  eyes->setChecked(vfoa.use_eyes);
  auto apply_vfoa = [this, mappings, eyes] {
    VfoaOptions o = paperVfoaOptions(parseVfoaMapping(mappings->checkedAction()->data().toString().toStdString()));
    o.use_eyes = eyes->isChecked();
    QSettings().setValue("vfoa/model", QString(vfoaMappingName(o.mapping)));
    QSettings().setValue("vfoa/eyes", o.use_eyes);
    gaze_->setVfoaOptions(o);
  };
  connect(mappings, &QActionGroup::triggered, this, apply_vfoa);
  connect(eyes, &QAction::toggled, this, apply_vfoa);
  gaze_->setVfoaOptions(vfoa);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About GazeLab"), this, [this] {
    QMessageBox::about(this, tr("About GazeLab"),
                       tr("GazeLab: a workstation for gaze experiments in human-robot interaction.\n"
                          "Running on the simulated lab."));
  });
  clock_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(clock_label_);
  const LabConfig& opened = runner_->lab();
  if (opened.kinect.backend.name == "sim" && opened.robot_backend.name == "sim" && opened.active_head.backend.name == "sim")
    statusBar()->showMessage(tr("Simulated lab, seed %1").arg(seed));
  else
    statusBar()->showMessage(tr("Lab %1: Kinect %2, robot %3, active head %4")
                                 .arg(QString::fromStdString(opened.name), QString::fromStdString(opened.kinect.backend.name),
                                      QString::fromStdString(opened.robot_backend.name), QString::fromStdString(opened.active_head.backend.name)));

  resize(1500, 950);
  QSettings settings;
  restoreGeometry(settings.value("main_window/geometry").toByteArray());
  restoreState(settings.value("main_window/state").toByteArray());

  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &MainWindow::refresh);
  timer_->start(40);
  runner_->start();
}

MainWindow::~MainWindow() {
  runner_->stop();
  gaze_.reset();
}

void MainWindow::stopAllMotors() {
  runner_->stopMotors();
  sequencer_->stopProtocol();
  statusBar()->showMessage(tr("Every motor stopped: the head stays held until it is re-armed."), 10000);
}

CalibrationWizard* MainWindow::openCalibration(Calibration which) {
  const LabConfig& lab = runner_->lab();
  WizardSpec spec;
  switch (which) {
    case Calibration::KinectIntrinsics: spec = cameraWizard(lab, WizardChannel::KinectColor); break;
    case Calibration::HeadLeftIntrinsics: spec = cameraWizard(lab, WizardChannel::HeadLeft); break;
    case Calibration::HeadRightIntrinsics: spec = cameraWizard(lab, WizardChannel::HeadRight); break;
    case Calibration::Rgbd: spec = rgbdWizard(lab); break;
    case Calibration::Zoom: spec = zoomWizard(lab); break;
    case Calibration::HeadStereo: spec = stereoWizard(lab); break;
    case Calibration::RobotMarker: {
      // The colour camera from the newest of the intrinsics and RGB-D wizards' files.
      QSettings settings;
      QString file;
      for (const char* key : {"calibration/kinect_rgbd.yaml", "calibration/kinect_color.yaml"}) {
        const QString f = settings.value(key).toString();
        if (!f.isEmpty() && QFileInfo::exists(f) && (file.isEmpty() || QFileInfo(f).lastModified() > QFileInfo(file).lastModified())) file = f;
      }
      // Said without blocking: the lab keeps running behind the message.
      auto refuse = [this](const QString& text) {
        auto* box = new QMessageBox(QMessageBox::Information, tr("Robot–camera"), text, QMessageBox::Ok, this);
        box->setObjectName("calibration_refused");
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
        statusBar()->showMessage(text, 10000);
      };
      if (file.isEmpty()) {
        refuse(tr("Calibrate the Kinect's colour camera first (Calibrate ▸ 1 or 2)."));
        return nullptr;
      }
      try {
        spec = robotMarkerWizard(lab, loadCameraCalibration(file.toStdString()).camera);
      } catch (const FileError& e) {
        refuse(tr("The colour camera's calibration cannot be read:\n%1").arg(e.what()));
        return nullptr;
      }
      spec.instructions += "\n" + tr("Colour camera: %1").arg(file);
      break;
    }
  }
  auto* w = new CalibrationWizard(std::move(spec), *runner_, this);
  w->setAttribute(Qt::WA_DeleteOnClose);
  connect(w, &CalibrationWizard::labFileChanged, this, &MainWindow::reloadLab);
  w->show();
  return w;
}

bool MainWindow::reloadLab(const QString& lab_file) {
  if (sequencer_->running()) {
    statusBar()->showMessage(tr("The lab reloads from %1 when asked again (File ▸ Reload lab) once the protocol has ended.").arg(lab_file), 15000);
    return false;
  }
  emit labReloadRequested(lab_file);
  return true;
}

GazeCalibrationPage* MainWindow::openGazeCalibration() {
  if (!gaze_calibration_) {
    const QString dir = gazeProfilesDirectory();
    // The speaker-based frames: the robot speaks through the lab's device queue.
    LabRunner* runner = runner_.get();
    gaze_calibration_ = new GazeCalibrationPage(
        *gaze_, dir, [runner](const std::string& sentence) { runner->command([sentence](Robot& robot, ActiveHead&) { robot.say(sentence); }); }, this);
    gaze_calibration_->setAttribute(Qt::WA_DeleteOnClose);
  }
  gaze_calibration_->show();
  gaze_calibration_->raise();
  return gaze_calibration_;
}

VfoaTracksDialog* MainWindow::openVfoaTracks() {
  if (!vfoa_tracks_) {
    vfoa_tracks_ = new VfoaTracksDialog(this);
    vfoa_tracks_->setAttribute(Qt::WA_DeleteOnClose);
  }
  vfoa_tracks_->show();
  vfoa_tracks_->raise();
  return vfoa_tracks_;
}

QDockWidget* MainWindow::addImageDock(const QString& title, const QString& name, ImageView* view, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(view);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (sequencer_->running() &&
      QMessageBox::question(this, tr("Quit"), tr("A protocol is running. Stop it (its session is kept up to now) and quit?")) != QMessageBox::Yes) {
    e->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("main_window/geometry", saveGeometry());
  settings.setValue("main_window/state", saveState());
  runner_->stop();
  e->accept();
}

void MainWindow::refresh() {
  const LabSnapshot s = runner_->snapshot();
  if (s.frame == last_frame_ || s.kinect_color.isNull()) return;
  last_frame_ = s.frame;
  ++frames_shown_;
  gaze_->submit(s);
  const std::vector<LiveGaze> fresh = gaze_->takeHistory();
  gaze_panel_->addSamples(fresh);
  vfoa_->setTruthKnown(s.truth);
  vfoa_->setAskedTarget(s.protocol.running ? s.protocol.asked_target : "");
  vfoa_->addSamples(fresh);
  sequencer_->showSnapshot(s);
  sequencer_->addSamples(fresh);
  scene_->showAskedTarget(s.protocol.running ? s.protocol.asked_point : std::nullopt);
  if (gaze_calibration_) {
    gaze_calibration_->setLabTime(s.sim_time);
    gaze_calibration_->addSamples(fresh);
  }
  // What the tracker saw, drawn on the colour image, while its newest sample is recent.
  const std::optional<LiveGaze> g = gaze_->latest();
  const bool recent = g && s.color_stamp - g->sample.stamp <= fromSeconds(0.25);
  if (recent && !s.color_raw.empty()) {
    cv::Mat shown = s.color_raw.clone();
    drawGazeOverlay(shown, g->sample, color_camera_, color_to_lab_);
    kinect_->setImage(toQImage(shown));
  } else {
    kinect_->setImage(s.kinect_color);
  }
  // The gaze ray, and the focus the attention model recognises highlighted.
  scene_->showTrackedGaze(recent && g->sample.hasGaze() ? std::optional<Ray>(g->sample.gaze) : std::nullopt,
                          recent ? g->focus_point : std::nullopt);
  depth_->setImage(s.kinect_depth);
  head_left_->setImage(s.head_left);
  head_right_->setImage(s.head_right);
  robot_cam_->setImage(s.robot_camera);
  scene_->showSnapshot(s);
  rearm_head_->setEnabled(s.head_latched || s.motors_stopped);
  toolbar_rearm_->setEnabled(s.head_latched || s.motors_stopped);
  head_panel_->showSnapshot(s);
  if (!s.head_rearm_answer.empty() && s.head_rearm_answer != shown_rearm_answer_)
    statusBar()->showMessage(tr("The head cannot move yet: %1").arg(QString::fromStdString(s.head_rearm_answer)), 8000);
  shown_rearm_answer_ = s.head_rearm_answer;
  status_->setRowCount(static_cast<int>(s.devices.size()));
  for (int i = 0; i < static_cast<int>(s.devices.size()); ++i) {
    const LabDevice& device = s.devices[static_cast<size_t>(i)];
    const DeviceStatus& d = device.status;
    const QString cells[5] = {QString::fromStdString(device.name), QString::fromStdString(device.backend), d.connected ? tr("yes") : tr("no"),
                              d.fault ? QString::fromStdString(d.message) : (d.message.empty() ? tr("none") : QString::fromStdString(d.message)),
                              QString::number(d.frame_rate, 'f', 1)};
    for (int c = 0; c < 5; ++c) {
      auto* item = status_->item(i, c);
      if (!item) status_->setItem(i, c, item = new QTableWidgetItem);
      item->setText(cells[c]);
    }
  }
  clock_label_->setText(tr("lab time %1 s · frame %2 · looking at: %3")
                            .arg(s.sim_time, 0, 'f', 1)
                            .arg(s.frame)
                            .arg(s.target.empty() ? tr("(in flight)") : QString::fromStdString(s.target)));
}

}  // namespace gazelab
