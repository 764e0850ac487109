#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes resources/examples/recruitment_ramp.csv: an isometric pulse-width ramp through the average patient's muscle.
"""Truth: threshold 100 us, saturation 350 us, plateau force 25 N; the muscle H(s) = wn^2 / (s^2 + 2 xi wn s + wn^2)
of the average patient (xi 0.69, wn 14.4 rad/s), integrated with RK4 at 0.1 ms (independent of the workbench's exact
ZOH), the activation held per 1 ms; recorded at 200 Hz with seeded Gaussian noise of 0.5 N (2 % of the plateau).
The ramp: 0 to 500 us over 15 s, then held 3 s."""
import csv
import random
import sys

XI, WN = 0.69, 14.4
TH, SAT, FMAX = 100.0, 350.0, 25.0
RAMP_S, HOLD_S = 15.0, 3.0


def activation(pw):
    return 0.0 if pw <= TH else 1.0 if pw >= SAT else (pw - TH) / (SAT - TH)


def main(path):
    random.seed(14)
    h = 1e-4
    x1 = x2 = 0.0  # force (unit gain) and its derivative
    rows = []
    steps = int(round((RAMP_S + HOLD_S) / h))
    a = 0.0
    for k in range(steps + 1):
        t = k * h
        if k % 10 == 0:  # the activation changes every ms
            a = activation(500.0 * min(1.0, t / RAMP_S))
        if k % 50 == 0:  # 200 Hz recording
            pw = 500.0 * min(1.0, t / RAMP_S)
            rows.append((round(t, 6), round(pw, 4), round(FMAX * x1 + random.gauss(0.0, 0.02 * FMAX), 5)))

        def f(y1, y2):
            return y2, WN * WN * (a - y1) - 2.0 * XI * WN * y2

        k1 = f(x1, x2)
        k2 = f(x1 + h / 2 * k1[0], x2 + h / 2 * k1[1])
        k3 = f(x1 + h / 2 * k2[0], x2 + h / 2 * k2[1])
        k4 = f(x1 + h * k3[0], x2 + h * k3[1])
        x1 += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        x2 += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    with open(path, "w", newline="") as out:
        out.write("# Isometric pulse-width ramp 0 -> 500 us over 15 s, held 3 s, through the average patient's muscle (xi 0.69,\n"
                  "# wn 14.4 rad/s); truth: threshold 100 us, saturation 350 us, plateau 25 N; noise 0.5 N (seed 14), 200 Hz.\n"
                  "# Made by tests/data/eenm/make_recruitment_ramp.py.\n")
        w = csv.writer(out)
        w.writerow(["t", "pulse_width_us", "force"])
        w.writerows(rows)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "resources/examples/recruitment_ramp.csv")
