#pragma once
// The active head's dock (issue 29): its joints, zoom and focus as the head reports them, who
// drives it (the tracker, the skin-colour follower, nobody, or the operator's jog) and the last
// hand-over, jog buttons for each joint (held: the joint turns at the jog speed within the head's
// limits while the face following waits), the Stop and Re-arm buttons, and seed 000 Fig. 9's
// plots over the last 30 s: the face's distance, the zoom and the vergence angle.
#include <QWidget>

#include "lab/lab_runner.h"

class QChart;
class QLabel;
class QLineSeries;
class QPushButton;
class QValueAxis;

namespace gazelab {

class HeadPanel : public QWidget {
  Q_OBJECT
 public:
  explicit HeadPanel(LabRunner& runner, QWidget* parent = nullptr);
  // From the main window at display rate.
  void showSnapshot(const LabSnapshot& s);
  QString controllerText() const;
  int plottedPoints() const;  // of the distance plot
  static constexpr double kJogSpeed = 0.25;  // rad/s

 signals:
  void stopRequested();
  void rearmRequested();

 private:
  struct Plot {
    QChart* chart = nullptr;
    QValueAxis *time = nullptr, *value = nullptr;
    std::vector<QLineSeries*> series;
  };
  Plot makePlot(const QString& title, const QString& unit, const QStringList& names, double lo, double hi);
  void append(Plot& p, double t, const std::vector<double>& values);

  LabRunner& runner_;
  QLabel* controller_;
  QLabel* event_;
  QLabel* joints_[4];
  QLabel* lens_[2];
  QPushButton* rearm_;
  Plot distance_, zoom_, vergence_;
  double window_s_ = 30.0;
  double last_t_ = -1;
};

}  // namespace gazelab
