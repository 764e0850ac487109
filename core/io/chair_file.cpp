// SPDX-License-Identifier: GPL-3.0-or-later
// Chair configuration files: the DSP's parameter set as versioned JSON, written atomically, newer versions refused.
#include "core/io/chair_file.h"

#include "core/i18n.h"
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <string_view>

namespace rehab::io {

using namespace rehab::device::dsp;

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::io::ChairFile", "rehab::io"}, s);
}

void setParam(ParamValues &v, const char *key, double value);

/// A profile's numeric fields under their file keys (the doubles written as JSON numbers: shortest round-trip form).
struct ProfileField {
    const char *key;
    double wheelchair::DrivingProfile::*member;
    double wheelchair::SipPuffPressure::*pressureMember;
};
const std::vector<ProfileField> &profileFields()
{
    using P = wheelchair::DrivingProfile;
    using S = wheelchair::SipPuffPressure;
    static const std::vector<ProfileField> fields{
        {"max_forward_speed_m_s", &P::maxForwardSpeedMS, nullptr},
        {"max_reverse_speed_m_s", &P::maxReverseSpeedMS, nullptr},
        {"max_turn_rate_rad_s", &P::maxTurnRateRadS, nullptr},
        {"acceleration_m_s2", &P::accelerationMS2, nullptr},
        {"deceleration_m_s2", &P::decelerationMS2, nullptr},
        {"turn_acceleration_rad_s2", &P::turnAccelerationRadS2, nullptr},
        {"tremor_damping_percent", &P::tremorDampingPercent, nullptr},
        {"sensor_full_scale_hpa", nullptr, &S::sensorFullScaleHpa},
        {"soft_threshold_hpa", nullptr, &S::softThresholdHpa},
        {"deadband_hpa", nullptr, &S::deadbandHpa},
        {"hard_threshold_hpa", nullptr, &S::hardThresholdHpa},
        {"short_window_s", &P::shortS, nullptr},
        {"medium_window_s", &P::mediumS, nullptr},
        {"long_window_s", &P::longS, nullptr},
        {"window_tolerance_s", &P::toleranceS, nullptr},
        {"min_gap_s", &P::minGapS, nullptr},
        {"braking_limit_m", &P::brakingLimitM, nullptr},
    };
    return fields;
}

double &fieldOf(wheelchair::DrivingProfile &p, const ProfileField &f)
{
    return f.member ? p.*(f.member) : p.pressure.*(f.pressureMember);
}

QJsonObject profileToJson(wheelchair::DrivingProfile p)
{
    QJsonObject o{{QStringLiteral("name"), p.name}};
    for (const ProfileField &f : profileFields())
        o.insert(QLatin1String(f.key), fieldOf(p, f));
    o.insert(QStringLiteral("turn_while_moving"), p.turnWhileMoving);
    return o;
}

/// The profile at `index` of the file; a missing field takes the default profile's value (listed in `defaulted`).
std::optional<wheelchair::DrivingProfile> profileFromJson(const QJsonValue &v, int index, QStringList &defaulted, QString &error)
{
    if (!v.isObject()) {
        error = tr("The chair file's profile %1 is not an object.").arg(index + 1);
        return std::nullopt;
    }
    const QJsonObject o = v.toObject();
    wheelchair::DrivingProfile p = wheelchair::defaultDrivingProfile();
    if (!o.value(QStringLiteral("name")).isString()) {
        error = tr("The chair file's profile %1 has no \"name\".").arg(index + 1);
        return std::nullopt;
    }
    p.name = o.value(QStringLiteral("name")).toString();
    QStringList known{QStringLiteral("name"), QStringLiteral("turn_while_moving")};
    for (const ProfileField &f : profileFields()) {
        known << QLatin1String(f.key);
        const QJsonValue x = o.value(QLatin1String(f.key));
        if (x.isUndefined()) {
            defaulted << QStringLiteral("profiles[%1].%2").arg(index).arg(QLatin1String(f.key));
            continue;
        }
        if (!x.isDouble() || !std::isfinite(x.toDouble())) {
            error = tr("The chair file's profile \"%1\": \"%2\" is not a number.").arg(p.name, QLatin1String(f.key));
            return std::nullopt;
        }
        fieldOf(p, f) = x.toDouble();
    }
    const QJsonValue turn = o.value(QStringLiteral("turn_while_moving"));
    if (!turn.isUndefined() && !turn.isBool()) {
        error = tr("The chair file's profile \"%1\": \"turn_while_moving\" must be true or false.").arg(p.name);
        return std::nullopt;
    }
    if (turn.isUndefined())
        defaulted << QStringLiteral("profiles[%1].turn_while_moving").arg(index);
    p.turnWhileMoving = turn.toBool(false);
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key())) {
            error = tr("The chair file's profile \"%1\" has an unknown field \"%2\".").arg(p.name, it.key());
            return std::nullopt;
        }
    return p;
}
} // namespace

QByteArray chairToJson(const ChairConfig &c)
{
    QJsonObject params;
    const auto &table = paramTable();
    for (std::size_t i = 0; i < table.size() && i < c.values.size(); ++i)
        params.insert(QLatin1String(table[i].key), c.values[i]);
    auto motor = [](const wheelchair::MotorModel &m, control::ControllerKind k, double delayS) {
        return QJsonObject{{QStringLiteral("gain_rad_s_per_v"), m.gainRadSPerV},
                           {QStringLiteral("time_constant_s"), m.timeConstantS},
                           {QStringLiteral("controller"), control::controllerKindKey(k)},
                           {QStringLiteral("computation_delay_s"), delayS}};
    };
    QJsonObject o{{QStringLiteral("format"), QLatin1String(ChairFileFormat)},
                  {QStringLiteral("version"), ChairFileVersion},
                  {QStringLiteral("name"), c.name},
                  {QStringLiteral("parameters"), params},
                  {QStringLiteral("motors"), QJsonObject{{QStringLiteral("left"), motor(c.leftMotor, c.leftController, c.leftComputationDelayS)},
                                                         {QStringLiteral("right"), motor(c.rightMotor, c.rightController, c.rightComputationDelayS)}}}};
    QJsonArray profiles;
    for (const wheelchair::DrivingProfile &p : c.profiles.profiles)
        profiles.append(profileToJson(p));
    o.insert(QStringLiteral("profiles"), profiles);
    const auto nameAt = [&](int i) {
        return i >= 0 && i < int(c.profiles.profiles.size()) ? QJsonValue(c.profiles.profiles[std::size_t(i)].name) : QJsonValue();
    };
    o.insert(QStringLiteral("active_profile"), nameAt(c.profiles.active));
    o.insert(QStringLiteral("attendant_profile"), nameAt(c.profiles.attendant));
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

ChairFileResult chairFromJson(const QByteArray &json)
{
    ChairFileResult r;
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        r.error = tr("Not a chair file: the JSON is invalid (%1).").arg(pe.errorString());
        return r;
    }
    const QJsonObject o = doc.object();
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(ChairFileFormat)) {
        r.error = tr("Not a chair file: \"format\" must be \"%1\".").arg(QLatin1String(ChairFileFormat));
        return r;
    }
    const int version = o.value(QStringLiteral("version")).toInt(0);
    if (version < 1) {
        r.error = tr("The chair file has no valid \"version\".");
        return r;
    }
    if (version > ChairFileVersion) {
        r.error = tr("The chair file is version %1; this workbench reads up to version %2. Update the workbench.")
                      .arg(version)
                      .arg(ChairFileVersion);
        return r;
    }
    ChairConfig c;
    c.name = o.value(QStringLiteral("name")).toString();
    const QJsonObject params = o.value(QStringLiteral("parameters")).toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        const ParamSpec *spec = findParam(it.key());
        if (!spec) {
            r.error = tr("The chair file has an unknown parameter \"%1\".").arg(it.key());
            return r;
        }
        if (!it.value().isDouble() || !std::isfinite(it.value().toDouble())) {
            r.error = tr("The chair file's parameter \"%1\" is not a number.").arg(it.key());
            return r;
        }
        // Compared as the chair holds them: the value and the limits as float32 (f32(1.2) = 1.20000005 is inside).
        const double v = it.value().toDouble();
        const double held = representable(spec->type, v);
        if (held < paramMin(*spec) || held > paramMax(*spec)) {
            r.error = tr("The chair file's %1 = %2 is outside %3 .. %4 %5.")
                          .arg(it.key())
                          .arg(v)
                          .arg(spec->minValue)
                          .arg(spec->maxValue)
                          .arg(QLatin1String(spec->unit));
            return r;
        }
        c.values[std::size_t(spec - paramTable().data())] = held;
    }
    for (const ParamSpec &p : paramTable())
        if (!params.contains(QLatin1String(p.key)))
            r.defaulted << QLatin1String(p.key);
    if (auto e = wheelchair::validateSipPuffParams(sipPuffParams(c.values))) {
        r.error = tr("The chair file's sip-and-puff parameters are inconsistent: %1").arg(*e);
        return r;
    }
    const QJsonObject motors = o.value(QStringLiteral("motors")).toObject();
    for (const char *side : {"left", "right"}) {
        if (!motors.contains(QLatin1String(side)))
            continue;
        const QJsonObject m = motors.value(QLatin1String(side)).toObject();
        const double gain = m.value(QStringLiteral("gain_rad_s_per_v")).toDouble(NAN);
        const double tau = m.value(QStringLiteral("time_constant_s")).toDouble(NAN);
        const auto kind = control::controllerKindFromKey(m.value(QStringLiteral("controller")).toString(QStringLiteral("pi")));
        if (!(gain > 0.0 && gain < 1e6 && tau > 0.0 && tau < 1e3)) {
            r.error = tr("The chair file's motor \"%1\" needs a positive gain (rad/s per V) and time constant (s).")
                          .arg(QLatin1String(side));
            return r;
        }
        if (!kind) {
            r.error = tr("The chair file's controller of motor \"%1\" must be \"p\", \"pi\" or \"pid\".").arg(QLatin1String(side));
            return r;
        }
        const bool left = side == std::string_view("left");
        const QJsonValue delay = m.value(QStringLiteral("computation_delay_s"));
        const double delayS = delay.isUndefined() ? 0.0 : delay.toDouble(NAN);
        const double ts = paramValue(c.values, left ? "left_ts_s" : "right_ts_s");
        if (auto e = control::computationDelayProblem(delayS, ts)) {
            r.error = tr("The chair file's computation delay of motor \"%1\": %2").arg(QLatin1String(side), *e);
            return r;
        }
        (left ? c.leftMotor : c.rightMotor) = {gain, tau};
        (left ? c.leftController : c.rightController) = *kind;
        (left ? c.leftComputationDelayS : c.rightComputationDelayS) = delayS;
    }
    if (version < 3) {
        // One profile made from the parameters (and version 2's command behaviour).
        const QJsonValue turn = o.value(QStringLiteral("commands")).toObject().value(QStringLiteral("turn_while_moving"));
        if (!turn.isUndefined() && !turn.isBool()) {
            r.error = tr("The chair file's \"turn_while_moving\" must be true or false.");
            return r;
        }
        // Before protocol 2.0 the one V ramp (max_accel_m_s2) also braked: an old set keeps braking as it did.
        if (!params.contains(QStringLiteral("decel_m_s2")))
            setParam(c.values, "decel_m_s2", paramValue(c.values, "max_accel_m_s2"));
        if (!params.contains(QStringLiteral("turn_while_moving")))
            setParam(c.values, "turn_while_moving", turn.toBool(false) ? 1.0 : 0.0);
        const wheelchair::DrivingProfile p = profileWithParams(wheelchair::defaultDrivingProfile(), c.values);
        c.profiles = wheelchair::ChairProfiles{{p}, 0, -1};
    } else {
        const QJsonValue list = o.value(QStringLiteral("profiles"));
        if (!list.isArray() || list.toArray().isEmpty()) {
            r.error = tr("The chair file (version 3) needs \"profiles\": a list of 1 to %1 driving profiles.")
                          .arg(wheelchair::MaxProfiles);
            return r;
        }
        wheelchair::ChairProfiles profiles;
        profiles.profiles.clear();
        const QJsonArray array = list.toArray();
        for (int i = 0; i < array.size(); ++i) {
            auto p = profileFromJson(array.at(i), i, r.defaulted, r.error);
            if (!p)
                return r;
            profiles.profiles.push_back(*p);
        }
        const auto indexOfName = [&](const char *key, bool required, int &index) {
            const QJsonValue v = o.value(QLatin1String(key));
            if (!required && (v.isUndefined() || v.isNull())) {
                index = -1;
                return true;
            }
            index = v.isString() ? profiles.indexOf(v.toString()) : -1;
            if (index < 0) {
                r.error = tr("The chair file's \"%1\" must be the name of one of its profiles.").arg(QLatin1String(key));
                return false;
            }
            return true;
        };
        if (!indexOfName("active_profile", true, profiles.active) || !indexOfName("attendant_profile", false, profiles.attendant))
            return r;
        if (auto e = wheelchair::validateChairProfiles(profiles)) {
            r.error = tr("The chair file's driving profiles: %1").arg(*e);
            return r;
        }
        c.profiles = profiles;
        setProfileParams(c.values, c.profiles.activeProfile()); // the active profile wins over "parameters"
    }
    if (auto e = wheelchair::validateChairProfiles(c.profiles)) {
        r.error = tr("The chair file's driving profiles: %1").arg(*e);
        return r;
    }
    r.config = c;
    return r;
}

namespace {
void setParam(ParamValues &v, const char *key, double value)
{
    const ParamSpec *spec = findParam(QString::fromLatin1(key));
    v[std::size_t(spec - paramTable().data())] = representable(spec->type, value);
}

/// `field` from the set's `key` unless the set holds field's value already (as the device would). `toDevice` and
/// `fromDevice` convert the profile's unit to the parameter's and back.
template<typename To, typename From>
void takeParam(double &field, const ParamValues &v, const char *key, To toDevice, From fromDevice)
{
    const ParamSpec *spec = findParam(QString::fromLatin1(key));
    const double held = v[std::size_t(spec - paramTable().data())];
    if (representable(spec->type, toDevice(field)) != held)
        field = fromDevice(held);
}
void takeParam(double &field, const ParamValues &v, const char *key)
{
    takeParam(field, v, key, [](double x) { return x; }, [](double x) { return x; });
}
void takeMs(double &fieldS, const ParamValues &v, const char *key)
{
    takeParam(fieldS, v, key, [](double s) { return std::round(s * 1000.0); }, [](double ms) { return ms / 1000.0; });
}
} // namespace

void setProfileParams(ParamValues &v, const wheelchair::DrivingProfile &p)
{
    setParam(v, "max_accel_m_s2", p.accelerationMS2);
    setParam(v, "max_ang_accel_rad_s2", p.turnAccelerationRadS2);
    setParam(v, "cruise_speed_m_s", p.maxForwardSpeedMS);
    setParam(v, "reverse_speed_m_s", p.maxReverseSpeedMS);
    setParam(v, "turn_rate_rad_s", p.maxTurnRateRadS);
    setParam(v, "sp_threshold", wheelchair::fractionOfFullScale(p.pressure.softThresholdHpa, p.pressure));
    setParam(v, "sp_hysteresis", wheelchair::fractionOfFullScale(p.pressure.deadbandHpa, p.pressure));
    setParam(v, "sp_short_ms", std::round(p.shortS * 1000.0));
    setParam(v, "sp_medium_ms", std::round(p.mediumS * 1000.0));
    setParam(v, "sp_long_ms", std::round(p.longS * 1000.0));
    setParam(v, "sp_tolerance_ms", std::round(p.toleranceS * 1000.0));
    setParam(v, "sp_min_gap_ms", std::round(p.minGapS * 1000.0));
    setParam(v, "decel_m_s2", p.decelerationMS2);
    setParam(v, "tremor_damping_pct", p.tremorDampingPercent);
    setParam(v, "sp_hard_threshold", wheelchair::fractionOfFullScale(p.pressure.hardThresholdHpa, p.pressure));
    setParam(v, "turn_while_moving", p.turnWhileMoving ? 1.0 : 0.0);
}

wheelchair::DrivingProfile profileWithParams(wheelchair::DrivingProfile p, const ParamValues &v)
{
    takeParam(p.accelerationMS2, v, "max_accel_m_s2");
    takeParam(p.turnAccelerationRadS2, v, "max_ang_accel_rad_s2");
    takeParam(p.maxForwardSpeedMS, v, "cruise_speed_m_s");
    takeParam(p.maxReverseSpeedMS, v, "reverse_speed_m_s");
    takeParam(p.maxTurnRateRadS, v, "turn_rate_rad_s");
    const wheelchair::SipPuffPressure scale = p.pressure;
    const auto toFraction = [&](double hpa) { return wheelchair::fractionOfFullScale(hpa, scale); };
    const auto toHpa = [&](double fraction) { return wheelchair::hpaOfFraction(fraction, scale); };
    takeParam(p.pressure.softThresholdHpa, v, "sp_threshold", toFraction, toHpa);
    takeParam(p.pressure.deadbandHpa, v, "sp_hysteresis", toFraction, toHpa);
    takeMs(p.shortS, v, "sp_short_ms");
    takeMs(p.mediumS, v, "sp_medium_ms");
    takeMs(p.longS, v, "sp_long_ms");
    takeMs(p.toleranceS, v, "sp_tolerance_ms");
    takeMs(p.minGapS, v, "sp_min_gap_ms");
    takeParam(p.decelerationMS2, v, "decel_m_s2");
    takeParam(p.tremorDampingPercent, v, "tremor_damping_pct");
    takeParam(p.pressure.hardThresholdHpa, v, "sp_hard_threshold", toFraction, toHpa);
    p.turnWhileMoving = paramValue(v, "turn_while_moving") != 0.0;
    return p;
}

ChairConfig chairConfigOf(const wheelchair::ChairSetup &s)
{
    ChairConfig c;
    c.name = s.name;
    c.leftMotor = s.chair.left;
    c.rightMotor = s.chair.right;
    c.leftController = s.leftLoop.controller;
    c.rightController = s.rightLoop.controller;
    c.leftComputationDelayS = s.leftLoop.computationDelayS;
    c.rightComputationDelayS = s.rightLoop.computationDelayS;
    c.profiles = s.profiles;
    c.profiles.activeProfile() = wheelchair::activeProfileOf(s);
    ParamValues &v = c.values;
    const control::PidGains l = s.leftLoop.effectiveGains();
    const control::PidGains rg = s.rightLoop.effectiveGains();
    setParam(v, "wheel_radius_m", s.chair.geometry.wheelRadiusM);
    setParam(v, "track_width_m", s.chair.geometry.trackWidthM);
    setParam(v, "gear_ratio", s.chair.gearRatio);
    setParam(v, "left_kp", l.kp);
    setParam(v, "left_ki", l.ki);
    setParam(v, "left_kd", l.kd);
    setParam(v, "left_ts_s", s.leftLoop.samplingTimeS);
    setParam(v, "right_kp", rg.kp);
    setParam(v, "right_ki", rg.ki);
    setParam(v, "right_kd", rg.kd);
    setParam(v, "right_ts_s", s.rightLoop.samplingTimeS);
    setParam(v, "max_speed_m_s", s.chair.maxSpeedMS);
    setParam(v, "max_turn_rate_rad_s", s.chair.maxTurnRateRadS);
    setParam(v, "max_accel_m_s2", s.chair.maxAccelerationMS2);
    setParam(v, "max_ang_accel_rad_s2", s.chair.maxAngularAccelerationRadS2);
    setParam(v, "pwm_limit_v", s.chair.pwmLimitV);
    setParam(v, "cruise_speed_m_s", s.speeds.cruiseSpeedMS);
    setParam(v, "reverse_speed_m_s", s.speeds.reverseSpeedMS);
    setParam(v, "turn_rate_rad_s", s.speeds.turnRateRadS);
    setParam(v, "sp_full_scale", s.sipPuff.fullScale);
    setParam(v, "sp_threshold", s.sipPuff.threshold);
    setParam(v, "sp_hysteresis", s.sipPuff.hysteresis);
    setParam(v, "sp_short_ms", std::round(s.sipPuff.shortS * 1000.0));
    setParam(v, "sp_medium_ms", std::round(s.sipPuff.mediumS * 1000.0));
    setParam(v, "sp_long_ms", std::round(s.sipPuff.longS * 1000.0));
    setParam(v, "sp_tolerance_ms", std::round(s.sipPuff.toleranceS * 1000.0));
    setParam(v, "sp_min_gap_ms", std::round(s.sipPuff.minGapS * 1000.0));
    setProfileParams(v, c.profiles.activeProfile());
    return c;
}

wheelchair::ChairSetup chairSetupOf(const ChairConfig &c)
{
    wheelchair::ChairSetup s = wheelchair::defaultChairSetup();
    const ParamValues &v = c.values;
    s.name = c.name;
    s.chair.left = c.leftMotor;
    s.chair.right = c.rightMotor;
    s.leftLoop.controller = c.leftController;
    s.rightLoop.controller = c.rightController;
    s.leftLoop.computationDelayS = c.leftComputationDelayS;
    s.rightLoop.computationDelayS = c.rightComputationDelayS;
    s.chair.geometry.wheelRadiusM = paramValue(v, "wheel_radius_m");
    s.chair.geometry.trackWidthM = paramValue(v, "track_width_m");
    s.chair.gearRatio = paramValue(v, "gear_ratio");
    s.leftLoop.gains = {paramValue(v, "left_kp"), paramValue(v, "left_ki"), paramValue(v, "left_kd")};
    s.leftLoop.samplingTimeS = paramValue(v, "left_ts_s");
    s.rightLoop.gains = {paramValue(v, "right_kp"), paramValue(v, "right_ki"), paramValue(v, "right_kd")};
    s.rightLoop.samplingTimeS = paramValue(v, "right_ts_s");
    s.chair.maxSpeedMS = paramValue(v, "max_speed_m_s");
    s.chair.maxTurnRateRadS = paramValue(v, "max_turn_rate_rad_s");
    s.chair.maxAccelerationMS2 = paramValue(v, "max_accel_m_s2");
    s.chair.maxAngularAccelerationRadS2 = paramValue(v, "max_ang_accel_rad_s2");
    s.chair.pwmLimitV = paramValue(v, "pwm_limit_v");
    s.speeds.cruiseSpeedMS = paramValue(v, "cruise_speed_m_s");
    s.speeds.reverseSpeedMS = paramValue(v, "reverse_speed_m_s");
    s.speeds.turnRateRadS = paramValue(v, "turn_rate_rad_s");
    s.sipPuff = sipPuffParams(v);
    s.profiles = c.profiles;
    if (s.profiles.active >= 0 && s.profiles.active < int(s.profiles.profiles.size())) {
        s.profiles.activeProfile() = profileWithParams(s.profiles.activeProfile(), v); // what the set holds wins
        wheelchair::applyProfile(s, s.profiles.activeProfile());
    }
    return s;
}

ChairFileResult readChairFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        ChairFileResult r;
        r.error = tr("Cannot read the chair file %1: %2.").arg(path, f.errorString());
        return r;
    }
    return chairFromJson(f.readAll());
}

std::optional<QString> writeChairFile(const QString &path, const ChairConfig &c)
{
    QSaveFile f(path);
    const QByteArray bytes = chairToJson(c);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return tr("Cannot write the chair file %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

} // namespace rehab::io
