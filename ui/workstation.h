#pragma once
// The workstation: the main window over one lab, reopened on another lab file when the window
// asks (File ▸ Reload lab, a wizard's result put into the lab file). The new lab file is judged
// first, and the running window kept with a message when it is refused; then the old lab closes
// before the new one opens its devices (a real Kinect opens once).
#include <QObject>
#include <QString>
#include <cstdint>
#include <functional>
#include <memory>

namespace gazelab {

class MainWindow;
struct LabConfig;

class Workstation : public QObject {
  Q_OBJECT
 public:
  // Throws what opening the lab throws (a calibration file that does not load).
  Workstation(const LabConfig& lab, std::uint64_t seed);
  ~Workstation() override;

  MainWindow& window() const { return *window_; }
  // Reopens the lab from `lab_file` now; false (with a message, and the window as it was) when
  // the file is refused. Called, a moment later, for every labReloadRequested.
  bool reopen(const QString& lab_file);
  // How a refusal is said: a message box by default; tests take the text.
  void setRefusalHandler(std::function<void(const QString&)> handler) { refused_ = std::move(handler); }

 signals:
  void reopened(const QString& lab_file);
  // The reopened lab's devices refused to open: there is no window any more.
  void failed(const QString& message);

 private:
  void wire();

  std::uint64_t seed_;
  std::unique_ptr<MainWindow> window_;
  std::function<void(const QString&)> refused_;
};

}  // namespace gazelab
