// SPDX-License-Identifier: GPL-3.0-or-later
// Timer 0 of the PIC18F4520 (thesis appendix E): increments, prescaler, T0CON code, the period really obtained.
#pragma once

#include <QString>

#include <optional>

namespace rehab::eenm {

struct PicTimerConfig {
    long increments = 0;   ///< N loaded as 65536 - N; the firmware's 5-character field
    int prescaler = 1;     ///< 1 (no prescaler) or 2 .. 256
    QString t0conCode;     ///< "08" without prescaler, "00" .. "07" for 2 .. 256; firmware writes 0x80 + code
    double actualTsS = 0.0;
    bool matchesRequest = true; ///< actualTsS equals the requested Ts (to 1e-9 relative)
    QString warning;       ///< set when the period differs from the request
};

struct PicTimerResult {
    std::optional<PicTimerConfig> config;
    QString error; ///< no setting reaches the period
};

/// N = Ts f / 4; N < 65536: 16-bit mode without prescaler; otherwise prescaler 2^ceil(log2(N/65536)) up to 256.
PicTimerResult picTimer0(double samplingTimeS, double clockMHz);

} // namespace rehab::eenm
