#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the SciPy reference data of the digital loop (ZOH c2d, poles, ideal closed-loop step responses).
"""Independent reference data for tests/core/control/tst_reference.cpp.

Run from anywhere:  /usr/bin/python3 tests/data/make_reference.py
(needs numpy and scipy; writes the ref_*.csv files beside this script).

Plants G(s) = beta wn^2 / (s^2 + 2 xi wn s + wn^2) are discretized with scipy.signal.cont2discrete
(zero-order hold). The loop is the firmware's PID (thesis eqs. 2.9-2.14):
    e(k) = r(k) - y(k),  I(k) = I(k-1) + Ki Ts e(k),  P = Kp e(k),
    D(k) = (Kd/Ts)(e(k) - e(k-1))   (derivative on the error), or
    D(k) = (Kd/Ts)(y(k-1) - y(k))   (derivative on the measurement),
    u(k) = P + I + D,
with y(k) = C x(k) read before u(k) is applied, x(k+1) = A x(k) + B u(k), zero initial state
(I(-1) = e(-1) = y(-1) = 0) and a unit setpoint step at k = 0. The 2-DOF controller is written as a
state-space system, closed around SciPy's ZOH plant (kept in state space) and run with
scipy.signal.dlsim.

Audit: the same ZOH (matrix exponential by Taylor series) and the same loop are also computed in
50-digit decimal arithmetic. The script stops when dlsim is more than 1e-11 (relative to max|y|,
max|u|) away from it. The c2d coefficients written in ref_c2d_zoh.csv (b1, b0, a1, a0) are the
50-digit values rounded to double; SciPy's own (scipy_b1 ...) are kept beside them: at Ts = 1e-4
SciPy's numerator loses about 1e-10 relative in the subtraction of ss2tf. The closed-loop
transfer functions run with lfilter are printed for comparison only: their degree-4 denominators
with roots clustered near z = 1 lose up to 1e-4 at Ts = 1e-4, which is why the references use the
state-space form.
"""

import math
import os
import sys
from decimal import Decimal, getcontext

import numpy as np
import scipy
import scipy.signal as sig

HERE = os.path.dirname(os.path.abspath(__file__))

# name, beta [N.s], xi, wn [rad/s]
PLANTS = [
    ("avg", 30.5, 0.69, 14.4),      # the EENM-PID program's average patient
    ("p1", 30.0, 0.68, 14.7),       # Law & Shields patients 1-4 (thesis table 4.1)
    ("p2", 32.8, 0.80, 12.7),
    ("p3", 27.0, 0.63, 15.8),
    ("p4", 32.1, 0.65, 14.5),
    ("overdamped", 20.0, 1.6, 9.0),
    ("critical", 25.0, 1.0, 12.0),
    ("light", 30.0, 0.1, 14.4),
    ("slow", 40.0, 0.7, 2.5),
    ("fast", 15.0, 0.6, 60.0),
]
SAMPLING_TIMES_S = [1e-4, 1e-3, 1e-2, 0.02]

# Arbitrary gain sets (Kp, Ki, Kd), each run on a few (plant, Ts) pairs.
ARBITRARY_GAINS = {
    "pid-a": (0.02, 0.6, 0.0004),
    "pi-b": (0.05, 0.3, 0.0),
    "i-c": (0.0, 0.2, 0.0),
    "pid-d": (0.01, 1.0, 0.001),
    "pid-e": (0.03, 0.05, 0.0002),
}
ARBITRARY_RUNS = [
    ("avg", 1e-4, "pid-a"), ("avg", 1e-3, "pid-a"), ("avg", 1e-2, "pid-a"), ("avg", 0.02, "pid-a"),
    ("avg", 1e-3, "pi-b"), ("p4", 1e-2, "pi-b"), ("light", 1e-3, "pid-e"), ("slow", 1e-2, "pid-e"), ("fast", 1e-2, "pid-d"), ("p3", 0.02, "i-c"),
    ("critical", 1e-3, "pid-d"), ("overdamped", 0.02, "pid-d"), ("fast", 1e-3, "pid-e"),
    ("p2", 1e-4, "pid-e"),
]


def duration_s(ts):
    return 5.0 if ts < 5e-4 else 10.0


def sample_count(ts, dur):
    # as rehab::control::LoopConfig::sampleCount()
    return int(math.floor(dur / ts + 1e-9)) + 1


def stride_for(n):
    for s in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000):
        if (n + s - 1) // s <= 250:
            return s
    return 1000


def stored_indices(n, stride):
    """The first 20 samples, every stride-th sample and the last one."""
    return sorted(set(range(min(20, n))) | set(range(0, n, stride)) | {n - 1})


def c2d(beta, xi, wn, ts):
    num = [beta * wn * wn]
    den = [1.0, 2.0 * xi * wn, wn * wn]
    numd, dend, _ = sig.cont2discrete((num, den), ts, method="zoh")
    numd = np.atleast_2d(numd)[0]
    assert len(numd) == 3 and len(dend) == 3 and dend[0] == 1.0
    assert abs(numd[0]) < 1e-13 * max(abs(numd[1]), abs(numd[2]))
    return float(numd[1]), float(numd[2]), float(dend[1]), float(dend[2])


def continuous_poles(xi, wn):
    if xi < 1.0:
        wd = wn * math.sqrt(1.0 - xi * xi)
        return [complex(-xi * wn, wd), complex(-xi * wn, -wd)]
    root = wn * math.sqrt(xi * xi - 1.0)
    return [complex(-xi * wn + root, 0.0), complex(-xi * wn - root, 0.0)]


def discrete_poles(xi, wn, ts):
    """Exactly exp(s Ts) of the continuous poles (not the roots of the rounded denominator)."""
    return [complex(np.exp(s * ts)) for s in continuous_poles(xi, wn)]


def zplane_gains(b1, b0, a1, a0, ts, te):
    """SPEC section 1, design method 1 (psi = 1)."""
    psi = 1.0
    w = 4.6 / (te * psi)
    r = math.exp(-w * psi * ts)
    k = -r * (r - 1.0) / (b1 * r + b0)
    sum_p, prod_p = -a1, a0
    kd = k * prod_p * ts
    kp = k * sum_p - 2.0 * kd / ts
    ki = (k - kp - kd / ts) / ts
    return kp, ki, kd


def plant_ss(beta, xi, wn, ts):
    """ZOH of SciPy's realisation of G(s) (tf2ss, controllable canonical form), kept in state space."""
    a, b, c, d = sig.tf2ss([beta * wn * wn], [1.0, 2.0 * xi * wn, wn * wn])
    ad, bd, cd, dd, _ = sig.cont2discrete((a, b, c, d), ts, method="zoh")
    assert np.all(dd == 0.0)
    return ad, bd, cd


def zplane_gains_exact(b1, b0, a1, a0, ts, te):
    """The same formulas in 50-digit decimals from the 50-digit ZOH: Ki = (K - Kp - Kd/Ts)/Ts cancels
    about (1 - p)^2 of K, so double arithmetic would lose up to 1e-8 at Ts = 1e-4."""
    ts, te = _dec(ts), _dec(te)
    w = Decimal("4.6") / te
    r = (-w * ts).exp()
    k = -r * (r - 1) / (b1 * r + b0)
    kd = k * a0 * ts
    kp = -k * a1 - 2 * kd / ts
    ki = (k - kp - kd / ts) / ts
    return float(kp), float(ki), float(kd)


def closed_loop_ss(plant, ts, gains, derivative):
    """State x = [plant x1, plant x2, I(k-1), e(k-1) or y(k-1)], input r, outputs [y, u]."""
    kp, ki, kd = gains
    ap, bp, cp = plant
    ac = np.array([[1.0, 0.0], [0.0, 0.0]])
    if derivative == "error":
        # u = I(k-1) + (Kp + Ki Ts + Kd/Ts) e - (Kd/Ts) e(k-1); xc+ = [I(k-1) + Ki Ts e, e]
        bc_e = np.array([[ki * ts], [1.0]])
        bc_r, bc_y = bc_e, -bc_e
        cc = np.array([[1.0, -kd / ts]])
        dc_r = kp + ki * ts + kd / ts
        dc_y = -dc_r
    else:
        # u = I(k-1) + (Kp + Ki Ts) e + (Kd/Ts)(y(k-1) - y); xc+ = [I(k-1) + Ki Ts e, y]
        bc_r = np.array([[ki * ts], [0.0]])
        bc_y = np.array([[-ki * ts], [1.0]])
        cc = np.array([[1.0, kd / ts]])
        dc_r = kp + ki * ts
        dc_y = -(kp + ki * ts) - kd / ts
    a = np.block([[ap + bp @ (dc_y * cp), bp @ cc], [bc_y @ cp, ac]])
    b = np.vstack([bp * dc_r, bc_r])
    c = np.vstack([np.hstack([cp, np.zeros((1, 2))]), np.hstack([dc_y * cp, cc])])
    d = np.array([[0.0], [dc_r]])
    return a, b, c, d


def closed_loop_tf(b1, b0, a1, a0, ts, gains, derivative):
    """Y/R and U/R as polynomials in z (descending), from C_r = Nr/(z(z-1)), C_y = Ny/(z(z-1))."""
    kp, ki, kd = gains
    npl = np.array([b1, b0])
    dpl = np.array([1.0, a1, a0])
    ny = np.array([kp + ki * ts + kd / ts, -kp - 2.0 * kd / ts, kd / ts])
    nr = ny if derivative == "error" else np.array([kp + ki * ts, -kp, 0.0])
    dc = np.array([1.0, -1.0, 0.0])
    char = np.polyadd(np.polymul(dpl, dc), np.polymul(npl, ny))
    y_num = np.polymul(npl, nr)
    u_num = np.polymul(dpl, nr)
    return y_num, u_num, char


def lfilter_response(num, char, n):
    # both in descending powers of z; pad the numerator to the denominator's length (causal in z^-1)
    num = np.concatenate([np.zeros(len(char) - len(num)), num])
    return sig.lfilter(num, char, np.ones(n))


# --- A 50-digit audit: the same plant and loop in decimal arithmetic, to check what SciPy gives ---
getcontext().prec = 50


def _dec(x):
    return Decimal(float(x))  # the exact value of the double


def _matmul(x, y):
    return [[sum(x[i][k] * y[k][j] for k in range(len(y))) for j in range(len(y[0]))] for i in range(len(x))]


def _expm(m):
    """Matrix exponential by scaling and squaring of a Taylor series, in 50-digit decimals."""
    n = len(m)
    norm = max(sum(abs(v) for v in row) for row in m)
    squarings = 0
    while norm > Decimal("0.01"):
        norm /= 2
        squarings += 1
    scale = Decimal(2) ** squarings
    x = [[v / scale for v in row] for row in m]
    e = [[Decimal(int(i == j)) for j in range(n)] for i in range(n)]
    term = [row[:] for row in e]
    for k in range(1, 80):
        term = [[v / k for v in row] for row in _matmul(term, x)]
        e = [[e[i][j] + term[i][j] for j in range(n)] for i in range(n)]
        if max(abs(v) for row in term for v in row) < Decimal("1e-60"):
            break
    for _ in range(squarings):
        e = _matmul(e, e)
    return e


def exact_plant(beta, xi, wn, ts):
    """ZOH of the controllable canonical form in decimals: Ad, Bd, C = [0, beta wn^2]."""
    beta, xi, wn, ts = map(_dec, (beta, xi, wn, ts))
    m = [[-2 * xi * wn * ts, -wn * wn * ts, ts], [ts, Decimal(0), Decimal(0)], [Decimal(0)] * 3]
    e = _expm(m)
    ad = [[e[0][0], e[0][1]], [e[1][0], e[1][1]]]
    bd = [e[0][2], e[1][2]]
    return ad, bd, beta * wn * wn


def exact_c2d(beta, xi, wn, ts):
    ad, bd, g = exact_plant(beta, xi, wn, ts)
    # C adj(zI - Ad) Bd with C = [0, g]
    b1 = g * bd[1]
    b0 = g * (ad[1][0] * bd[0] - ad[0][0] * bd[1])
    a1 = -(ad[0][0] + ad[1][1])
    a0 = ad[0][0] * ad[1][1] - ad[0][1] * ad[1][0]
    return b1, b0, a1, a0


def exact_response(beta, xi, wn, ts, gains, derivative, n):
    ad, bd, g = exact_plant(beta, xi, wn, ts)
    kp, ki, kd = map(_dec, gains)
    tsd = _dec(ts)
    x1 = x2 = integral = e_prev = y_prev = Decimal(0)
    ys, us = [], []
    on_error = derivative == "error"
    for _ in range(n):
        y = g * x2
        e = 1 - y
        d = kd / tsd * ((e - e_prev) if on_error else (y_prev - y))
        integral = integral + ki * e * tsd
        u = kp * e + integral + d
        ys.append(y)
        us.append(u)
        x1, x2 = ad[0][0] * x1 + ad[0][1] * x2 + bd[0] * u, ad[1][0] * x1 + ad[1][1] * x2 + bd[1] * u
        e_prev, y_prev = e, y
    return ys, us


def fmt(x):
    return repr(float(x))


def main():
    c2d_rows = []
    worst_c2d = [0.0]
    worst_gain_double = [0.0]
    worst_vs_exact = {}
    loops = []  # (loop id, plant tuple, ts, gains label, te or '', gains)
    for name, beta, xi, wn in PLANTS:
        for ts in SAMPLING_TIMES_S:
            b1, b0, a1, a0 = c2d(beta, xi, wn, ts)
            poles = discrete_poles(xi, wn, ts)
            # the exact poles must be the roots of the SciPy denominator (loosely for a double pole)
            found = np.roots([1.0, a1, a0])
            tol = 1e-7 if abs(poles[0] - poles[1]) < 1e-6 else 1e-12
            for p in poles:
                assert min(abs(found - p)) < tol, (name, ts, p, found)
            ex = exact_c2d(beta, xi, wn, ts)
            for got, want in zip((b1, b0, a1, a0), ex):
                worst_c2d[0] = max(worst_c2d[0], float(abs(_dec(got) - want) / abs(want)))
            exact = tuple(float(v) for v in ex)
            c2d_rows.append((name, beta, xi, wn, ts, *exact, poles, (b1, b0, a1, a0)))
            tes = [3.0, 4.0] if name == "avg" else [4.0]
            for te in tes:
                gains = zplane_gains_exact(*ex, ts, te)
                approx = zplane_gains(*exact, ts, te)
                for g_exact, g_double in zip(gains, approx):
                    worst_gain_double[0] = max(worst_gain_double[0], abs(g_double - g_exact) / abs(g_exact))
                loops.append((f"{name}-ts{ts:g}-zplane-te{te:g}", (name, beta, xi, wn), ts, "zplane", te, gains,
                              (b1, b0, a1, a0)))
    plant_by_name = {p[0]: p for p in PLANTS}
    c2d_by_key = {(r[0], r[4]): r for r in c2d_rows}
    for name, ts, label in ARBITRARY_RUNS:
        r = c2d_by_key[(name, ts)]
        loops.append((f"{name}-ts{ts:g}-{label}", plant_by_name[name], ts, label, None, ARBITRARY_GAINS[label],
                      (r[5], r[6], r[7], r[8])))

    with open(os.path.join(HERE, "ref_c2d_zoh.csv"), "w") as f:
        f.write("plant,beta,xi,wn_rad_s,ts_s,b1,b0,a1,a0,p1_re,p1_im,p2_re,p2_im,scipy_b1,scipy_b0,scipy_a1,scipy_a0\n")
        for name, beta, xi, wn, ts, b1, b0, a1, a0, poles, scipy_coefficients in c2d_rows:
            f.write(",".join([name] + [fmt(v) for v in (beta, xi, wn, ts, b1, b0, a1, a0)]
                             + [fmt(v) for p in poles for v in (p.real, p.imag)]
                             + [fmt(v) for v in scipy_coefficients]) + "\n")

    worst_ss_vs_tf = 0.0
    worst_pole_check = 0.0
    case_rows = []
    pole_rows = []
    resp_rows = []
    for loop_id, (name, beta, xi, wn), ts, label, te, gains, (b1, b0, a1, a0) in loops:
        plant = plant_ss(beta, xi, wn, ts)
        a, _, _, _ = closed_loop_ss(plant, ts, gains, "error")
        cl_poles = np.linalg.eigvals(a)
        # the same poles for derivative on the measurement (only the setpoint path differs)
        a_m, _, _, _ = closed_loop_ss(plant, ts, gains, "measurement")
        char = closed_loop_tf(b1, b0, a1, a0, ts, gains, "error")[2]
        for p in cl_poles:
            # residual of the characteristic polynomial, scaled by its coefficients
            scale = np.polyval(np.abs(char), abs(p))
            if scale > 0.0:
                worst_pole_check = max(worst_pole_check, abs(np.polyval(char, p)) / scale)
        assert np.allclose(np.sort_complex(np.linalg.eigvals(a_m)), np.sort_complex(cl_poles), atol=1e-6)
        if max(abs(cl_poles)) >= 1.0:
            sys.exit(f"{loop_id}: closed loop unstable (max |pole| = {max(abs(cl_poles))}); change the gains")
        for p in sorted(cl_poles, key=lambda z: (-abs(z), z.imag)):
            pole_rows.append((loop_id, p))
        dur = duration_s(ts)
        n = sample_count(ts, dur)
        stride = stride_for(n)
        keep = stored_indices(n, stride)
        for derivative in ("error", "measurement"):
            case_id = f"{loop_id}-{derivative[0:4]}"
            a, b, c, d = closed_loop_ss(plant, ts, gains, derivative)
            _, out, _ = sig.dlsim((a, b, c, d, ts), np.ones(n), t=np.arange(n) * ts)
            y, u = out[:, 0], out[:, 1]
            y_num, u_num, char = closed_loop_tf(b1, b0, a1, a0, ts, gains, derivative)
            y_tf = lfilter_response(y_num, char, n)
            u_tf = lfilter_response(u_num, char, n)
            dy = np.max(np.abs(y - y_tf)) / np.max(np.abs(y))
            du = np.max(np.abs(u - u_tf)) / np.max(np.abs(u))
            worst_ss_vs_tf = max(worst_ss_vs_tf, dy, du)
            ex_y, ex_u = exact_response(beta, xi, wn, ts, gains, derivative, n)
            ey = max(abs(float(Decimal(repr(float(y[k]))) - ex_y[k])) for k in range(n)) / float(max(map(abs, ex_y)))
            eu = max(abs(float(Decimal(repr(float(u[k]))) - ex_u[k])) for k in range(n)) / float(max(map(abs, ex_u)))
            worst_vs_exact[ts] = max(worst_vs_exact.get(ts, 0.0), ey, eu)
            if ey > 1e-11 or eu > 1e-11:
                sys.exit(f"{case_id}: dlsim is {ey:.3g} (y), {eu:.3g} (u) away from the 50-digit recursion")
            kp, ki, kd = gains
            case_rows.append((case_id, loop_id, name, beta, xi, wn, ts, label, te, kp, ki, kd, derivative, dur, n,
                              stride, float(np.max(np.abs(y))), float(np.max(np.abs(u)))))
            for k in keep:
                resp_rows.append((case_id, k, y[k], u[k]))

    with open(os.path.join(HERE, "ref_step_cases.csv"), "w") as f:
        f.write("case,loop,plant,beta,xi,wn_rad_s,ts_s,gains,te_s,kp,ki,kd,derivative,duration_s,samples,stride,"
                "max_abs_y,max_abs_u\n")
        for row in case_rows:
            (case_id, loop_id, name, beta, xi, wn, ts, label, te, kp, ki, kd, derivative, dur, n, stride,
             ymax, umax) = row
            f.write(",".join([case_id, loop_id, name] + [fmt(v) for v in (beta, xi, wn, ts)]
                             + [label, "" if te is None else fmt(te)] + [fmt(v) for v in (kp, ki, kd)]
                             + [derivative, fmt(dur), str(n), str(stride), fmt(ymax), fmt(umax)]) + "\n")
    with open(os.path.join(HERE, "ref_closed_loop_poles.csv"), "w") as f:
        f.write("loop,re,im\n")
        for loop_id, p in pole_rows:
            f.write(f"{loop_id},{fmt(p.real)},{fmt(p.imag)}\n")
    with open(os.path.join(HERE, "ref_step_responses.csv"), "w") as f:
        f.write("case,k,y,u\n")
        for case_id, k, y, u in resp_rows:
            f.write(f"{case_id},{k},{fmt(y)},{fmt(u)}\n")

    print(f"scipy {scipy.__version__}, numpy {np.__version__}")
    print(f"{len(c2d_rows)} c2d cases, {len(loops)} loops, {len(case_rows)} step responses, "
          f"{len(resp_rows)} stored samples")
    print(f"max |dlsim - lfilter on the closed-loop TF| / max|.| (for comparison only): {worst_ss_vs_tf:.3g}")
    print(f"max relative difference of the SciPy c2d coefficients from the 50-digit ZOH: {worst_c2d[0]:.3g}")
    print(f"max relative difference of the z-plane gains evaluated in double from the 50-digit ones: "
          f"{worst_gain_double[0]:.3g}")
    for ts in sorted(worst_vs_exact):
        print(f"Ts = {ts:g}: max |dlsim - 50-digit recursion| / max|.| (y and u): {worst_vs_exact[ts]:.3g}")
    print(f"max scaled residual of the closed-loop poles in the characteristic polynomial: {worst_pole_check:.3g}")


if __name__ == "__main__":
    main()
