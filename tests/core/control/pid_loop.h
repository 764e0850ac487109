// SPDX-License-Identifier: GPL-3.0-or-later
// The margin and frequency-response tests' loop: the firmware's PID law in series with a discrete plant.
#pragma once

#include "core/control/transfer_function.h"

#include <numbers>

namespace rehab::test {

inline constexpr double Pi = std::numbers::pi;

/// L(z) = C(z) G(z) with the firmware's PID law Kp + Ki Ts / (1 - z^-1) + (Kd / Ts)(1 - z^-1).
inline control::TransferFunction pidLoop(const control::TransferFunction &plant, double kp, double ki, double kd)
{
    using control::Polynomial;
    const double ts = plant.samplingTimeS;
    const auto c = control::TransferFunction::discrete(
        Polynomial::fromDescending({kp + ki * ts + kd / ts, -(kp + 2.0 * kd / ts), kd / ts}),
        Polynomial::fromDescending({1.0, -1.0, 0.0}), ts);
    return c.series(plant);
}

} // namespace rehab::test
