// SPDX-License-Identifier: GPL-3.0-or-later
// The seven configuration fields of the PIC18F4520 firmware (appendix F): widths, markers, defaults, formatting.
#include "core/device/pic18_config.h"

#include "core/i18n.h"
#include "core/eenm/firmware_format.h"

#include <QCoreApplication>
#include <QStringList>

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
} // namespace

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

Pic18ConfigResult makePic18Config(const Pic18Values &v)
{
    Pic18ConfigResult r;
    Pic18Config c;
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
