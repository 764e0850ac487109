// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP's commands, reached through `device ... --device wheelchair` and `devsim wheelchair`.
#pragma once

#include "registry.h"

namespace rehab::cli {

Options wheelchairDevsimOptions();
Options wheelchairDevicePushOptions();
Options wheelchairDeviceReadOptions();
int runWheelchairDevsim(const QCommandLineParser &p);
int runWheelchairDevicePush(const QCommandLineParser &p);
int runWheelchairDeviceRead(const QCommandLineParser &p);

} // namespace rehab::cli
