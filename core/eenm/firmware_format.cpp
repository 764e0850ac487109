// SPDX-License-Identifier: GPL-3.0-or-later
// Values as the PIC firmware reads them: 11-character "%.4e" with three exponent digits, 5- and 2-digit fields.
#include "core/eenm/firmware_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rehab::eenm {

std::optional<QString> formatFirmwareFloat(double v)
{
    if (!std::isfinite(v) || v < 0.0 || std::signbit(v))
        return std::nullopt;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4e", v); // d.dddde[+-]XX with at least two exponent digits
    const char *e = std::strchr(buf, 'e');
    if (!e)
        return std::nullopt;
    const int exponent = std::atoi(e + 1);
    if (exponent < -999 || exponent > 999)
        return std::nullopt;
    char out[32];
    std::snprintf(out, sizeof out, "%.*se%c%03d", static_cast<int>(e - buf), buf, exponent > 0 ? '+' : '-',
                  std::abs(exponent));
    const QString s = QString::fromLatin1(out);
    if (s.size() != FirmwareFloatWidth)
        return std::nullopt;
    return s;
}

std::optional<double> firmwareRoundTrip(double v)
{
    const auto s = formatFirmwareFloat(v);
    if (!s)
        return std::nullopt;
    return std::strtod(s->toLatin1().constData(), nullptr);
}

std::optional<QString> formatFirmwareIncrements(long n)
{
    if (n < 0 || n > 65535)
        return std::nullopt;
    return QStringLiteral("%1").arg(n, FirmwareIncrementsWidth, 10, QLatin1Char('0'));
}

} // namespace rehab::eenm
