#pragma once

class QCoreApplication;
class QString;

namespace rivage {

// Installs Rivage's and Qt's own translations for `language` ("fr", "fr_FR", "en", ...).
// Returns whether Rivage's catalogue was found (English needs none and returns false).
bool InstallTranslations(QCoreApplication& app, const QString& language);

}  // namespace rivage
