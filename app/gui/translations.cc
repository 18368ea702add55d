#include "app/gui/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace rivage {

bool InstallTranslations(QCoreApplication& app, const QString& language) {
  // The C/POSIX locale (headless machines, CI) reads as English.
  const QLocale parsed(language);
  const QLocale locale = parsed.language() == QLocale::C ? QLocale(QLocale::English) : parsed;
  QLocale::setDefault(locale);
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    app.installTranslator(qt);
  auto* rivage = new QTranslator(&app);
  // The catalogues are compiled into the binary under :/i18n (translations/*.ts).
  if (!rivage->load(locale, QStringLiteral("rivage"), QStringLiteral("_"),
                    QStringLiteral(":/i18n"))) {
    delete rivage;
    return false;
  }
  app.installTranslator(rivage);
  return true;
}

}  // namespace rivage
