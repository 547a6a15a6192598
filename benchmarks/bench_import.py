"""Benchmark: how long ``import flightdyn`` takes (no matplotlib), against baselines, same run.

Each import is timed in a fresh interpreter (``python -c``: the clock starts after the
interpreter is up, so only the import is timed), repeated; the median is printed. Baselines,
timed the same way in the same run:

- ``import numpy``: the floor (the compute API is numpy arrays);
- ``import numpy, scipy.linalg, scipy.optimize, scipy.signal``: what the package imported at
  the top of its modules before these imports were moved into the functions that need them.

Goal: ``import flightdyn`` <= 0.3 s, and neither scipy nor matplotlib imported by it (the
plotting and widget modules load on first use, scipy submodules inside the functions that
call them). Timings on a shared machine are noisy; the ratio to the numpy floor is steadier.
Exits non-zero only if ``import flightdyn`` pulls in scipy or matplotlib.

Run: .venv/bin/python benchmarks/bench_import.py [REPEATS]
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOAL_S = 0.3

TIMER = (
    "import json, sys, time\n"
    "t0 = time.perf_counter()\n"
    "{stmt}\n"
    "dt = time.perf_counter() - t0\n"
    "heavy = sorted({{m.split('.')[0] for m in sys.modules}} & {{'scipy', 'matplotlib'}})\n"
    "print(json.dumps([dt, heavy]))\n"
)


def time_import(stmt: str, repeats: int) -> tuple[float, list[float], list[str]]:
    """Median [s], all times [s], and the heavy packages the statement imported."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH", "")]))
    times, heavy = [], []
    for _ in range(repeats):
        out = subprocess.run([sys.executable, "-c", TIMER.format(stmt=stmt)], cwd=ROOT, env=env,
                             capture_output=True, text=True, check=True, timeout=120).stdout
        dt, heavy = json.loads(out)
        times.append(dt)
    return statistics.median(times), times, heavy


def main(repeats: int = 7) -> int:
    # one throw-away run of each: the first import after an install compiles .pyc files
    cases = {
        "import numpy": "import numpy",
        "numpy + scipy.linalg/optimize/signal": (
            "import numpy, scipy.linalg, scipy.optimize, scipy.signal"),
        "import flightdyn": "import flightdyn",
    }
    for stmt in cases.values():
        time_import(stmt, 1)
    results = {name: time_import(stmt, repeats) for name, stmt in cases.items()}
    floor = results["import numpy"][0]
    print(f"import times, median of {repeats} fresh interpreters ({sys.executable}):")
    for name, (median, times, heavy) in results.items():
        spread = f"{min(times):.3f}-{max(times):.3f}"
        print(f"  {name:40s} {median:6.3f} s  (range {spread} s, {median / floor:4.1f}x numpy)"
              + (f"  imports {', '.join(heavy)}" if heavy and name == "import flightdyn" else ""))
    fd_median, _, fd_heavy = results["import flightdyn"]
    eager = results["numpy + scipy.linalg/optimize/signal"][0]
    print(f"import flightdyn: {fd_median:.3f} s (goal <= {GOAL_S} s: "
          f"{'met' if fd_median <= GOAL_S else 'NOT met'}); "
          f"{fd_median / eager:.2f}x the eager numpy + scipy imports, "
          f"{fd_median - floor:+.3f} s over numpy alone")
    if fd_heavy:
        print(f"FAIL: import flightdyn imports {', '.join(fd_heavy)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 7))
