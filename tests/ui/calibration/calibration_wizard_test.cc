// QtTest: the calibration wizards driven on the simulated lab as an operator drives them: the
// space bar to capture, Calibrate, Cancel, Drop, Save; the robot–camera and zoom wizards move
// the devices themselves. Results are checked against the simulator's ground truth.
#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <cstdio>

#include <opencv2/core.hpp>

#include "calibration/calibration_file.h"
#include "calibration/calibration_wizard.h"
#include "calibration/coverage_view.h"
#include "calibration/wizard_specs.h"
#include "config/lab_config.h"
#include "lab/lab_calibrations.h"
#include "lab/lab_runner.h"
#include "main_window.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"

using namespace gazelab;

namespace {

constexpr std::uint64_t kSeed = 5;

QPushButton* buttonLabelled(QWidget* w, const QString& text) {
  for (QPushButton* b : w->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

// Waits, the event loop running, until `done` holds or `seconds` of wall time have passed. (QTRY's
// timeouts count its polling steps, which stretch without bound on a loaded machine.)
template <typename Predicate>
bool waitFor(Predicate done, double seconds) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < 1000 * seconds) QTest::qWait(50);
  return done();
}

QString statusOf(QWidget* w) { return w->findChild<QLabel*>("status")->text(); }

// Presses Space as an impatient operator would: every few tenths of a second while the board is
// in view. The wizard takes a view only when the board is still and somewhere new; the first
// press after a capture must be refused, the board not having moved.
bool captureWithSpace(CalibrationWizard& w, size_t count, double seconds = 400) {
  bool refusal_seen = false;
  const bool got = waitFor(
      [&] {
        if (w.views().size() >= count) return true;
        if (w.boardInView()) {
          const size_t before = w.views().size();
          QTest::keyClick(&w, Qt::Key_Space);
          if (w.views().size() > before && !refusal_seen) {
            QTest::keyClick(&w, Qt::Key_Space);
            refusal_seen = w.views().size() == before + 1 && statusOf(&w).contains("where view");
            if (!refusal_seen) std::printf("a second press at the same place was not refused: %s\n", qPrintable(statusOf(&w)));
          }
        }
        QTest::qWait(250);
        return false;
      },
      seconds);
  if (!got) std::printf("%zu of %zu views after %.0f s: %s\n", w.views().size(), count, seconds, qPrintable(statusOf(&w)));
  return got && refusal_seen;
}

Pose readPose(const std::string& file, const char* r_key, const char* t_key) {
  cv::FileStorage fs(file, cv::FileStorage::READ);
  cv::Mat R, T;
  fs[r_key] >> R;
  fs[t_key] >> T;
  Pose p = Pose::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = R.at<double>(i, j);
    p.translation()(i) = T.at<double>(i);
  }
  return p;
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QSettings().clear();
    QSettings().setValue("calibration/folder", dir_.path());
  }

  // The operator's chain: the Kinect colour camera's intrinsics (captured with the space bar,
  // one view dropped, saved), then the robot–camera wizard, which takes that file and drives
  // Baxter through its pose set by itself.
  void intrinsicsThenRobotMarker() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    SimLab truth(lab, kSeed);  // the same seed: the same simulated Kinect
    MainWindow main(lab, kSeed);
    main.show();
    QCOMPARE(main.openCalibration(MainWindow::Calibration::RobotMarker), nullptr);  // no colour calibration yet
    auto* refused = main.findChild<QMessageBox*>("calibration_refused");
    QVERIFY(refused);
    QVERIFY(refused->text().contains("first"));
    refused->close();

    CalibrationWizard* w = main.openCalibration(MainWindow::Calibration::KinectIntrinsics);
    QVERIFY(w);
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QPushButton* calibrate = buttonLabelled(w, "Calibrate");
    QVERIFY(calibrate);
    QVERIFY(!calibrate->isEnabled());
    QVERIFY(captureWithSpace(*w, 17));
    // A view dropped from the list is gone from the fit.
    auto* list = w->findChild<QTableWidget*>();
    QCOMPARE(list->rowCount(), 17);
    list->selectRow(0);
    QTest::mouseClick(buttonLabelled(w, "Drop selected views"), Qt::LeftButton);
    QCOMPARE(w->views().size(), size_t(16));
    QCOMPARE(list->rowCount(), 16);
    const Coverage& c = w->coverageView()->coverage();
    std::printf("coverage after 16 views: x %.2f y %.2f size %.2f skew %.2f\n", c.progress[0], c.progress[1], c.progress[2], c.progress[3]);
    QVERIFY(c.progress[0] > 0.5 && c.progress[1] > 0.5);
    QVERIFY(calibrate->isEnabled());
    QTest::mouseClick(calibrate, Qt::LeftButton);
    QVERIFY2(waitFor([&] { return w->page() == CalibrationWizard::Page::Result; }, 120), qPrintable(statusOf(w)));
    QVERIFY(w->solution());
    std::printf("intrinsics wizard: held-out %.3f px\n%s\n", w->solution()->held_out_rms, qPrintable(w->findChild<QLabel*>("summary")->text()));
    QVERIFY(w->solution()->held_out_rms > 0 && w->solution()->held_out_rms < 0.5);
    QTest::mouseClick(buttonLabelled(w, "Save"), Qt::LeftButton);
    QVERIFY2(!w->savedPath().isEmpty(), qPrintable(w->findChild<QLabel*>("save_status")->text()));
    const CameraFile saved = loadCameraCalibration(w->savedPath().toStdString());
    const CameraModel& t = truth.kinectTruth().color;
    QVERIFY(std::abs(saved.camera.fx / t.fx - 1) < 0.005);
    QVERIFY(std::abs(saved.camera.cx - t.cx) < 3);
    w->close();
    QTest::qWait(200);

    CalibrationWizard* r = main.openCalibration(MainWindow::Calibration::RobotMarker);
    QVERIFY(r);
    QVERIFY(!buttonLabelled(r, "Capture (Space)")->isVisible());
    // The pose set ends by itself; on a loaded machine the simulated lab runs slower than real time.
  waitFor([&] { return r->views().size() >= 16 || statusOf(r).startsWith("Pose set done"); }, 600);
  QVERIFY2(r->views().size() >= 16, qPrintable(statusOf(r)));
    QTest::mouseClick(buttonLabelled(r, "Calibrate"), Qt::LeftButton);
    QVERIFY2(waitFor([&] { return r->page() == CalibrationWizard::Page::Result; }, 120), qPrintable(statusOf(r)));
    std::printf("robot-marker wizard: %zu poses, held-out %.3f px\n%s\n", r->views().size(), r->solution()->held_out_rms,
                qPrintable(r->findChild<QLabel*>("summary")->text()));
    QTest::mouseClick(buttonLabelled(r, "Save"), Qt::LeftButton);
    QVERIFY(!r->savedPath().isEmpty());
    const Pose found = readPose(r->savedPath().toStdString(), "R_camera_from_base", "T_camera_from_base");
    const Pose want = truth.kinectColorPose().inverse();
    const double deg = rad2deg(Eigen::AngleAxisd((found * want.inverse()).linear()).angle());
    const double mm = 1e3 * (found.translation() - want.translation()).norm();
    std::printf("robot-marker wizard against the truth: %.3f deg, %.2f mm\n", deg, mm);
    QVERIFY(deg < 0.2);
    QVERIFY(mm < 2.0);
    r->close();
  }

  // The RGB-D wizard: IR images are taken with the colour ones; a solve cancelled midway leaves
  // the views and writes nothing; solved again it gives c0, c1 within 0.5% of the truth.
  void rgbdCancelThenSolve() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    SimLab truth(lab, kSeed);
    LabRunner runner(lab, kSeed);
    runner.start();
    CalibrationWizard w(rgbdWizard(lab), runner);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(captureWithSpace(w, 19));
    int with_ir = 0;
    for (const auto& v : w.views()) with_ir += !v.corners[1].empty();
    std::printf("RGB-D wizard: %zu views, %d with IR corners\n", w.views().size(), with_ir);
    QVERIFY(with_ir >= 4);
    QTest::mouseClick(buttonLabelled(&w, "Calibrate"), Qt::LeftButton);
    QCOMPARE(w.page(), CalibrationWizard::Page::Solving);
    QTest::qWait(1500);
    QTest::mouseClick(buttonLabelled(&w, "Cancel"), Qt::LeftButton);
    QVERIFY2(waitFor([&] { return w.page() == CalibrationWizard::Page::Capture; }, 120), qPrintable(statusOf(&w)));
    QVERIFY(!w.solution());
    QCOMPARE(w.views().size(), size_t(19));
    QVERIFY2(w.findChild<QLabel*>("status")->text().contains("did not finish"), qPrintable(w.findChild<QLabel*>("status")->text()));
    QTest::mouseClick(buttonLabelled(&w, "Calibrate"), Qt::LeftButton);
    QVERIFY2(waitFor([&] { return w.page() == CalibrationWizard::Page::Result; }, 480), qPrintable(statusOf(&w)));
    std::printf("%s\n", qPrintable(w.findChild<QLabel*>("summary")->text()));
    const QString file = dir_.filePath("rgbd_test.yaml");
    w.fileEdit()->setText(file);
    QTest::mouseClick(buttonLabelled(&w, "Save"), Qt::LeftButton);
    QCOMPARE(w.savedPath(), file);
    cv::FileStorage fs(file.toStdString(), cv::FileStorage::READ);
    const double c0 = fs["disparity_c0"], c1 = fs["disparity_c1"];
    std::printf("RGB-D wizard: c0 %.5f (true %.5f), c1 %.7f (true %.7f)\n", c0, truth.kinectTruth().disparity.c0, c1, truth.kinectTruth().disparity.c1);
    QVERIFY(std::abs(c0 / truth.kinectTruth().disparity.c0 - 1) < 0.005);
    QVERIFY(std::abs(c1 / truth.kinectTruth().disparity.c1 - 1) < 0.005);
    // The colour camera in the RGB-D file reads as a camera file (what the robot–camera wizard takes).
    QVERIFY(std::abs(loadCameraCalibration(file.toStdString()).camera.fx / truth.kinectTruth().color.fx - 1) < 0.005);
    // A file that cannot be written is said so, and nothing is saved.
    w.fileEdit()->setText("/proc/gazelab/cannot.yaml");
    QTest::mouseClick(buttonLabelled(&w, "Save"), Qt::LeftButton);
    QVERIFY(w.findChild<QLabel*>("save_status")->text().startsWith("Not saved"));
    QCOMPARE(w.savedPath(), file);
  }

  // The zoom wizard turns the head and steps the lens through its settings twice by itself:
  // focus sweeps with the board at 1.2 m, then views at each zoom with the table's focus. The
  // table's line lies within 0.03 of the simulator's true focus for 1.2 m at the high zooms; the
  // Eq. 1 fit predicts fx within 1% of the simulator's lens along the table.
  void zoomStepsTheLens() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    SimLab truth(lab, kSeed);
    LabRunner runner(lab, kSeed);
    runner.start();
    CalibrationWizard w(zoomWizard(lab), runner);  // 8 settings of 9 views
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(waitFor([&] { return w.views().size() >= 8 * 9; }, 600), qPrintable(statusOf(&w)));
    QTest::mouseClick(buttonLabelled(&w, "Calibrate"), Qt::LeftButton);
    QVERIFY2(waitFor([&] { return w.page() == CalibrationWizard::Page::Result; }, 120), qPrintable(statusOf(&w)));
    std::printf("%s\n%s\n", qPrintable(w.findChild<QLabel*>("summary")->text()), qPrintable(w.findChild<QLabel*>("held_out")->text()));
    QVERIFY(w.solution()->held_out_rms < 0.03);  // leave-one-out fx error, extrapolated at the range's ends
    QTest::mouseClick(buttonLabelled(&w, "Save"), Qt::LeftButton);
    QVERIFY(!w.savedPath().isEmpty());
    cv::FileStorage fs(w.savedPath().toStdString(), cv::FileStorage::READ);
    cv::Mat k, line;
    fs["fx"] >> k;
    fs["focus_table_line"] >> line;
    QCOMPARE(static_cast<double>(fs["focus_table_distance"]), 1.2);
    QVERIFY(line.total() == 2);
    ZoomPolynomial fx;
    for (int i = 0; i < 6; ++i) fx.k(i) = k.at<double>(i);
    double worst = 0, worst_focus = 0;
    for (int i = 0; i <= 10; ++i) {
      const double zoom = i / 10.0, focus = std::clamp(line.at<double>(0) + line.at<double>(1) * zoom, 0.0, 1.0);
      const double want = truth.activeHeadTruth().lens[0].fx(zoom, focus);
      worst = std::max(worst, std::abs(fx(zoom, focus) / want - 1));
      if (zoom >= 0.6) worst_focus = std::max(worst_focus, std::abs(focus - truth.activeHeadTruth().focusFor(0, zoom, 1.2)));
    }
    std::printf("zoom wizard: fx within %.2f%% of the true lens over the range; focus table within %.3f of the truth at zoom 0.6-1\n",
                100 * worst, worst_focus);
    QVERIFY(worst < 0.01);
    QVERIFY(worst_focus < 0.03);
  }

  // The stereo wizard sets the head up by itself and takes views when the board is still in
  // both cameras: the pair's pose within three of its reported standard deviations of the
  // simulator's, and within 0.5 degree and 3 mm. The reported sigmas are the largest of each
  // part's three axes, so the bound on the error's norm is 3 sqrt(3) of them. Which views are
  // taken depends on the timing of the live lab, so the error varies from run to run (0.06-0.43
  // degree and up to 2.6 mm with 20 views, the last on a loaded CI machine); 30 views keep the
  // absolute bounds well clear of that spread.
  void stereoPairFromTheHead() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    SimLab truth(lab, kSeed);
    LabRunner runner(lab, kSeed);
    runner.start();
    CalibrationWizard w(stereoWizard(lab, 30), runner);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(waitFor([&] { return w.views().size() >= 30; }, 600), qPrintable(statusOf(&w)));
    QTest::mouseClick(buttonLabelled(&w, "Calibrate"), Qt::LeftButton);
    QVERIFY2(waitFor([&] { return w.page() == CalibrationWizard::Page::Result; }, 120), qPrintable(statusOf(&w)));
    std::printf("%s\n%s\n", qPrintable(w.findChild<QLabel*>("summary")->text()), qPrintable(w.findChild<QLabel*>("held_out")->text()));
    QVERIFY(w.solution()->held_out_rms > 0 && w.solution()->held_out_rms < 0.5);
    QTest::mouseClick(buttonLabelled(&w, "Save"), Qt::LeftButton);
    QVERIFY(!w.savedPath().isEmpty());
    const Pose found = readPose(w.savedPath().toStdString(), "R", "T");
    // The truth at the joint angles the head holds (it stopped within a fraction of a milliradian).
    truth.headSim().q = runner.snapshot().head.position;
    const Pose want = truth.activeHeadCameraPose(1).inverse() * truth.activeHeadCameraPose(0);
    const double deg = rad2deg(Eigen::AngleAxisd((found * want.inverse()).linear()).angle());
    const double mm = 1e3 * (found.translation() - want.translation()).norm();
    cv::FileStorage fs(w.savedPath().toStdString(), cv::FileStorage::READ);
    const double sd_deg = fs["rotation_sd_deg"], sd_mm = 1e3 * static_cast<double>(fs["translation_sd_m"]);
    std::printf("stereo wizard against the truth: %.4f deg, %.3f mm (one sigma %.4f deg, %.3f mm)\n", deg, mm, sd_deg, sd_mm);
    QVERIFY(sd_deg > 0 && sd_mm > 0);
    QVERIFY(deg < 3 * std::sqrt(3.0) * sd_deg);
    QVERIFY(mm < 3 * std::sqrt(3.0) * sd_mm);
    QVERIFY(deg < 0.5);
    QVERIFY(mm < 3.0);
    // The file keeps the joints it was taken at: the reference for the vergence at run time.
    cv::Mat reference;
    fs["vergence_reference_rad"] >> reference;
    QCOMPARE(reference.total(), size_t(2));
    QVERIFY(std::abs(reference.at<double>(0) - truth.headSim().q[2]) < 1e-3 && std::abs(reference.at<double>(1) - truth.headSim().q[3]) < 1e-3);

    // Saved again with "use it in the lab file": the default lab is one GazeLab ships, so a copy
    // beside the calibration takes it, and the lab is asked to reload from that copy.
    QCheckBox* use = w.useInLabBox();
    QVERIFY(use && use->isVisible() && !use->isChecked());
    const QString copy = dir_.filePath("default.lab");
    QCOMPARE(w.labFileTarget(), copy);
    QVERIFY(use->text().contains(copy));
    use->setChecked(true);
    QSignalSpy reload(&w, &CalibrationWizard::labFileChanged);
    const std::string shipped = QFileInfo(QString::fromStdString(defaultLabFilePath())).lastModified().toString().toStdString();
    QTest::mouseClick(buttonLabelled(&w, "Save"), Qt::LeftButton);
    QVERIFY2(reload.count() == 1, qPrintable(w.findChild<QLabel*>("save_status")->text()));
    QCOMPARE(reload.at(0).at(0).toString(), copy);
    const LabConfig reloaded = LabConfig::load(copy.toStdString());
    QCOMPARE(QString::fromStdString(reloaded.calibrations.stereo.path), QFileInfo(w.savedPath()).absoluteFilePath());
    QVERIFY(loadLabCalibrations(reloaded).activeHead(reloaded.active_head).pair);
    QCOMPARE(QFileInfo(QString::fromStdString(defaultLabFilePath())).lastModified().toString().toStdString(), shipped);
  }

 private:
  QTemporaryDir dir_;
};

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the figures appear as they are measured
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLabTest");
  // Settings apart per test function: ctest runs them side by side.
  QApplication::setApplicationName(QString("CalibrationWizardTest-%1").arg(argc > 1 ? argv[1] : "all"));
  CalibrationWizardTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "calibration_wizard_test.moc"
