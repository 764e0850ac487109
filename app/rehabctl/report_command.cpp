// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl report`: the EENM-PID study's or the wheelchair's PDF report, rendered offscreen (no display needed).
#include "cli_common.h"
#include "commands.h"
#include "study_options.h"

#include "core/io/chair_file.h"
#include "widgets/report/chair_report.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"

#include <QApplication>
#include <QDate>
#include <QDir>
#include <QFileInfo>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace rehab::cli {

namespace {
constexpr int MaxClinicianFieldLength = 120;

/// --prepared-by, --clinic, --session-date (YYYY-MM-DD; default today).
widgets::ClinicianFields clinicianFromOptions(const QCommandLineParser &p)
{
    widgets::ClinicianFields f;
    for (const auto &[name, field] : {std::pair{"prepared-by", &f.preparedBy}, std::pair{"clinic", &f.clinic}}) {
        if (!p.isSet(QLatin1String(name)))
            continue;
        *field = p.value(QLatin1String(name)).trimmed();
        if (field->isEmpty() || field->size() > MaxClinicianFieldLength)
            throw UsageError(QStringLiteral("--%1 must be 1 to %2 characters").arg(QLatin1String(name)).arg(MaxClinicianFieldLength));
    }
    if (p.isSet(QStringLiteral("session-date"))) {
        f.sessionDate = QDate::fromString(p.value(QStringLiteral("session-date")), Qt::ISODate);
        if (!f.sessionDate.isValid())
            throw UsageError(QStringLiteral("--session-date: \"%1\" is not a date YYYY-MM-DD, e.g. 2026-12-17")
                                 .arg(p.value(QStringLiteral("session-date"))));
    }
    return f;
}

int writeChairReportFromFile(const QCommandLineParser &p, const QString &out)
{
    const QString path = p.value(QStringLiteral("chair"));
    if (path.trimmed().isEmpty())
        throw UsageError(QStringLiteral("--chair needs a chair file: --chair FILE.json"));
    QStringList eenmOptions = p.optionNames();
    for (const char *own : {"chair", "out", "lang", "prepared-by", "clinic", "session-date"})
        eenmOptions.removeAll(QLatin1String(own));
    if (!eenmOptions.isEmpty())
        throw UsageError(QStringLiteral("--%1 does not apply to the chair report; give --chair FILE.json, --out, --lang "
                                        "and the clinician's --prepared-by, --clinic, --session-date only")
                             .arg(eenmOptions.first()));
    const io::ChairFileResult file = io::readChairFile(path);
    if (!file.config)
        throw UsageError(QStringLiteral("--chair: %1").arg(file.error));
    widgets::ChairReportOptions options;
    options.chairFilePath = QFileInfo(path).absoluteFilePath();
    options.clinician = clinicianFromOptions(p);
    if (auto e = widgets::writeChairReport(out, io::chairSetupOf(*file.config), options)) {
        std::fprintf(stderr, "rehabctl: %s\n", qPrintable(*e));
        return ExitFailure;
    }
    printLine(QStringLiteral("report written to %1").arg(QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())));
    return ExitOk;
}
} // namespace

int runReportCommand(const QStringList &args)
{
    if (!qobject_cast<QApplication *>(QCoreApplication::instance()))
        throw UsageError(QStringLiteral("report needs the GUI libraries; run it through rehabctl's main"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Write the EENM-PID report (PDF, A4) for a patient and a design, or with "
                                               "--chair the wheelchair report of a chair file."));
    p.addHelpOption();
    addDesignOptions(p);
    addSimulationOptions(p);
    p.addOption({QStringLiteral("chair"),
                 QStringLiteral("Write the wheelchair report of this chair file (rehab-workbench/chair JSON) instead; "
                                "the patient, design and simulation options do not apply."),
                 QStringLiteral("file.json")});
    p.addOption({QStringLiteral("out"), QStringLiteral("The PDF file to write."), QStringLiteral("file.pdf")});
    p.addOption({QStringLiteral("prepared-by"), QStringLiteral("Who prepared the report (above the signature line)."),
                 QStringLiteral("name")});
    p.addOption({QStringLiteral("clinic"), QStringLiteral("The clinic or service."), QStringLiteral("name")});
    p.addOption({QStringLiteral("session-date"), QStringLiteral("Date of the session (default: today)."),
                 QStringLiteral("YYYY-MM-DD")});
    p.addOption({QStringLiteral("lang"), QStringLiteral("Language of the report: en or pt_BR (default: the system's)."),
                 QStringLiteral("code")});
    parseOrThrow(p, args);
    if (p.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(p.helpText()), stdout);
        return ExitOk;
    }
    if (!p.isSet(QStringLiteral("out")))
        throw UsageError(QStringLiteral("report: give the PDF to write with --out FILE.pdf"));
    const QString out = p.value(QStringLiteral("out"));
    const auto lang = optionalChoice(p, QStringLiteral("lang"), widgets::availableLanguages());
    widgets::installTranslations(widgets::resolveLanguage(lang.value_or(QString())));

    if (p.isSet(QStringLiteral("chair")))
        return writeChairReportFromFile(p, out);
    const eenm::StudySpec spec = studySpecFromOptions(p, true);
    const eenm::StudyResult result = runStudyOrThrow(spec);
    widgets::ReportOptions options;
    options.clinician = clinicianFromOptions(p);
    if (auto e = widgets::writeEenmReport(out, spec, result, options)) {
        std::fprintf(stderr, "rehabctl: %s\n", qPrintable(*e));
        return ExitFailure;
    }
    printLine(QStringLiteral("report written to %1").arg(QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())));
    return ExitOk;
}

int runReportMain(int argc, char **argv)
{
    // Reports are drawn with the GUI libraries; without a display, draw them offscreen.
    const bool noDisplay = qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if (noDisplay && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rehabctl"));
    QCoreApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION));
    try {
        return runReportCommand(QCoreApplication::arguments().mid(1));
    } catch (const UsageError &e) {
        std::fprintf(stderr, "rehabctl: %s\n", e.what());
        return ExitUsage;
    }
}

} // namespace rehab::cli
