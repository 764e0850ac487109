// SPDX-License-Identifier: GPL-3.0-or-later
// Values as the PIC firmware reads them: 11-character "%.4e" with three exponent digits, 5- and 2-digit fields.
#pragma once

#include <QString>

#include <optional>

namespace rehab::eenm {

constexpr int FirmwareFloatWidth = 11;     ///< TS, Kp, Ki, Kd, Y
constexpr int FirmwareIncrementsWidth = 5; ///< N
constexpr int FirmwareT0conWidth = 2;      ///< T0CON code

/// "4.7605e-003"; 1 is written "1.0000e-000" as in the thesis. Null when the value does not fit 11 characters
/// (negative, NaN, infinite, or an exponent beyond three digits).
std::optional<QString> formatFirmwareFloat(double v);
/// The value the firmware's atof() will read back from the 11 characters (rounded to 5 significant digits).
std::optional<double> firmwareRoundTrip(double v);
/// "10000": zero-padded to 5 digits; null outside 0 .. 65535.
std::optional<QString> formatFirmwareIncrements(long n);

} // namespace rehab::eenm
