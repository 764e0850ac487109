// SPDX-License-Identifier: GPL-3.0-or-later
// Sizing the digital implementation: converter bits (thesis eqs. 2.7, 2.8) and the word length (section 4.2.1.1).
#include "core/eenm/sizing.h"

#include <cmath>
#include <limits>

namespace rehab::eenm {

namespace {
ConverterSizing size(double span, double precision)
{
    ConverterSizing s;
    s.precision = precision;
    s.exactBits = std::log2(span / precision);
    s.bits = std::isfinite(s.exactBits) ? static_cast<int>(std::ceil(s.exactBits - 1e-12)) : 0;
    return s;
}
} // namespace

ConverterSizing adcBitsNeeded(double lowV, double highV, double precision)
{
    ConverterSizing s = size(std::abs(highV - lowV), precision);
    s.rangeV = std::abs(highV - lowV);
    return s;
}

ConverterSizing dacBitsNeeded(double lowV, double highV, double plantDcGain, double precision)
{
    ConverterSizing s = size(std::abs(highV - lowV) * std::abs(plantDcGain), precision);
    s.rangeV = std::abs(highV - lowV);
    return s;
}

WordLength wordLengthNeeded(const control::PidGains &g, double ts, double integralAtRest)
{
    WordLength w;
    const std::pair<const char *, double> candidates[] = {
        {"Kp", std::abs(g.kp)}, {"Ki", std::abs(g.ki)}, {"Kd", std::abs(g.kd)}, {"Ki*Ts", std::abs(g.ki * ts)}};
    w.smallestValue = std::numeric_limits<double>::infinity();
    for (const auto &[name, v] : candidates) {
        if (v > 0.0 && v < w.smallestValue) {
            w.smallestValue = v;
            w.smallestName = QLatin1String(name);
        }
    }
    if (!std::isfinite(w.smallestValue)) {
        w.smallestValue = 0.0;
        return w;
    }
    w.exponent = std::log2(w.smallestValue);
    w.mantissaBits = std::max(0, static_cast<int>(std::ceil(-w.exponent - 1e-12)));
    w.totalBits = w.mantissaBits + 1;
    w.fitsFloat32 = w.mantissaBits <= 23;
    // A float32 sum I + Ki Ts e rounds back to I when |Ki Ts e| < ulp(I) / 2.
    const float rest = static_cast<float>(std::abs(integralAtRest));
    if (rest > 0.0f && g.ki != 0.0) {
        const double ulp = static_cast<double>(std::nextafter(rest, std::numeric_limits<float>::infinity()) - rest);
        w.integratorStallError = ulp / 2.0 / std::abs(g.ki * ts);
    }
    return w;
}

} // namespace rehab::eenm
