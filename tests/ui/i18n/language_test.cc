// QtTest: the French translation is complete and is what the window shows when chosen.
#include <QApplication>
#include <QFile>
#include <QMenuBar>
#include <QXmlStreamReader>
#include <QtTest/QtTest>

#include "config/lab_config.h"
#include "i18n/language.h"
#include "main_window.h"

using namespace gazelab;

class LanguageTest : public QObject {
  Q_OBJECT
 private slots:
  void frenchTranslationIsComplete() {
    QFile ts(GAZELAB_TRANSLATIONS_DIR "/gazelab_fr.ts");
    QVERIFY2(ts.open(QIODevice::ReadOnly), qPrintable(ts.fileName()));
    QXmlStreamReader xml(&ts);
    int messages = 0;
    QStringList untranslated;
    QString source;
    while (!xml.atEnd()) {
      xml.readNext();
      if (!xml.isStartElement()) continue;
      if (xml.name() == u"source") source = xml.readElementText();
      if (xml.name() == u"translation") {
        ++messages;
        const bool unfinished = xml.attributes().value("type") == u"unfinished";
        if (unfinished || xml.readElementText().isEmpty()) untranslated << source;
      }
    }
    QVERIFY(!xml.hasError());
    QVERIFY(messages > 20);
    QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(" | ")));
  }

  void chosenLanguageReachesTheWindow() {
    QCOMPARE(installTranslation("fr"), QString("fr"));
    {
      MainWindow w(LabConfig::load(defaultLabFilePath()), 1);
      QStringList menus;
      for (QAction* a : w.menuBar()->actions()) menus << a->text();
      QVERIFY2(menus.contains("&Fichier"), qPrintable(menus.join(",")));
      QVERIFY2(menus.contains("&Réglages"), qPrintable(menus.join(",")));
    }
    QCOMPARE(installTranslation("en"), QString("en"));
    MainWindow w(LabConfig::load(defaultLabFilePath()), 1);
    QCOMPARE(w.menuBar()->actions().first()->text(), QString("&File"));
    // A language with no translation falls back to English rather than failing.
    QCOMPARE(installTranslation("xx"), QString("en"));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GazeLabTest");
  LanguageTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "language_test.moc"
