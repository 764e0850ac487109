#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Times scipy.signal.dlsim on the ideal closed loop of the average patient (z-plane design, te = 3 s,
# Ts = 1 ms, derivative on the error), 2000 s = 2 million steps; prints "steps_per_second N".
import time

import numpy as np
from scipy import signal

beta, xi, wn, ts, te = 30.5, 0.69, 14.4, 1e-3, 3.0
num_d, den_d, _ = signal.cont2discrete(([beta * wn**2], [1, 2 * xi * wn, wn**2]), ts, "zoh")
num_d = np.trim_zeros(num_d.flatten(), "f")
a1, a0 = den_d[1], den_d[2]
r = np.exp(-4.6 / te * ts)
k = -r * (r - 1) / np.polyval(num_d, r)
kd = k * a0 * ts
kp = -k * a1 - 2 * kd / ts
ki = (k - kp - kd / ts) / ts
pid_num = [kp + ki * ts + kd / ts, -(kp + 2 * kd / ts), kd / ts]
pid_den = [1.0, -1.0, 0.0]
open_num = np.polymul(pid_num, num_d)
open_den = np.polymul(pid_den, den_d)
closed = signal.dlti(open_num, np.polyadd(open_den, open_num), dt=ts)
n = 2_000_001
u = np.ones(n)
best = 0.0
for _ in range(3):
    t0 = time.perf_counter()
    signal.dlsim(closed, u)
    best = max(best, n / (time.perf_counter() - t0))
print(f"steps_per_second {best:.0f}")
