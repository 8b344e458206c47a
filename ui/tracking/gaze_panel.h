#pragma once
// The live gaze dock: what the tracker gives now (source, confidence, looked-at target, or why
// there is no gaze) and a plot of the gaze error against the target the participant is on over
// the last seconds, as seed 000 Fig. 8 plots it.
#include <QWidget>

#include "tracking/live_gaze_tracker.h"

class QChart;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace gazelab {

class GazePanel : public QWidget {
  Q_OBJECT
 public:
  explicit GazePanel(QWidget* parent = nullptr);
  // New samples, oldest first.
  void addSamples(const std::vector<LiveGaze>& samples);
  int plottedPoints() const;
  // Which Kinect calibration the tracker runs on, said under the figures; `factory` is also a
  // warning: the factory values can cost the gaze many degrees.
  void setCalibrationNote(const QString& note, bool factory);
  QString stateText() const;

 private:
  QLabel* state_;
  QLabel* figures_;
  QLabel* calibration_;
  QChart* chart_;
  QLineSeries* error_;
  QValueAxis *time_axis_, *error_axis_;
  double window_s_ = 20.0;
  // Mean error over the window, for the figures line.
  double sum_ = 0;
  int count_ = 0;
};

}  // namespace gazelab
