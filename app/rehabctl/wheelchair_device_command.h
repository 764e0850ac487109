// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP's commands, reached through `device ... --device wheelchair` and `devsim wheelchair`.
#pragma once

#include <QStringList>

namespace rehab::cli {

int runWheelchairDevsim(const QStringList &args);      ///< args[0] is the command path
int runWheelchairDevicePush(const QStringList &args);
int runWheelchairDeviceRead(const QStringList &args);

} // namespace rehab::cli
