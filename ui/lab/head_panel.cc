#include "lab/head_panel.h"

#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QValueAxis>
#include <QVBoxLayout>

#include <cmath>

#include "geometry/pose.h"

namespace gazelab {

HeadPanel::HeadPanel(LabRunner& runner, QWidget* parent) : QWidget(parent), runner_(runner) {
  setObjectName("head_panel");
  auto* layout = new QVBoxLayout(this);
  controller_ = new QLabel(tr("Driven by: nobody yet"), this);
  controller_->setObjectName("head_controller");
  QFont bold = controller_->font();
  bold.setBold(true);
  controller_->setFont(bold);
  event_ = new QLabel(this);
  event_->setObjectName("head_control_event");
  event_->setWordWrap(true);
  layout->addWidget(controller_);
  layout->addWidget(event_);

  auto* grid = new QGridLayout;
  const QString names[4] = {tr("Pan"), tr("Tilt"), tr("Left vergence"), tr("Right vergence")};
  for (int j = 0; j < 4; ++j) {
    grid->addWidget(new QLabel(names[j], this), j, 0);
    joints_[j] = new QLabel("-", this);
    joints_[j]->setObjectName(QString("head_joint_%1").arg(j));
    grid->addWidget(joints_[j], j, 1);
    // Held, a jog button turns its joint; released, the joint stops and the following resumes.
    for (int sign : {-1, 1}) {
      auto* b = new QPushButton(sign < 0 ? QString::fromUtf8("◀") : QString::fromUtf8("▶"), this);
      b->setObjectName(QString("jog_%1_%2").arg(j).arg(sign < 0 ? "minus" : "plus"));
      b->setToolTip(tr("Hold to turn the joint at %1 deg/s (within its limits)").arg(rad2deg(kJogSpeed), 0, 'f', 0));
      b->setAutoRepeat(true);  // repeated while held: a real head drops a command older than 0.2 s
      b->setAutoRepeatInterval(100);
      connect(b, &QPushButton::pressed, this, [this, j, sign] {
        std::array<double, 4> v{};
        v[static_cast<size_t>(j)] = sign * kJogSpeed;
        runner_.jogHead(v);
      });
      connect(b, &QPushButton::released, this, [this, b] {
        if (!b->isDown()) runner_.jogHead({});
      });
      grid->addWidget(b, j, sign < 0 ? 2 : 3);
    }
  }
  const QString lens_names[2] = {tr("Left lens"), tr("Right lens")};
  for (int k = 0; k < 2; ++k) {
    grid->addWidget(new QLabel(lens_names[k], this), 4 + k, 0);
    lens_[k] = new QLabel("-", this);
    lens_[k]->setObjectName(QString("head_lens_%1").arg(k));
    grid->addWidget(lens_[k], 4 + k, 1, 1, 3);
  }
  layout->addLayout(grid);

  auto* buttons = new QHBoxLayout;
  auto* stop = new QPushButton(tr("Stop all motors (Esc)"), this);
  stop->setObjectName("head_stop");
  stop->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; padding: 6px; }");
  rearm_ = new QPushButton(tr("Re-arm"), this);
  rearm_->setObjectName("head_rearm");
  rearm_->setEnabled(false);
  connect(stop, &QPushButton::clicked, this, &HeadPanel::stopRequested);
  connect(rearm_, &QPushButton::clicked, this, &HeadPanel::rearmRequested);
  buttons->addWidget(stop, 2);
  buttons->addWidget(rearm_, 1);
  layout->addLayout(buttons);

  distance_ = makePlot(tr("The face's distance"), tr("m"), {tr("distance")}, 0, 3.5);
  zoom_ = makePlot(tr("Zoom, left (blue) and right (green)"), tr("0 wide .. 1 tele"), {tr("left"), tr("right")}, 0, 1);
  vergence_ = makePlot(tr("Vergence"), tr("deg"), {tr("vergence")}, 0, 40);
  for (Plot* p : {&distance_, &zoom_, &vergence_}) {
    auto* view = new QChartView(p->chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(80);
    layout->addWidget(view, 1);
  }
}

HeadPanel::Plot HeadPanel::makePlot(const QString& title, const QString& unit, const QStringList& names, double lo, double hi) {
  Plot p;
  p.chart = new QChart;
  p.chart->setTitle(QString("%1 (%2)").arg(title, unit));
  p.chart->legend()->hide();
  p.chart->setMargins(QMargins(2, 2, 2, 2));
  p.time = new QValueAxis(p.chart);
  p.value = new QValueAxis(p.chart);
  p.value->setRange(lo, hi);
  // Small type and three ticks: the dock gives each plot little height.
  QFont small = p.chart->titleFont();
  small.setPointSizeF(7.5);
  p.chart->setTitleFont(small);
  p.value->setLabelsFont(small);
  p.time->setLabelsFont(small);
  p.value->setTickCount(3);
  p.value->setLabelFormat(hi - lo >= 10 ? "%.0f" : "%.1f");
  p.time->setLabelFormat("%.0f");
  p.chart->addAxis(p.time, Qt::AlignBottom);
  p.chart->addAxis(p.value, Qt::AlignLeft);
  for (const QString& n : names) {
    auto* s = new QLineSeries(p.chart);
    s->setName(n);
    p.chart->addSeries(s);
    s->attachAxis(p.time);
    s->attachAxis(p.value);
    p.series.push_back(s);
  }
  return p;
}

void HeadPanel::append(Plot& p, double t, const std::vector<double>& values) {
  for (size_t i = 0; i < p.series.size() && i < values.size(); ++i) {
    QLineSeries* s = p.series[i];
    if (std::isfinite(values[i])) s->append(t, values[i]);
    int old = 0;
    while (old < s->count() && s->at(old).x() < t - window_s_) ++old;
    if (old > 0) s->removePoints(0, old);
  }
  p.time->setRange(std::max(0.0, t - window_s_), std::max(window_s_, t));
}

QString HeadPanel::controllerText() const { return controller_->text(); }

int HeadPanel::plottedPoints() const { return static_cast<int>(distance_.series.front()->count()); }

void HeadPanel::showSnapshot(const LabSnapshot& s) {
  const ActiveHeadState& h = s.head;
  for (int j = 0; j < 4; ++j) joints_[j]->setText(QString("%1 deg").arg(rad2deg(h.position[static_cast<size_t>(j)]), 0, 'f', 1));
  for (int k = 0; k < 2; ++k)
    lens_[k]->setText(tr("zoom %1, focus %2").arg(h.zoom[static_cast<size_t>(k)], 0, 'f', 2).arg(h.focus[static_cast<size_t>(k)], 0, 'f', 2));
  rearm_->setEnabled(s.head_latched || s.motors_stopped);
  QString who;
  if (s.motors_stopped) who = tr("Stopped by the operator: re-arm to move again");
  else if (s.head_latched) who = tr("Held (a fault or a stop): re-arm to move again");
  else if (s.head_jogging) who = tr("Driven by: the operator's jog");
  else if (s.head_control) {
    switch (s.head_control->controller) {
      case HeadController::Tracker: who = tr("Driven by: the gaze tracker"); break;
      case HeadController::SkinFollower: who = tr("Driven by: the skin-colour follower"); break;
      case HeadController::None: who = tr("Driven by: nobody (no face)"); break;
    }
    if (s.head_control->halted) who += tr(" (halted: no frames)");
  } else {
    who = tr("Driven by: nobody (the face following is off)");
  }
  controller_->setText(who);
  event_->setText(QString::fromStdString(s.head_control_event));
  if (!s.head_control || s.sim_time <= last_t_) return;
  last_t_ = s.sim_time;
  const HeadControlCycle& c = *s.head_control;
  append(distance_, s.sim_time, {c.distance ? *c.distance : std::nan("")});
  append(zoom_, s.sim_time, {h.zoom[0], h.zoom[1]});
  append(vergence_, s.sim_time, {rad2deg(h.position[3] - h.position[2])});
}

}  // namespace gazelab
