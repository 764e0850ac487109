// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl report`: the EENM-PID study's or the wheelchair's PDF report, rendered offscreen (no display needed).
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "study_options.h"

#include "core/io/chair_file.h"
#include "widgets/report/chair_report.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"

#include <QApplication>
#include <QDate>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>
#include <optional>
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
int runReportCommand(const QCommandLineParser &p)
{
    if (!qobject_cast<QApplication *>(QCoreApplication::instance()))
        throw UsageError(QStringLiteral("report needs the GUI libraries; run it through rehabctl's main"));
    if (!p.isSet(QStringLiteral("out")))
        throw UsageError(QStringLiteral("report: give the PDF to write with --out FILE.pdf"));
    const QString out = p.value(QStringLiteral("out"));
    if (!out.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive))
        throw UsageError(QStringLiteral("--out: \"%1\" must end in .pdf: the report is a PDF, and a PDF under another name "
                                        "opens in the wrong program").arg(out));
    const auto lang = optionalChoice(p, QStringLiteral("lang"), widgets::availableLanguages());
    widgets::installTranslations(widgets::resolveLanguage(lang.value_or(QString())));

    if (p.isSet(QStringLiteral("chair")))
        return writeChairReportFromFile(p, out);
    const eenm::StudySpec spec = studySpecFromOptions(p, true);
    const eenm::StudyResult result = runStudyOrThrow(spec);
    noteAveragePatient(p);
    widgets::ReportOptions options;
    options.clinician = clinicianFromOptions(p);
    if (auto e = widgets::writeEenmReport(out, spec, result, options)) {
        std::fprintf(stderr, "rehabctl: %s\n", qPrintable(*e));
        return ExitFailure;
    }
    printLine(QStringLiteral("report written to %1").arg(QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())));
    return ExitOk;
}

Options reportOptions()
{
    Options o = designOptions();
    o << simulationOptions();
    o << Options{
        opt("chair", "Write the wheelchair report of this chair file (rehab-workbench/chair JSON) instead; the patient, "
                     "design and simulation options do not apply.", "file.json").unit("path").def("none (the EENM-PID report)").range("a chair file"),
        opt("out", "The PDF file to write.", "file.pdf").unit("path").def("required").range("a writable file ending in .pdf"),
        opt("prepared-by", "Who prepared the report (above the signature line).", "name").unit("text").def("none").range("1 to 120 characters"),
        opt("clinic", "The clinic or service.", "name").unit("text").def("none").range("1 to 120 characters"),
        opt("session-date", "Date of the session.", "YYYY-MM-DD").unit("date").def("today").range("a valid ISO date"),
        opt("lang", "Language of the report.", "code").unit("none").def("the system's").range("en|pt_BR"),
    };
    return o;
}
} // namespace

std::vector<Command> reportCommands()
{
    Command c{QStringLiteral("report"), QString(),
              QStringLiteral("Write the EENM-PID report (PDF, A4) for a patient and a design, or with --chair the wheelchair report of a chair file."),
              reportOptions(), QStringLiteral("rehabctl report --preset avg --firmware --out report.pdf --lang pt_BR"), runReportCommand};
    c.needsGui = true;
    return {c};
}

int runReportMain(int argc, char **argv)
{
    // Reports are drawn with the GUI libraries; without a display, draw them offscreen.
    const bool noDisplay = qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if (noDisplay && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Without XDG_RUNTIME_DIR, QStandardPaths warns on every call; a private one (0700, removed on exit) keeps stderr
    // for the report's own messages.
    std::optional<QTemporaryDir> runtimeDir;
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        runtimeDir.emplace(QDir::tempPath() + QStringLiteral("/rehabctl-runtime-XXXXXX"));
        if (runtimeDir->isValid())
            qputenv("XDG_RUNTIME_DIR", QFile::encodeName(runtimeDir->path()));
    }
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rehabctl"));
    QCoreApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION));
    try {
        return dispatch(QCoreApplication::arguments().mid(1));
    } catch (const UsageError &e) {
        std::fprintf(stderr, "rehabctl: %s\n", e.what());
        return ExitUsage;
    }
}

} // namespace rehab::cli
