#include "workstation.h"

#include <QApplication>
#include <QMessageBox>
#include <QTimer>

#include "config/lab_config.h"
#include "i18n/language.h"
#include "lab/lab_calibrations.h"
#include "main_window.h"

namespace gazelab {

Workstation::Workstation(const LabConfig& lab, std::uint64_t seed) : seed_(seed), window_(std::make_unique<MainWindow>(lab, seed)) {
  refused_ = [this](const QString& text) { QMessageBox::warning(window_.get(), "GazeLab", text); };
  wire();
}

Workstation::~Workstation() = default;

void Workstation::wire() {
  // A moment later: the request comes from within the window (a wizard's Save), which closes.
  connect(window_.get(), &MainWindow::labReloadRequested, this, [this](const QString& file) {
    QTimer::singleShot(0, this, [this, file] { reopen(file); });
  });
}

bool Workstation::reopen(const QString& lab_file) {
  LabConfig next;
  try {
    next = LabConfig::load(lab_file.toStdString());
    if (std::vector<FileIssue> problems = labCalibrationProblems(next); !problems.empty()) throw FileError(std::move(problems));
  } catch (const std::exception& e) {
    refused_(labFileRefusedMessage(QString::fromStdString(e.what())));
    return false;
  }
  const bool visible = window_->isVisible();
  const bool quit_on_close = QApplication::quitOnLastWindowClosed();
  QApplication::setQuitOnLastWindowClosed(false);  // the window between the two is none
  window_->close();
  window_.reset();
  try {
    window_ = std::make_unique<MainWindow>(next, seed_);
  } catch (const std::exception& e) {
    QApplication::setQuitOnLastWindowClosed(quit_on_close);
    emit failed(labFileRefusedMessage(QString::fromStdString(e.what())));
    return false;
  }
  wire();
  if (visible) window_->show();
  QApplication::setQuitOnLastWindowClosed(quit_on_close);
  emit reopened(lab_file);
  return true;
}

}  // namespace gazelab
