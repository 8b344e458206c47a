#include "calibration_wizard.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QKeyEvent>
#include <QStackedWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/view_coverage.h"
#include "config/lab_config.h"
#include "lab/lab_calibrations.h"
#include "coverage_view.h"
#include "live_board_detector.h"
#include "views/image_view.h"

namespace gazelab {

namespace {

QPushButton* button(const QString& text, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setFocusPolicy(Qt::NoFocus);  // the space bar captures; it never presses a button
  return b;
}

}  // namespace

CalibrationWizard::CalibrationWizard(WizardSpec spec, LabRunner& lab, QWidget* parent)
    : QDialog(parent), spec_(std::move(spec)), lab_(lab) {
  setWindowTitle(spec_.title);
  setObjectName("CalibrationWizard");
  if (spec_.optional_channel.size() < spec_.channels.size()) spec_.optional_channel.resize(spec_.channels.size(), false);
  detector_ = std::make_unique<LiveBoardDetector>(spec_.board, spec_.channels);

  auto* root = new QHBoxLayout(this);
  pages_ = new QStackedWidget(this);
  root->addWidget(pages_, 3);

  // Capture: live views, coverage, status.
  auto* capture_page = new QWidget(pages_);
  auto* cl = new QVBoxLayout(capture_page);
  instructions_ = new QLabel(spec_.instructions, capture_page);
  instructions_->setWordWrap(true);
  cl->addWidget(instructions_);
  auto* live_row = new QHBoxLayout;
  for (WizardChannel c : spec_.channels) {
    auto* v = new ImageView(channelName(c), capture_page);
    v->setMinimumSize(320, 240);
    live_.push_back(v);
    live_row->addWidget(v);
  }
  cl->addLayout(live_row, 1);
  coverage_ = new CoverageView(capture_page);
  coverage_->setVisible(spec_.show_coverage);
  cl->addWidget(coverage_);
  status_ = new QLabel(capture_page);
  status_->setObjectName("status");
  cl->addWidget(status_);
  auto* capture_buttons = new QHBoxLayout;
  capture_button_ = button(tr("Capture (Space)"), capture_page);
  capture_button_->setVisible(!spec_.driver);
  solve_button_ = button(tr("Calibrate"), capture_page);
  capture_buttons->addWidget(capture_button_);
  capture_buttons->addStretch();
  capture_buttons->addWidget(solve_button_);
  cl->addLayout(capture_buttons);
  pages_->addWidget(capture_page);

  // Solving: progress and Cancel.
  auto* solve_page = new QWidget(pages_);
  auto* sl = new QVBoxLayout(solve_page);
  sl->addStretch();
  solve_label_ = new QLabel(tr("Calibrating…"), solve_page);
  sl->addWidget(solve_label_);
  progress_bar_ = new QProgressBar(solve_page);
  sl->addWidget(progress_bar_);
  auto* cancel = button(tr("Cancel"), solve_page);
  sl->addWidget(cancel, 0, Qt::AlignRight);
  sl->addStretch();
  pages_->addWidget(solve_page);

  // Result: summary, held-out check, Save.
  auto* result_page = new QWidget(pages_);
  auto* rl = new QVBoxLayout(result_page);
  summary_ = new QLabel(result_page);
  summary_->setObjectName("summary");
  summary_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  rl->addWidget(summary_, 1);
  held_out_ = new QLabel(result_page);
  held_out_->setObjectName("held_out");
  rl->addWidget(held_out_);
  auto* file_row = new QHBoxLayout;
  file_row->addWidget(new QLabel(tr("File:"), result_page));
  const QString folder = QSettings().value("calibration/folder", QDir::home().filePath("gazelab-calibration")).toString();
  file_ = new QLineEdit(QDir(folder).filePath(QString::fromStdString(spec_.default_file)), result_page);
  file_row->addWidget(file_, 1);
  auto* browse = button(tr("Browse…"), result_page);
  file_row->addWidget(browse);
  rl->addLayout(file_row);
  use_in_lab_ = new QCheckBox(result_page);
  use_in_lab_->setObjectName("use_in_lab");
  use_in_lab_->setVisible(!spec_.lab_key.empty());
  rl->addWidget(use_in_lab_);
  save_status_ = new QLabel(result_page);
  save_status_->setObjectName("save_status");
  save_status_->setWordWrap(true);
  rl->addWidget(save_status_);
  auto* result_buttons = new QHBoxLayout;
  auto* back = button(tr("Back to capture"), result_page);
  auto* save_button = button(tr("Save"), result_page);
  result_buttons->addWidget(back);
  result_buttons->addStretch();
  result_buttons->addWidget(save_button);
  rl->addLayout(result_buttons);
  pages_->addWidget(result_page);

  // The views, on every page.
  auto* side = new QVBoxLayout;
  list_ = new QTableWidget(0, 3, this);
  list_->setHorizontalHeaderLabels({tr("View"), tr("Error (px)"), tr("Use")});
  list_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  list_->verticalHeader()->hide();
  list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  list_->setSelectionBehavior(QAbstractItemView::SelectRows);
  list_->setFocusPolicy(Qt::NoFocus);
  side->addWidget(list_, 1);
  auto* drop = button(tr("Drop selected views"), this);
  side->addWidget(drop);
  root->addLayout(side, 1);

  connect(capture_button_, &QPushButton::clicked, this, &CalibrationWizard::capture);
  connect(solve_button_, &QPushButton::clicked, this, &CalibrationWizard::startSolve);
  connect(cancel, &QPushButton::clicked, this, &CalibrationWizard::cancelSolve);
  connect(back, &QPushButton::clicked, this, &CalibrationWizard::backToCapture);
  connect(save_button, &QPushButton::clicked, this, &CalibrationWizard::save);
  connect(drop, &QPushButton::clicked, this, &CalibrationWizard::dropSelected);
  auto say_lab_target = [this] {
    const bool shipped = labFileTarget() != QString::fromStdString(lab_.lab().source_file);
    use_in_lab_->setText(shipped ? tr("Use it in a new lab file, %1 (this lab as GazeLab ships it, with [calibrations] %2), and reload the lab")
                                       .arg(labFileTarget(), QString::fromStdString(spec_.lab_key))
                                 : tr("Use it in the lab file %1 ([calibrations] %2) and reload the lab")
                                       .arg(labFileTarget(), QString::fromStdString(spec_.lab_key)));
  };
  say_lab_target();
  connect(file_, &QLineEdit::textChanged, this, say_lab_target);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save the calibration"), file_->text(), tr("OpenCV YAML (*.yaml *.yml)"));
    if (!f.isEmpty()) file_->setText(f);
  });

  if (spec_.assistant) lab_.setAssistant(spec_.assistant);
  lab_.setIrWanted(spec_.ir);
  lab_.setHeadCamerasEveryFrame(true);
  lab_.setFreeViewing(false);
  if (spec_.driver) {
    driver_ = spec_.driver();
    driver_->start(lab_);
  }
  refreshCoverage();
  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &CalibrationWizard::tick);
  timer_->start(40);
  resize(1200, 760);
}

CalibrationWizard::~CalibrationWizard() {
  cancel_ = true;
  if (solver_.joinable()) solver_.join();
  stopDriver();
  lab_.setAssistant(std::nullopt);
  lab_.setIrWanted(false);
  lab_.setHeadCamerasEveryFrame(false);
  lab_.setFreeViewing(true);
}

CalibrationWizard::Page CalibrationWizard::page() const { return static_cast<Page>(pages_->currentIndex()); }

void CalibrationWizard::stopDriver() {
  if (driver_) driver_->stop(lab_);
}

void CalibrationWizard::keyPressEvent(QKeyEvent* e) {
  // No child takes the space bar (the buttons and the list never hold the focus).
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
    if (page() == Page::Capture) capture();
    e->accept();
    return;
  }
  QDialog::keyPressEvent(e);
}

void CalibrationWizard::closeEvent(QCloseEvent* e) {
  cancelSolve();
  if (solver_.joinable()) solver_.join();
  stopDriver();
  QDialog::closeEvent(e);
}

void CalibrationWizard::tick() {
  const LabSnapshot s = lab_.snapshot();
  const bool capturing = page() == Page::Capture;
  if (capturing && s.frame != last_frame_ && !s.color_raw.empty()) {
    last_frame_ = s.frame;
    detector_->submit(s, driver_ ? driver_->searchRegion() : std::nullopt);
  }
  std::optional<BoardDetection> d = detector_->latest();
  const bool fresh = d && d->snapshot.frame != last_detection_;
  if (fresh) {
    last_detection_ = d->snapshot.frame;
    board_in_view_ = true;
    for (size_t c = 0; c < spec_.channels.size(); ++c) {
      const auto& corners = d->corners[c];
      if (!corners && !spec_.optional_channel[c]) board_in_view_ = false;  // also when the channel has no image yet
      cv::Mat image = channelImage(d->snapshot, spec_.channels[c]);
      if (image.empty()) continue;
      cv::Mat shown;
      if (image.channels() == 1) cv::cvtColor(image, shown, cv::COLOR_GRAY2BGR);
      else shown = image.clone();
      if (corners) cv::drawChessboardCorners(shown, cv::Size(spec_.board.cols, spec_.board.rows), *corners, true);
      live_[c]->setImage(toQImage(shown));
    }
    if (!driver_)
      status_->setText(board_in_view_ ? tr("Board found: press Space to capture this view.")
                                      : tr("No board in view: hold the whole board in front of the camera."));
  }
  if (driver_ && capturing) {
    const WizardDriver::Step step = driver_->step(lab_, s, fresh ? &*d : nullptr);
    if (step == WizardDriver::Step::Capture && fresh && board_in_view_) addView(*d);
    else if (step == WizardDriver::Step::Capture && fresh) driver_->missed();
    status_->setText(driver_->status());
  }
  if (page() == Page::Solving) {
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      if (progress_ < 0) {
        progress_bar_->setRange(0, 0);  // busy
      } else {
        progress_bar_->setRange(0, 1000);
        progress_bar_->setValue(static_cast<int>(1000 * progress_));
      }
      solve_label_->setText(progress_text_);
    }
    if (solve_done_) finishSolve();
  }
}

void CalibrationWizard::addView(const BoardDetection& d) {
  WizardView v;
  v.name = tr("view %1").arg(++captured_, 2, 10, QChar('0'));
  for (size_t c = 0; c < spec_.channels.size(); ++c) {
    v.images.push_back(channelImage(d.snapshot, spec_.channels[c]).clone());
    v.corners.push_back(d.corners[c] ? *d.corners[c] : std::vector<cv::Point2f>{});
  }
  v.disparity = d.snapshot.disparity_raw.clone();
  v.held_out = spec_.hold_out_every > 0 && captured_ % spec_.hold_out_every == 0;
  if (driver_) driver_->annotate(v, d.snapshot);
  views_.push_back(std::move(v));
  solution_.reset();
  refreshList();
  refreshCoverage();
}

bool CalibrationWizard::capture() {
  if (driver_ || page() != Page::Capture) return false;
  const std::optional<BoardDetection> d = detector_->latest();
  if (!d || !board_in_view_ || !d->corners[0]) {
    status_->setText(tr("No board in view: nothing captured."));
    return false;
  }
  // As an operator would not: a board in motion (blurred on a real camera), or one held where
  // a view already is (it adds nothing but weight to that place).
  if (!d->still) {
    status_->setText(tr("The board is moving: hold it still, then press Space."));
    return false;
  }
  const cv::Size size = channelImage(d->snapshot, spec_.channels[0]).size();
  const ViewPlace place = viewPlace(*d->corners[0], spec_.board, size);
  for (const auto& v : views_) {
    if (v.corners.empty() || v.corners[0].empty() || isNovel(place, {viewPlace(v.corners[0], spec_.board, size)}, 0.05)) continue;
    status_->setText(tr("The board is where %1 was: move or tilt it, then press Space.").arg(v.name));
    return false;
  }
  addView(*d);
  status_->setText(tr("Captured %1.").arg(views_.back().name));
  return true;
}

void CalibrationWizard::refreshCoverage() {
  std::vector<ViewPlace> places;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::Size size;
  for (const auto& v : views_) {
    if (v.corners.empty() || v.corners[0].empty()) continue;
    size = v.images[0].size();
    places.push_back(viewPlace(v.corners[0], spec_.board, size));
    corners.push_back(v.corners[0]);
  }
  coverage_->setCoverage(coverage(places, corners, size.area() ? size : cv::Size(640, 480), spec_.min_views));
  int fit = 0;
  for (const auto& v : views_) fit += !v.held_out;
  solve_button_->setEnabled(fit >= spec_.min_views);
  solve_button_->setToolTip(tr("Needs at least %1 views in the fit").arg(spec_.min_views));
}

void CalibrationWizard::refreshList() {
  list_->setRowCount(static_cast<int>(views_.size()));
  std::vector<double> error(views_.size(), -1);
  if (solution_)
    for (size_t k = 0; k < fitted_.size() && k < solution_->errors.size(); ++k) error[fitted_[k]] = solution_->errors[k];
  for (int i = 0; i < list_->rowCount(); ++i) {
    const WizardView& v = views_[static_cast<size_t>(i)];
    const QString cells[3] = {v.name, error[static_cast<size_t>(i)] < 0 ? QString("–") : QString::number(error[static_cast<size_t>(i)], 'f', 3),
                              v.held_out ? tr("held out") : tr("fit")};
    for (int c = 0; c < 3; ++c) {
      auto* item = list_->item(i, c);
      if (!item) list_->setItem(i, c, item = new QTableWidgetItem);
      item->setText(cells[c]);
    }
  }
}

void CalibrationWizard::dropSelected() {
  if (page() == Page::Solving) return;  // the solve's views stay as they were given to it
  std::vector<int> rows;
  for (const auto& r : list_->selectionModel()->selectedRows()) rows.push_back(r.row());
  std::sort(rows.rbegin(), rows.rend());
  for (int r : rows)
    if (r >= 0 && r < static_cast<int>(views_.size())) views_.erase(views_.begin() + r);
  if (!rows.empty()) {
    solution_.reset();
    if (page() == Page::Result) backToCapture();
  }
  refreshList();
  refreshCoverage();
}

void CalibrationWizard::startSolve() {
  if (page() != Page::Capture || solver_.joinable()) return;
  std::vector<WizardView> fit, held;
  fitted_.clear();
  for (size_t i = 0; i < views_.size(); ++i) {
    if (views_[i].held_out) {
      held.push_back(views_[i]);
    } else {
      fit.push_back(views_[i]);
      fitted_.push_back(i);
    }
  }
  if (static_cast<int>(fit.size()) < spec_.min_views) {
    status_->setText(tr("Capture at least %1 views for the fit first (%2 so far).").arg(spec_.min_views).arg(fit.size()));
    return;
  }
  cancel_ = false;
  solve_done_ = false;
  solve_error_.clear();
  progress_ = -1;
  progress_text_ = tr("Calibrating from %1 views…").arg(fit.size());
  pages_->setCurrentIndex(static_cast<int>(Page::Solving));
  solver_ = std::thread([this, fit = std::move(fit), held = std::move(held)] {
    const SolveProgress progress = [this](double fraction, const QString& what) {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      progress_ = fraction;
      progress_text_ = what;
      return !cancel_.load();
    };
    try {
      pending_solution_ = std::make_unique<WizardSolution>(spec_.solve(fit, held, progress));
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      solve_error_ = cancel_ ? tr("Cancelled.") : QString::fromStdString(e.what());
    }
    solve_done_ = true;
  });
}

void CalibrationWizard::cancelSolve() { cancel_ = true; }

void CalibrationWizard::finishSolve() {
  solver_.join();
  solve_done_ = false;
  if (!pending_solution_) {
    pages_->setCurrentIndex(static_cast<int>(Page::Capture));
    status_->setText(tr("The calibration did not finish: %1").arg(solve_error_));
    return;
  }
  solution_ = std::move(pending_solution_);
  summary_->setText(solution_->summary);
  held_out_->setText(!solution_->held_out.isEmpty() ? solution_->held_out
                     : solution_->held_out_rms < 0  ? tr("Held-out check: no views were held out.")
                                                    : tr("Held-out check: %1 px over the views kept out of the fit.")
                                                          .arg(solution_->held_out_rms, 0, 'f', 3));
  save_status_->clear();
  refreshList();
  pages_->setCurrentIndex(static_cast<int>(Page::Result));
}

bool CalibrationWizard::save() {
  if (!solution_ || page() != Page::Result) return false;
  const QString path = file_->text();
  try {
    QDir().mkpath(QFileInfo(path).absolutePath());
    solution_->save(path.toStdString());
  } catch (const std::exception& e) {
    save_status_->setText(tr("Not saved: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  saved_path_ = path;
  QSettings settings;
  settings.setValue("calibration/folder", QFileInfo(path).absolutePath());
  settings.setValue(QString("calibration/") + QString::fromStdString(spec_.default_file), path);
  save_status_->setText(tr("Saved to %1.").arg(path));
  emit saved(path);
  if (!spec_.lab_key.empty() && use_in_lab_->isChecked()) {
    const QString lab_file = labFileTarget();
    try {
      putLabCalibration(lab_.lab().source_file, spec_.lab_key, path.toStdString(), lab_file.toStdString());
    } catch (const std::exception& e) {
      save_status_->setText(tr("Saved to %1, but not put into the lab file: %2").arg(path, QString::fromStdString(e.what())));
      return true;
    }
    save_status_->setText(tr("Saved to %1 and put into the lab file %2; the lab reloads with it.").arg(path, lab_file));
    emit labFileChanged(lab_file);
  }
  return true;
}

QString CalibrationWizard::labFileTarget() const {
  const QString lab_file = QString::fromStdString(lab_.lab().source_file);
  const QString shipped = QDir(QString::fromStdString(resourceDirectory())).canonicalPath();
  const QString canonical = QFileInfo(lab_file).canonicalFilePath();
  if (shipped.isEmpty() || !canonical.startsWith(shipped + "/")) return lab_file;
  return QFileInfo(file_->text()).absoluteDir().filePath(QFileInfo(lab_file).fileName());
}

void CalibrationWizard::backToCapture() {
  if (page() == Page::Solving) return;
  pages_->setCurrentIndex(static_cast<int>(Page::Capture));
}

}  // namespace gazelab
