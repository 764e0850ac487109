// SPDX-License-Identifier: GPL-3.0-or-later
// A/D and D/A converter models: bits, range, code offset, rounding and what happens out of range.
#include "core/control/quantizer.h"

#include <algorithm>
#include <limits>

namespace rehab::control {

double applyRounding(double x, Rounding mode)
{
    switch (mode) {
    case Rounding::TowardZero: return std::trunc(x);
    case Rounding::Floor: return std::floor(x);
    case Rounding::Nearest: return std::round(x);
    }
    return x;
}

std::int64_t roundToCode(double scaled, Rounding mode)
{
    constexpr double limit = 4.0e18;
    if (!(scaled == scaled))
        return 0;
    const double r = applyRounding(std::clamp(scaled, -limit, limit), mode);
    return static_cast<std::int64_t>(r);
}

CodeResult fitCode(std::int64_t raw, const ConverterSpec &spec)
{
    CodeResult r;
    r.rawCode = raw;
    const std::int64_t count = spec.codeCount();
    if (raw >= 0 && raw < count) {
        r.code = raw;
        return r;
    }
    r.overflowed = true;
    if (spec.overflow == Overflow::Clamp)
        r.code = std::clamp<std::int64_t>(raw, 0, count - 1);
    else
        r.code = ((raw % count) + count) % count;
    return r;
}

CodeResult adcConvert(double volts, const ConverterSpec &spec)
{
    return fitCode(roundToCode((volts - spec.lowV) / spec.lsbV(), spec.rounding), spec);
}

} // namespace rehab::control
