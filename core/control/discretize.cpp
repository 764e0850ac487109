// SPDX-License-Identifier: GPL-3.0-or-later
// Exact zero-order-hold discretization by the matrix exponential.
#include "core/control/discretize.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>

namespace rehab::control {

StateSpace c2dZoh(const StateSpace &continuous, double samplingTimeS)
{
    const int n = continuous.order();
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
    m.topLeftCorner(n, n) = continuous.a * samplingTimeS;
    m.topRightCorner(n, 1) = continuous.b * samplingTimeS;
    const Eigen::MatrixXd e = m.exp();
    StateSpace d;
    d.a = e.topLeftCorner(n, n);
    d.b = e.topRightCorner(n, 1);
    d.c = continuous.c;
    d.d = continuous.d;
    d.samplingTimeS = samplingTimeS;
    return d;
}

std::optional<TransferFunction> c2dZoh(const TransferFunction &continuous, double samplingTimeS)
{
    const auto ss = realize(continuous);
    if (!ss || samplingTimeS <= 0.0)
        return std::nullopt;
    TransferFunction d = toTransferFunction(c2dZoh(*ss, samplingTimeS));
    // Round-off leaves tiny leading numerator terms where the exact result has none.
    const double scale = std::max(1.0, std::abs(d.num.coefficient(d.den.degree())));
    if (continuous.isStrictlyProper() && std::abs(d.num.coefficient(d.den.degree())) < 1e-13 * scale) {
        std::vector<double> c = d.num.ascending();
        if (static_cast<int>(c.size()) > d.den.degree())
            c.resize(static_cast<std::size_t>(d.den.degree()));
        d.num = Polynomial::fromAscending(std::move(c));
    }
    return d;
}

} // namespace rehab::control
