#pragma once
// A calibration wizard: a live view of the camera(s) with the board's corners drawn, capture on
// the space bar (or automatic, the spec's driver moving the devices), coverage bars, the list of
// views with each one's error (a bad one can be dropped), a solve on its own thread with a
// progress bar and Cancel, the result with the held-out check, and Save.
#include <QDialog>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "wizard_spec.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableWidget;
class QTimer;
class QCheckBox;

namespace gazelab {

class CoverageView;
class ImageView;
class LiveBoardDetector;

class CalibrationWizard : public QDialog {
  Q_OBJECT
 public:
  enum class Page { Capture, Solving, Result };

  CalibrationWizard(WizardSpec spec, LabRunner& lab, QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  Page page() const;
  const std::vector<WizardView>& views() const { return views_; }
  const WizardSolution* solution() const { return solution_ ? solution_.get() : nullptr; }
  bool boardInView() const { return board_in_view_; }
  QString savedPath() const { return saved_path_; }
  const CoverageView* coverageView() const { return coverage_; }
  QLineEdit* fileEdit() const { return file_; }
  // "Use it in the lab file": shown for the calibrations a lab file names; off until ticked.
  QCheckBox* useInLabBox() const { return use_in_lab_; }
  // Where Save with the box ticked puts the result: the current lab file, or (for a lab that
  // GazeLab ships) a copy of it beside the calibration file.
  QString labFileTarget() const;

 public slots:
  bool capture();      // the space bar: the latest detection becomes a view; false when no board is in it
  void dropSelected();
  void startSolve();
  void cancelSolve();
  bool save();
  void backToCapture();

 signals:
  void saved(const QString& path);
  // The result was put into this lab file (the current one, or a copy of a lab GazeLab ships):
  // the lab is to be reloaded from it.
  void labFileChanged(const QString& lab_file);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void tick();
  void addView(const BoardDetection& d);
  void refreshList();
  void refreshCoverage();
  void finishSolve();
  void stopDriver();

  WizardSpec spec_;
  LabRunner& lab_;
  QCheckBox* use_in_lab_ = nullptr;
  std::unique_ptr<LiveBoardDetector> detector_;
  std::unique_ptr<WizardDriver> driver_;
  std::vector<WizardView> views_;
  int captured_ = 0;  // names views in order, also after drops
  std::int64_t last_frame_ = -1, last_detection_ = -1;
  bool board_in_view_ = false;

  // The solve's thread and what it reports.
  std::thread solver_;
  std::atomic<bool> cancel_{false}, solve_done_{false};
  mutable std::mutex progress_mutex_;
  double progress_ = -1;
  QString progress_text_, solve_error_;
  std::unique_ptr<WizardSolution> pending_solution_, solution_;
  std::vector<size_t> fitted_;  // indices into views_ of the solution's fitted views
  QString saved_path_;

  QStackedWidget* pages_ = nullptr;
  std::vector<ImageView*> live_;
  CoverageView* coverage_ = nullptr;
  QLabel *instructions_ = nullptr, *status_ = nullptr, *solve_label_ = nullptr, *summary_ = nullptr, *held_out_ = nullptr,
         *save_status_ = nullptr;
  QPushButton *capture_button_ = nullptr, *solve_button_ = nullptr;
  QProgressBar* progress_bar_ = nullptr;
  QTableWidget* list_ = nullptr;
  QLineEdit* file_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace gazelab
