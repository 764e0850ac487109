// SPDX-License-Identifier: GPL-3.0-or-later
// rehab-workbench: the GUI of Rehab Control Workbench (EENM-PID first). `--lang en|pt_BR` overrides the locale.
#include "widgets/main_window.h"
#include "widgets/report/eenm_report.h"
#include "widgets/session_recovery.h"
#include "widgets/translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>
#include <QTimer>

#include <cstdio>

int main(int argc, char **argv)
{
    // With no display at all, do the useful thing: write the average patient's report and say where.
    const bool headless = qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
                          qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
    if (headless)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("rehab-workbench"));
    QApplication::setOrganizationName(QStringLiteral("rehab-workbench"));
    QApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("rehab-workbench"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Rehab Control Workbench"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption lang(QStringLiteral("lang"), QStringLiteral("Interface language: en or pt_BR."),
                                  QStringLiteral("code"));
    const QCommandLineOption patient(QStringLiteral("patient"), QStringLiteral("Patient file to open."),
                                     QStringLiteral("file"));
    parser.addOptions({lang, patient});
    parser.process(app);

    const QString wanted = parser.isSet(lang) ? parser.value(lang) : QSettings().value(QStringLiteral("language")).toString();
    if (parser.isSet(lang) && !rehab::widgets::availableLanguages().contains(wanted)) {
        std::fprintf(stderr, "rehab-workbench: --lang must be en or pt_BR\n");
        return 2;
    }
    rehab::widgets::installTranslations(rehab::widgets::resolveLanguage(wanted));

    if (headless) {
        rehab::eenm::StudySpec spec;
        spec.patient = *rehab::eenm::presetPatient(QStringLiteral("avg"));
        spec.simulation = rehab::eenm::firmwareSimulation(); // as the window's default: what the stimulator runs
        const QString out = QDir::current().absoluteFilePath(QStringLiteral("eenm-report-average-patient.pdf"));
        if (auto e = rehab::widgets::writeEenmReport(out, spec, rehab::eenm::runStudy(spec))) {
            std::fprintf(stderr, "rehab-workbench: %s\n", qPrintable(*e));
            return 1;
        }
        std::printf("No display found: wrote the EENM-PID report for the average patient to %s\n", qPrintable(out));
        return 0;
    }
    rehab::widgets::MainWindow window;
    window.show();
    if (parser.isSet(patient))
        window.openPatientFile(parser.value(patient));
    // What a crash or a kill left unsaved is offered once the window is up; from then on it is autosaved.
    QTimer::singleShot(0, &window, [&window] { window.startSessionRecovery(); });
    // SIGTERM and SIGHUP (shutdown, logout, kill): the work goes to the recovery file, then a normal exit.
    rehab::widgets::handleTerminationSignals([&window](int) {
        window.saveSessionBeforeExit();
        QApplication::exit(0);
    });
    return app.exec();
}
