"""Benchmark: tracked parameter sweep (flightdyn.loci.sweep) vs a naive per-point loop.

Run: ``.venv/bin/python benchmarks/bench_sweep.py [--points 1000] [--repeat 50]``

For the static-margin sweep of Fig. 5.7 (longitudinal) and the C_n_beta sweep of
Fig. 5.12 (lateral), 747 condition 2, it times in the same run:

* ``sweep``: the vectorised, branch-tracked, named locus;
* naive: one plant per value (``fd.longitudinal(fc.with_static_margin(v))``),
  ``np.linalg.eigvals``, and the same least-squared-distance matching to the previous
  point, in a Python loop;
* naive + names: the same, plus ``fd.modes`` per value for the mode names (what
  ``sweep`` returns).

It prints median times and ratios, checks that the eigenvalue sets agree at every
point and that the names agree, and exits non-zero if they do not.
"""

from __future__ import annotations

import argparse
import itertools
import os
import statistics
import sys
import time

import numpy as np

import flightdyn as fd
from flightdyn.loci import sweep

GOAL_MS = 5.0
GOAL_RATIO = 3.0
PERMS = np.array(list(itertools.permutations(range(4))))


def build(fc, parameter, value, axis):
    f = fc.with_static_margin(value) if parameter == "static_margin" else fc.replace(
        **{parameter: value})
    return (fd.longitudinal if axis == "longitudinal" else fd.lateral)(f)


def naive(fc, parameter, values, axis, names=False):
    """Per-point loop: plant, eigvals, matching to the previous point (and fd.modes)."""
    lam = np.empty((len(values), 4), dtype=complex)
    out = np.empty((len(values), 4), dtype="<U20")
    prev = None
    for i, v in enumerate(values):
        plant = build(fc, parameter, v, axis)
        e = np.linalg.eigvals(plant.A).astype(complex)
        if prev is not None:
            cost = (np.abs(e[PERMS] - prev) ** 2).sum(axis=1)
            e = e[PERMS[np.argmin(cost)]]
        lam[i] = prev = e
        if names:
            for m in fd.modes(plant):
                for root in m.roots:
                    out[i, np.argmin(np.abs(e - root))] = m.name
    return lam, out


def timed_ms(repeat, func, *args, **kwargs) -> tuple[float, float]:
    """Median and minimum wall time [ms] of ``repeat`` calls."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        func(*args, **kwargs)
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times), 1e3 * min(times)


def compare(loc, lam, names) -> tuple[float, int]:
    """Largest root-set difference (relative to max |lambda|) and name mismatches."""
    worst, bad_names = 0.0, 0
    scale = np.abs(lam).max()
    for i in range(len(lam)):
        cost = (np.abs(loc.eigenvalues[i][PERMS] - lam[i]) ** 2).sum(axis=1)
        p = PERMS[np.argmin(cost)]  # fast column p[k] <-> naive column k
        worst = max(worst, float(np.abs(loc.eigenvalues[i][p] - lam[i]).max()) / scale)
        bad_names += int(np.any(loc.mode_names[i][p] != names[i]))
    return worst, bad_names


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=50, help="repeats of the fast sweep")
    ap.add_argument("--naive-repeat", type=int, default=5)
    args = ap.parse_args(argv)
    fc = fd.load_aircraft("b747").condition(2)
    n = args.points
    cases = [
        ("static_margin", np.linspace(0.22, -0.05, n), "longitudinal", "Fig. 5.7"),
        ("Cn_beta", np.linspace(-0.07, 0.69, n), "lateral", "Fig. 5.12"),
    ]
    # a root at a (near-)double root is only defined to ~sqrt(eps |A|); elsewhere ~eps
    tolerance = 1e-6
    failed = False
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"flightdyn.loci.sweep, {n} points, 747 condition 2 (median of {args.repeat} / "
          f"{args.naive_repeat} runs; {os.cpu_count()} CPUs, load average {load:.2f})")
    print(f"{'sweep':<28}{'sweep ms':>10}{'naive ms':>10}{'ratio':>8}"
          f"{'+names ms':>11}{'ratio':>8}{'max |d lambda|':>16}{'names':>7}")
    for parameter, values, axis, fig in cases:
        sweep(fc, parameter, values, axis=axis)  # warm up
        t_fast, t_min = timed_ms(args.repeat, sweep, fc, parameter, values, axis=axis)
        t_naive, _ = timed_ms(args.naive_repeat, naive, fc, parameter, values, axis)
        t_named, _ = timed_ms(args.naive_repeat, naive, fc, parameter, values, axis, names=True)
        loc = sweep(fc, parameter, values, axis=axis)
        lam, names = naive(fc, parameter, values, axis, names=True)
        worst, bad = compare(loc, lam, names)
        ok = worst <= tolerance and bad == 0
        failed |= not ok
        label = f"{parameter} ({fig}, {axis[:3]})"
        print(f"{label:<28}{t_fast:>10.2f}{t_naive:>10.1f}{t_naive / t_fast:>7.0f}x"
              f"{t_named:>11.1f}{t_named / t_fast:>7.0f}x{worst:>16.1e}{bad:>7d}"
              f"  {loc.method}")
        goals = (f"  sweep min {t_min:.2f} ms; "
                 f"goal median <= {GOAL_MS:g} ms: {'met' if t_fast <= GOAL_MS else 'MISSED'}; "
                 f"ratio >= {GOAL_RATIO:g}x: "
                 f"{'met' if t_naive / t_fast >= GOAL_RATIO else 'MISSED'}")
        print(goals)
    if failed:
        print(f"FAIL: sweep and the naive loop disagree (roots to {tolerance:g} relative, "
              "or names)")
        return 1
    print("eigenvalue sets and names agree at every point")
    return 0


if __name__ == "__main__":
    sys.exit(main())
