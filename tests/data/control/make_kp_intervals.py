#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Reference stable-Kp intervals by brute force with NumPy/SciPy (roots on a fine grid, then bisection), independent of
# the C++ Routh code. Writes kp_intervals_reference.csv; run with /usr/bin/python3 (numpy, scipy).
import numpy as np
from scipy.signal import cont2discrete

# (ts, controller 0=P 1=PI 2=PID, ki, kd, num (descending), den (descending))
CASES = [
    (0.0, 0, 0.0, 0.0, [1], [1, 3, 3, 1]),
    (0.0, 1, 0.5, 0.0, [1], [1, 3, 3, 1]),
    (0.0, 2, 0.5, 0.8, [1], [1, 3, 3, 1]),
    (0.0, 2, 2.0, 0.1, [1, 3], np.polymul([1, 3, 2], [1, 4]).tolist()),
    (0.0, 2, 1.0, 0.5, [1, 1], [1, -0.5, 2]),
    (0.01, 0, 0.0, 0.0, [318.7], [1, 10.09]),
    (0.01, 1, 2.0, 0.0, [318.7], [1, 10.09]),
    (0.001, 2, 5.0, 0.0005, [318.7], [1, 10.09]),
    (0.1, 2, 0.5, 0.8, [1], [1, 3, 3, 1]),
    (0.05, 1, 1.0, 0.0, [1, 3], np.polymul([1, 3, 2], [1, 4]).tolist()),
]


def trim(p):
    p = np.atleast_1d(np.asarray(p, dtype=float))
    scale = np.max(np.abs(p))
    i = 0
    while i < len(p) - 1 and abs(p[i]) <= 1e-13 * scale:
        i += 1
    return p[i:]


def family(ts, ctrl, ki, kd, num, den):
    """(a, b) with the characteristic polynomial a + kp b (descending)."""
    if ts == 0.0:
        if ctrl == 0:
            return np.array(den, float), np.array(num, float)
        cd = [1.0, 0.0]
        c0 = [kd, 0.0, ki] if ctrl == 2 else [0.0, ki]
        c1 = [0.0, 1.0, 0.0] if ctrl == 2 else [1.0, 0.0]
        return np.polyadd(np.polymul(cd, den), np.polymul(c0, num)), np.polymul(c1, num)
    nz, dz, _ = cont2discrete((num, den), ts, method='zoh')
    nz, dz = trim(nz.flatten()), trim(dz)
    if ctrl == 0:
        return dz, nz
    kdv = kd if ctrl == 2 else 0.0
    c0 = [ki * ts + kdv / ts, -2.0 * kdv / ts, kdv / ts]
    c1 = [1.0, -1.0, 0.0]
    return np.polyadd(np.polymul([1.0, -1.0, 0.0], dz), np.polymul(c0, nz)), np.polymul(c1, nz)


def stable(a, b, kp, discrete):
    n = max(len(a), len(b)) - 1
    p = np.polyadd(a, kp * np.asarray(b))
    if abs(p[0]) <= 1e-12 * np.max(np.abs(p)) or len(p) - 1 < n:
        return False
    r = np.roots(p)
    return bool(np.all(np.abs(r) < 1.0)) if discrete else bool(np.all(r.real < 0.0))


def intervals(a, b, discrete):
    grid = np.unique(np.concatenate([-np.logspace(5, 2, 1500), np.linspace(-100.0, 100.0, 20001), np.logspace(2, 5, 1500)]))
    st = [stable(a, b, k, discrete) for k in grid]
    out, lo = [], None
    for i, s in enumerate(st):
        if s and lo is None:
            lo = -np.inf if i == 0 else bisect(a, b, grid[i - 1], grid[i], discrete)
        if not s and lo is not None:
            out.append((lo, bisect(a, b, grid[i - 1], grid[i], discrete)))
            lo = None
    if lo is not None:
        out.append((lo, np.inf))
    return out


def bisect(a, b, k0, k1, discrete):
    s0 = stable(a, b, k0, discrete)
    for _ in range(200):
        m = 0.5 * (k0 + k1)
        if m in (k0, k1):
            break
        if stable(a, b, m, discrete) == s0:
            k0 = m
        else:
            k1 = m
    return 0.5 * (k0 + k1)


def main():
    rows = []
    for ts, ctrl, ki, kd, num, den in CASES:
        a, b = family(ts, ctrl, ki, kd, num, den)
        ivs = intervals(a, b, ts > 0.0)
        numpad = [0.0] * (3 - len(num)) + list(num)
        denpad = [0.0] * (5 - len(den)) + list(den)
        if not ivs:
            rows.append([ts, ctrl, ki, kd] + numpad + denpad + [0, 0, 0, 0, 0])
        for lo, hi in ivs:
            rows.append([ts, ctrl, ki, kd] + numpad + denpad +
                        [len(ivs), 0.0 if np.isinf(lo) else lo, 0.0 if np.isinf(hi) else hi,
                         1 if np.isinf(lo) else 0, 1 if np.isinf(hi) else 0])
    header = ('ts,controller,ki,kd,num2,num1,num0,den4,den3,den2,den1,den0,'
              'intervals,kp_lo,kp_hi,lo_unbounded,hi_unbounded')
    with open('kp_intervals_reference.csv', 'w') as f:
        f.write('# Made by make_kp_intervals.py (NumPy roots on a grid of Kp: 20001 in [-100, 100], 1500 log-spaced each side out to 1e5; then bisection; an interval still stable at +/-1e5 is taken as unbounded).\n')
        f.write(header + '\n')
        for r in rows:
            f.write(','.join(repr(float(v)) for v in r) + '\n')


if __name__ == '__main__':
    main()
