// SPDX-License-Identifier: GPL-3.0-or-later
// Driving profiles in physical units (speeds, ramps, tremor damping, hPa thresholds, windows), up to 8 per chair.
#pragma once

#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/sip_puff_decoder.h"
#include "core/wheelchair/sip_puff_pressure.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// What a clinician sets for one user or situation. The defaults are today's chair defaults exactly (CommandSpeeds,
/// ChairParams' ramps, SipPuffParams on a +/-20 hPa sensor), so that a chair with one default profile drives as before.
struct DrivingProfile {
    QString name;
    double maxForwardSpeedMS = 0.6;        ///< V after "forward" (the DSP's cruise_speed_m_s)
    double maxReverseSpeedMS = 0.3;        ///< |V| after "backward" (reverse_speed_m_s)
    double maxTurnRateRadS = 0.5;          ///< |W| after "left" / "right" (turn_rate_rad_s)
    double accelerationMS2 = 0.6;          ///< the V ramp while |V| grows (max_accel_m_s2)
    double decelerationMS2 = 0.6;          ///< the V ramp while |V| shrinks, braking included (decel_m_s2)
    double turnAccelerationRadS2 = 2.0;    ///< the W ramp (max_ang_accel_rad_s2)
    double tremorDampingPercent = 0.0;     ///< 0-100 %: the command's low-pass (DriveSimParams::tremorDampingPercent)
    SipPuffPressure pressure;              ///< the thresholds in hPa and the sensor's full scale
    double shortS = 0.5;                   ///< the decoder's windows (SipPuffParams), whole milliseconds
    double mediumS = 1.0;
    double longS = 1.5;
    double toleranceS = 0.2;
    double minGapS = 0.05;
    bool turnWhileMoving = false;          ///< false: "left"/"right" while moving first stop the chair, then turn
    double brakingLimitM = 1.0;            ///< the largest stopping distance the clinician allows (braking check)

    /// Every field equal (as a file or protocol round trip must give them back).
    friend bool operator==(const DrivingProfile &, const DrivingProfile &) = default;
};

constexpr int MaxProfiles = 8;
constexpr int MaxProfileNameLength = 32;
/// Ranges a profile's values must lie in (the DSP parameters' ranges where the DSP holds the value).
constexpr double MinProfileSpeedMS = 0.05, MaxProfileSpeedMS = 3.0;
constexpr double MinProfileTurnRateRadS = 0.05, MaxProfileTurnRateRadS = 3.0;
constexpr double MinProfileRampMS2 = 0.05, MaxProfileRampMS2 = 3.0;
constexpr double MinProfileTurnAccelRadS2 = 0.1, MaxProfileTurnAccelRadS2 = 10.0;
constexpr double MinSensorFullScaleHpa = 1.0, MaxSensorFullScaleHpa = 500.0;
constexpr double MinBrakingLimitM = 0.1, MaxBrakingLimitM = 20.0;

/// The one profile of a new chair: today's defaults, named "Standard" in the user's language.
DrivingProfile defaultDrivingProfile();

/// Null when the profile can be used; otherwise a sentence naming the field (in words) and its allowed range.
std::optional<QString> validateDrivingProfile(const DrivingProfile &p);

/// A chair's profiles: 1 to MaxProfiles, names unique and non-empty, exactly one active, at most one for the attendant.
struct ChairProfiles {
    std::vector<DrivingProfile> profiles{defaultDrivingProfile()};
    int active = 0;     ///< index of the profile the chair drives with
    int attendant = -1; ///< index of the attendant's profile, -1: none

    const DrivingProfile &activeProfile() const { return profiles.at(std::size_t(active)); }
    DrivingProfile &activeProfile() { return profiles.at(std::size_t(active)); }
    int indexOf(const QString &name) const; ///< -1 when no profile has that name

    friend bool operator==(const ChairProfiles &, const ChairProfiles &) = default;
};

std::optional<QString> validateChairProfiles(const ChairProfiles &c);

// --- the mapping onto the parts that drive: one place, so that the study, the simulation and the push agree ------

/// The command speeds of a profile.
CommandSpeeds commandSpeedsOf(const DrivingProfile &p);
/// The decoder of a profile: its thresholds as fractions of the full scale (fractionOfFullScale), its windows; the
/// sensor's raw full scale and the baseline tracking are the chair's (from `chair`).
SipPuffParams sipPuffParamsOf(const DrivingProfile &p, const SipPuffParams &chair = {});
/// The profile's fields that the decoder holds, back from it (thresholds in hPa on p's sensor scale, windows).
void setFromSipPuffParams(DrivingProfile &p, const SipPuffParams &s);
/// Sets a drive simulation's command speeds, ramps (acceleration, deceleration, turn acceleration) and tremor damping.
void applyToDriveSim(DriveSimParams &sim, const DrivingProfile &p);

} // namespace rehab::wheelchair
