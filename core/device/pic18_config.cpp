// SPDX-License-Identifier: GPL-3.0-or-later
// The seven configuration fields of the PIC18F4520 firmware (appendix F): widths, markers, defaults, formatting.
#include "core/device/pic18_config.h"

#include "core/i18n.h"
#include "core/eenm/firmware_format.h"
#include "core/eenm/pic_timer.h"

#include <QCoreApplication>
#include <QStringList>

#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace rehab::device {

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::device::Pic18Config", "rehab::device"}, s);
}

bool isFloatChar(char c)
{
    return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
}

/// What the firmware's float holds after atof() of the 11 characters: single precision, subnormals flushed to 0.
float firmwareFloat(const QByteArray &field)
{
    const float f = static_cast<float>(std::strtod(QByteArray(field).constData(), nullptr));
    return std::fpclassify(f) == FP_SUBNORMAL ? 0.0f : f;
}

float flushed(float f)
{
    return std::fpclassify(f) == FP_SUBNORMAL ? 0.0f : f;
}

/// %Ln with 5 significant digits: decimal commas in pt_BR, points in the command line (C locale).
QString num(const QString &text, double v)
{
    return text.arg(v, 0, 'g', 5);
}

/// "Kp = 3 is outside ... 0 .. 2. Nothing was sent." for one field.
QString outsideRange(Pic18Field f, double value, double lo, double hi, const QString &unit, const QString &what)
{
    QString s = tr("%1 = %L2 is outside %3: accepted %L4 .. %L5%6. Nothing was sent.").arg(fieldName(f));
    s = num(s, value).arg(what);
    return num(num(s, lo), hi).arg(unit.isEmpty() ? QString() : QLatin1Char(' ') + unit);
}

/// Finite and held by the PIC's float: 0 or FLT_MIN .. FLT_MAX in magnitude (1e300 and 1e-300 are not).
std::optional<QString> checkFloatRange(Pic18Field f, double v)
{
    const double a = std::abs(v);
    if (a == 0.0 || (a >= Pic18Limits::floatMin() && a <= Pic18Limits::floatMax()))
        return std::nullopt;
    const QString s = tr("%1 = %L2 cannot be held by the PIC's 32-bit float: accepted 0 or %L3 .. %L4 in magnitude. "
                         "Nothing was sent.")
                          .arg(fieldName(f));
    return num(num(num(s, v), Pic18Limits::floatMin()), Pic18Limits::floatMax());
}

/// A coefficient of the law as the firmware computes it (in its float) against the design's; null when within
/// Pic18Limits::LawRelTolerance.
std::optional<QString> checkLawCoefficient(Pic18Field f, double value, const QString &term, float held, double wanted,
                                           double lo, double hi)
{
    if (wanted == 0.0 || std::abs(double(held) - wanted) <= Pic18Limits::LawRelTolerance * std::abs(wanted))
        return std::nullopt;
    QString s = tr("%1 = %L2: the firmware computes %3 = %L4 in its 32-bit float instead of %L5 (more than %L6 % off), "
                   "another controller: accepted %1 = 0 or %L7 .. %L8. Nothing was sent.")
                    .arg(fieldName(f));
    s = num(s, value).arg(term);
    s = num(num(num(s, double(held)), wanted), Pic18Limits::LawRelTolerance * 100.0);
    return num(num(s, lo), hi);
}
} // namespace

double Pic18Limits::floatMin()
{
    return double(FLT_MIN);
}

double Pic18Limits::floatMax()
{
    return double(FLT_MAX);
}

double Pic18Limits::tsMinS(double clockMHz)
{
    return MinCyclesPerSample * 4.0 / (clockMHz * 1e6);
}

double Pic18Limits::tsMaxS(double clockMHz)
{
    return 65535.0 * 256.0 * 4.0 / (clockMHz * 1e6);
}

int fieldWidth(Pic18Field f)
{
    switch (f) {
    case Pic18Field::N:
        return eenm::FirmwareIncrementsWidth;
    case Pic18Field::T0con:
        return eenm::FirmwareT0conWidth;
    default:
        return eenm::FirmwareFloatWidth;
    }
}

QString fieldName(Pic18Field f)
{
    static const char *const names[] = {"TS", "Kp", "Ki", "Kd", "Y", "N", "T0CON"};
    return QLatin1String(names[static_cast<int>(f)]);
}

char fieldMarker(Pic18Field f)
{
    static const char markers[] = {'T', 'P', 'I', 'D', 'Y', 'N', '0'};
    return markers[static_cast<int>(f)];
}

int fieldEepromOffset(Pic18Field f)
{
    int offset = 1;
    for (Pic18Field g : Pic18Fields) {
        if (g == f)
            return offset;
        offset += fieldWidth(g) + 1;
    }
    return offset;
}

int fieldPushOffset(Pic18Field f)
{
    int offset = 0;
    for (Pic18Field g : Pic18Fields) {
        if (g == f)
            return offset;
        offset += fieldWidth(g);
    }
    return offset;
}

QByteArray Pic18Config::pushBytes() const
{
    QByteArray out;
    for (const QByteArray &f : fields)
        out += f;
    return out;
}

Pic18Config firmwareDefaults()
{
    Pic18Config c;
    c[Pic18Field::Ts] = "1.0000e-003";
    c[Pic18Field::Kp] = "6.3668e-003";
    c[Pic18Field::Ki] = "7.4033e-002";
    c[Pic18Field::Kd] = "3.2329e-004";
    c[Pic18Field::Y] = "1.0000e-000";
    c[Pic18Field::N] = "10000";
    c[Pic18Field::T0con] = "08";
    return c;
}

Pic18ConfigResult makePic18Config(const Pic18Values &v, double clockMHz)
{
    Pic18ConfigResult r;
    Pic18Config c;
    if (!(std::isfinite(clockMHz) && clockMHz > 0.0 && clockMHz <= Pic18DefaultClockMHz)) {
        r.error = num(num(tr("The clock %L1 MHz is outside what the PIC18F4520 runs at: accepted above 0 and up to %L2 "
                             "MHz. Nothing was sent."),
                          clockMHz),
                      Pic18DefaultClockMHz);
        return r;
    }
    const struct {
        Pic18Field field;
        double value;
    } floats[] = {{Pic18Field::Ts, v.tsS}, {Pic18Field::Kp, v.kp}, {Pic18Field::Ki, v.ki},
                  {Pic18Field::Kd, v.kd}, {Pic18Field::Y, v.setpoint}};
    for (const auto &f : floats) {
        const auto s = eenm::formatFirmwareFloat(f.value);
        if (!s) {
            r.error = std::isfinite(f.value) && f.value < 0.0
                          ? tr("%1 = %2 is negative: the firmware reads exactly 11 characters and a negative value "
                               "with 4 decimals needs 12. Nothing was sent; change the design so that %1 is not negative.")
                                .arg(fieldName(f.field))
                                .arg(f.value)
                          : tr("%1 = %2 cannot be written in the firmware's 11-character format. Nothing was sent.")
                                .arg(fieldName(f.field))
                                .arg(f.value);
            return r;
        }
        c[f.field] = s->toLatin1();
    }
    if (!(v.tsS > 0.0)) {
        r.error = tr("TS must be above 0 s. Nothing was sent.");
        return r;
    }
    for (const auto &f : floats) {
        if (auto e = checkFloatRange(f.field, f.value)) {
            r.error = *e;
            return r;
        }
    }
    const double tsMin = Pic18Limits::tsMinS(clockMHz), tsMax = Pic18Limits::tsMaxS(clockMHz);
    const struct {
        Pic18Field field;
        double value, lo, hi;
        QString unit, what;
    } ranges[] = {
        {Pic18Field::Ts, v.tsS, tsMin, tsMax, QStringLiteral("s"),
         num(tr("what Timer 0 gives at %L1 MHz with time for the control law"), clockMHz)},
        {Pic18Field::Kp, v.kp, 0.0, Pic18Limits::KpMax, QString(), tr("the range of the design")},
        {Pic18Field::Ki, v.ki, 0.0, Pic18Limits::KiMax, QStringLiteral("1/s"), tr("the range of the design")},
        {Pic18Field::Kd, v.kd, 0.0, Pic18Limits::KdMax, QStringLiteral("s"), tr("the range of the design")},
        {Pic18Field::Y, v.setpoint, 0.0, Pic18Limits::SetpointMax, QStringLiteral("V"), tr("the firmware's A/D range")},
    };
    for (const auto &g : ranges) {
        if (!(g.value >= g.lo && g.value <= g.hi)) {
            r.error = outsideRange(g.field, g.value, g.lo, g.hi, g.unit, g.what);
            return r;
        }
    }
    const auto n = eenm::formatFirmwareIncrements(v.increments);
    if (!n || v.increments < 1) {
        r.error = tr("N = %1 increments does not fit Timer 0 (1 .. 65535). Nothing was sent; choose another sampling "
                     "time or clock.")
                      .arg(v.increments);
        return r;
    }
    c[Pic18Field::N] = n->toLatin1();
    c[Pic18Field::T0con] = v.t0conCode.toLatin1();
    if (auto e = validatePic18Config(c)) {
        r.error = *e;
        return r;
    }
    // The law the firmware runs, in its float: P = Kp e, I += (Ki TS) e, D = (Kd / TS) (y(k-1) - y(k)).
    const float ts = firmwareFloat(c[Pic18Field::Ts]);
    const float kp = firmwareFloat(c[Pic18Field::Kp]);
    const float kiTs = flushed(firmwareFloat(c[Pic18Field::Ki]) * ts);
    const float kdOverTs = flushed(firmwareFloat(c[Pic18Field::Kd]) / ts);
    const double fmin = Pic18Limits::floatMin();
    if (auto e = checkLawCoefficient(Pic18Field::Ts, v.tsS, QStringLiteral("TS"), ts, v.tsS, tsMin, tsMax))
        r.error = *e;
    else if (auto e2 = checkLawCoefficient(Pic18Field::Kp, v.kp, QStringLiteral("Kp"), kp, v.kp, fmin, Pic18Limits::KpMax))
        r.error = *e2;
    else if (auto e3 = checkLawCoefficient(Pic18Field::Ki, v.ki, QStringLiteral("Ki TS"), kiTs, v.ki * v.tsS,
                                           std::max(fmin, fmin / v.tsS), Pic18Limits::KiMax))
        r.error = *e3;
    else if (auto e4 = checkLawCoefficient(Pic18Field::Kd, v.kd, QStringLiteral("Kd / TS"), kdOverTs, v.kd / v.tsS,
                                           std::max(fmin, fmin * v.tsS), Pic18Limits::KdMax))
        r.error = *e4;
    if (!r.error.isEmpty())
        return r;
    // N and T0CON must give TS at the clock, to one timer count: the law's TS is not measured, it is this number.
    const Pic18Parsed parsed = parsePic18Config(c);
    const double period = parsed.timerPeriodS(clockMHz);
    const int prescaler = (parsed.t0conDivisor & 0x08) ? 1 : (2 << (parsed.t0conDivisor & 0x07));
    const double count = prescaler * 4.0 / (clockMHz * 1e6);
    if (!(std::abs(period - parsed.tsS) <= count * (1.0 + 1e-9))) {
        const eenm::PicTimerResult t = eenm::picTimer0(parsed.tsS, clockMHz);
        const QString suggestion = t.config ? num(tr(" For TS = %L1 s use N = %2 and T0CON %3."), parsed.tsS)
                                                  .arg(t.config->increments)
                                                  .arg(t.config->t0conCode)
                                            : QString();
        QString s = tr("N = %1 with T0CON %2 gives a sampling period of %L3 s at %L4 MHz, but TS = %L5 s: accepted "
                       "within one timer count (%L6 s) of TS.%7 Nothing was sent.")
                        .arg(QString::fromLatin1(c[Pic18Field::N]), QString::fromLatin1(c[Pic18Field::T0con]));
        s = num(num(num(num(s, period), clockMHz), parsed.tsS), count);
        r.error = s.arg(suggestion);
        return r;
    }
    r.config = c;
    return r;
}

std::optional<QString> validatePic18Config(const Pic18Config &c)
{
    for (Pic18Field f : Pic18Fields) {
        const QByteArray &s = c[f];
        if (s.size() != fieldWidth(f))
            return tr("%1 must be exactly %2 characters (got \"%3\", %4). Nothing was sent.")
                .arg(fieldName(f))
                .arg(fieldWidth(f))
                .arg(QString::fromLatin1(s))
                .arg(s.size());
        for (char ch : s) {
            const bool ok = (f == Pic18Field::N || f == Pic18Field::T0con) ? (ch >= '0' && ch <= '9') : isFloatChar(ch);
            if (!ok)
                return tr("%1 = \"%2\" contains a character the firmware cannot read. Nothing was sent.")
                    .arg(fieldName(f), QString::fromLatin1(s));
        }
        if (f != Pic18Field::N && f != Pic18Field::T0con) {
            char *end = nullptr;
            const QByteArray z = s; // NUL-terminated copy
            const double v = std::strtod(z.constData(), &end);
            if (end != z.constData() + z.size() || !std::isfinite(v))
                return tr("%1 = \"%2\" is not a number the firmware can read. Nothing was sent.")
                    .arg(fieldName(f), QString::fromLatin1(s));
        }
    }
    const int code = c[Pic18Field::T0con].toInt();
    if (code < 0 || code > 8)
        return tr("T0CON code \"%1\" is not one of 00 .. 08. Nothing was sent.").arg(QString::fromLatin1(c[Pic18Field::T0con]));
    if (c[Pic18Field::N].toLong() < 1)
        return tr("N must be at least 1 increment. Nothing was sent.");
    return std::nullopt;
}

double Pic18Parsed::timerPeriodS(double clockMHz) const
{
    if (!(clockMHz > 0.0))
        return 0.0;
    const int prescaler = (t0conDivisor & 0x08) ? 1 : (2 << (t0conDivisor & 0x07));
    const long loaded = increments & 0xFFFF; // the firmware loads 65536 - N into the 16-bit timer
    const long counts = loaded == 0 ? 65536 : loaded;
    return double(counts) * 4.0 / (clockMHz * 1e6) * prescaler;
}

Pic18Parsed parsePic18Config(const Pic18Config &c)
{
    const auto f = [&c](Pic18Field field) { return std::atof(QByteArray(c[field]).constData()); };
    Pic18Parsed p;
    p.tsS = f(Pic18Field::Ts);
    p.kp = f(Pic18Field::Kp);
    p.ki = f(Pic18Field::Ki);
    p.kd = f(Pic18Field::Kd);
    p.setpoint = f(Pic18Field::Y);
    p.increments = std::atol(QByteArray(c[Pic18Field::N]).constData());
    p.t0conDivisor = std::atoi(QByteArray(c[Pic18Field::T0con]).constData());
    return p;
}

QString describeConfig(const Pic18Config &c)
{
    QStringList parts;
    for (Pic18Field f : Pic18Fields)
        parts << QStringLiteral("%1 = %2").arg(fieldName(f), QString::fromLatin1(c[f]));
    return parts.join(QStringLiteral(", "));
}

} // namespace rehab::device
