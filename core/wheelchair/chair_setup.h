// SPDX-License-Identifier: GPL-3.0-or-later
// Everything the wheelchair tab edits: the chair, its two motors and speed loops, the command speeds, the decoder.
#pragma once

#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/driving_profile.h"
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
    /// The driving profiles. `speeds`, the chair's two ramps (maxAccelerationMS2, maxAngularAccelerationRadS2) and
    /// `sipPuff`'s thresholds and windows are the ACTIVE profile's values applied (applyProfile); the profile keeps
    /// what the setup has no field for (deceleration, tremor damping, hPa scale, hard threshold, braking limit).
    ChairProfiles profiles;

    const MotorModel &motor(MotorSide side) const { return side == MotorSide::Left ? chair.left : chair.right; }
    MotorModel &motor(MotorSide side) { return side == MotorSide::Left ? chair.left : chair.right; }
    const MotorLoopSetup &loop(MotorSide side) const { return side == MotorSide::Left ? leftLoop : rightLoop; }
    MotorLoopSetup &loop(MotorSide side) { return side == MotorSide::Left ? leftLoop : rightLoop; }
};

/// The paper's chair: its two identified motors, PI speed loops at 1 ms by defaultSpeedGains().
ChairSetup defaultChairSetup();

/// Null when the setup can be simulated and pushed; otherwise a message naming the field.
std::optional<QString> validateChairSetup(const ChairSetup &s);

/// Puts a profile's values into the setup's speeds, ramps and decoder (the chair's limits and motors stay).
void applyProfile(ChairSetup &s, const DrivingProfile &p);
/// The active profile as the setup now drives it: its stored fields, with those the setup holds read back from it
/// (so that an edit of the setup's speeds is the active profile's edit).
DrivingProfile activeProfileOf(const ChairSetup &s);
/// Stores the setup's values into the active profile, makes `index` the active one and applies it. False (nothing
/// changed) when there is no such profile.
bool selectProfile(ChairSetup &s, int index);

/// The drive simulation of this setup (the left loop's sampling period for both loops, as the DSP runs
/// one control interrupt).
DriveSimParams driveSimParams(const ChairSetup &s, double durationS);

/// The shaft-speed step that corresponds to driving straight at the cruise speed: the natural step for
/// each speed loop.
double cruiseShaftSpeedRadS(const ChairSetup &s);

} // namespace rehab::wheelchair
