// SPDX-License-Identifier: GPL-3.0-or-later
// SISO transfer functions, continuous (s) or discrete (z), with poles, zeros, DC gain and interconnections.
#pragma once

#include "core/control/polynomial.h"

#include <complex>
#include <vector>

namespace rehab::control {

struct TransferFunction {
    Polynomial num;
    Polynomial den;
    double samplingTimeS = 0.0; ///< 0 for a continuous-time system

    static TransferFunction continuous(Polynomial n, Polynomial d) { return {std::move(n), std::move(d), 0.0}; }
    static TransferFunction discrete(Polynomial n, Polynomial d, double ts) { return {std::move(n), std::move(d), ts}; }

    bool isDiscrete() const { return samplingTimeS > 0.0; }
    bool isProper() const { return num.degree() <= den.degree(); }
    bool isStrictlyProper() const { return num.degree() < den.degree(); }
    std::vector<std::complex<double>> poles() const { return den.roots(); }
    std::vector<std::complex<double>> zeros() const { return num.roots(); }
    std::complex<double> evaluate(std::complex<double> x) const { return num.evaluate(x) / den.evaluate(x); }
    /// Gain at s = 0 (continuous) or z = 1 (discrete); +/-infinity when a pole sits there.
    double dcGain() const;
    /// Numerator and denominator scaled so that the denominator is monic.
    TransferFunction normalized() const;

    TransferFunction series(const TransferFunction &other) const;
    /// Closed loop with unity negative feedback: L / (1 + L).
    TransferFunction unityFeedback() const;
};

} // namespace rehab::control
