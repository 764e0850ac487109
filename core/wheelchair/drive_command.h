// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's five commands, their (V, W) set points, and the "forward@0,left@3" command-list syntax.
#pragma once

#include "core/wheelchair/kinematics.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

enum class DriveCommand { Stop, Forward, Backward, Left, Right };

QString driveCommandKey(DriveCommand c); ///< "stop", "forward", "backward", "left", "right"
std::optional<DriveCommand> driveCommandFromKey(const QString &key);
/// The command in the user's language ("forward", "para frente"), for labels and tables.
QString driveCommandName(DriveCommand c);

struct TimedCommand {
    double tS = 0.0;
    DriveCommand command = DriveCommand::Stop;
};

/// What each command asks for. Left and right turn on the spot by default (V = 0), the safer choice
/// for a sip-and-puff user; turnWhileMoving keeps the current V instead.
struct CommandSpeeds {
    double cruiseSpeedMS = 0.6;
    double reverseSpeedMS = 0.3;
    double turnRateRadS = 0.5;
    bool turnWhileMoving = false;
};

/// The (V, W) set point after `command`, given the set point before it (for turnWhileMoving).
/// Left is W = -turnRate (counterclockwise, see kinematics.h), right W = +turnRate.
BodySpeed setPointFor(DriveCommand command, const CommandSpeeds &speeds, const BodySpeed &previous);

struct CommandListResult {
    std::vector<TimedCommand> commands; ///< sorted by time
    QString error;
};
/// Parses "forward@0,left@3,stop@5" (times in seconds, non-negative, non-decreasing).
CommandListResult parseCommandList(const QString &text);

} // namespace rehab::wheelchair
