// SPDX-License-Identifier: GPL-3.0-or-later
// Stability margins of a digital loop: gain and phase margins, delay margin, sensitivity peak, bandwidth.
#pragma once

#include "core/control/transfer_function.h"

#include <optional>
#include <vector>

namespace rehab::control {

/// The margins of a discrete loop L(z) = N(z)/D(z) closed with unity negative feedback (the loop broken at the plant
/// input: L = C G). Every crossing is a root, on the unit circle, of a polynomial built from N and D, polished on
/// L(e^{jwTs}) itself: no frequency grid. Frequencies are in rad/s, within (0, pi/Ts].
struct StabilityMargins {
    bool stable = false;   ///< every closed-loop pole (root of N + D) strictly inside the unit circle
    int unstablePoles = 0; ///< closed-loop poles on or outside the unit circle

    /// Of all phase crossovers (phase -180 deg), the one whose gain margin is closest to 0 dB, as MATLAB's margin.
    std::optional<double> gainMargin; ///< 1/|L| there (ratio); nullopt when the phase never crosses -180 deg
    std::optional<double> gainMarginDb;
    std::optional<double> phaseCrossoverRadS;
    /// Of all gain crossovers (|L| = 1), the one with the smallest phase margin.
    std::optional<double> phaseMarginDeg; ///< 180 deg + arg L there, in (-180, 180]; nullopt when |L| never is 1
    std::optional<double> gainCrossoverRadS;
    /// PM [rad] / wc: the extra loop delay that makes the loop unstable at that crossover (nullopt when PM <= 0).
    std::optional<double> delayMarginS;

    double sensitivityPeak = 0.0; ///< Ms = max |1 / (1 + L)| over the frequencies
    double sensitivityPeakRadS = 0.0;
    double modulusMargin = 0.0; ///< 1 / Ms: the distance of the Nyquist curve to -1
    /// The lowest frequency where the closed loop L/(1+L) falls to its DC gain / sqrt(2) (MATLAB's bandwidth);
    /// nullopt when it never does below pi/Ts or the DC gain is zero.
    std::optional<double> bandwidthRadS;

    std::vector<double> gainCrossoversRadS;  ///< all of them, ascending
    std::vector<double> phaseCrossoversRadS; ///< all of them, ascending
};

/// The margins of `loop` (discrete; proper). Throws std::invalid_argument for a continuous or improper loop.
StabilityMargins discreteMargins(const TransferFunction &loop);

} // namespace rehab::control
