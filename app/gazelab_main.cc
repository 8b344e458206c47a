// gazelab: the workstation GUI, on the simulated lab by default.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QPointer>
#include <QTimer>
#include <cstdio>
#include <map>
#include <memory>

#include "config/lab_config.h"
#include "i18n/language.h"
#include "calibration/calibration_wizard.h"
#include "main_window.h"
#include "workstation.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLab");
  QApplication::setApplicationName("GazeLab");
  QCommandLineParser parser;
  parser.setApplicationDescription("GazeLab: a workstation for gaze experiments in human-robot interaction");
  parser.addHelpOption();
  QCommandLineOption lab_opt("lab", "Lab file (default: the simulated default lab).", "FILE");
  QCommandLineOption seed_opt("seed", "Seed of the simulated lab.", "N", "1");
  QCommandLineOption shot_opt("screenshot", "Grab the window into FILE after MS milliseconds and quit.", "FILE");
  QCommandLineOption after_opt("screenshot-after", "Delay before the screenshot, ms.", "MS", "4000");
  QCommandLineOption calibrate_opt("calibrate", "Open a calibration wizard at start: camera, head-left, head-right, rgbd, robot-marker, stereo or zoom.",
                                   "KIND");
  parser.addOptions({lab_opt, seed_opt, shot_opt, after_opt, calibrate_opt});
  parser.process(app);
  gazelab::installTranslation(gazelab::chosenLanguage());

  gazelab::LabConfig lab;
  const std::string lab_path = parser.isSet(lab_opt) ? parser.value(lab_opt).toStdString() : gazelab::defaultLabFilePath();
  try {
    lab = gazelab::LabConfig::load(lab_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab: the lab file was refused:\n%s\n", e.what());
    QMessageBox::critical(nullptr, "GazeLab", gazelab::labFileRefusedMessage(e.what()));
    return 1;
  }
  // Opening the lab's devices can still refuse it: a calibration file that does not load.
  std::unique_ptr<gazelab::Workstation> workstation;
  try {
    workstation = std::make_unique<gazelab::Workstation>(lab, parser.value(seed_opt).toULongLong());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab: the lab was refused:\n%s\n", e.what());
    QMessageBox::critical(nullptr, "GazeLab", gazelab::labFileRefusedMessage(e.what()));
    return 1;
  }
  QObject::connect(workstation.get(), &gazelab::Workstation::reopened, &app,
                   [](const QString& file) { std::fprintf(stderr, "gazelab: the lab reopened from %s\n", qPrintable(file)); });
  QObject::connect(workstation.get(), &gazelab::Workstation::failed, &app, [&app](const QString& message) {
    std::fprintf(stderr, "gazelab: the lab was refused:\n%s\n", qPrintable(message));
    QMessageBox::critical(nullptr, "GazeLab", message);
    app.exit(1);
  });
  gazelab::MainWindow& window = workstation->window();
  window.show();
  QWidget* shown = &window;
  if (parser.isSet(calibrate_opt)) {
    using C = gazelab::MainWindow::Calibration;
    const std::map<QString, C> kinds = {{"camera", C::KinectIntrinsics}, {"head-left", C::HeadLeftIntrinsics},
                                        {"head-right", C::HeadRightIntrinsics}, {"rgbd", C::Rgbd},
                                        {"robot-marker", C::RobotMarker}, {"stereo", C::HeadStereo}, {"zoom", C::Zoom}};
    const auto it = kinds.find(parser.value(calibrate_opt));
    if (it == kinds.end()) {
      std::fprintf(stderr, "gazelab: --calibrate: '%s' is not one of camera, head-left, head-right, rgbd, robot-marker, stereo, zoom\n",
                   qPrintable(parser.value(calibrate_opt)));
      return 2;
    }
    if (QWidget* w = window.openCalibration(it->second)) shown = w;
  }
  if (parser.isSet(shot_opt)) {
    const QString file = parser.value(shot_opt);
    QTimer::singleShot(parser.value(after_opt).toInt(), &app, [&workstation, shown = QPointer<QWidget>(shown), file] {
      (shown ? shown.data() : &workstation->window())->grab().save(file);  // the wizard, unless a reload closed it
      workstation->window().close();
    });
  }
  return app.exec();
}
