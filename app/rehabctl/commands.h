// SPDX-License-Identifier: GPL-3.0-or-later
// The commands of rehabctl, each a run function on its parsed options and the options it takes.
#pragma once

#include "registry.h"

#include <QCommandLineParser>

namespace rehab::cli {

Options robustnessOptions();
Options fatigueOptions();
Options timingOptions();
Options identifyOptions();
Options stimulationOptions();
Options recruitmentOptions();
int runRobustnessCommand(const QCommandLineParser &p); ///< eenm robustness
int runFatigueCommand(const QCommandLineParser &p);    ///< eenm fatigue
int runTimingCommand(const QCommandLineParser &p);     ///< eenm timing
int runIdentifyCommand(const QCommandLineParser &p);   ///< eenm identify
int runStimulationCommand(const QCommandLineParser &p); ///< eenm stimulation
int runRecruitmentCommand(const QCommandLineParser &p); ///< eenm recruitment
int runReportMain(int argc, char **argv);              ///< creates the (offscreen when headless) QApplication, runs report

} // namespace rehab::cli
