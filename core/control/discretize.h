// SPDX-License-Identifier: GPL-3.0-or-later
// Exact zero-order-hold discretization by the matrix exponential.
#pragma once

#include "core/control/state_space.h"

#include <optional>

namespace rehab::control {

/// Ad = e^{A Ts}, Bd = (integral_0^Ts e^{A t} dt) B, from the exponential of [[A B],[0 0]] Ts.
StateSpace c2dZoh(const StateSpace &continuous, double samplingTimeS);

/// ZOH equivalent of a continuous transfer function (as MATLAB's c2d(G, Ts, 'zoh')).
std::optional<TransferFunction> c2dZoh(const TransferFunction &continuous, double samplingTimeS);

} // namespace rehab::control
