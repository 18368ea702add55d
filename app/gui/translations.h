#pragma once

class QCoreApplication;
class QString;

namespace rivage {

// Installs Rivage's and Qt's own translations for `language` ("fr", "fr_FR", "en", ...).
// Returns whether a Rivage catalogue was installed (languages without one get English).
bool InstallTranslations(QCoreApplication& app, const QString& language);

}  // namespace rivage
