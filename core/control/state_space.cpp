// SPDX-License-Identifier: GPL-3.0-or-later
// SISO state-space models: realisation of a transfer function and the way back.
#include "core/control/state_space.h"

#include "core/control/eigenvalues.h"

namespace rehab::control {

std::optional<StateSpace> realize(const TransferFunction &tf)
{
    if (tf.den.isZero() || !tf.isProper())
        return std::nullopt;
    const TransferFunction m = tf.normalized();
    const int n = m.den.degree();
    StateSpace ss;
    ss.samplingTimeS = tf.samplingTimeS;
    ss.a = Eigen::MatrixXd::Zero(n, n);
    ss.b = Eigen::VectorXd::Zero(n);
    ss.c = Eigen::RowVectorXd::Zero(n);
    ss.d = m.num.coefficient(n);
    // x1' = -a_{n-1} x1 - ... - a0 xn + u ; x_{i+1}' = x_i  (MATLAB's tf2ss form)
    for (int j = 0; j < n; ++j)
        ss.a(0, j) = -m.den.coefficient(n - 1 - j);
    for (int i = 1; i < n; ++i)
        ss.a(i, i - 1) = 1.0;
    if (n > 0)
        ss.b(0) = 1.0;
    for (int j = 0; j < n; ++j)
        ss.c(j) = m.num.coefficient(n - 1 - j) - ss.d * m.den.coefficient(n - 1 - j);
    return ss;
}

namespace {
Polynomial characteristicPolynomial(const Eigen::MatrixXd &a)
{
    if (a.rows() == 0)
        return Polynomial::constant(1.0);
    return Polynomial::fromRoots(eigenvalues(a));
}
} // namespace

TransferFunction toTransferFunction(const StateSpace &ss)
{
    const Polynomial den = characteristicPolynomial(ss.a);
    const Polynomial num = characteristicPolynomial(ss.a - ss.b * ss.c) + den * (ss.d - 1.0);
    return {num, den, ss.samplingTimeS};
}

} // namespace rehab::control
