// SPDX-License-Identifier: GPL-3.0-or-later
// The command groups of rehabctl; args[0] is the group name, args[1] the command.
#pragma once

#include <QStringList>

namespace rehab::cli {

int runEenmCommand(const QStringList &args);
int runWheelchairCommand(const QStringList &args);

} // namespace rehab::cli
