// SPDX-License-Identifier: GPL-3.0-or-later
// Routh-Hurwitz: the numeric Routh table (with its special cases) and the exact set of stabilizing gains k of d(s) + k n(s).
#include "core/control/routh.h"

#include <QCoreApplication>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rehab::control {

namespace {
constexpr double EntryRelTol = 1e-11;   ///< a computed entry this small relative to its terms is a zero
constexpr double CoefRelTol = 1e-12;    ///< a gain-dependent coefficient this small relative to its terms is zero
constexpr double EpsilonReplacement = 1e-9; ///< epsilon of the zero-in-first-column rule (on the normalized table)
constexpr double RootImagTol = 1e-6;    ///< accept a root of a boundary polynomial as real below this (relative)
constexpr double ClusterRelTol = 1e-7;  ///< boundaries closer than this (relative) are one boundary (the median)

QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::control", text);
}

int signOf(double v)
{
    return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

/// One new Routh entry r0[j+1] - (r0[0]/r1[0]) r1[j+1], set to zero when it is rounding noise.
double routhEntry(const std::vector<double> &r0, const std::vector<double> &r1, std::size_t j)
{
    const double a = j + 1 < r0.size() ? r0[j + 1] : 0.0;
    const double b = j + 1 < r1.size() ? r1[j + 1] : 0.0;
    const double t = (r0[0] / r1[0]) * b;
    const double v = a - t;
    if (std::abs(v) <= EntryRelTol * (std::abs(a) + std::abs(t)))
        return 0.0;
    return v;
}

double maxAbs(const std::vector<double> &v)
{
    double m = 0.0;
    for (double x : v)
        m = std::max(m, std::abs(x));
    return m;
}

/// Hurwitz leading principal minor of order `order` for descending coefficients c[0] = a_n .. c[n] = a_0.
long double hurwitzMinor(const std::vector<double> &descending, int order)
{
    const int n = static_cast<int>(descending.size()) - 1;
    if (order <= 0)
        return 1.0L;
    auto coef = [&](int power) -> long double {
        return (power < 0 || power > n) ? 0.0L : static_cast<long double>(descending[static_cast<std::size_t>(n - power)]);
    };
    std::vector<long double> m(static_cast<std::size_t>(order * order));
    for (int i = 0; i < order; ++i)
        for (int j = 0; j < order; ++j)
            // 1-based: H(i, j) = a_{n - 2j + i}
            m[static_cast<std::size_t>(i * order + j)] = coef(n - 2 * (j + 1) + (i + 1));
    long double det = 1.0L;
    for (int col = 0; col < order; ++col) {
        int piv = col;
        for (int r = col + 1; r < order; ++r)
            if (std::abs(m[static_cast<std::size_t>(r * order + col)]) > std::abs(m[static_cast<std::size_t>(piv * order + col)]))
                piv = r;
        const long double pv = m[static_cast<std::size_t>(piv * order + col)];
        if (pv == 0.0L)
            return 0.0L;
        if (piv != col) {
            for (int j = 0; j < order; ++j)
                std::swap(m[static_cast<std::size_t>(piv * order + j)], m[static_cast<std::size_t>(col * order + j)]);
            det = -det;
        }
        det *= pv;
        for (int r = col + 1; r < order; ++r) {
            const long double f = m[static_cast<std::size_t>(r * order + col)] / pv;
            if (f == 0.0L)
                continue;
            for (int j = col; j < order; ++j)
                m[static_cast<std::size_t>(r * order + j)] -= f * m[static_cast<std::size_t>(col * order + j)];
        }
    }
    return det;
}

/// Coefficients of a(s) + k b(s) in descending powers for a fixed degree n, with cancellation noise removed.
std::vector<double> familyDescending(const AffineFamily &f, int n, double k)
{
    std::vector<double> c(static_cast<std::size_t>(n) + 1);
    for (int p = 0; p <= n; ++p) {
        const double a = f.a.coefficient(p);
        const double kb = k * f.b.coefficient(p);
        double v = a + kb;
        if (std::abs(v) <= CoefRelTol * (std::abs(a) + std::abs(kb)))
            v = 0.0;
        c[static_cast<std::size_t>(n - p)] = v;
    }
    return c;
}

bool stableAt(const AffineFamily &f, int n, double k)
{
    const std::vector<double> c = familyDescending(f, n, k);
    if (c.front() == 0.0)
        return false; // the degree drops: a root went through infinity
    return isHurwitz(Polynomial::fromDescending(c));
}

/// Delta_order(k) as a polynomial in k, by interpolation at Chebyshev nodes scaled by sigma.
Polynomial interpolateMinor(const AffineFamily &f, int n, int order, double sigma, Polynomial *xDomain)
{
    const int m = order + 1; // degree <= order
    Eigen::MatrixXd v(m, m);
    Eigen::VectorXd y(m);
    for (int j = 0; j < m; ++j) {
        const double x = std::cos(std::numbers::pi * (2.0 * j + 1.0) / (2.0 * m));
        double p = 1.0;
        for (int c = 0; c < m; ++c) {
            v(j, c) = p;
            p *= x;
        }
        y(j) = static_cast<double>(hurwitzMinor(familyDescending(f, n, sigma * x), order));
    }
    const Eigen::VectorXd cx = v.partialPivLu().solve(y);
    std::vector<double> asc(static_cast<std::size_t>(m));
    double biggest = 0.0;
    for (int c = 0; c < m; ++c)
        biggest = std::max(biggest, std::abs(cx(c)));
    std::vector<double> xs(static_cast<std::size_t>(m));
    for (int c = 0; c < m; ++c) {
        double cv = cx(c);
        if (std::abs(cv) <= 1e-11 * biggest)
            cv = 0.0;
        xs[static_cast<std::size_t>(c)] = cv;
        asc[static_cast<std::size_t>(c)] = cv / std::pow(sigma, c);
    }
    if (xDomain)
        *xDomain = Polynomial::fromAscending(xs);
    return Polynomial::fromAscending(asc);
}

/// Newton polish of a root k0 of Delta_order on the direct determinant; keeps k0 when that does not improve it.
double polishRoot(const AffineFamily &f, int n, int order, const Polynomial &delta, double k0)
{
    auto value = [&](double k) { return std::abs(static_cast<double>(hurwitzMinor(familyDescending(f, n, k), order))); };
    const Polynomial d1 = delta.derivative();
    double k = k0;
    double best = value(k0);
    double bestK = k0;
    for (int it = 0; it < 8 && best > 0.0; ++it) {
        const double fk = static_cast<double>(hurwitzMinor(familyDescending(f, n, k), order));
        const double dk = d1.evaluate(k);
        if (dk == 0.0 || !std::isfinite(dk))
            break;
        const double next = k - fk / dk;
        if (!std::isfinite(next))
            break;
        const double vn = value(next);
        if (vn < best) {
            best = vn;
            bestK = next;
        }
        if (next == k)
            break;
        k = next;
    }
    return bestK;
}

/// The real k with Delta_order(k) = 0 as generalized eigenvalues of the pencil (H_a, -H_b): the Hurwitz
/// matrix is linear in the coefficients, so H(k) = H_a + k H_b, and QZ finds the k without forming
/// the polynomial (no dependence on a scale of k).
void addPencilRoots(const AffineFamily &f, int n, int order, std::vector<double> &ks)
{
    if (order <= 0)
        return;
    auto matrix = [&](const Polynomial &p) {
        Eigen::MatrixXd m(order, order);
        for (int i = 0; i < order; ++i)
            for (int j = 0; j < order; ++j)
                m(i, j) = p.coefficient(n - 2 * (j + 1) + (i + 1));
        return m;
    };
    const Eigen::MatrixXd ha = matrix(f.a);
    const Eigen::MatrixXd hb = matrix(f.b);
    if (hb.isZero(0.0))
        return;
    Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz(ha, -hb, false);
    if (qz.info() != Eigen::Success)
        return;
    const auto alphas = qz.alphas();
    const auto betas = qz.betas();
    for (Eigen::Index i = 0; i < alphas.size(); ++i) {
        if (betas(i) == 0.0)
            continue;
        const std::complex<double> k = alphas(i) / betas(i);
        if (std::isfinite(k.real()) && std::abs(k.imag()) <= RootImagTol * std::max(1.0, std::abs(k.real())))
            ks.push_back(k.real());
    }
}

void addRealRoots(const Polynomial &xPoly, double sigma, std::vector<double> &xs)
{
    if (xPoly.degree() < 1)
        return;
    for (const auto &r : xPoly.roots()) {
        if (std::isfinite(r.real()) && std::abs(r.imag()) <= RootImagTol * std::max(1.0, std::abs(r.real())))
            xs.push_back(sigma * r.real());
    }
}
} // namespace

bool GainSet::contains(double k) const
{
    return std::any_of(intervals.begin(), intervals.end(), [k](const GainInterval &i) { return i.contains(k); });
}

RouthTable routhTable(const Polynomial &pIn)
{
    RouthTable t;
    const int n = pIn.degree();
    t.degree = n;
    if (n < 0)
        return t;
    if (n == 0) {
        t.rows = {{pIn.coefficient(0)}};
        t.firstColumn = {pIn.coefficient(0)};
        t.hurwitz = true;
        return t;
    }
    // Normalize so that the largest coefficient is 1 (the epsilon rule needs a scale).
    double scale = 0.0;
    for (double c : pIn.ascending())
        scale = std::max(scale, std::abs(c));
    const std::vector<double> d = (pIn * (1.0 / scale)).descending();
    const std::size_t width = static_cast<std::size_t>(n / 2 + 1);
    std::vector<double> r0(width, 0.0), r1(width, 0.0);
    for (int i = 0; i <= n; ++i)
        (i % 2 == 0 ? r0 : r1)[static_cast<std::size_t>(i / 2)] = d[static_cast<std::size_t>(i)];
    t.rows = {r0, r1};
    int firstAuxRow = -1;
    int firstAuxDegree = 0;
    for (int i = 1; i <= n; ++i) {
        std::vector<double> &row = t.rows[static_cast<std::size_t>(i)];
        const std::vector<double> &above = t.rows[static_cast<std::size_t>(i - 1)];
        if (maxAbs(row) == 0.0) {
            // Row of zeros: auxiliary polynomial A(s) from the row above, of power m = n - (i - 1).
            t.rowOfZerosFound = true;
            const int m = n - (i - 1);
            std::vector<double> aux(static_cast<std::size_t>(m) + 1, 0.0);
            for (std::size_t j = 0; j < above.size(); ++j) {
                const int power = m - 2 * static_cast<int>(j);
                if (power < 0)
                    break;
                aux[static_cast<std::size_t>(power)] = above[j];
                row[j] = above[j] * power; // dA/ds
            }
            t.auxiliaryPolynomials.push_back(Polynomial::fromAscending(aux));
            if (firstAuxRow < 0) {
                firstAuxRow = i - 1;
                firstAuxDegree = m;
            }
        }
        if (row[0] == 0.0) {
            t.epsilonUsed = true;
            row[0] = EpsilonReplacement;
        }
        if (i == n)
            break;
        std::vector<double> next(width, 0.0);
        for (std::size_t j = 0; j + 1 < width; ++j)
            next[j] = routhEntry(above, row, j);
        t.rows.push_back(std::move(next));
    }
    for (const auto &row : t.rows)
        t.firstColumn.push_back(row[0] * scale);
    auto signChanges = [&](std::size_t from) {
        int changes = 0;
        for (std::size_t i = from + 1; i < t.firstColumn.size(); ++i)
            if (signOf(t.firstColumn[i]) != signOf(t.firstColumn[i - 1]))
                ++changes;
        return changes;
    };
    t.rightHalfPlaneRoots = signChanges(0);
    if (firstAuxRow >= 0)
        t.imaginaryAxisRoots = firstAuxDegree - 2 * signChanges(static_cast<std::size_t>(firstAuxRow));
    for (auto &row : t.rows)
        for (double &v : row)
            v *= scale;
    t.hurwitz = !t.epsilonUsed && !t.rowOfZerosFound && t.rightHalfPlaneRoots == 0;
    return t;
}

bool isHurwitz(const Polynomial &p)
{
    const int n = p.degree();
    if (n < 0)
        return false;
    if (n == 0)
        return true;
    std::vector<double> d = p.descending();
    const double sign = d.front() > 0.0 ? 1.0 : -1.0;
    const double biggest = maxAbs(d);
    for (double &v : d) {
        v *= sign / biggest;
        if (!(v > 0.0))
            return false; // a missing or negative coefficient (cancellation noise is removed by the callers)
    }
    const std::size_t width = static_cast<std::size_t>(n / 2 + 1);
    std::vector<double> r0(width, 0.0), r1(width, 0.0);
    for (int i = 0; i <= n; ++i)
        (i % 2 == 0 ? r0 : r1)[static_cast<std::size_t>(i / 2)] = d[static_cast<std::size_t>(i)];
    for (int i = 2; i <= n; ++i) {
        std::vector<double> next(width, 0.0);
        for (std::size_t j = 0; j + 1 < width; ++j)
            next[j] = routhEntry(r0, r1, j);
        if (!(next[0] > 0.0))
            return false;
        r0 = std::move(r1);
        r1 = std::move(next);
    }
    return true;
}

double hurwitzDeterminant(const Polynomial &p, int order)
{
    return static_cast<double>(hurwitzMinor(p.descending(), order));
}

StableGainResult stableGainSet(const AffineFamily &original)
{
    StableGainResult r;
    const int n = original.degree();
    if (n < 0) {
        r.error = tr("The characteristic polynomial is zero for every gain: check the numerator and denominator.");
        return r;
    }
    r.leadingCoefficient = Polynomial::fromAscending({original.a.coefficient(n), original.b.coefficient(n)});
    // Stability does not change under s -> c s (c > 0), the boundaries in k neither; choose c so that the
    // constant and leading coefficients have equal weight (roots clustered near 0 or far out, as the
    // bilinear image of a fast-sampled loop, otherwise leave coefficients spread over many decades).
    double c = 1.0;
    {
        const double am = maxAbs(original.a.ascending()), bm = maxAbs(original.b.ascending());
        const double kScale = (am > 0.0 && bm > 0.0) ? am / bm : 1.0;
        const double m0 = std::abs(original.a.coefficient(0)) + kScale * std::abs(original.b.coefficient(0));
        const double mn = std::abs(original.a.coefficient(n)) + kScale * std::abs(original.b.coefficient(n));
        if (n > 0 && m0 > 0.0 && mn > 0.0 && std::isfinite(m0 / mn))
            c = std::pow(m0 / mn, 1.0 / n);
        if (!(c > 0.0) || !std::isfinite(c))
            c = 1.0;
    }
    AffineFamily f = original;
    if (c != 1.0) {
        std::vector<double> a = original.a.ascending(), b = original.b.ascending();
        double ci = 1.0;
        for (int i = 0; i <= n; ++i, ci *= c) {
            if (i < static_cast<int>(a.size()))
                a[static_cast<std::size_t>(i)] *= ci;
            if (i < static_cast<int>(b.size()))
                b[static_cast<std::size_t>(i)] *= ci;
        }
        f = {Polynomial::fromAscending(a), Polynomial::fromAscending(b)};
    }
    const double aMax = maxAbs(f.a.ascending());
    const double bMax = maxAbs(f.b.ascending());
    const double sigma = (aMax > 0.0 && bMax > 0.0) ? aMax / bMax : 1.0;

    std::vector<double> cand;
    auto linearRoot = [&](int power) {
        const double b = f.b.coefficient(power);
        if (b != 0.0)
            cand.push_back(-f.a.coefficient(power) / b);
    };
    linearRoot(n);
    linearRoot(0);
    r.hurwitzDeterminants.push_back(Polynomial::constant(1.0));
    for (int order = 1; order <= n; ++order) {
        Polynomial xPoly;
        const Polynomial delta = interpolateMinor(f, n, order, sigma, &xPoly);
        // Delta_i is homogeneous: under s -> c s it is multiplied by c^(i n - i (i + 1) / 2).
        r.hurwitzDeterminants.push_back(delta * std::pow(c, -(order * n - order * (order + 1) / 2.0)));
        std::vector<double> roots;
        addRealRoots(xPoly, sigma, roots);
        addPencilRoots(f, n, order, roots);
        for (double k : roots)
            cand.push_back(polishRoot(f, n, order, delta, k));
        // A multiple root (roots touching the axis) is found poorly by Newton on Delta itself; the
        // simple roots of the derivative land on it accurately. Extra candidates cost one test each.
        std::vector<double> flat;
        addRealRoots(xPoly.derivative(), sigma, flat);
        const Polynomial d1 = delta.derivative(), d2 = d1.derivative();
        for (double k : flat) {
            for (int it = 0; it < 6; ++it) {
                const double den = d2.evaluate(k);
                if (den == 0.0)
                    break;
                const double next = k - d1.evaluate(k) / den;
                if (!std::isfinite(next) || next == k)
                    break;
                k = next;
            }
            if (std::abs(delta.evaluate(k)) <= 1e-9 * std::max(1.0, std::abs(d1.evaluate(k)) + std::abs(k * d1.evaluate(k))))
                cand.push_back(k);
        }
    }
    std::sort(cand.begin(), cand.end());
    // One boundary per cluster of nearly equal roots.
    std::vector<double> b;
    std::vector<double> cluster;
    auto flush = [&] {
        if (!cluster.empty())
            b.push_back(cluster[cluster.size() / 2]);
        cluster.clear();
    };
    for (double k : cand) {
        if (!std::isfinite(k))
            continue;
        if (!cluster.empty() && std::abs(k - cluster.front()) > ClusterRelTol * std::max({std::abs(k), std::abs(cluster.front()), 1e-300}))
            flush();
        cluster.push_back(k);
    }
    flush();
    r.boundaries = b;

    constexpr double inf = std::numeric_limits<double>::infinity();
    // Alternating elements: interval (b[i-1], b[i]) then point b[i].
    std::vector<bool> intervalStable(b.size() + 1);
    for (std::size_t i = 0; i <= b.size(); ++i) {
        double k;
        if (b.empty())
            k = 0.0;
        else if (i == 0)
            k = b.front() - std::max(1.0, std::abs(b.front()));
        else if (i == b.size())
            k = b.back() + std::max(1.0, std::abs(b.back()));
        else
            k = 0.5 * (b[i - 1] + b[i]);
        intervalStable[i] = stableAt(f, n, k);
    }
    double start = -inf;
    bool open = intervalStable[0];
    for (std::size_t i = 0; i < b.size(); ++i) {
        const bool pointStable = intervalStable[i] && intervalStable[i + 1] && stableAt(f, n, b[i]);
        if (open && !pointStable) {
            r.stable.intervals.push_back({start, b[i]});
            open = false;
        }
        if (!open && intervalStable[i + 1]) {
            start = b[i];
            open = true;
        }
    }
    if (open)
        r.stable.intervals.push_back({start, inf});
    return r;
}

RouthFirstColumnInGain routhFirstColumnInGain(const AffineFamily &family)
{
    RouthFirstColumnInGain c;
    const StableGainResult r = stableGainSet(family);
    if (!r.error.isEmpty())
        return c;
    c.numerators.push_back(r.leadingCoefficient);
    c.denominators.push_back(Polynomial::constant(1.0));
    for (std::size_t i = 1; i < r.hurwitzDeterminants.size(); ++i) {
        c.numerators.push_back(r.hurwitzDeterminants[i]);
        c.denominators.push_back(r.hurwitzDeterminants[i - 1]);
    }
    return c;
}

} // namespace rehab::control
