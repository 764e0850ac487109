// SPDX-License-Identifier: GPL-3.0-or-later
// Schur stability of discrete-time polynomials: the Jury (Schur-Cohn) table and the bilinear map to the s-like w plane.
#include "core/control/jury.h"

#include <algorithm>
#include <cmath>

namespace rehab::control {

namespace {
constexpr double JuryRelTol = 1e-12;
}

JuryTable juryTable(const Polynomial &p)
{
    JuryTable t;
    if (p.degree() < 0)
        return t;
    std::vector<double> q = p.ascending();
    double scale = 0.0;
    for (double v : q)
        scale = std::max(scale, std::abs(v));
    for (double &v : q)
        v /= scale;
    t.rows.push_back(q);
    int row = 0;
    while (q.size() > 1) {
        const std::size_t m = q.size() - 1;
        const double a0 = q.front();
        const double am = q.back();
        if (!(std::abs(a0) < std::abs(am) * (1.0 - JuryRelTol))) {
            t.failedRow = row;
            return t;
        }
        std::vector<double> next(m);
        double biggest = 0.0;
        for (std::size_t j = 0; j < m; ++j) {
            const double x = am * q[j + 1];
            const double y = a0 * q[m - 1 - j];
            double v = x - y;
            if (std::abs(v) <= 1e-13 * (std::abs(x) + std::abs(y)))
                v = 0.0;
            next[j] = v;
            biggest = std::max(biggest, std::abs(v));
        }
        if (biggest == 0.0) {
            t.failedRow = row + 1;
            return t;
        }
        for (double &v : next)
            v /= biggest;
        q = std::move(next);
        t.rows.push_back(q);
        ++row;
    }
    t.schurStable = true;
    return t;
}

bool isSchurStable(const Polynomial &p)
{
    return p.degree() >= 0 && juryTable(p).schurStable;
}

Polynomial bilinearToW(const Polynomial &p, int degree)
{
    const Polynomial onePlus = Polynomial::fromAscending({1.0, 1.0});
    const Polynomial oneMinus = Polynomial::fromAscending({1.0, -1.0});
    // Powers of (1 + w) and (1 - w) up to degree.
    std::vector<Polynomial> plusPow{Polynomial::constant(1.0)}, minusPow{Polynomial::constant(1.0)};
    for (int i = 1; i <= degree; ++i) {
        plusPow.push_back(plusPow.back() * onePlus);
        minusPow.push_back(minusPow.back() * oneMinus);
    }
    Polynomial w;
    for (int i = 0; i <= p.degree() && i <= degree; ++i) {
        const double c = p.coefficient(i);
        if (c != 0.0)
            w = w + plusPow[static_cast<std::size_t>(i)] * minusPow[static_cast<std::size_t>(degree - i)] * c;
    }
    return w;
}

} // namespace rehab::control
