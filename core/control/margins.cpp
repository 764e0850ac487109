// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/margins.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace rehab::control {

namespace {
using cd = std::complex<double>;
constexpr double Pi = std::numbers::pi;
/// |root| - 1 still taken as a candidate angle: the companion matrix loses digits when the roots cluster near z = 1
/// (every loop sampled fast), so the roots only propose where to look; L itself decides.
constexpr double LooseCircleTolerance = 1e-2;
constexpr int LogGridPoints = 1500;    ///< theta from 1e-7 to pi, uniform in log theta
constexpr int LinearGridPoints = 500;  ///< and uniform in theta
constexpr double LowestAngle = 1e-7;   ///< w = 1e-7 / Ts: below it, no crossing is looked for

/// z^k p(z).
Polynomial shifted(const Polynomial &p, int k)
{
    if (p.isZero())
        return p;
    std::vector<double> c(std::size_t(k), 0.0);
    c.insert(c.end(), p.ascending().begin(), p.ascending().end());
    return Polynomial::fromAscending(std::move(c));
}

/// z^m a(z) b(1/z), a polynomial for m >= deg b: on the unit circle it is z^m a(z) conj(b(z)).
Polynomial circleProduct(const Polynomial &a, const Polynomial &b, int m)
{
    if (a.isZero() || b.isZero())
        return {};
    std::vector<double> rev = b.ascending();
    std::reverse(rev.begin(), rev.end()); // b(1/z) z^deg b
    return shifted(a * Polynomial::fromAscending(std::move(rev)), m - b.degree());
}

/// The angles in (0, pi] of the roots of p near the unit circle.
void addCircleAngles(const Polynomial &p, std::vector<double> &angles)
{
    if (p.degree() < 1)
        return;
    for (const cd &r : p.roots())
        if (std::abs(std::abs(r) - 1.0) <= LooseCircleTolerance) {
            const double theta = std::abs(std::arg(r)); // conjugate pairs give the same angle
            if (theta >= LowestAngle)
                angles.push_back(theta);
        }
}

/// The zero of f in [a, b] (f(a) and f(b) of opposite signs), to the last bit.
double bisect(const std::function<double(double)> &f, double a, double b)
{
    double fa = f(a);
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b)
            break;
        const double fm = f(mid);
        if (fm == 0.0)
            return mid;
        if ((fm < 0) == (fa < 0)) {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
    return std::abs(fa) <= std::abs(f(b)) ? a : b;
}

/// The maximum of f on [a, b] by golden section (f unimodal there).
double goldenMax(const std::function<double(double)> &f, double a, double b)
{
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < 200 && b - a > 1e-15 * std::max(1.0, b); ++i) {
        if (fc >= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    return fc >= fd ? c : d;
}

/// Wraps an angle in degrees to (-180, 180].
double wrapDegrees(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w <= -180.0)
        w += 360.0;
    else if (w > 180.0)
        w -= 360.0;
    return w;
}
} // namespace

StabilityMargins discreteMargins(const TransferFunction &loop)
{
    if (!loop.isDiscrete())
        throw std::invalid_argument("discreteMargins: the loop is not discrete");
    if (!loop.isProper() || loop.den.isZero())
        throw std::invalid_argument("discreteMargins: the loop is not proper");
    const double ts = loop.samplingTimeS;
    const Polynomial &num = loop.num;
    const Polynomial &den = loop.den;
    const Polynomial closed = num + den; // 1 + L = (N + D) / D
    const int n = den.degree();
    const auto at = [](double theta) { return std::polar(1.0, theta); };
    const auto L = [&](double theta) { return num.evaluate(at(theta)) / den.evaluate(at(theta)); };

    StabilityMargins m;
    for (const cd &p : closed.roots())
        if (std::abs(p) >= 1.0)
            ++m.unstablePoles;
    m.stable = closed.degree() >= 0 && m.unstablePoles == 0;

    const cd t0 = num.evaluate(cd(1.0)) / closed.evaluate(cd(1.0));
    const double dc2 = std::norm(t0); // |T(1)|^2 of the closed loop T = N / (N + D)

    // Where to look: a grid, and the roots on the circle of |N|^2 - |D|^2 (gain crossovers), Im(N conj D) (phase
    // crossovers), the derivative of |N + D|^2 / |D|^2 (sensitivity peaks) and 2|N|^2 - |T(1)|^2 |N + D|^2 (bandwidth).
    std::vector<double> theta;
    theta.reserve(LogGridPoints + LinearGridPoints + 64);
    for (int i = 0; i < LogGridPoints; ++i)
        theta.push_back(LowestAngle * std::pow(Pi / LowestAngle, double(i) / (LogGridPoints - 1)));
    for (int i = 1; i <= LinearGridPoints; ++i)
        theta.push_back(Pi * i / LinearGridPoints);
    if (!num.isZero()) {
        const Polynomial nn = circleProduct(num, num, n), dd = circleProduct(den, den, n), pp = circleProduct(closed, closed, n);
        addCircleAngles(nn - dd, theta);
        addCircleAngles(circleProduct(num, den, n) - circleProduct(den, num, n), theta);
        addCircleAngles(pp.derivative() * dd - pp * dd.derivative(), theta);
        if (std::isfinite(dc2) && dc2 > 0.0)
            addCircleAngles(nn * 2.0 - pp * dc2, theta);
    }
    std::sort(theta.begin(), theta.end());
    theta.erase(std::unique(theta.begin(), theta.end()), theta.end());
    theta.back() = Pi;
    std::vector<cd> l(theta.size());
    for (std::size_t k = 0; k < theta.size(); ++k)
        l[k] = L(theta[k]);

    // Gain crossovers: log|L| changes sign.
    const auto logGain = [&](double t) { return std::log(std::abs(L(t))); };
    for (std::size_t k = 1; k < theta.size() && !num.isZero(); ++k) {
        if ((std::abs(l[k - 1]) < 1.0) == (std::abs(l[k]) < 1.0))
            continue;
        const double t = bisect(logGain, theta[k - 1], theta[k]);
        m.gainCrossoversRadS.push_back(t / ts);
        const double pm = wrapDegrees(180.0 + std::arg(L(t)) * 180.0 / Pi);
        if (!m.phaseMarginDeg || pm < *m.phaseMarginDeg) {
            m.phaseMarginDeg = pm;
            m.gainCrossoverRadS = t / ts;
        }
    }
    if (m.phaseMarginDeg && *m.phaseMarginDeg > 0.0)
        m.delayMarginS = *m.phaseMarginDeg * Pi / 180.0 / *m.gainCrossoverRadS;

    // Phase crossovers: Im L changes sign where Re L < 0; and w = pi/Ts, where L is real, when L(-1) < 0.
    const auto imagOverAbs = [&](double t) {
        const cd v = L(t);
        return v.imag() / std::abs(v);
    };
    double closestLogGm = 0.0;
    const auto phaseCrossover = [&](double t) {
        const double gm = 1.0 / std::abs(L(t));
        m.phaseCrossoversRadS.push_back(t / ts);
        if (!m.gainMargin || std::abs(std::log(gm)) < closestLogGm) {
            m.gainMargin = gm;
            m.phaseCrossoverRadS = t / ts;
            closestLogGm = std::abs(std::log(gm));
        }
    };
    for (std::size_t k = 1; k < theta.size() && !num.isZero(); ++k) {
        if ((l[k - 1].imag() < 0) == (l[k].imag() < 0) || (l[k - 1].real() >= 0 && l[k].real() >= 0))
            continue;
        const double t = bisect(imagOverAbs, theta[k - 1], theta[k]);
        if (L(t).real() < 0.0 && Pi - t > 1e-12)
            phaseCrossover(t);
    }
    if (!num.isZero() && L(Pi).real() < 0.0)
        phaseCrossover(Pi);
    if (m.gainMargin)
        m.gainMarginDb = 20.0 * std::log10(*m.gainMargin);

    // Sensitivity peak: every local maximum of 1/|1 + L| on the candidates, refined.
    const auto sensitivity = [&](double t) { return 1.0 / std::abs(1.0 + L(t)); };
    for (std::size_t k = 0; k < theta.size(); ++k) {
        const double s = 1.0 / std::abs(1.0 + l[k]);
        const bool peak = (k == 0 || s >= 1.0 / std::abs(1.0 + l[k - 1])) &&
                          (k + 1 == theta.size() || s >= 1.0 / std::abs(1.0 + l[k + 1]));
        if (!peak)
            continue;
        double t = theta[k];
        if (k > 0 && k + 1 < theta.size())
            t = goldenMax(sensitivity, theta[k - 1], theta[k + 1]);
        const double st = std::max(s, sensitivity(t));
        if (st > m.sensitivityPeak || std::isnan(st)) {
            m.sensitivityPeak = std::isnan(st) ? INFINITY : st;
            m.sensitivityPeakRadS = (st == s ? theta[k] : t) / ts;
        }
    }
    const double s0 = std::abs(den.evaluate(cd(1.0))) / std::abs(closed.evaluate(cd(1.0))); // w = 0
    if (s0 > m.sensitivityPeak) {
        m.sensitivityPeak = s0;
        m.sensitivityPeakRadS = 0.0;
    }
    m.modulusMargin = 1.0 / m.sensitivityPeak;

    // Bandwidth: the first frequency where |T|^2 falls to |T(1)|^2 / 2.
    if (std::isfinite(dc2) && dc2 > 0.0 && !num.isZero()) {
        const auto excess = [&](double t) {
            return 2.0 * std::norm(num.evaluate(at(t))) - dc2 * std::norm(closed.evaluate(at(t)));
        };
        double previous = excess(theta.front());
        for (std::size_t k = 1; k < theta.size(); ++k) {
            const double e = excess(theta[k]);
            if ((previous < 0) != (e < 0)) {
                m.bandwidthRadS = bisect(excess, theta[k - 1], theta[k]) / ts;
                break;
            }
            previous = e;
        }
    }
    return m;
}

} // namespace rehab::control
