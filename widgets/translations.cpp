// SPDX-License-Identifier: GPL-3.0-or-later
// Loading the compiled-in translations: the project's and Qt's own (dialog buttons), by language code.
#include "widgets/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <memory>

namespace rehab::widgets {

namespace {
std::unique_ptr<QTranslator> g_project;
std::unique_ptr<QTranslator> g_qt;
QString g_current = QStringLiteral("en");

/// Numbers read like "6324.5" or "6324,5": no thousands separator in engineering values.
void setDefaultLocale(QLocale locale)
{
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    QLocale::setDefault(locale);
}
} // namespace

QStringList availableLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("pt_BR")};
}

QString resolveLanguage(const QString &overrideCode)
{
    if (availableLanguages().contains(overrideCode))
        return overrideCode;
    const QLocale system;
    if (system.language() == QLocale::Portuguese)
        return QStringLiteral("pt_BR");
    return QStringLiteral("en");
}

bool installTranslations(const QString &code)
{
    for (auto *t : {&g_project, &g_qt}) {
        if (*t) {
            QCoreApplication::removeTranslator(t->get());
            t->reset();
        }
    }
    g_current = QStringLiteral("en");
    setDefaultLocale(QLocale(QLocale::English, QLocale::UnitedStates));
    if (code == QLatin1String("en"))
        return true;
    auto project = std::make_unique<QTranslator>();
    if (!project->load(QStringLiteral(":/i18n/rehab_%1.qm").arg(code)))
        return false;
    QCoreApplication::installTranslator(project.get());
    g_project = std::move(project);
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        g_qt = std::move(qt);
    }
    setDefaultLocale(QLocale(code));
    g_current = code;
    return true;
}

QString currentLanguage()
{
    return g_current;
}

} // namespace rehab::widgets
