// SPDX-License-Identifier: GPL-3.0-or-later
// A/D and D/A converter models: bits, range, code offset, rounding and what happens out of range.
#pragma once

#include <cmath>
#include <cstdint>

namespace rehab::control {

enum class Rounding { TowardZero, Floor, Nearest };
enum class Overflow { Clamp, Wrap };

/// A converter of `bits` bits whose codes 0 .. 2^bits - 1 span lowV .. highV (code c <-> lowV + c * lsb).
/// The software side, as the firmware writes it, uses a code offset instead of lowV:
///  - A/D: value = (code - codeOffset) * lsb       (firmware: (code - 0x55) * 1.2 / 1024)
///  - D/A: code  = round(u * 2^bits / range) + codeOffset   (firmware: trunc(u * 1024 / 0.2) + 0x1FF)
struct ConverterSpec {
    bool enabled = false;
    int bits = 10;
    double lowV = 0.0;
    double highV = 1.0;
    int codeOffset = 0;
    Rounding rounding = Rounding::Floor;
    Overflow overflow = Overflow::Clamp;

    double rangeV() const { return highV - lowV; }
    double lsbV() const { return rangeV() / std::ldexp(1.0, bits); }
    std::int64_t codeCount() const { return std::int64_t{1} << bits; }
    /// The offset that makes (code - offset) * lsb equal lowV + code * lsb, rounded to a code.
    static int naturalOffset(double lowV, double highV, int bits)
    {
        return static_cast<int>(std::lround(-lowV / ((highV - lowV) / std::ldexp(1.0, bits))));
    }
};

struct CodeResult {
    std::int64_t code = 0;
    bool overflowed = false; ///< the raw code left 0 .. 2^bits - 1 and was wrapped or clamped
    std::int64_t rawCode = 0;
};

inline double applyRounding(double x, Rounding mode)
{
    switch (mode) {
    case Rounding::TowardZero: return std::trunc(x);
    case Rounding::Floor: return std::floor(x);
    case Rounding::Nearest: return std::round(x);
    }
    return x;
}

/// Rounds a scaled value to an integer code; beyond +/-4e18 it saturates there, NaN gives 0.
/// Exactly applyRounding() and a conversion, without the library calls: |clamped| < 2^63, so the conversion
/// truncates exactly, trunc(x) is a double (converting it back is exact), and x - trunc(x) is exact.
inline std::int64_t roundToCode(double scaled, Rounding mode)
{
    constexpr double Limit = 4.0e18;
    if (!(scaled == scaled))
        return 0;
    const double clamped = scaled < -Limit ? -Limit : (scaled > Limit ? Limit : scaled);
    const auto truncated = static_cast<std::int64_t>(clamped);
    switch (mode) {
    case Rounding::TowardZero: return truncated;
    case Rounding::Floor: return truncated - (clamped < static_cast<double>(truncated) ? 1 : 0);
    case Rounding::Nearest: {
        const double fraction = clamped - static_cast<double>(truncated); // halves go away from zero
        return truncated + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
    }
    }
    return truncated;
}

/// Brings an integer code into 0 .. codeCount - 1 as the overflow mode says (wrap keeps the low bits).
inline CodeResult fitCode(std::int64_t raw, std::int64_t codeCount, Overflow overflow)
{
    CodeResult r;
    r.rawCode = raw;
    if (raw >= 0 && raw < codeCount) {
        r.code = raw;
        return r;
    }
    r.overflowed = true;
    if (overflow == Overflow::Clamp)
        r.code = raw < 0 ? 0 : codeCount - 1;
    else
        r.code = raw & (codeCount - 1); // two's complement: the low `bits` bits, as the port pins see them
    return r;
}

inline CodeResult fitCode(std::int64_t raw, const ConverterSpec &spec)
{
    return fitCode(raw, spec.codeCount(), spec.overflow);
}

/// The A/D conversion done by the hardware: analog volts to a code.
inline CodeResult adcConvert(double volts, const ConverterSpec &spec)
{
    return fitCode(roundToCode((volts - spec.lowV) / spec.lsbV(), spec.rounding), spec);
}

/// The D/A output of a code, in volts.
inline double dacOutput(std::int64_t code, const ConverterSpec &spec)
{
    return spec.lowV + static_cast<double>(code) * spec.lsbV();
}

} // namespace rehab::control
