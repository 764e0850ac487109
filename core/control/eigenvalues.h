// SPDX-License-Identifier: GPL-3.0-or-later
// The eigenvalues of a real square matrix: the one place that instantiates Eigen's EigenSolver.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace rehab::control {

/// The eigenvalues of the real square matrix a (Eigen's EigenSolver, no eigenvectors), in the solver's order; empty
/// for an empty matrix. EigenSolver is costly to compile (about 9 s of CPU per file under the sanitizers); every
/// caller goes through this function so that one translation unit instantiates it.
std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd &a);

} // namespace rehab::control
