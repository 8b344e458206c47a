#include "tracking/gaze_panel.h"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>

namespace gazelab {

GazePanel::GazePanel(QWidget* parent) : QWidget(parent) {
  setObjectName("gaze_panel");
  auto* layout = new QVBoxLayout(this);
  state_ = new QLabel(tr("Gaze: waiting for the tracker"), this);
  state_->setObjectName("gaze_state");
  state_->setWordWrap(true);
  figures_ = new QLabel(this);
  figures_->setObjectName("gaze_figures");
  calibration_ = new QLabel(this);
  calibration_->setObjectName("gaze_calibration_note");
  calibration_->setWordWrap(true);
  layout->addWidget(state_);
  layout->addWidget(figures_);
  layout->addWidget(calibration_);
  chart_ = new QChart;
  chart_->legend()->hide();
  chart_->setTitle(tr("Gaze error against the target looked at (deg)"));
  error_ = new QLineSeries(chart_);
  chart_->addSeries(error_);
  time_axis_ = new QValueAxis(chart_);
  time_axis_->setTitleText(tr("lab time (s)"));
  error_axis_ = new QValueAxis(chart_);
  error_axis_->setRange(0, 20);
  error_axis_->setTitleText(tr("error (deg)"));
  chart_->addAxis(time_axis_, Qt::AlignBottom);
  chart_->addAxis(error_axis_, Qt::AlignLeft);
  error_->attachAxis(time_axis_);
  error_->attachAxis(error_axis_);
  auto* view = new QChartView(chart_, this);
  view->setObjectName("gaze_error_plot");
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(180);
  layout->addWidget(view, 1);
}

void GazePanel::addSamples(const std::vector<LiveGaze>& samples) {
  if (samples.empty()) return;
  for (const LiveGaze& g : samples)
    if (g.error_deg) error_->append(g.sim_time, *g.error_deg);
  const double now = samples.back().sim_time;
  // Only the window's points stay.
  int old = 0;
  while (old < error_->count() && error_->at(old).x() < now - window_s_) ++old;
  if (old > 0) error_->removePoints(0, old);
  time_axis_->setRange(now - window_s_, now);
  sum_ = 0;
  count_ = error_->count();
  double top = 10;
  for (int i = 0; i < count_; ++i) {
    sum_ += error_->at(i).y();
    top = std::max(top, error_->at(i).y());
  }
  error_axis_->setRange(0, std::min(45.0, 5.0 * std::ceil(top / 5.0)));

  const LiveGaze& g = samples.back();
  const GazeSample& s = g.sample;
  QString text;
  if (!s.hasGaze()) {
    text = tr("No gaze: %1").arg(QString::fromStdString(s.reason));
  } else {
    text = tr("Gaze from the %1 (%2 camera), confidence %3; looking at: %4")
               .arg(s.source == GazeSource::Eyes ? tr("eyes") : tr("head pose"))
               .arg(QString::fromStdString(s.eyes_camera.empty() ? "-" : s.eyes_camera))
               .arg(s.confidence, 0, 'f', 2)
               .arg(s.target.empty() ? tr("nothing within tau") : QString::fromStdString(s.target));
    if (s.source == GazeSource::Head && !s.reason.empty()) text += "\n" + QString::fromStdString(s.reason);
    if (s.head_from_stereo) text += "\n" + tr("Head pose: the Kinect lost the eyes; moved by the active head's stereo pair");
  }
  state_->setText(text);
  figures_->setText(tr("Target: %1 · mean error over %2 s: %3 · tracker %4 ms per frame")
                        .arg(g.known_target.empty() ? tr("(in flight)") : QString::fromStdString(g.known_target))
                        .arg(window_s_, 0, 'f', 0)
                        .arg(count_ ? QString::number(sum_ / count_, 'f', 1) + QString::fromUtf8("°") : QString("-"))
                        .arg(g.process_ms, 0, 'f', 1));
}

void GazePanel::setCalibrationNote(const QString& note, bool factory) {
  calibration_->setText(factory ? tr("%1: calibrate the Kinect (Calibrate ▸ 2) for an accurate gaze.").arg(note) : note);
  calibration_->setStyleSheet(factory ? "color: #a04000;" : "");
}

int GazePanel::plottedPoints() const { return error_->count(); }

QString GazePanel::stateText() const { return state_->text(); }

}  // namespace gazelab
