// SPDX-License-Identifier: GPL-3.0-or-later
// Timer 0 of the PIC18F4520 (thesis appendix E): increments, prescaler, T0CON code, the period really obtained.
#include "core/eenm/pic_timer.h"

#include <QCoreApplication>

#include <cmath>

namespace rehab::eenm {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}
constexpr double TimerRange = 65536.0;
constexpr int MaxPrescaler = 256;
} // namespace

PicTimerResult picTimer0(double ts, double clockMHz)
{
    if (!std::isfinite(clockMHz) || clockMHz <= 0.0 || clockMHz > 1000.0)
        return {std::nullopt, tr("The clock must be above 0 and at most 1000 MHz (got %1).").arg(clockMHz)};
    if (!std::isfinite(ts) || ts <= 0.0)
        return {std::nullopt, tr("Ts must be a positive number of seconds (got %1).").arg(ts)};
    const double instructionHz = clockMHz * 1e6 / 4.0; // one timer increment per instruction cycle
    double n = ts * instructionHz;
    // Values like 1e-3 * 40e6 / 4 land a hair off an integer; do not let that cost an increment.
    if (std::abs(n - std::round(n)) < 1e-9 * std::max(1.0, n))
        n = std::round(n);
    PicTimerConfig c;
    if (n < TimerRange) {
        c.prescaler = 1;
        c.t0conCode = QStringLiteral("08");
    } else {
        const double ratio = n / TimerRange;
        if (ratio > MaxPrescaler)
            return {std::nullopt,
                    tr("Ts = %1 s is too long for Timer 0 at %2 MHz: even the 1:256 prescaler reaches only %3 s. "
                       "Use a shorter Ts or a slower clock.")
                        .arg(ts)
                        .arg(clockMHz)
                        .arg(TimerRange * MaxPrescaler / instructionHz)};
        const int exponent = static_cast<int>(std::ceil(std::log2(ratio)));
        c.prescaler = 1 << exponent;
        c.t0conCode = QStringLiteral("%1").arg(exponent - 1, 2, 10, QLatin1Char('0'));
    }
    c.increments = static_cast<long>(std::floor(n / c.prescaler));
    if (c.increments < 1)
        return {std::nullopt,
                tr("Ts = %1 s is shorter than one Timer 0 increment at %2 MHz (%3 s).")
                    .arg(ts)
                    .arg(clockMHz)
                    .arg(1.0 / instructionHz)};
    c.actualTsS = static_cast<double>(c.increments) * c.prescaler / instructionHz;
    c.matchesRequest = std::abs(c.actualTsS - ts) <= 1e-9 * ts;
    if (!c.matchesRequest)
        c.warning = tr("Timer 0 cannot make exactly Ts = %1 s at %2 MHz: it will sample every %3 s (%4 % off). "
                       "The controller still computes with Ts = %1 s; choose a Ts that is a whole number of "
                       "%5 s steps to remove the mismatch.")
                        .arg(ts)
                        .arg(clockMHz)
                        .arg(c.actualTsS, 0, 'g', 8)
                        .arg((c.actualTsS - ts) / ts * 100.0, 0, 'g', 3)
                        .arg(c.prescaler / instructionHz, 0, 'g', 6);
    return {c, {}};
}

} // namespace rehab::eenm
