#pragma once
// The workstation's language: English source strings, translations compiled from
// translations/*.ts into the binary. The language follows the system locale unless one is
// chosen in Settings > Language (stored in QSettings as "language").
#include <QString>
#include <QStringList>

class QTranslator;

namespace gazelab {

// Codes with a translation, plus "en" (the source language).
QStringList availableLanguages();
// The chosen code, or "" for the system's.
QString chosenLanguage();
void setChosenLanguage(const QString& code);
// Installs the translator for `code` ("" = the system locale's) into the application; returns
// the code in effect ("en" when there is no translation for it).
QString installTranslation(const QString& code);

// What the workstation says when its lab file is refused (before any window exists).
QString labFileRefusedMessage(const QString& problems);

}  // namespace gazelab
