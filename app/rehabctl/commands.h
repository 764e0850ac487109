// SPDX-License-Identifier: GPL-3.0-or-later
// The command groups of rehabctl; args[0] is the group name, args[1] the command.
#pragma once

#include <QStringList>

namespace rehab::cli {

int runEenmCommand(const QStringList &args);
int runRobustnessCommand(const QStringList &args); ///< eenm robustness
int runFatigueCommand(const QStringList &args);    ///< eenm fatigue
int runIdentifyCommand(const QStringList &args);   ///< eenm identify
int runDeviceCommand(const QStringList &args);
int runDevsimCommand(const QStringList &args);
int runReportCommand(const QStringList &args); ///< needs a QApplication: rehabctl's main calls runReportMain
int runReportMain(int argc, char **argv);      ///< creates the (offscreen when headless) QApplication, runs report
int runWheelchairCommand(const QStringList &args);

} // namespace rehab::cli
