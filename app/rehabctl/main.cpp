// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl: the headless command line of Rehab Control Workbench.
#include "cli_common.h"
#include "commands.h"

#include <QCoreApplication>
#include <QLocale>

#include <cstdio>
#include <cstring>

namespace {
struct CommandGroup {
    const char *name;
    const char *summary;
    int (*run)(const QStringList &args);
};

constexpr CommandGroup Groups[] = {
    {"eenm", "design | simulate: the stimulator's PID", rehab::cli::runEenmCommand},
    {"device", "push | read | ports: configure the PIC18F4520 stimulator, verified", rehab::cli::runDeviceCommand},
    {"devsim", "pic18f4520: the virtual stimulator on a pseudo-terminal", rehab::cli::runDevsimCommand},
#ifdef REHAB_CLI_WITH_GUI
    {"report", "the EENM-PID PDF report, or the chair's with --chair FILE.json (--out FILE.pdf, --lang en|pt_BR)", rehab::cli::runReportCommand},
#endif
    {"wheelchair", "stability | region | identify | decode | simulate: the chair", rehab::cli::runWheelchairCommand},
};

void printUsage()
{
    std::fputs("usage: rehabctl <group> <command> [options]   (rehabctl <group> <command> --help)\n", stderr);
    for (const CommandGroup &g : Groups)
        std::fprintf(stderr, "  %-12s %s\n", g.name, g.summary);
}
} // namespace

int main(int argc, char **argv)
{
#ifdef REHAB_CLI_WITH_GUI
    if (argc > 1 && std::strcmp(argv[1], "report") == 0)
        return rehab::cli::runReportMain(argc, argv); // a QApplication instead of the QCoreApplication below
#endif
    QCoreApplication app(argc, argv);
    QLocale::setDefault(QLocale::c()); // numbers in messages, text and JSON with '.', whatever LANG says
    QCoreApplication::setApplicationName(QStringLiteral("rehabctl"));
    QCoreApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION));
    const QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty() || args[0] == QLatin1String("--help") || args[0] == QLatin1String("-h")) {
        printUsage();
        return args.isEmpty() ? rehab::cli::ExitUsage : rehab::cli::ExitOk;
    }
    for (const CommandGroup &g : Groups) {
        if (args[0] == QLatin1String(g.name)) {
            try {
                return g.run(args);
            } catch (const rehab::cli::UsageError &e) {
                std::fprintf(stderr, "rehabctl: %s\n", e.what());
                return rehab::cli::ExitUsage;
            }
        }
    }
    std::fprintf(stderr, "rehabctl: unknown command group \"%s\"\n", qPrintable(args[0]));
    printUsage();
    return rehab::cli::ExitUsage;
}
