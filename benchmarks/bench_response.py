"""Benchmark: flightdyn.response.free_response vs scipy.signal.lsim, same run.

Boeing 747, condition 2, longitudinal plant (Eq. 5.52, dimensional states
u, w [ft/s], q [rad/s], theta [rad]); free response from w(0) = 10 ft/s on
t = linspace(0, 600, 2001) s (zero input for lsim). Prints median times, the
speed-up (goal >= 10x), the largest difference relative to max |x| (goal <= 1e-10),
and the per-call cost over 1000 repeated calls (mean and median). Also
times a ZOH elevator step (forced_response vs lsim(interp=False)) for information.

Exits non-zero if the answers disagree (difference > 1e-10 relative).

Run: .venv/bin/python benchmarks/bench_response.py
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

# Both sides work on 4x4 matrices, where BLAS threads only add wake-up latency: idle
# OpenBLAS threads spinning after one call were seen to slow the next call ~30x on a
# busy 2-core machine. Time both single-threaded unless the caller sets the variable.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from scipy import signal  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import flightdyn as fd  # noqa: E402
from flightdyn.response import (  # noqa: E402
    forced_response,
    free_response,
    simulate,
    step_input,
)

GOAL_RATIO = 10.0
GOAL_DIFF = 1e-10


def median_times(fast, slow, rounds: int, per_round: int = 5) -> tuple[float, float]:
    """Median wall times [s] of fast() and slow(), calls interleaved round by round.

    Interleaving exposes both to the same machine load, so their ratio is fair even
    on a busy machine; each round times one slow() and ``per_round`` fast() calls.
    """
    fast()
    slow()
    tf, ts = [], []
    for _ in range(rounds):
        t0 = time.perf_counter()
        slow()
        ts.append(time.perf_counter() - t0)
        for _ in range(per_round):
            t0 = time.perf_counter()
            fast()
            tf.append(time.perf_counter() - t0)
    return statistics.median(tf), statistics.median(ts)


def main() -> int:
    fc = fd.load_aircraft("b747").condition(2)
    lon = fd.longitudinal(fc)
    A, B = lon.A, lon.B
    n, m = B.shape
    C, D = np.eye(n), np.zeros((n, m))
    t = np.linspace(0.0, 600.0, 2001)
    x0 = np.array([0.0, 10.0, 0.0, 0.0])  # w(0) = 10 ft/s (about 2 deg of alpha)
    zero = np.zeros((t.size, m))

    def ours():
        return free_response(lon, x0, t)

    def theirs():
        return signal.lsim((A, B, C, D), zero, t, X0=x0)[2]

    x_ours, x_lsim = ours(), theirs()
    scale = float(np.max(np.abs(x_lsim)))
    diff = float(np.max(np.abs(x_ours - x_lsim))) / scale

    t_ours, t_lsim = median_times(ours, theirs, rounds=50)
    ratio = t_lsim / t_ours

    def per_call_us(fn) -> tuple[float, float]:
        """Mean and median cost of one call over 1000 repeated calls [us]."""
        times = np.empty(1000)
        t1 = time.perf_counter()
        for i in range(1000):
            ti = time.perf_counter()
            fn()
            times[i] = time.perf_counter() - ti
        mean = (time.perf_counter() - t1) / 1000
        return mean * 1e6, float(np.median(times)) * 1e6

    per_call = per_call_us(ours)
    per_call_sim = per_call_us(lambda: simulate(lon, t, x0=x0))

    # forced (ZOH) elevator step, for information
    de = step_input(t, amplitude=np.radians(-1.0))
    U = np.column_stack([de, np.zeros_like(de)])

    def ours_forced():
        return forced_response(lon, t, {"delta_e": de}, x0=x0).x

    def lsim_forced():
        return signal.lsim((A, B, C, D), U, t, X0=x0, interp=False)[2]

    xf, xl = ours_forced(), lsim_forced()
    diff_f = float(np.max(np.abs(xf - xl))) / float(np.max(np.abs(xl)))
    tf_ours, tf_lsim = median_times(ours_forced, lsim_forced, rounds=30)

    print("flightdyn free_response vs scipy.signal.lsim")
    print("  plant: Boeing 747 condition 2, longitudinal (Eq. 5.52), x0 = (0, 10 ft/s, 0, 0)")
    print(f"  grid : t = linspace(0, 600, {t.size}) s; "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")
    print(f"  free_response median : {t_ours * 1e6:10.1f} us")
    print(f"  lsim median          : {t_lsim * 1e6:10.1f} us")
    print(f"  speed-up             : {ratio:10.1f} x   (goal >= {GOAL_RATIO:g} x)")
    print(f"  max |diff| / max |x| : {diff:10.2e}     (goal <= {GOAL_DIFF:g})")
    print("  1000 repeated calls, per call (mean / median):")
    print(f"    free_response      : {per_call[0]:8.1f} / {per_call[1]:8.1f} us")
    print(f"    simulate           : {per_call_sim[0]:8.1f} / {per_call_sim[1]:8.1f} us"
          "   (free response + stability flag)")
    print("forced_response (elevator step -1 deg, ZOH) vs lsim(interp=False), for information")
    print(f"  forced_response median : {tf_ours * 1e6:10.1f} us")
    print(f"  lsim median            : {tf_lsim * 1e6:10.1f} us")
    print(f"  speed-up               : {tf_lsim / tf_ours:10.1f} x")
    print(f"  max |diff| / max |x|   : {diff_f:10.2e}")

    ok = True
    if not diff <= GOAL_DIFF:
        print(f"FAIL: free responses disagree ({diff:.2e} > {GOAL_DIFF:g})")
        ok = False
    if not diff_f <= GOAL_DIFF:
        print(f"FAIL: forced responses disagree ({diff_f:.2e} > {GOAL_DIFF:g})")
        ok = False
    if ratio < GOAL_RATIO:
        print(f"NOTE: speed-up {ratio:.1f} x is below the goal of {GOAL_RATIO:g} x")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
