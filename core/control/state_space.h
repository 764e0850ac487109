// SPDX-License-Identifier: GPL-3.0-or-later
// SISO state-space models: realisation of a transfer function and the way back.
#pragma once

#include "core/control/transfer_function.h"

#include <Eigen/Dense>

#include <optional>

namespace rehab::control {

struct StateSpace {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
    double d = 0.0;
    double samplingTimeS = 0.0; ///< 0 for continuous time

    int order() const { return static_cast<int>(a.rows()); }
};

/// Controllable canonical realisation; nullopt when the transfer function is improper or empty.
std::optional<StateSpace> realize(const TransferFunction &tf);

/// Transfer function of a SISO state-space model (den = poly(A), num = poly(A - BC) + (D - 1) poly(A)).
TransferFunction toTransferFunction(const StateSpace &ss);

} // namespace rehab::control
