// gazelab: the workstation GUI, on the simulated lab by default.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>

#include "config/lab_config.h"
#include "i18n/language.h"
#include "main_window.h"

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
  parser.addOptions({lab_opt, seed_opt, shot_opt, after_opt});
  parser.process(app);
  gazelab::installTranslation(gazelab::chosenLanguage());

  gazelab::LabConfig lab;
  const std::string lab_path = parser.isSet(lab_opt) ? parser.value(lab_opt).toStdString() : gazelab::defaultLabFilePath();
  try {
    lab = gazelab::LabConfig::load(lab_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab: the lab file was refused:\n%s\n", e.what());
    QMessageBox::critical(nullptr, "GazeLab", QApplication::translate("gazelab", "The lab file was refused:\n%1").arg(e.what()));
    return 1;
  }
  gazelab::MainWindow window(lab, parser.value(seed_opt).toULongLong());
  window.show();
  if (parser.isSet(shot_opt)) {
    const QString file = parser.value(shot_opt);
    QTimer::singleShot(parser.value(after_opt).toInt(), &window, [&window, file] {
      window.grab().save(file);
      window.close();
    });
  }
  return app.exec();
}
