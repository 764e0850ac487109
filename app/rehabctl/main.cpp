// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl: the headless command line of Rehab Control Workbench; its commands are in registry.cpp's table.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"

#include <QCoreApplication>
#include <QLocale>

#include <cstdio>
#include <cstring>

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
    try {
        return rehab::cli::dispatch(QCoreApplication::arguments().mid(1));
    } catch (const rehab::cli::UsageError &e) {
        std::fprintf(stderr, "rehabctl: %s\n", e.what());
        return rehab::cli::ExitUsage;
    }
}
