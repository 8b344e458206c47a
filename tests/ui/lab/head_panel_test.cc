// QtTest under Xvfb: the active head's dock on the live simulated lab, used as an operator would.
// The head finds the face by itself and the dock says the tracker drives it, with the joints,
// the lens and Fig. 9's plots live; a held jog button turns its joint and pauses the following;
// Esc stops every motor, the head holds still and the dock says so, until Re-arm.
#include <QLabel>
#include <QPushButton>
#include <QtTest/QtTest>

#include "config/lab_config.h"
#include "lab/head_panel.h"
#include "lab/lab_runner.h"
#include "main_window.h"

using namespace gazelab;

class HeadPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void drivesJogsStopsAndRearms() {
    const LabConfig lab = LabConfig::load(defaultLabFilePath());
    MainWindow w(lab, 4);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    HeadPanel* panel = w.headPanel();
    QTRY_VERIFY_WITH_TIMEOUT(panel->controllerText() == "Driven by: the gaze tracker", 60000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->plottedPoints() > 10, 30000);
    QVERIFY(panel->findChild<QLabel*>("head_joint_0")->text().endsWith("deg"));
    QVERIFY(panel->findChild<QLabel*>("head_lens_0")->text().startsWith("zoom"));

    // Jog: pan held to the left for a second of lab time turns it by about the jog speed.
    auto* jog = panel->findChild<QPushButton*>("jog_0_plus");
    QVERIFY(jog);
    const LabSnapshot before = w.lab().snapshot();
    QTest::mousePress(jog, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w.lab().snapshot().sim_time > before.sim_time + 1.0, 20000);
    const LabSnapshot during = w.lab().snapshot();
    QTest::mouseRelease(jog, Qt::LeftButton);
    const double turned = during.head.position[0] - before.head.position[0], held_for = during.sim_time - before.sim_time;
    std::printf("jog: pan turned %.3f rad in %.2f s of lab time (%.2f rad/s held)\n", turned, held_for, HeadPanel::kJogSpeed);
    QVERIFY(turned > 0.5 * HeadPanel::kJogSpeed * held_for);
    QVERIFY(turned < 1.5 * HeadPanel::kJogSpeed * held_for + 0.05);
    QTRY_VERIFY_WITH_TIMEOUT(panel->controllerText() == "Driven by: the gaze tracker", 30000);

    // Esc: every motor stops; the head holds, and moves again only after Re-arm.
    if (!w.isActiveWindow()) {
      w.activateWindow();
      QVERIFY(QTest::qWaitForWindowActive(&w));
    }
    QTest::keyClick(&w, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(w.lab().snapshot().motors_stopped, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(panel->controllerText(), QString("Stopped by the operator: re-arm to move again"), 10000);
    const LabSnapshot stopped = w.lab().snapshot();
    QVERIFY(stopped.head_latched);
    QTRY_VERIFY_WITH_TIMEOUT(w.lab().snapshot().sim_time > stopped.sim_time + 1.0, 20000);
    const LabSnapshot later = w.lab().snapshot();
    // At rest within the braking distance of the moment it stopped.
    for (size_t j = 0; j < 4; ++j) QVERIFY(std::abs(later.head.position[j] - stopped.head.position[j]) < 0.05);
    for (double v : later.head.velocity) QCOMPARE(v, 0.0);
    auto* rearm = panel->findChild<QPushButton*>("head_rearm");
    QVERIFY(rearm->isEnabled());
    QTest::mouseClick(rearm, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!w.lab().snapshot().motors_stopped && !w.lab().snapshot().head_latched, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->controllerText().startsWith("Driven by: the"), 30000);
  }
};

QTEST_MAIN(HeadPanelTest)
#include "head_panel_test.moc"
