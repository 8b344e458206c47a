// QtTest under Xvfb: the main window shows live frames from the simulated lab, in the camera
// views and in the 3D view, and they change over time; the live gaze tracker follows the
// participant's gaze with the active head on the face.
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QTemporaryDir>
#include <fstream>
#include <QtTest/QtTest>

#include "config/lab_config.h"
#include "calibration/calibration_file.h"
#include "calibration/robot_marker.h"
#include "lab/lab_calibrations.h"
#include "lab/lab_runner.h"
#include "main_window.h"
#include "workstation.h"
#include "tracking/gaze_panel.h"
#include "tracking/live_gaze_tracker.h"
#include "tracking/vfoa_timeline.h"
#include "views/image_view.h"
#include "views/scene_view.h"

using namespace gazelab;

namespace {

// Share of pixels that differ from the image's first pixel: a blank image scores ~0.
double nonBlank(const QImage& img) {
  if (img.isNull()) return 0;
  const QImage s = img.scaled(80, 60).convertToFormat(QImage::Format_RGB32);
  const QRgb first = s.pixel(0, 0);
  int differ = 0;
  for (int y = 0; y < s.height(); ++y)
    for (int x = 0; x < s.width(); ++x) differ += s.pixel(x, y) != first;
  return static_cast<double>(differ) / (s.width() * s.height());
}

// What a view shows of its image: the grab inside the rectangle the image is drawn in (the view
// keeps the aspect ratio, with bars beside or above it in a dock of another shape).
QImage drawnPart(ImageView* view) {
  const QImage grab = view->grab().toImage();
  if (view->image().isNull()) return grab;
  const QSize fit = view->image().size().scaled(grab.size(), Qt::KeepAspectRatio);
  return grab.copy(QRect(QPoint((grab.width() - fit.width()) / 2, (grab.height() - fit.height()) / 2), fit));
}

double meanAbsDiff(const QImage& a, const QImage& b) {
  const QImage x = a.scaled(160, 120).convertToFormat(QImage::Format_RGB32), y = b.scaled(160, 120).convertToFormat(QImage::Format_RGB32);
  double sum = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i) {
      const QRgb p = x.pixel(i, j), q = y.pixel(i, j);
      sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
    }
  return sum / (3.0 * x.width() * x.height());
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  // The head turns to the face by itself and the tracker reads the eyes in its images; the
  // gaze dock plots the error against the target the simulated participant is on. Over 150
  // samples (what a loaded machine gives in a minute or two): gaze in most, from the eyes in
  // most of those, read in the head's images in some, and a median error a tracker without
  // the participant's bias correction reaches (the default lab's biases are 2-6 deg). The window
  // runs on the Kinect's factory calibration (no RGB-D file saved here): seed 3's Kinect is close
  // to it. Seed 2's is not, and gives 21 deg live, as `gazelab-cli evaluate` does on its session
  // without --rgbd (5.9 deg with its calibration).
  void tracksTheGazeLive() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    MainWindow w(lab, 3);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    std::vector<LiveGaze> seen;
    TimestampNs last = 0;
    for (int i = 0; i < 3000 && seen.size() < 150; ++i) {
      QTest::qWait(40);
      const std::optional<LiveGaze> g = w.gazeTracker().latest();
      if (!g || g->sample.stamp == last) continue;
      last = g->sample.stamp;
      seen.push_back(*g);
    }
    QVERIFY2(seen.size() >= 150, qPrintable(QString("only %1 samples").arg(seen.size())));
    int with_gaze = 0, eyes = 0, head_camera = 0;
    std::vector<double> errors;
    for (const LiveGaze& g : seen) {
      with_gaze += g.sample.hasGaze();
      eyes += g.sample.source == GazeSource::Eyes;
      head_camera += g.sample.eyes_camera == "head";
      if (g.error_deg) errors.push_back(*g.error_deg);
    }
    QVERIFY(errors.size() > 50);
    std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
    const double median = errors[errors.size() / 2];
    std::printf("live gaze: %zu samples, %d with gaze, %d from the eyes, %d read in the head's images; median error %.1f deg\n", seen.size(),
                with_gaze, eyes, head_camera, median);
    QVERIFY(with_gaze > 0.8 * seen.size());
    QVERIFY(eyes > 0.5 * with_gaze);
    QVERIFY(head_camera > 0.2 * seen.size());
    QVERIFY(median < 15.0);
    QVERIFY(w.gazePanel()->plottedPoints() > 20);
    // The live focus (G1 with the eyes): the simulated participant's own target in most samples
    // that have one, and the strip under the 3D view says it.
    int with_target = 0, focus_right = 0;
    for (const LiveGaze& g : seen)
      if (!g.known_target.empty()) {
        ++with_target;
        focus_right += g.focus == g.known_target;
      }
    std::printf("live focus: the participant's target in %d of %d samples that have one\n", focus_right, with_target);
    QVERIFY(with_target > 50);
    QVERIFY(focus_right > 0.6 * with_target);
    QVERIFY2(w.vfoaTimeline()->stateText().startsWith("Attention: "), qPrintable(w.vfoaTimeline()->stateText()));
    // No RGB-D file saved here: the dock says the tracker runs on the factory calibration.
    QVERIFY(w.gazePanel()->findChild<QLabel*>("gaze_calibration_note")->text().startsWith("Kinect factory calibration"));
    QVERIFY(w.gazePanel()->stateText().startsWith("Gaze from") || w.gazePanel()->stateText().startsWith("No gaze"));
  }

  void showsLiveFramesThatChange() {
    QSettings().clear();
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    MainWindow w(lab, 5);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.framesShown() > 3, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.headLeftView()->image().isNull(), 20000);
    const QImage kinect0 = drawnPart(w.kinectView());
    const QImage depth0 = drawnPart(w.depthView());
    const QImage head0 = drawnPart(w.headLeftView());
    const QImage scene0 = w.sceneView()->image();
    QVERIFY2(nonBlank(kinect0) > 0.5, "Kinect view is blank");
    QVERIFY2(nonBlank(depth0) > 0.5, "depth view is blank");
    QVERIFY2(nonBlank(head0) > 0.5, "active head view is blank");
    QVERIFY2(nonBlank(scene0) > 0.2, "3D view is blank");
    const std::int64_t shown = w.framesShown();
    QTRY_VERIFY_WITH_TIMEOUT(w.framesShown() > shown + 15, 30000);
    QTest::qWait(500);
    const QImage kinect1 = drawnPart(w.kinectView());
    const QImage scene1 = w.sceneView()->image();
    // The participant moves, so the camera views and the 3D view change.
    QVERIFY2(meanAbsDiff(kinect0, kinect1) > 0.05, "Kinect view does not change");
    QVERIFY2(meanAbsDiff(scene0, scene1) > 0.01, "3D view does not change");
    w.close();
  }

  void restoresTheWindowLayoutBetweenRuns() {
    QSettings().clear();
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    {
      MainWindow w(lab, 1);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      auto* depth = w.findChild<QDockWidget*>("dock_kinect_depth");
      QVERIFY(depth && depth->isVisible());
      depth->hide();
      w.resize(1234, 876);
      w.close();  // closing saves the layout
    }
    MainWindow again(lab, 1);
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QVERIFY(!again.findChild<QDockWidget*>("dock_kinect_depth")->isVisible());
    QVERIFY(again.findChild<QDockWidget*>("dock_kinect_color")->isVisible());
    QCOMPARE(again.size(), QSize(1234, 876));
    again.close();
  }

  // File > Reload lab and a wizard's Save reopen the lab from a lab file: one that is refused
  // leaves the running window as it was; one that loads replaces it, its calibrations in use.
  void reopensTheLabFromItsLabFile() {
    QSettings().clear();
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    RobotMarkerCalibration rm;
    rm.camera_from_base = poseFromXyzRpy({0.1, 0.2, 1.5}, {0.1, -0.2, 0.3});
    rm.per_sample_rms = {0.2};
    saveRobotMarkerCalibration(dir.filePath("robot.yaml").toStdString(), rm, {});
    const std::string good = dir.filePath("lab.lab").toStdString(), bad = dir.filePath("bad.lab").toStdString();
    putLabCalibration(defaultLabFilePath(), "robot_marker", dir.filePath("robot.yaml").toStdString(), good);
    {
      std::ifstream shipped(defaultLabFilePath());
      std::ofstream(bad) << shipped.rdbuf() << "\n[calibrations]\nrgbd = missing.yaml\n";
    }

    Workstation ws(LabConfig::load(defaultLabFilePath()), 1);
    QString refusal;
    ws.setRefusalHandler([&](const QString& text) { refusal = text; });
    ws.window().show();
    QVERIFY(QTest::qWaitForWindowExposed(&ws.window()));
    QVERIFY(!ws.reopen(QString::fromStdString(bad)));
    QVERIFY2(refusal.contains("bad.lab") && refusal.contains("calibrations.rgbd"), qPrintable(refusal));
    QCOMPARE(ws.window().lab().lab().source_file, defaultLabFilePath());
    QVERIFY(ws.window().isVisible());

    QSignalSpy reopened(&ws, &Workstation::reopened);
    QVERIFY(ws.window().reloadLab(QString::fromStdString(good)));
    QTRY_COMPARE_WITH_TIMEOUT(reopened.count(), 1, 20000);
    QCOMPARE(ws.window().lab().lab().source_file, good);
    QVERIFY(ws.window().lab().calibrations().robot_marker);
    QVERIFY(ws.window().isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(ws.window().framesShown() > 3, 20000);
    ws.window().close();
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLabTest");
  MainWindowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "main_window_test.moc"
