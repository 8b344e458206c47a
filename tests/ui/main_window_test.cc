// QtTest under Xvfb: the main window shows live frames from the simulated lab, in the camera
// views and in the 3D view, and they change over time.
#include <QApplication>
#include <QDockWidget>
#include <QtTest/QtTest>

#include "config/lab_config.h"
#include "main_window.h"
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
  void showsLiveFramesThatChange() {
    QSettings().clear();
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    MainWindow w(lab, 5);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.framesShown() > 3, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.headLeftView()->image().isNull(), 20000);
    const QImage kinect0 = w.kinectView()->grab().toImage();
    const QImage depth0 = w.depthView()->grab().toImage();
    const QImage head0 = w.headLeftView()->grab().toImage();
    const QImage scene0 = w.sceneView()->image();
    QVERIFY2(nonBlank(kinect0) > 0.5, "Kinect view is blank");
    QVERIFY2(nonBlank(depth0) > 0.5, "depth view is blank");
    QVERIFY2(nonBlank(head0) > 0.5, "active head view is blank");
    QVERIFY2(nonBlank(scene0) > 0.2, "3D view is blank");
    const std::int64_t shown = w.framesShown();
    QTRY_VERIFY_WITH_TIMEOUT(w.framesShown() > shown + 15, 30000);
    QTest::qWait(500);
    const QImage kinect1 = w.kinectView()->grab().toImage();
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
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLabTest");
  MainWindowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "main_window_test.moc"
