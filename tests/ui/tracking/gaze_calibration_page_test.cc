// QtTest under Xvfb: an operator calibrates a participant's gaze on the live simulated lab
// through Participant ▸ Gaze calibration, as seed 001 §3-4 does: collect, compute, see the error
// before and after, save and apply. The saved profile reads back; the live gaze is then corrected.
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QtTest/QtTest>

#include "attention/bias_correction.h"
#include "config/lab_config.h"
#include "main_window.h"
#include "tracking/gaze_calibration_page.h"
#include "tracking/live_gaze_tracker.h"

using namespace gazelab;

class GazeCalibrationPageTest : public QObject {
  Q_OBJECT
 private slots:
  // Seed 3 with a participant biased by 6-8 deg (on the Kinect's factory calibration): the page
  // collects, fits and reports the error before and after on the held-out 40%, and the applied
  // profile lowers the live error on the targets that follow. The held-out change itself is not
  // asserted: it ranged from -5% to +23% in five runs (5.1-6.3 deg before), as the estimator's
  // own error varies from target to target and the two parts hold different targets
  // (docs/tracking.md); the live error fell from 6.8-7.7 to 4.1-4.8 deg.
  void collectComputeSaveApply() {
    QTemporaryDir dir;
    LabConfig lab = LabConfig::load(defaultLabFilePath());
    lab.participant.bias_deg = Eigen::Vector2d(6.0, 8.0);
    MainWindow w(lab, 3);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    GazeCalibrationPage* page = w.openGazeCalibration();
    QVERIFY(page);
    QCOMPARE(w.openGazeCalibration(), page);  // one page at a time
    page->participantEdit()->clear();
    QTest::keyClicks(page->participantEdit(), "Jane Doe");  // a name: the space is refused
    QCOMPARE(page->participantEdit()->text(), QString("JaneDoe"));
    page->participantEdit()->setText("P07");
    page->findChild<QLineEdit*>("profile_file")->setText(dir.filePath("P07.gaze"));
    page->secondsBox()->setValue(30);
    QTest::mouseClick(page->findChild<QPushButton*>("collect"), Qt::LeftButton);
    QCOMPARE(page->state(), GazeCalibrationPage::State::Collecting);
    QVERIFY(!page->findChild<QPushButton*>("save")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(page->state() != GazeCalibrationPage::State::Collecting, 240000);
    QVERIFY2(page->state() == GazeCalibrationPage::State::Computed, qPrintable(page->findChild<QLabel*>("status")->text()));
    std::printf("%s\n", qPrintable(page->findChild<QLabel*>("result")->text()));
    QVERIFY(page->collectedFrames() > 100);
    QVERIFY(page->errorBeforeDeg() > 0 && page->errorAfterDeg() > 0);
    QVERIFY(page->profile() && page->profile()->bias.frames == page->collectedFrames());

    // Live error with no correction, then with it.
    auto liveMedian = [&](int n) {
      std::vector<double> errors;
      TimestampNs last = 0;
      for (int i = 0; i < 4000 && static_cast<int>(errors.size()) < n; ++i) {
        QTest::qWait(40);
        const auto g = w.gazeTracker().latest();
        if (!g || g->sample.stamp == last) continue;
        last = g->sample.stamp;
        if (g->error_deg && g->sample.source == GazeSource::Eyes) errors.push_back(*g->error_deg);
      }
      std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
      return errors.empty() ? 1e9 : errors[errors.size() / 2];
    };
    const double uncorrected = liveMedian(80);
    QTest::mouseClick(page->findChild<QPushButton*>("save"), Qt::LeftButton);
    QCOMPARE(page->state(), GazeCalibrationPage::State::Saved);
    QVERIFY(w.gazeTracker().bias().has_value());
    const GazeProfile back = loadGazeProfile(dir.filePath("P07.gaze").toStdString());
    QCOMPARE(back.participant, std::string("P07"));
    QCOMPARE(back.method, std::string("lmeds"));
    QVERIFY(std::abs(back.bias.pan - page->profile()->bias.pan) < 1e-6);
    const double corrected = liveMedian(80);
    // For a person to look at: GAZELAB_TEST_SCREENSHOTS=DIR keeps the page and the window.
    if (const QByteArray shots = qgetenv("GAZELAB_TEST_SCREENSHOTS"); !shots.isEmpty()) {
      page->grab().save(QDir(shots).filePath("gaze_calibration_page.png"));
      w.grab().save(QDir(shots).filePath("gaze_calibration_window.png"));
    }
    std::printf("live median error on the eyes: %.2f deg uncorrected, %.2f deg with the profile\n", uncorrected, corrected);
    QVERIFY(corrected < uncorrected);

    // A profile that cannot be written is said so, and the live gaze keeps its correction.
    page->findChild<QLineEdit*>("profile_file")->setText("/proc/gazelab/P07.gaze");
    QTest::mouseClick(page->findChild<QPushButton*>("save"), Qt::LeftButton);
    QVERIFY(page->findChild<QLabel*>("status")->text().startsWith("Not saved"));
  }
};

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLabTest");
  QApplication::setApplicationName("GazeCalibrationPageTest");
  GazeCalibrationPageTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "gaze_calibration_page_test.moc"
