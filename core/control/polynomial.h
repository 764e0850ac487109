// SPDX-License-Identifier: GPL-3.0-or-later
// Real polynomials: arithmetic, evaluation, roots (companion matrix) and construction from roots.
#pragma once

#include <complex>
#include <initializer_list>
#include <vector>

namespace rehab::control {

/// A real polynomial. Coefficients are kept in ascending powers (c[0] is the constant term);
/// the constructors from descending coefficients match MATLAB/Octave/SciPy conventions.
class Polynomial {
public:
    Polynomial() = default;
    /// Ascending coefficients: {c0, c1, c2, ...}.
    static Polynomial fromAscending(std::vector<double> ascending);
    /// Descending coefficients, as written on paper and in MATLAB: {cn, ..., c1, c0}.
    static Polynomial fromDescending(const std::vector<double> &descending);
    static Polynomial constant(double c) { return fromAscending({c}); }
    /// The monic polynomial with the given roots; complex roots must come in conjugate pairs.
    static Polynomial fromRoots(const std::vector<std::complex<double>> &roots);

    /// Degree of the polynomial; -1 for the zero polynomial.
    int degree() const { return static_cast<int>(c_.size()) - 1; }
    bool isZero() const { return c_.empty(); }
    /// Coefficient of s^power (0 when outside the stored range).
    double coefficient(int power) const;
    double leading() const { return c_.empty() ? 0.0 : c_.back(); }
    const std::vector<double> &ascending() const { return c_; }
    std::vector<double> descending() const;

    double evaluate(double x) const;
    std::complex<double> evaluate(std::complex<double> x) const;
    Polynomial derivative() const;
    /// Roots by the eigenvalues of the companion matrix (as MATLAB's roots()).
    std::vector<std::complex<double>> roots() const;
    /// The polynomial with every coefficient divided by the leading one.
    Polynomial monic() const;
    /// Coefficients whose magnitude is below tol * max|c| set to zero, then trimmed.
    Polynomial chopped(double relativeTolerance) const;

    Polynomial operator+(const Polynomial &o) const;
    Polynomial operator-(const Polynomial &o) const;
    Polynomial operator*(const Polynomial &o) const;
    Polynomial operator*(double k) const;
    Polynomial operator-() const { return *this * -1.0; }
    bool operator==(const Polynomial &o) const = default;

    /// Euclidean division: *this = q * divisor + r, deg r < deg divisor.
    struct Division;
    Division divide(const Polynomial &divisor) const;

private:
    void trim();
    std::vector<double> c_; // ascending, no trailing zeros
};

struct Polynomial::Division {
    Polynomial quotient;
    Polynomial remainder;
};

inline Polynomial operator*(double k, const Polynomial &p) { return p * k; }

} // namespace rehab::control
