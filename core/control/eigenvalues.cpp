// SPDX-License-Identifier: GPL-3.0-or-later
// The eigenvalues of a real square matrix: the one place that instantiates Eigen's EigenSolver.
#include "core/control/eigenvalues.h"

#include <Eigen/Eigenvalues>

namespace rehab::control {

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd &a)
{
    if (a.rows() == 0)
        return {};
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
    return {solver.eigenvalues().begin(), solver.eigenvalues().end()};
}

} // namespace rehab::control
