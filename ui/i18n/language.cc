#include "i18n/language.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace gazelab {

namespace {
QTranslator* installed = nullptr;
}

QStringList availableLanguages() { return {"en", "fr"}; }

QString chosenLanguage() { return QSettings().value("language").toString(); }

void setChosenLanguage(const QString& code) { QSettings().setValue("language", code); }

QString installTranslation(const QString& code) {
  const QString lang = code.isEmpty() ? QLocale::system().name().section('_', 0, 0) : code;
  if (installed) {
    QCoreApplication::removeTranslator(installed);
    delete installed;
    installed = nullptr;
  }
  if (lang == "en" || !availableLanguages().contains(lang)) return "en";
  auto* t = new QTranslator;
  if (!t->load(":/i18n/gazelab_" + lang + ".qm")) {
    delete t;
    return "en";
  }
  QCoreApplication::installTranslator(t);
  installed = t;
  return lang;
}

QString labFileRefusedMessage(const QString& problems) {
  return QCoreApplication::translate("gazelab", "The lab file was refused:\n%1").arg(problems);
}

}  // namespace gazelab
