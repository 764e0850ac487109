// SPDX-License-Identifier: GPL-3.0-or-later
// Routh-Hurwitz: the numeric Routh table (with its special cases) and the exact set of stabilizing gains k of d(s) + k n(s).
#pragma once

#include "core/control/polynomial.h"

#include <QString>

#include <limits>
#include <vector>

namespace rehab::control {

/// An open interval (lo, hi) of a gain; lo = -infinity or hi = +infinity for an unbounded end.
struct GainInterval {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool contains(double k) const { return k > lo && k < hi; }
    bool operator==(const GainInterval &o) const = default;
};

/// A union of disjoint open intervals in increasing order (possibly empty).
struct GainSet {
    std::vector<GainInterval> intervals;
    bool empty() const { return intervals.empty(); }
    bool contains(double k) const;
};

/// The Routh table of a real polynomial evaluated numerically, with the textbook special cases:
/// a zero first element in a row that is not all zero is replaced by a small positive epsilon
/// (limit epsilon -> 0+), and a row of zeros is replaced by the derivative of the auxiliary
/// polynomial formed from the row above (its roots are symmetric about the origin).
struct RouthTable {
    /// rows[i] holds the coefficients of the row of s^(n-i) (left to right).
    std::vector<std::vector<double>> rows;
    std::vector<double> firstColumn;
    int degree = 0;
    int rightHalfPlaneRoots = 0;   ///< sign changes in the first column
    int imaginaryAxisRoots = 0;    ///< roots of the auxiliary polynomials on the imaginary axis (origin included)
    bool epsilonUsed = false;      ///< a zero appeared in the first column of a non-zero row
    bool rowOfZerosFound = false;  ///< an all-zero row appeared (symmetric roots)
    std::vector<Polynomial> auxiliaryPolynomials;
    bool hurwitz = false;          ///< all roots strictly in the left half-plane
};

RouthTable routhTable(const Polynomial &p);

/// Fast yes/no Hurwitz test by the Routh table: a zero (within relative rounding) in the
/// first column, a missing or sign-changing coefficient, or degree < 1 with no root give the
/// obvious answers. Degree 0 (a non-zero constant) counts as stable (no roots).
bool isHurwitz(const Polynomial &p);

/// The characteristic polynomial p(s, k) = a(s) + k b(s), affine in the gain k.
struct AffineFamily {
    Polynomial a;
    Polynomial b;
    Polynomial at(double k) const { return a + b * k; }
    int degree() const { return std::max(a.degree(), b.degree()); }
};

/// Result of the exact gain analysis.
struct StableGainResult {
    GainSet stable;
    /// The real k where stability may change: roots of the leading and constant coefficients of
    /// p(s, k) and of the Hurwitz determinants Delta_i(k) (the numerators and denominators of the
    /// Routh first column, which is a_n(k), Delta_1/Delta_0, Delta_2/Delta_1, ..., Delta_n/Delta_{n-1}).
    std::vector<double> boundaries;
    /// Delta_0 = 1, Delta_1(k) .. Delta_n(k) as polynomials in k.
    std::vector<Polynomial> hurwitzDeterminants;
    Polynomial leadingCoefficient;  ///< a_n(k)
    QString error;                  ///< set when the family is empty (p(s, k) = 0 for every k)
};

/// The exact set of k for which every root of a(s) + k b(s) lies strictly in the left half-plane.
/// A k where the degree drops (a root escapes through infinity: the loop is not well posed) is
/// counted as unstable. Every boundary is a root of one of the polynomials listed above; each open
/// interval between consecutive boundaries is decided by a Routh test at an interior point, and each
/// boundary point on its own. Stable intervals are open at their ends.
StableGainResult stableGainSet(const AffineFamily &family);

/// The Routh first column of a(s) + k b(s) as polynomials/rational functions of k, entry i being
/// numerators[i] / denominators[i].
struct RouthFirstColumnInGain {
    std::vector<Polynomial> numerators;
    std::vector<Polynomial> denominators;
};
RouthFirstColumnInGain routhFirstColumnInGain(const AffineFamily &family);

/// Hurwitz determinant Delta_i (leading principal minor of order i of the Hurwitz matrix) of p.
double hurwitzDeterminant(const Polynomial &p, int order);

} // namespace rehab::control
