#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reference stability margins of digital PID loops, for tests/core/control/tst_margins.cpp.

Independent of the C++ method (roots of polynomials on the unit circle): here every crossing is found on a dense
frequency grid (400,000 points, uniform in w Ts and in log w) and refined by scipy.optimize.brentq on L(e^{jwTs})
itself; the sensitivity peak by a grid maximum refined with minimize_scalar; the closed-loop poles by numpy.roots.
The loop is L(z) = C(z) G(z): G the ZOH of G(s) = beta wn^2 / (s^2 + 2 xi wn s + wn^2) (make_reference.py's 50-digit
matrix exponential, rounded to double and stored: the test builds the loop from the stored coefficients), C the
firmware's law Kp + Ki Ts / (1 - z^-1) + (Kd / Ts)(1 - z^-1).

Run with /usr/bin/python3 (Debian's python3-scipy) from the repository: it rewrites margins_reference.csv.
"""
import csv
import math
import os
import sys

import numpy as np
import scipy.signal as sig
from scipy.optimize import brentq, minimize_scalar

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from make_reference import PLANTS, exact_c2d, zplane_gains  # noqa: E402  (the committed reference's 50-digit ZOH and design)

HERE = os.path.dirname(os.path.abspath(__file__))
GRID = 400_000


def loop_polys(b1, b0, a1, a0, ts, kp, ki, kd):
    """Descending N, D of L(z) = C(z) G(z)."""
    cn = [kp + ki * ts + kd / ts, -(kp + 2.0 * kd / ts), kd / ts]
    cd = [1.0, -1.0, 0.0]
    return np.polymul(cn, [b1, b0]), np.polymul(cd, [1.0, a1, a0])


def margins(num, den, ts):
    L = lambda th: np.polyval(num, np.exp(1j * th)) / np.polyval(den, np.exp(1j * th))
    lin = np.linspace(0.0, math.pi, GRID // 2)[1:]
    log = np.logspace(-9, math.log10(math.pi), GRID // 2)
    th = np.unique(np.concatenate([lin, log]))
    l = L(th)
    out = {}
    # gain crossovers
    g = np.log(np.abs(l))
    idx = np.where(np.sign(g[:-1]) != np.sign(g[1:]))[0]
    pms = []
    for i in idx:
        t = brentq(lambda x: math.log(abs(L(x))), th[i], th[i + 1], xtol=1e-16, rtol=8.9e-16, maxiter=200)
        pm = math.degrees(np.angle(L(t))) + 180.0
        pm = (pm + 180.0) % 360.0 - 180.0 if pm > 180.0 or pm <= -180.0 else pm
        pms.append((pm, t / ts))
    if pms:
        pm, wc = min(pms)
        out["phaseMarginDeg"], out["gainCrossoverRadS"] = pm, wc
        out["delayMarginS"] = math.radians(pm) / wc if pm > 0 else float("nan")
    else:
        out["phaseMarginDeg"] = out["gainCrossoverRadS"] = out["delayMarginS"] = float("nan")
    out["gainCrossovers"] = len(pms)
    # phase crossovers: Im L = 0 with Re L < 0
    im = np.imag(l) / np.abs(l)
    idx = np.where((np.sign(im[:-1]) != np.sign(im[1:])) & (np.real(l[:-1]) < 0))[0]
    gms = []
    for i in idx:
        t = brentq(lambda x: (lambda v: v.imag / abs(v))(L(x)), th[i], th[i + 1], xtol=1e-16, rtol=8.9e-16, maxiter=200)
        if L(t).real < 0:
            gms.append((abs(math.log(1.0 / abs(L(t)))), 1.0 / abs(L(t)), t / ts))
    lpi = L(math.pi)
    if lpi.real < 0 and not any(abs(w * ts - math.pi) < 1e-9 for _, _, w in gms):
        gms.append((abs(math.log(1.0 / abs(lpi))), 1.0 / abs(lpi), math.pi / ts))
    if gms:
        _, gm, wg = min(gms)
        out["gainMargin"], out["phaseCrossoverRadS"] = gm, wg
    else:
        out["gainMargin"] = out["phaseCrossoverRadS"] = float("nan")
    out["phaseCrossovers"] = len(gms)
    # sensitivity peak
    s = 1.0 / np.abs(1.0 + l)
    i = int(np.argmax(s))
    lo, hi = th[max(i - 1, 0)], th[min(i + 1, len(th) - 1)]
    r = minimize_scalar(lambda x: -1.0 / abs(1.0 + L(x)), bounds=(lo, hi), method="bounded", options={"xatol": 1e-15})
    ms = max(-r.fun, s[i], 1.0 / abs(1.0 + L(math.pi)))
    out["sensitivityPeak"] = ms
    # closed loop
    closed = np.polyadd(num, den)
    poles = np.roots(closed)
    out["unstablePoles"] = int(np.sum(np.abs(poles) >= 1.0))
    # bandwidth: first frequency where |T| = |T(1)| / sqrt(2)
    T = lambda x: np.polyval(num, np.exp(1j * x)) / np.polyval(closed, np.exp(1j * x))
    t0 = abs(np.polyval(num, 1.0) / np.polyval(closed, 1.0))
    f = np.abs(T(th)) - t0 / math.sqrt(2.0)
    idx = np.where(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    out["bandwidthRadS"] = (brentq(lambda x: abs(T(x)) - t0 / math.sqrt(2.0), th[idx[0]], th[idx[0] + 1], xtol=1e-16,
                                   rtol=8.9e-16) / ts if len(idx) else float("nan"))
    return out


def cases():
    rng = np.random.default_rng(20261217)
    plants = {name: (beta, xi, wn) for name, beta, xi, wn in PLANTS}
    # The design of each preset (SPEC method 1, te = 4 s) at the firmware's Ts and at others.
    for name in ("avg", "p1", "p2", "p3", "p4"):
        for ts in (1e-3, 1e-2, 0.02):
            beta, xi, wn = plants[name]
            b1, b0, a1, a0 = (float(v) for v in exact_c2d(beta, xi, wn, ts))
            yield (f"{name} designed", beta, xi, wn, ts) + zplane_gains(b1, b0, a1, a0, ts, 4.0)
    # Random patients and gains: from timid to aggressive (moderate margins, some unstable).
    for i in range(40):
        beta, xi, wn = rng.uniform(10, 100), rng.uniform(0.3, 1.5), rng.uniform(5, 40)
        ts = float(rng.choice([1e-3, 2e-3, 5e-3, 1e-2, 2e-2]))
        kp = rng.uniform(0.0, 0.08)
        ki = rng.uniform(0.05, 3.0)
        kd = rng.uniform(0.0, 0.002) if i % 3 else 0.0
        yield (f"random {i}", beta, xi, wn, ts, kp, ki, kd)


def main():
    path = os.path.join(HERE, "margins_reference.csv")
    keys = ["unstablePoles", "gainMargin", "phaseCrossoverRadS", "phaseMarginDeg", "gainCrossoverRadS",
            "delayMarginS", "sensitivityPeak", "bandwidthRadS", "gainCrossovers", "phaseCrossovers"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        # Numbers only (the test's CSV reader): a value that does not exist is written as -1 (every one of them is
        # positive when it exists, but the phase margin, which exists when gainCrossovers > 0).
        w.writerow(["case", "beta", "xi", "wn", "ts", "kp", "ki", "kd", "b1", "b0", "a1", "a0"] + keys)
        for i, case in enumerate(cases()):
            name, beta, xi, wn, ts, kp, ki, kd = case
            b1, b0, a1, a0 = (float(v) for v in exact_c2d(beta, xi, wn, ts))
            num, den = loop_polys(b1, b0, a1, a0, ts, kp, ki, kd)
            m = margins(num, den, ts)
            row = [i] + [repr(float(x)) for x in (beta, xi, wn, ts, kp, ki, kd, b1, b0, a1, a0)]
            for k in keys:
                v = m[k]
                row.append(v if isinstance(v, int) else repr(-1.0 if math.isnan(v) else float(v)))
            w.writerow(row)
            print(i, name, {k: m[k] for k in ("unstablePoles", "gainMargin", "phaseMarginDeg", "sensitivityPeak")})
    print("wrote", path)


if __name__ == "__main__":
    main()
