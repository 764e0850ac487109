// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl: the headless command line of Rehab Control Workbench.
#include "cli_common.h"
#include "commands.h"

#include <QCoreApplication>

#include <cstdio>

namespace {
struct CommandGroup {
    const char *name;
    const char *summary;
    int (*run)(const QStringList &args);
};

constexpr CommandGroup Groups[] = {
    {"eenm", "design | simulate: the stimulator's PID", rehab::cli::runEenmCommand},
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
    QCoreApplication app(argc, argv);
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
