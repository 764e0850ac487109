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

double applyRounding(double x, Rounding mode);

/// Brings an integer code into 0 .. 2^bits - 1 as the spec's overflow mode says.
CodeResult fitCode(std::int64_t raw, const ConverterSpec &spec);

/// The A/D conversion done by the hardware: analog volts to a code.
CodeResult adcConvert(double volts, const ConverterSpec &spec);

/// The D/A output of a code, in volts.
inline double dacOutput(std::int64_t code, const ConverterSpec &spec)
{
    return spec.lowV + static_cast<double>(code) * spec.lsbV();
}

/// Rounds a scaled value to an integer code; a value beyond the int64 range saturates (and is reported).
std::int64_t roundToCode(double scaled, Rounding mode);

} // namespace rehab::control
