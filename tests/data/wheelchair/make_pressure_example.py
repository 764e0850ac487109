#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes resources/examples/sip_puff_pressure_hpa.csv: a calibration recording in hPa with tremor, drift and a hard puff.
"""A pressure recording to try `rehabctl wheelchair decode --csv ... --threshold-hpa 4 --hysteresis-hpa 1
--hard-threshold-hpa 14` on (not real patient data): 100 Hz, 40 ms edges, on each pulse a 5-8 Hz tremor of 15 % of
its height, Gaussian noise of 0.2 hPa and a baseline drift of +1.5 hPa over the recording (fixed seed, so the file
is reproducible). With those thresholds: forward, left, stop, stop (hard, at once), and the sub-threshold puff and a
0.2 s glitch give no command (the glitch is rejected as too short).

Columns: t_s [s], pressure_hpa [hPa] (puff positive, sip negative).
Run from anywhere: /usr/bin/python3 tests/data/wheelchair/make_pressure_example.py
"""
import math
import pathlib
import random

SEED = 1515
TS = 0.01
EDGE_S = 0.04
DURATION_S = 14.0
NOISE_HPA = 0.2
DRIFT_HPA = 1.5
TREMOR = 0.15
PULSES = [  # start [s], duration [s], height [hPa]
    (1.0, 1.0, 10.0),   # puff 1 s: forward
    (3.5, 1.0, -9.0),   # sip 1 s: left
    (6.0, 0.5, 11.0),   # puff 0.5 s: stop
    (8.0, 1.0, 2.0),    # sub-threshold puff: nothing
    (10.0, 1.0, 18.0),  # hard puff: stop at once, whatever its length
    (12.5, 0.2, 10.0),  # glitch: too short
]

rng = random.Random(SEED)
tremor = [(rng.uniform(5.0, 8.0), rng.uniform(0.0, 2.0 * math.pi)) for _ in PULSES]
rows = []
k = 0
while k * TS <= DURATION_S + 1e-9:
    t = round(k * TS, 9)
    x = DRIFT_HPA * t / DURATION_S + rng.gauss(0.0, NOISE_HPA)
    for (start, dur, height), (f, phase) in zip(PULSES, tremor):
        u = t - start
        shape = 0.0
        if 0.0 <= u < EDGE_S:
            shape = u / EDGE_S
        elif EDGE_S <= u < dur:
            shape = 1.0
        elif dur <= u < dur + EDGE_S:
            shape = 1.0 - (u - dur) / EDGE_S
        x += height * shape * (1.0 + TREMOR * math.sin(2.0 * math.pi * f * t + phase))
    rows.append(f"{t:.2f},{x:.3f}")
    k += 1

out = pathlib.Path(__file__).resolve().parents[3] / "resources" / "examples" / "sip_puff_pressure_hpa.csv"
header = [
    "# Example sip-and-puff calibration recording in hPa (not patient data): forward, left, stop, a sub-threshold",
    "# puff, a hard puff (18 hPa) and a 0.2 s glitch; 5-8 Hz tremor 15 %, noise 0.2 hPa, drift +1.5 hPa (seed 1515).",
    "# Made by tests/data/wheelchair/make_pressure_example.py.",
    "t_s,pressure_hpa",
]
out.write_text("\n".join(header + rows) + "\n")
