"""Tests of the mode-shape animation explorer (flightdyn.explorers.mode_animation).

compute() is tested directly against fd.flight_path and the notes' periods; the widget
(Agg + Image backend, no browser) against the drawn artists.
"""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.errors import InputError
from flightdyn.explorers.mode_animation_explorer import (
    AMPLITUDE,
    N_FRAMES,
    ModeShapeExplorer,
    ModeShapeParams,
    mode_animation,
)


def test_compute_phugoid_path_is_the_flight_path(fc2):
    s = ModeShapeExplorer.compute(ModeShapeParams(fc2, "longitudinal", "phugoid", 10.0, 20.0))
    lon_s = fd.longitudinal(fc2).scaled()
    # two phugoid periods, T = 46.9 s (Eq. 5.58)
    assert s.path.t[-1] == pytest.approx(2 * 46.9, rel=0.005)
    ref = fd.flight_path(lon_s, "phugoid", np.linspace(0.0, s.path.t[-1], N_FRAMES),
                         amplitude=AMPLITUDE)
    np.testing.assert_allclose(s.path.h, ref.h, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(s.path.theta, ref.theta, rtol=1e-12, atol=1e-15)
    k = int(np.argmin(np.abs(ref.t - 20.0)))
    assert s.k == k and s.t == ref.t[k]
    assert f"h = {ref.h[k]:+.2f} ft" in s.summary
    assert f"theta = {ref.theta[k]:+.4f} rad" in s.summary
    assert "height scale x10" in s.summary and "(stable)" in s.summary
    # a time step reuses the cached path (no recomputation per frame)
    s2 = ModeShapeExplorer.compute(ModeShapeParams(fc2, "longitudinal", "phugoid", 10.0, 40.0))
    assert s2.path is s.path and s2.k > s.k


def test_compute_lateral_modes(fc2, b747):
    s = ModeShapeExplorer.compute(ModeShapeParams(fc2, "lateral", "dutch roll", 5.0, 0.0))
    assert s.path.t[-1] == pytest.approx(2 * 8.45, rel=0.005)  # Eq. (5.96)
    assert s.path.phi[0] == pytest.approx(AMPLITUDE)  # phi is the largest component
    fc10 = b747.condition(10)
    s = ModeShapeExplorer.compute(ModeShapeParams(fc10, "lateral", "spiral", 1.0, 600.0))
    assert "(unstable)" in s.summary
    lam = next(m for m in fd.modes(fd.lateral(fc10)) if m.name == "spiral").eigenvalue.real
    assert s.path.t[-1] == pytest.approx(600.0)  # 3 / lambda = 655 s, capped
    r = s.path.response.state("r")
    assert r[-1] / r[0] == pytest.approx(math.exp(lam * 600.0), rel=1e-9)


def test_widget_time_steps_blit_and_move_the_symbol(fc2):
    ex = mode_animation(axis="longitudinal", mode="phugoid", backend="image")
    try:
        time = ex.controls["time"]
        assert len(time.options) == N_FRAMES and ex.play.max == N_FRAMES - 1
        assert ex.play_link.source == (ex.play, "value")
        assert ex.play_link.target == (time, "index")
        full0, blits0 = ex.blit_manager.full_draws, ex.blit_manager.blits
        png = ex.view.value
        time.value = time.options[60][1]
        assert ex.blit_manager.full_draws == full0  # only the animated artists were redrawn
        assert ex.blit_manager.blits == blits0 + 1 and ex.view.value != png
        fp, view = ex.state.path, ex.plot.views[0]
        X = np.column_stack([view.outline, np.ones(len(view.outline))])
        M = np.linalg.lstsq(X, view.marker.get_xy()[:len(view.outline)], rcond=None)[0]
        assert math.atan2(M[0, 1], M[0, 0]) == pytest.approx(fp.theta[60], abs=1e-12)
        assert ex.plot.cursor.get_xdata()[0] == fp.t[60]
        assert f"t = {fp.t[60]:.1f} s" in ex.summary()
        # a mode change resets the time slider and the exaggeration, and redraws fully
        ex.controls["mode"].value = "short period"
        assert ex.controls["time"].value == 0.0
        assert ex.state.path.t[-1] < 30.0
        assert ex.controls["exaggeration"].value == ex.plot.exaggeration
        assert ex.blit_manager.full_draws > full0
        ex.controls["exaggeration"].value = 200.0
        assert ex.plot.views[0].ax.get_aspect() == 200.0
        assert "\u00d7200" in ex.plot.views[0].ax.get_ylabel()
    finally:
        ex.close()


def test_widget_lateral_condition_change(b747):
    ex = mode_animation(axis="lateral", mode="spiral", backend="image")
    try:
        ex.controls["condition"].value = "10"
        assert ex.controls["mode"].value == "spiral"
        assert "condition 10" in ex.summary() and "(unstable)" in ex.summary()
        rear = ex.plot.views[1]
        ex.controls["time"].value = ex.controls["time"].options[100][1]
        fp = ex.state.path
        assert rear.symbol_angle_of(rear.marker) == pytest.approx(-fp.phi[100], abs=1e-12)
    finally:
        ex.close()


def test_bad_arguments():
    with pytest.raises(InputError, match="axis"):
        mode_animation(axis="vertical", backend="image")
    with pytest.raises(InputError, match="mode"):
        mode_animation(axis="longitudinal", mode="dutch roll", backend="image")
    with pytest.raises(InputError, match="condition"):
        mode_animation(condition=3, backend="image")
    with pytest.raises(InputError, match="exaggeration"):
        mode_animation(exaggeration=0.0, backend="image")
    with pytest.raises(InputError, match="aircraft"):
        mode_animation(aircraft=747, backend="image")


@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_explorer_fits_a_laptop_column(axis):
    # the browser test's laptop fit (1366 x 768, file browser open), checked from Python:
    # figure <= 920 px (9.2 in x 100 dpi, as the other explorers) and every control
    # row (condition, mode, exaggeration; play, time) within the 934 px explorer box
    from layout_budget import FIGURE_PX, check_fits

    ex = mode_animation(axis=axis, backend="image")
    try:
        fig_px, rows = check_fits(ex)
        assert fig_px == pytest.approx(FIGURE_PX) and len(rows) == 3  # + aircraft
    finally:
        ex.close()


@pytest.mark.parametrize("axis, mode", [("longitudinal", "phugoid"), ("lateral", "dutch roll")])
def test_explorer_draws_the_stated_exaggeration_exactly(axis, mode):
    # fixed subplot margins (no layout engine): the drawn aspect of the path view is the
    # exaggeration the status line and axis label state, to rounding, on matplotlib 3.10
    # and 3.11 (a constrained-layout figure is only within apply_aspect's 0.5 % dead band)
    ex = mode_animation(axis=axis, mode=mode, backend="image")
    try:
        ex.figure.canvas.draw()
        E = ex.state.exaggeration
        ax = next(a for a in ex.figure.axes if a.get_aspect() != "auto")
        (x0, y0), (x1, y1) = ax.transData.transform([(0.0, 0.0), (1000.0, 1000.0)])
        assert abs((y1 - y0) / (x1 - x0)) == pytest.approx(E, rel=1e-9)
        assert f"\u00d7{E:g}" in ex.state.status_html
    finally:
        ex.close()
