#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Times scipy.signal.dlsim on the ideal closed loop of the average patient: the baseline of the loop benchmark.
"""Usage: /usr/bin/python3 tests/bench/make_scipy_baseline.py [--repeats N] [--settling S] [--json]

The loop is the one of tests/data/make_reference.py: the average patient (beta 30.5, xi 0.69,
wn 14.4), ZOH at Ts = 1 ms, the z-plane PID of the SPEC's method 1 (te = --settling, default 4 s
as `rehabctl eenm design`), derivative on the error, double precision, no converters. It is
written in state space with the 2-DOF controller (4 states, outputs y and u) and run with
scipy.signal.dlsim for 10 s and 100 s. Building the system is not timed. A loop step is one
sample. The best of --repeats runs is reported.
"""

import argparse
import json
import os
import sys
import time

import numpy as np
import scipy
import scipy.signal as sig

sys.dont_write_bytecode = True  # leave no __pycache__ in tests/data
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data"))
import make_reference as ref  # noqa: E402  (the reference loop, shared so that both time the same thing)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--settling", type=float, default=4.0)
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = parser.parse_args()
    if args.repeats < 1 or not args.settling > 0.0:
        parser.error("--repeats must be at least 1 and --settling above 0")

    beta, xi, wn, ts = 30.5, 0.69, 14.4, 1e-3
    gains = ref.zplane_gains(*ref.c2d(beta, xi, wn, ts), ts, args.settling)
    a, b, c, d = ref.closed_loop_ss(ref.plant_ss(beta, xi, wn, ts), ts, gains, "error")
    system = (a, b, c, d, ts)

    results = []
    for duration in (10.0, 100.0):
        n = ref.sample_count(ts, duration)
        r = np.ones(n)
        t = np.arange(n) * ts
        best = float("inf")
        for _ in range(args.repeats):
            start = time.perf_counter()
            _, out, _ = sig.dlsim(system, r, t=t)
            best = min(best, time.perf_counter() - start)
        final_y = float(out[-1, 0])
        if not abs(final_y - 1.0) < 1e-3:
            sys.exit(f"the loop did not settle at the setpoint (y = {final_y}); the baseline would be meaningless")
        results.append({"durationS": duration, "samples": n, "bestSeconds": best, "stepsPerSecond": n / best,
                        "finalY": final_y})

    if args.json:
        print(json.dumps({"tool": f"scipy {scipy.__version__} dlsim", "numpy": np.__version__,
                          "gains": dict(zip(("Kp", "Ki", "Kd"), gains)), "repeats": args.repeats,
                          "runs": results}))
    else:
        print(f"scipy {scipy.__version__} (numpy {np.__version__}) dlsim, average patient, Ts = 1 ms, "
              f"z-plane PID te = {args.settling:g} s (Kp {gains[0]:.6g}, Ki {gains[1]:.6g}, Kd {gains[2]:.6g}), "
              f"derivative on the error, best of {args.repeats}")
        for res in results:
            print(f"  {res['durationS']:g} s ({res['samples']} steps): {res['bestSeconds'] * 1e3:.3f} ms, "
                  f"{res['stepsPerSecond']:.4g} steps/s")


if __name__ == "__main__":
    main()
