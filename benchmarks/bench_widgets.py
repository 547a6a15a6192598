"""Benchmark: one slider update of each explorer vs rebuilding its figure, same run.

Run: ``.venv/bin/python benchmarks/bench_widgets.py [--rounds 15]``

For each explorer of :mod:`flightdyn.explorers` (Agg canvas, the Image fallback) a
slider is "dragged" through a sequence of nearby values; per value it times, rounds
interleaved so that machine load hits all of them alike:

* compute: ``Explorer.compute(params)`` alone (flightdyn's physics for the new value);
* update (draw): compute + put the data in the same artists + ``figure.canvas.draw()``;
* update (blit): compute + artists + restore the cached background and
  ``draw_artist`` the changing artists (what the explorers do on a slider move), + the
  PNG the Image widget is sent (``Explorer.redraw``); where axes limits moved, the moved
  axes are redrawn first ('axes'), or, if they cannot be redrawn alone, the figure
  ('full'): the last column counts both;
* rebuild: compute + a new Figure with every plot built from scratch +
  ``canvas.draw()`` + its PNG (the naive baseline, e.g. ``interact`` with
  ``plt.subplots``, whose inline figure is sent as a PNG too: both sides pay one);
* png: encoding the Agg buffer alone (the fallback's extra cost; an ipympl canvas sends
  a diff image instead).

It prints the medians and the ratios rebuild / update. Goals: compute <= 5 ms, update
(blit) >= 10x faster than a rebuild. It checks that the blitted (and 'axes') pixels
equal a full draw and that the current-root marker holds the computed roots, and exits
non-zero if not.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

# Small (4x4) linear algebra: idle BLAS threads only add wake-up latency on a busy
# 2-core machine (see bench_response.py). Time single-threaded unless the caller sets it.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from flightdyn import explorers, plotting  # noqa: E402

GOAL_COMPUTE = 5e-3  # s
GOAL_RATIO = 10.0  # issue 19: update vs rebuild stays >= 10x


def _cases():
    """(label, factory, control name, drag values): small steps, like a slider drag."""
    return [
        ("spring-mass-damper (zeta)", lambda: explorers.spring_mass_damper(
            backend="image"), "zeta", np.round(np.arange(0.30, 0.60, 0.01), 2)),
        ("longitudinal (static margin)", lambda: explorers.longitudinal(
            backend="image"), "static_margin", np.round(np.arange(0.22, 0.07, -0.005), 3)),
        ("lateral (Cn_beta)", lambda: explorers.lateral(backend="image"), "Cn_beta",
         np.round(np.arange(0.150, 0.300, 0.002), 3)),
        ("root locus (static margin)", lambda: explorers.root_locus(backend="image"),
         "value", np.round(np.arange(0.22, 0.07, -0.005), 3)),
        ("yaw damper (gain)", lambda: explorers.yaw_damper(backend="image"), "gain",
         np.round(np.arange(-0.5, -1.5, -0.02), 2)),
        ("control inputs (amplitude)", lambda: explorers.control_inputs(backend="image"),
         "amplitude", np.round(np.arange(1.0, 6.0, 0.5), 1)),
        ("design map (Cn_beta)", lambda: explorers.design_map(backend="image"), "Cn_beta",
         np.round(np.arange(0.150, 0.300, 0.002), 3)),
    ]


def _params(ex, name, value):
    """The explorer's params with control ``name`` at ``value`` (nothing updated)."""
    w = ex.controls[name]
    w.unobserve(ex._on_change, names="value")
    try:
        w.value = float(value)
        return ex.params()
    finally:
        w.observe(ex._on_change, names="value")


def _rebuild(ex, state):
    """A new figure with the explorer's plots built from scratch, drawn once (the
    explorer's own build() on a fresh Figure: its plot attributes are restored after)."""
    keep = dict(vars(ex))
    fig = plotting.new_figure(figsize=tuple(ex.figure.get_size_inches()), layout="none")
    try:
        ex.build(fig, state)
        fig.canvas.draw()
    finally:
        vars(ex).clear()
        vars(ex).update(keep)
    return fig


def _redraw_keeping_regions(ex):
    """A full draw that records the axes' regions, as the BlitManager's own full draw
    after limits moved does (a plain one forgets them: the next limit change would be a
    full draw instead of a redraw of the moved axes)."""
    ex.blit_manager.draw(record_regions=True)


def bench(label, make, control, values, rounds):
    ex = make()
    canvas = ex.figure.canvas
    times = {k: [] for k in ("compute", "draw", "blit", "rebuild", "png")}
    ok = True
    hows = []
    k = 0
    prev = ex.state
    for _ in range(rounds):
        v = values[k % len(values)]
        k += 1
        p = _params(ex, control, v)
        t0 = time.perf_counter()
        state = ex.compute(p)
        times["compute"].append(time.perf_counter() - t0)

        v = values[k % len(values)]
        k += 1
        p = _params(ex, control, v)
        t0 = time.perf_counter()
        new = ex.compute(p)
        ex.draw(new, prev)
        prev = new
        canvas.draw()  # a full draw; the draw event re-caches the background
        times["draw"].append(time.perf_counter() - t0)
        _redraw_keeping_regions(ex)  # as after the explorer's own update (untimed)

        v = values[k % len(values)]
        k += 1
        p = _params(ex, control, v)
        t0 = time.perf_counter()
        state = ex.compute(p)
        ex.draw(state, prev)
        how = ex.redraw(ex.needs_full_redraw(state, prev))  # blit, or full if limits moved
        prev = state
        times["blit"].append(time.perf_counter() - t0)
        hows.append(how)
        if how in ("blit", "axes"):
            blitted = np.asarray(canvas.buffer_rgba()).copy()
            _redraw_keeping_regions(ex)
            if not np.array_equal(blitted, np.asarray(canvas.buffer_rgba())):
                print(f"FAIL {label}: {how} pixels differ from a full draw at {v}")
                ok = False
        marker = _current_marker(ex)
        if marker is not None:
            want = np.sort_complex(np.asarray(state.roots, dtype=complex))
            got = marker.get_offsets()
            got = np.sort_complex(got[:, 0] + 1j * got[:, 1])
            if not np.allclose(got, want, atol=1e-12):
                print(f"FAIL {label}: the current marker does not hold the roots at {v}")
                ok = False

        t0 = time.perf_counter()
        plotting.canvas_png(canvas)
        times["png"].append(time.perf_counter() - t0)

        t0 = time.perf_counter()
        plotting.canvas_png(_rebuild(ex, ex.compute(p)).canvas)
        times["rebuild"].append(time.perf_counter() - t0)
    med = {key: statistics.median(val) for key, val in times.items()}
    ex.close()
    return med, ok, (hows.count("full"), hows.count("axes"))


def _current_marker(ex):
    if hasattr(ex, "locus_plot"):
        return ex.locus_plot.current
    if hasattr(ex, "locus_plots"):
        return ex.locus_plots["Cl_beta"].current
    if hasattr(ex, "roots_plot"):
        return ex.roots_plot.points
    return None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--only", default="", help="only the explorers whose label "
                        "contains this text")
    args = parser.parse_args(argv)
    print("flightdyn.explorers: one slider update vs rebuilding the figure (Agg, medians)")
    print(f"  rounds: {args.rounds} per explorer; "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")
    header = (f"  {'explorer':30s} {'compute':>9s} {'upd/draw':>9s} {'upd/blit':>9s} "
              f"{'rebuild':>9s} {'png':>8s}  {'rebuild/draw':>12s} {'rebuild/blit':>12s}"
              "  full/axes redraws")
    print(header)
    ok_all, notes = True, []
    for label, make, control, values in _cases():
        if args.only not in label:
            continue
        med, ok, fulls = bench(label, make, control, values, args.rounds)
        ok_all &= ok
        r_draw = med["rebuild"] / med["draw"]
        r_blit = med["rebuild"] / med["blit"]
        ms = {k: v * 1e3 for k, v in med.items()}
        print(f"  {label:30s} {ms['compute']:7.2f}ms {ms['draw']:7.1f}ms {ms['blit']:7.1f}ms "
              f"{ms['rebuild']:7.1f}ms {ms['png']:6.1f}ms  {r_draw:11.1f}x {r_blit:11.1f}x"
              f"  {fulls[0]}/{fulls[1]} of {args.rounds}")
        if med["compute"] > GOAL_COMPUTE:
            notes.append(f"{label}: compute {ms['compute']:.2f} ms above the goal of "
                         f"{GOAL_COMPUTE * 1e3:g} ms")
        if r_blit < GOAL_RATIO:
            notes.append(f"{label}: update {r_blit:.1f}x faster than a rebuild, below the "
                         f"goal of {GOAL_RATIO:g}x")
    print(f"  goals: compute <= {GOAL_COMPUTE * 1e3:g} ms; rebuild/blit >= {GOAL_RATIO:g}x")
    for n in notes:
        print("NOTE: " + n)
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())
