#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes resources/examples/chair_forward_measured.csv: a stand-in "measured" forward run of the default chair.
"""An example recording for the Motion view's "Import measured…" (there is no real chair data in the
repository: the paper shows its figures 12 and 13 only as pictures).

Run from anywhere:  /usr/bin/python3 tests/data/wheelchair/make_motion_example.py
(needs numpy; rewrites resources/examples/chair_forward_measured.csv).

What it simulates, independently of the C++ code (same equations, written again here):
the default chair (wheel radius R = 0.17 m, track D = 0.56 m, gear 32:1, PWM limit 24 V, V ramp
0.6 m/s^2) driven forward at the default cruise speed 0.6 m/s from rest at t = 0, with each wheel's
digital PI speed loop at Ts = 1 ms designed for the paper's motor models (left 318.7/(s + 10.09),
right 135.4/(s + 9.835); PI by pole placement, double pole at 4/0.25 s = 16 rad/s), but the motors of
this "real" chair have a different gain: the left 8 % lower, the right 6 % higher than the models.
The wheel speeds [rad/s at the wheel] are recorded every 20 ms (the DSP's 50 Hz telemetry) with
Gaussian noise of 0.03 rad/s (seed 2008), for 4 s.
"""

import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "..", "resources", "examples", "chair_forward_measured.csv")

R, D, GEAR, PWM = 0.17, 0.56, 32.0, 24.0
CRUISE, ACCEL = 0.6, 0.6
TS, DURATION, RECORD_EVERY = 1e-3, 4.0, 20
LEFT_MODEL = (318.7 / 10.09, 1.0 / 10.09)   # K m [rad/s per V], T [s]
RIGHT_MODEL = (135.4 / 9.835, 1.0 / 9.835)
LEFT_GAIN_FACTOR, RIGHT_GAIN_FACTOR = 0.92, 1.06
NOISE_RAD_S = 0.03
SEED = 2008


def pi_gains(k, t, settling_s=0.25, damping=1.0):
    """Pole placement of a PI on k/(t s + 1): s^2 + 2 z wn s + wn^2 with wn = 4/(z ts)."""
    wn = 4.0 / (damping * settling_s)
    a, b = 1.0 / t, k / t
    return (2.0 * damping * wn - a) / b, wn * wn / b


class SpeedLoop:
    """The firmware's PI with conditional-integration anti-windup and a clamped output."""

    def __init__(self, kp, ki):
        self.kp, self.ki, self.integral = kp, ki, 0.0

    def update(self, ref, y):
        e = ref - y
        p = self.kp * e
        candidate = self.integral + self.ki * TS * e
        free = p + candidate
        saturated = abs(free) > PWM
        if not (saturated and ((free > 0 and e > 0) or (free < 0 and e < 0))):
            self.integral = candidate
        return float(np.clip(p + self.integral, -PWM, PWM))


def main():
    loops = [SpeedLoop(*pi_gains(*LEFT_MODEL)), SpeedLoop(*pi_gains(*RIGHT_MODEL))]
    motors = []
    for (k, t), factor in ((LEFT_MODEL, LEFT_GAIN_FACTOR), (RIGHT_MODEL, RIGHT_GAIN_FACTOR)):
        a = np.exp(-TS / t)
        motors.append((a, k * factor * (1.0 - a)))  # exact ZOH step of the first-order motor
    shaft = [0.0, 0.0]
    v_ref = 0.0
    steps = int(round(DURATION / TS))
    rows = []
    for k in range(steps + 1):
        v_ref = v_ref + np.clip(CRUISE - v_ref, -ACCEL * TS, ACCEL * TS)
        wheel_ref = v_ref / R  # W = 0: both wheels the same
        if k % RECORD_EVERY == 0:
            rows.append((k * TS, shaft[0] / GEAR, shaft[1] / GEAR))
        volts = [loops[i].update(wheel_ref * GEAR, shaft[i]) for i in range(2)]
        for i in range(2):
            a, b = motors[i]
            shaft[i] = a * shaft[i] + b * volts[i]
    rng = np.random.default_rng(SEED)
    data = np.array(rows)
    data[:, 1:] += rng.normal(0.0, NOISE_RAD_S, size=(len(rows), 2))
    with open(OUT, "w", encoding="utf-8") as f:
        f.write("# Example motion recording for the Motion view (not real chair data).\n")
        f.write("# Made by tests/data/wheelchair/make_motion_example.py: the default chair driven forward at\n")
        f.write("# 0.6 m/s from rest at t = 0, PI speed loops at 1 ms designed for the paper's motor models,\n")
        f.write("# but motors with %+d %% (left) and %+d %% (right) gain; wheel speeds at the wheel every 20 ms\n"
                % (round((LEFT_GAIN_FACTOR - 1) * 100), round((RIGHT_GAIN_FACTOR - 1) * 100)))
        f.write("# with Gaussian noise of %g rad/s (seed %d).\n" % (NOISE_RAD_S, SEED))
        f.write("# Columns: t [s] since the command, wl and wr [rad/s] wheel speeds, positive forward.\n")
        f.write("t,wl,wr\n")
        for t, wl, wr in data:
            f.write("%.3f,%.5f,%.5f\n" % (t, wl, wr))
    print("wrote %d samples to %s" % (len(data), os.path.normpath(OUT)))


if __name__ == "__main__":
    main()
