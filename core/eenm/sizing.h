// SPDX-License-Identifier: GPL-3.0-or-later
// Sizing the digital implementation: converter bits (thesis eqs. 2.7, 2.8) and the word length (section 4.2.1.1).
#pragma once

#include "core/control/loop_simulator.h"

#include <QString>

namespace rehab::eenm {

struct ConverterSizing {
    double rangeV = 0.0;
    double precision = 0.0; ///< the output precision wanted, in the plant output's units
    double exactBits = 0.0; ///< log2(range [* gain] / precision)
    int bits = 0;           ///< ceil of exactBits
};

/// eq. 2.7: bits = log2(range / precision).
ConverterSizing adcBitsNeeded(double lowV, double highV, double precision);
/// eq. 2.8: bits = log2(range * dcGain / precision): the D/A step is amplified by the plant's static gain.
ConverterSizing dacBitsNeeded(double lowV, double highV, double plantDcGain, double precision);

struct WordLength {
    double smallestValue = 0.0; ///< the smallest of |Kp|, |Ki|, |Kd| and the integral correction Ki Ts
    QString smallestName;       ///< "Kp", "Ki", "Kd" or "Ki*Ts"
    double exponent = 0.0;      ///< log2(smallest): the value is 2^exponent
    int mantissaBits = 0;       ///< ceil(-log2(smallest))
    int totalBits = 0;          ///< mantissa bits plus a sign bit
    bool fitsFloat32 = true;    ///< within the 23-bit mantissa (24 with the hidden bit) of IEEE single precision
    double integratorStallError = 0.0; ///< float32: |e| below this no longer moves the settled integrator
};

/// Word length for the gains and the integral correction; integralAtRest is the integrator value at steady
/// state (setpoint / plant DC gain), used for the float32 stall estimate.
WordLength wordLengthNeeded(const control::PidGains &g, double samplingTimeS, double integralAtRest);

} // namespace rehab::eenm
