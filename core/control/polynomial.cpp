// SPDX-License-Identifier: GPL-3.0-or-later
// Real polynomials: arithmetic, evaluation, roots (companion matrix) and construction from roots.
#include "core/control/polynomial.h"

#include "core/control/eigenvalues.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace rehab::control {

Polynomial Polynomial::fromAscending(std::vector<double> ascending)
{
    Polynomial p;
    p.c_ = std::move(ascending);
    p.trim();
    return p;
}

Polynomial Polynomial::fromDescending(const std::vector<double> &descending)
{
    return fromAscending(std::vector<double>(descending.rbegin(), descending.rend()));
}

Polynomial Polynomial::fromRoots(const std::vector<std::complex<double>> &roots)
{
    std::vector<std::complex<double>> c{1.0};
    for (const auto &r : roots) {
        std::vector<std::complex<double>> next(c.size() + 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
            next[i + 1] += c[i];
            next[i] -= r * c[i];
        }
        c = std::move(next);
    }
    std::vector<double> real(c.size());
    std::transform(c.begin(), c.end(), real.begin(), [](auto v) { return v.real(); });
    return fromAscending(std::move(real));
}

double Polynomial::coefficient(int power) const
{
    if (power < 0 || power >= static_cast<int>(c_.size()))
        return 0.0;
    return c_[static_cast<std::size_t>(power)];
}

std::vector<double> Polynomial::descending() const
{
    return {c_.rbegin(), c_.rend()};
}

double Polynomial::evaluate(double x) const
{
    double acc = 0.0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it)
        acc = acc * x + *it;
    return acc;
}

std::complex<double> Polynomial::evaluate(std::complex<double> x) const
{
    std::complex<double> acc = 0.0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it)
        acc = acc * x + *it;
    return acc;
}

Polynomial Polynomial::derivative() const
{
    if (c_.size() <= 1)
        return {};
    std::vector<double> d(c_.size() - 1);
    for (std::size_t i = 1; i < c_.size(); ++i)
        d[i - 1] = c_[i] * static_cast<double>(i);
    return fromAscending(std::move(d));
}

std::vector<std::complex<double>> Polynomial::roots() const
{
    std::vector<std::complex<double>> result;
    // Zero roots first: trailing zero coefficients.
    std::size_t lowest = 0;
    while (lowest < c_.size() && c_[lowest] == 0.0)
        ++lowest;
    const int n = degree() - static_cast<int>(lowest);
    for (std::size_t i = 0; i < lowest && degree() > 0; ++i)
        result.emplace_back(0.0, 0.0);
    if (n <= 0)
        return result;
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    const double lead = c_.back();
    for (int j = 0; j < n; ++j)
        companion(0, j) = -c_[static_cast<std::size_t>(n - 1 - j) + lowest] / lead;
    for (int i = 1; i < n; ++i)
        companion(i, i - 1) = 1.0;
    const std::vector<std::complex<double>> ev = eigenvalues(companion);
    result.insert(result.end(), ev.begin(), ev.end());
    return result;
}

Polynomial Polynomial::monic() const
{
    if (c_.empty())
        return {};
    return *this * (1.0 / c_.back());
}

Polynomial Polynomial::chopped(double relativeTolerance) const
{
    double biggest = 0.0;
    for (double v : c_)
        biggest = std::max(biggest, std::abs(v));
    std::vector<double> c = c_;
    for (double &v : c)
        if (std::abs(v) <= relativeTolerance * biggest)
            v = 0.0;
    return fromAscending(std::move(c));
}

Polynomial Polynomial::operator+(const Polynomial &o) const
{
    std::vector<double> c(std::max(c_.size(), o.c_.size()), 0.0);
    for (std::size_t i = 0; i < c_.size(); ++i)
        c[i] += c_[i];
    for (std::size_t i = 0; i < o.c_.size(); ++i)
        c[i] += o.c_[i];
    return fromAscending(std::move(c));
}

Polynomial Polynomial::operator-(const Polynomial &o) const
{
    return *this + o * -1.0;
}

Polynomial Polynomial::operator*(const Polynomial &o) const
{
    if (c_.empty() || o.c_.empty())
        return {};
    std::vector<double> c(c_.size() + o.c_.size() - 1, 0.0);
    for (std::size_t i = 0; i < c_.size(); ++i)
        for (std::size_t j = 0; j < o.c_.size(); ++j)
            c[i + j] += c_[i] * o.c_[j];
    return fromAscending(std::move(c));
}

Polynomial Polynomial::operator*(double k) const
{
    std::vector<double> c = c_;
    for (double &v : c)
        v *= k;
    return fromAscending(std::move(c));
}

Polynomial::Division Polynomial::divide(const Polynomial &divisor) const
{
    Division d;
    if (divisor.isZero())
        return d;
    std::vector<double> rem = c_;
    const int dn = divisor.degree();
    const int qn = degree() - dn;
    if (qn < 0) {
        d.remainder = *this;
        return d;
    }
    std::vector<double> q(static_cast<std::size_t>(qn) + 1, 0.0);
    for (int k = qn; k >= 0; --k) {
        const double coef = rem[static_cast<std::size_t>(k + dn)] / divisor.leading();
        q[static_cast<std::size_t>(k)] = coef;
        for (int j = 0; j <= dn; ++j)
            rem[static_cast<std::size_t>(k + j)] -= coef * divisor.coefficient(j);
    }
    rem.resize(static_cast<std::size_t>(std::max(dn, 0)));
    d.quotient = fromAscending(std::move(q));
    d.remainder = fromAscending(std::move(rem));
    return d;
}

void Polynomial::trim()
{
    while (!c_.empty() && c_.back() == 0.0)
        c_.pop_back();
}

} // namespace rehab::control
