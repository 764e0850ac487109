// SPDX-License-Identifier: GPL-3.0-or-later
// Everything the wheelchair tab edits: the chair, its two motors and speed loops, the command speeds, the decoder.
#pragma once

#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/motor_loop.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QString>

#include <optional>

namespace rehab::wheelchair {

enum class MotorSide { Left, Right };

struct ChairSetup {
    QString name;
    ChairParams chair = defaultChair(); ///< geometry, gear ratio, the two motor models, limits
    CommandSpeeds speeds;
    SipPuffParams sipPuff;
    MotorLoopSetup leftLoop;
    MotorLoopSetup rightLoop;

    const MotorModel &motor(MotorSide side) const { return side == MotorSide::Left ? chair.left : chair.right; }
    MotorModel &motor(MotorSide side) { return side == MotorSide::Left ? chair.left : chair.right; }
    const MotorLoopSetup &loop(MotorSide side) const { return side == MotorSide::Left ? leftLoop : rightLoop; }
    MotorLoopSetup &loop(MotorSide side) { return side == MotorSide::Left ? leftLoop : rightLoop; }
};

/// The paper's chair: its two identified motors, PI speed loops at 1 ms by defaultSpeedGains().
ChairSetup defaultChairSetup();

/// Null when the setup can be simulated and pushed; otherwise a message naming the field.
std::optional<QString> validateChairSetup(const ChairSetup &s);

/// The drive simulation of this setup (the left loop's sampling period for both loops, as the DSP runs
/// one control interrupt).
DriveSimParams driveSimParams(const ChairSetup &s, double durationS);

/// The shaft-speed step that corresponds to driving straight at the cruise speed: the natural step for
/// each speed loop.
double cruiseShaftSpeedRadS(const ChairSetup &s);

} // namespace rehab::wheelchair
