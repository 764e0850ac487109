#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes resources/examples/motor_left_step.csv: the paper's left motor 318.7/(s + 10.09) under a 7 V step.
"""A recording to try "Identify from CSV…" on: the paper's left motor (Cruz et al., identified by ARMAX
from a 7 V step sampled at 1 ms) simulated exactly under a zero-order-hold input with SciPy, plus
Gaussian measurement noise of 2 % of the final speed (fixed seed, so the file is reproducible).

Columns: time [s], armature voltage [V], motor shaft speed [rad/s].
Run from the repository root: /usr/bin/python3 tests/data/wheelchair/make_motor_step.py
"""
import pathlib

import numpy as np
from scipy import signal

NUMERATOR = 318.7  # b of b / (s + p)
POLE = 10.09       # p
STEP_V = 7.0
STEP_AT_S = 0.5
TS = 1e-3
DURATION_S = 1.5
NOISE_FRACTION = 0.02
SEED = 20070601

t = np.round(np.arange(0.0, DURATION_S + TS / 2, TS), 9)
u = np.where(t >= STEP_AT_S - TS / 2, STEP_V, 0.0)
# state space x' = -p x + u, y = b x (the transfer-function form warns about its leading zero numerator)
a_d, b_d, c_d, d_d, _ = signal.cont2discrete((np.array([[-POLE]]), np.array([[1.0]]), np.array([[NUMERATOR]]), np.array([[0.0]])), TS, method="zoh")
_, y, _ = signal.dlsim((a_d, b_d, c_d, d_d, TS), u)
y = y.ravel()
final = NUMERATOR / POLE * STEP_V
rng = np.random.default_rng(SEED)
noisy = y + rng.normal(0.0, NOISE_FRACTION * final, size=y.shape)

out = pathlib.Path(__file__).resolve().parents[3] / "resources" / "examples" / "motor_left_step.csv"
with out.open("w", newline="\n") as f:
    f.write("# The paper's left motor 318.7/(s + 10.09) (K m = %.4f rad/s per V, T = %.5f s), %g V step at %g s,\n"
            % (NUMERATOR / POLE, 1.0 / POLE, STEP_V, STEP_AT_S))
    f.write("# %g ms sampling, Gaussian noise of %g %% of the final speed (seed %d). "
            "Made by tests/data/wheelchair/make_motor_step.py.\n" % (TS * 1e3, NOISE_FRACTION * 100, SEED))
    f.write("time_s,voltage_v,speed_rad_s\n")
    for ti, ui, yi in zip(t, u, noisy):
        f.write("%.3f,%.1f,%.4f\n" % (ti, ui, yi))
print("wrote %s: %d rows, final speed %.3f rad/s" % (out, len(t), final))
