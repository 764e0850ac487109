// SPDX-License-Identifier: GPL-3.0-or-later
// Loading the compiled-in translations: the project's and Qt's own (dialog buttons), by language code.
#pragma once

#include <QString>
#include <QStringList>

namespace rehab::widgets {

/// "en" and "pt_BR".
QStringList availableLanguages();
/// The language to use: the override when it is one of availableLanguages(), else the system locale's.
QString resolveLanguage(const QString &overrideCode);
/// Replaces the installed translators with those of `code` ("en" removes them). Returns false when the
/// project's translation for a non-English language could not be loaded.
bool installTranslations(const QString &code);
QString currentLanguage();

} // namespace rehab::widgets
