// SPDX-License-Identifier: GPL-3.0-or-later
// Schur stability of discrete-time polynomials: the Jury (Schur-Cohn) table and the bilinear map to the s-like w plane.
#pragma once

#include "core/control/polynomial.h"

#include <vector>

namespace rehab::control {

/// The Jury table in its Schur-Cohn reduced form: rows[0] are the coefficients of p (ascending),
/// each next row the reduction p_{m-1}(z) = (a_m p_m(z) - a_0 p_m*(z)) / z. p is Schur stable
/// (every root strictly inside the unit circle) if and only if |a_0| < |a_m| in every row.
struct JuryTable {
    std::vector<std::vector<double>> rows;
    bool schurStable = false;
    int failedRow = -1; ///< the first row where |a_0| >= |a_m| (within rounding), -1 when stable
};

JuryTable juryTable(const Polynomial &p);
bool isSchurStable(const Polynomial &p);

/// The bilinear map z = (1 + w) / (1 - w): returns (1 - w)^degree p((1 + w) / (1 - w)).
/// |z| < 1 maps onto Re w < 0, so p is Schur stable if and only if the result has degree `degree`
/// and is Hurwitz. `degree` must be at least p.degree().
Polynomial bilinearToW(const Polynomial &p, int degree);

} // namespace rehab::control
