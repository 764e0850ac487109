// SPDX-License-Identifier: GPL-3.0-or-later
// Driving profiles in physical units (speeds, ramps, tremor damping, hPa thresholds, windows), up to 8 per chair.
#include "core/wheelchair/driving_profile.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSet>

#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

QString num(double v)
{
    return QLocale().toString(v, 'g', 6);
}

bool within(double v, double lo, double hi)
{
    return std::isfinite(v) && v >= lo && v <= hi;
}

/// As the DSP compares: the value and the limits as float32 (f32(0.01) = 0.00999999978 is inside 0.01 .. 0.95).
bool withinDevice(double v, double lo, double hi)
{
    return std::isfinite(v) && double(float(v)) >= double(float(lo)) && double(float(v)) <= double(float(hi));
}

bool wholeMs(double s)
{
    return std::abs(s * 1000.0 - std::round(s * 1000.0)) < 1e-6;
}

/// "The <field> must be between <lo> and <hi> <unit>."
QString rangeError(const QString &field, double lo, double hi, const QString &unit)
{
    return tr("The %1 must be between %2 and %3 %4.").arg(field, num(lo), num(hi), unit);
}
} // namespace

DrivingProfile defaultDrivingProfile()
{
    DrivingProfile p;
    p.name = tr("Standard");
    return p;
}

std::optional<QString> validateDrivingProfile(const DrivingProfile &p)
{
    const QString name = p.name.trimmed();
    if (name.isEmpty())
        return tr("A driving profile needs a name.");
    if (p.name.size() > MaxProfileNameLength)
        return tr("The profile name \"%1\" is longer than %2 characters.").arg(p.name).arg(MaxProfileNameLength);
    const QString ms = QStringLiteral("m/s"), ms2 = QStringLiteral("m/s²"), rads = QStringLiteral("rad/s"),
                  rads2 = QStringLiteral("rad/s²"), hpa = QStringLiteral("hPa"), s = QStringLiteral("s");
    const auto in = [&](const QString &field) { return tr("Profile \"%1\": %2").arg(p.name, field); };
    if (!withinDevice(p.maxForwardSpeedMS, MinProfileSpeedMS, MaxProfileSpeedMS))
        return in(rangeError(tr("maximum forward speed"), MinProfileSpeedMS, MaxProfileSpeedMS, ms));
    if (!withinDevice(p.maxReverseSpeedMS, MinProfileSpeedMS, MaxProfileSpeedMS))
        return in(rangeError(tr("maximum reverse speed"), MinProfileSpeedMS, MaxProfileSpeedMS, ms));
    if (!withinDevice(p.maxTurnRateRadS, MinProfileTurnRateRadS, MaxProfileTurnRateRadS))
        return in(rangeError(tr("maximum turn rate"), MinProfileTurnRateRadS, MaxProfileTurnRateRadS, rads));
    if (!withinDevice(p.accelerationMS2, MinProfileRampMS2, MaxProfileRampMS2))
        return in(rangeError(tr("acceleration"), MinProfileRampMS2, MaxProfileRampMS2, ms2));
    if (!withinDevice(p.decelerationMS2, MinProfileRampMS2, MaxProfileRampMS2))
        return in(rangeError(tr("deceleration"), MinProfileRampMS2, MaxProfileRampMS2, ms2));
    if (!withinDevice(p.turnAccelerationRadS2, MinProfileTurnAccelRadS2, MaxProfileTurnAccelRadS2))
        return in(rangeError(tr("turn acceleration"), MinProfileTurnAccelRadS2, MaxProfileTurnAccelRadS2, rads2));
    if (!withinDevice(p.tremorDampingPercent, 0.0, 100.0))
        return in(rangeError(tr("tremor damping"), 0.0, 100.0, QStringLiteral("%")));
    const SipPuffPressure &sp = p.pressure;
    if (!within(sp.sensorFullScaleHpa, MinSensorFullScaleHpa, MaxSensorFullScaleHpa))
        return in(rangeError(tr("sensor's full scale"), MinSensorFullScaleHpa, MaxSensorFullScaleHpa, hpa));
    // The DSP's ranges are fractions of the full scale (sp_threshold 0.01-0.95, sp_hysteresis 0-0.5): in hPa here.
    const double fs = sp.sensorFullScaleHpa;
    if (!std::isfinite(sp.softThresholdHpa) || !withinDevice(sp.softThresholdHpa / fs, 0.01, 0.95))
        return in(rangeError(tr("soft threshold"), 0.01 * fs, 0.95 * fs, hpa));
    if (!withinDevice(sp.deadbandHpa / fs, 0.0, 0.5) || sp.deadbandHpa >= sp.softThresholdHpa)
        return in(tr("the deadband must be at least 0 hPa, below the soft threshold (%1 hPa) and at most %2 hPa.")
                      .arg(num(sp.softThresholdHpa), num(0.5 * fs)));
    if (!(sp.hardThresholdHpa == 0.0 || (std::isfinite(sp.hardThresholdHpa) && sp.hardThresholdHpa > sp.softThresholdHpa
                                          && sp.hardThresholdHpa < fs)))
        return in(tr("the hard threshold must be 0 hPa (none) or above the soft threshold (%1 hPa) and below the "
                     "sensor's full scale (%2 hPa), which a saturated sensor reads and never passes.")
                      .arg(num(sp.softThresholdHpa), num(fs)));
    struct Window {
        double v;
        const char *field;
        double lo, hi;
    };
    for (const Window &w : {Window{p.shortS, QT_TRANSLATE_NOOP("rehab::wheelchair", "short window"), 0.1, 5.0},
                            Window{p.mediumS, QT_TRANSLATE_NOOP("rehab::wheelchair", "medium window"), 0.1, 5.0},
                            Window{p.longS, QT_TRANSLATE_NOOP("rehab::wheelchair", "long window"), 0.1, 5.0},
                            Window{p.toleranceS, QT_TRANSLATE_NOOP("rehab::wheelchair", "window tolerance"), 0.01, 1.0},
                            Window{p.minGapS, QT_TRANSLATE_NOOP("rehab::wheelchair", "minimum gap"), 0.0, 1.0}}) {
        if (!within(w.v, w.lo, w.hi) || !wholeMs(w.v))
            return in(tr("the %1 must be a whole number of milliseconds between %2 and %3 s.").arg(tr(w.field), num(w.lo), num(w.hi)));
    }
    if (!(p.shortS < p.mediumS && p.mediumS < p.longS))
        return in(tr("the windows must be in the order short < medium < long."));
    if (auto e = validateSipPuffParams(sipPuffParamsOf(p)))
        return in(*e);
    if (!within(p.brakingLimitM, MinBrakingLimitM, MaxBrakingLimitM))
        return in(rangeError(tr("braking-distance limit"), MinBrakingLimitM, MaxBrakingLimitM, QStringLiteral("m")));
    return std::nullopt;
}

int ChairProfiles::indexOf(const QString &name) const
{
    for (std::size_t i = 0; i < profiles.size(); ++i)
        if (profiles[i].name == name)
            return int(i);
    return -1;
}

std::optional<QString> validateChairProfiles(const ChairProfiles &c)
{
    if (c.profiles.empty() || c.profiles.size() > std::size_t(MaxProfiles))
        return tr("A chair holds 1 to %1 driving profiles; this one has %2.").arg(MaxProfiles).arg(c.profiles.size());
    QSet<QString> names;
    for (const DrivingProfile &p : c.profiles) {
        if (auto e = validateDrivingProfile(p))
            return e;
        if (names.contains(p.name.trimmed().toCaseFolded()))
            return tr("Two driving profiles are named \"%1\": each needs its own name.").arg(p.name);
        names.insert(p.name.trimmed().toCaseFolded());
    }
    if (c.active < 0 || c.active >= int(c.profiles.size()))
        return tr("Exactly one driving profile must be active.");
    if (c.attendant < -1 || c.attendant >= int(c.profiles.size()))
        return tr("The attendant's profile must be one of the chair's profiles, or none.");
    return std::nullopt;
}

CommandSpeeds commandSpeedsOf(const DrivingProfile &p)
{
    CommandSpeeds s;
    s.cruiseSpeedMS = p.maxForwardSpeedMS;
    s.reverseSpeedMS = p.maxReverseSpeedMS;
    s.turnRateRadS = p.maxTurnRateRadS;
    s.turnWhileMoving = p.turnWhileMoving;
    return s;
}

SipPuffParams sipPuffParamsOf(const DrivingProfile &p, const SipPuffParams &chair)
{
    SipPuffParams s = chair;
    s.threshold = fractionOfFullScale(p.pressure.softThresholdHpa, p.pressure);
    s.hysteresis = fractionOfFullScale(p.pressure.deadbandHpa, p.pressure);
    s.hardThreshold = fractionOfFullScale(p.pressure.hardThresholdHpa, p.pressure);
    s.shortS = p.shortS;
    s.mediumS = p.mediumS;
    s.longS = p.longS;
    s.toleranceS = p.toleranceS;
    s.minGapS = p.minGapS;
    return s;
}

void setFromSipPuffParams(DrivingProfile &p, const SipPuffParams &s)
{
    p.pressure.softThresholdHpa = hpaOfFraction(s.threshold, p.pressure);
    p.pressure.deadbandHpa = hpaOfFraction(s.hysteresis, p.pressure);
    p.pressure.hardThresholdHpa = hpaOfFraction(s.hardThreshold, p.pressure);
    p.shortS = s.shortS;
    p.mediumS = s.mediumS;
    p.longS = s.longS;
    p.toleranceS = s.toleranceS;
    p.minGapS = s.minGapS;
}

void applyToDriveSim(DriveSimParams &sim, const DrivingProfile &p)
{
    sim.speeds = commandSpeedsOf(p);
    sim.chair.maxAccelerationMS2 = p.accelerationMS2;
    sim.chair.maxAngularAccelerationRadS2 = p.turnAccelerationRadS2;
    sim.accelerationMS2 = p.accelerationMS2;
    sim.decelerationMS2 = p.decelerationMS2;
    sim.tremorDampingPercent = p.tremorDampingPercent;
}

} // namespace rehab::wheelchair
