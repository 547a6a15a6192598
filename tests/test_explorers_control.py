"""flightdyn.explorers.control_inputs and .yaw_damper: compute() of the input and yaw-damper
explorers against independent computations (expm/lsim-free: a step-by-step
matrix-exponential loop, numpy eigenvalues), then the wiring on the Agg/Image backend
(same artists, new data)."""

import math

import numpy as np
import pytest
import scipy.linalg

import flightdyn as fd
from flightdyn import explorers
from flightdyn.errors import InputError
from flightdyn.explorers import control_inputs_explorer as ci
from flightdyn.explorers import yaw_damper_explorer as yd


def _zoh_loop(A, B, t, u):
    """x_{k+1} = e^{A dt} x_k + int_0^dt e^{A s} ds B u_k, step by step (uniform grid)."""
    dt = t[1] - t[0]
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = A, B
    E = scipy.linalg.expm(M * dt)
    Phi, Gam = E[:n, :n], E[:n, n:]
    x = np.zeros((t.size, n))
    for k in range(t.size - 1):
        x[k + 1] = Phi @ x[k] + Gam @ u[k]
    return x


@pytest.mark.parametrize("inp,shape", [("delta_e", "doublet"), ("delta_a", "pulse"),
                                       ("delta_r", "step")])
def test_input_compute_against_a_zoh_loop(fc2, inp, shape):
    p = ci.InputParams(fc2, inp, shape, amplitude=-1.5, duration=2.5)
    s = ci.InputExplorer.compute(p)
    plant = (fd.longitudinal(fc2) if inp == "delta_e" else fd.lateral(fc2)).scaled()
    assert s.plant.states == plant.states
    amp = math.radians(-1.5)
    t = s.t_long
    on = (t >= 1.0 - 1e-9) & (t < 3.5 - 1e-9)
    second = (t >= 3.5 - 1e-9) & (t < 6.0 - 1e-9)
    u_ref = {"step": np.where(t >= 1.0 - 1e-9, amp, 0.0), "pulse": np.where(on, amp, 0.0),
             "doublet": np.where(on, amp, 0.0) - np.where(second, amp, 0.0)}[shape]
    np.testing.assert_allclose(s.u_long, u_ref, atol=1e-15)
    U = np.zeros((t.size, 2))
    U[:, plant.inputs.index(inp)] = u_ref
    ref = _zoh_loop(plant.A, plant.B, t, U)
    scale = np.max(np.abs(ref), axis=0)
    np.testing.assert_allclose(s.x_long / scale, ref / scale, atol=1e-9)
    for k in range(4):  # the printed peaks are the extremes of the response
        assert abs(s.peaks[k]) == pytest.approx(np.max(np.abs(ref[:, k])), rel=1e-9)
    assert f"{abs(s.peaks[0]):.5f}" in s.summary


def test_input_compute_zero_throttle_column_says_so(fc2):
    s = ci.InputExplorer.compute(ci.InputParams(fc2, "delta_T", "step", 10.0, 1.0))
    assert s.zero_input and "zero" in s.summary
    assert np.all(s.x_long == 0.0)


def test_input_step_summary_prints_the_dc_gain(fc2):
    """Step of delta_r at condition 2: steady states = G(0) x amplitude, G(0) = c(-A)^-1 b
    (the lateral plant is stable there)."""
    s = ci.InputExplorer.compute(ci.InputParams(fc2, "delta_r", "step", 2.0, 1.0))
    plant = fd.lateral(fc2).scaled()
    ss = np.linalg.solve(-plant.A, plant.B[:, 0]) * math.radians(2.0)
    line = [x for x in s.summary.splitlines() if x.startswith("steady state")][0]
    for name, v in zip(plant.states, ss):
        assert f"{name} {round(v, 5) + 0.0:+.5f}" in line


def test_input_compute_bad_names(fc2):
    with pytest.raises(InputError, match="input"):
        ci.InputExplorer.compute(ci.InputParams(fc2, "flaps"))
    with pytest.raises(InputError, match="shape"):
        ci.InputExplorer.compute(ci.InputParams(fc2, "delta_e", "ramp"))
    with pytest.raises(InputError, match="amplitude"):
        explorers.control_inputs(amplitude=20, backend="image")


def test_yaw_damper_compute_against_numpy(b747):
    fc = b747.condition(9)
    s = yd.YawDamperExplorer.compute(yd.YawDamperParams(fc, -0.8, 3.0))
    lat = fd.lateral(fc).scaled()
    # closed loop x' = (A - K b c) x + K b x_w, x_w' = (r - x_w)/tau, built here by hand
    b = lat.B[:, 0]
    A = np.zeros((5, 5))
    A[:4, :4] = lat.A + 0.8 * np.outer(b, np.eye(4)[3])
    A[:4, 4] = -0.8 * b
    A[4, 3], A[4, 4] = 1 / 3.0, -1 / 3.0
    lam = np.linalg.eigvals(A)
    np.testing.assert_allclose(np.sort_complex(s.roots), np.sort_complex(lam), atol=1e-10)
    # the doublet response (beta, r) with the damper, by the ZOH loop on the hand-built loop
    t = s.t
    u = np.zeros((t.size, 2))
    a = math.radians(2.0)
    u[(t >= 1 - 1e-9) & (t < 3 - 1e-9), 0] = a
    u[(t >= 3 - 1e-9) & (t < 5 - 1e-9), 0] = -a
    Bc = np.vstack([lat.B, np.zeros((1, 2))])
    ref = _zoh_loop(A, Bc, t, u)[:, [0, 3]]
    np.testing.assert_allclose(s.closed_loop, ref, atol=1e-10 * np.max(np.abs(ref)))
    open_ref = _zoh_loop(lat.A, lat.B, t, u)[:, [0, 3]]
    np.testing.assert_allclose(s.open_loop, open_ref, atol=1e-10 * np.max(np.abs(open_ref)))
    assert s.levels["dutch roll"]["mode"] == 1 and "dutch roll L1" in s.summary


@pytest.mark.parametrize("name", ["navion", "f104", "cv880", "b747"])
def test_yaw_damper_rates_by_the_airplanes_own_class(name, monkeypatch):
    """The closed loop is rated with the class of the airplane's data file (the plant
    does not carry it): Class I for the Navion, IV for the F-104, not the 747's III."""
    seen = []
    real = fd.control.closed_loop_levels

    def spy(*args, **kwargs):
        seen.append(kwargs.get("aircraft_class"))
        return real(*args, **kwargs)

    monkeypatch.setattr(fd.control, "closed_loop_levels", spy)
    fc = next(iter(fd.load_aircraft(name)))
    s = yd.YawDamperExplorer.compute(yd.YawDamperParams(fc, -0.5, 3.0))
    assert seen == [fc.aircraft_class] and fc.aircraft_class in ("I", "II", "III", "IV")
    want = real(fd.lateral(fc).scaled(), -0.5, fc.category, washout=3.0,
                aircraft_class=fc.aircraft_class)
    assert s.levels == want


def test_yaw_damper_zero_gain_is_the_bare_airplane(b747):
    fc = b747.condition(9)
    s = yd.YawDamperExplorer.compute(yd.YawDamperParams(fc, 0.0, 0.0))
    np.testing.assert_allclose(np.sort_complex(s.roots),
                               np.sort_complex(np.linalg.eigvals(fd.lateral(fc).A)), atol=1e-12)
    np.testing.assert_allclose(s.closed_loop, s.open_loop, atol=1e-15)
    assert s.levels["dutch roll"]["mode"] == fd.flying_qualities(fc).levels["dutch roll"]


def test_explorers_wiring_same_artists_new_data(fc2):
    e = explorers.control_inputs(backend="image")
    fig = e.figure
    e.controls["input"].value = "delta_a"
    e.controls["shape"].value = "pulse"
    e.controls["amplitude"].value = 2.0
    assert e.figure is fig and e.last_error is None
    s = ci.InputExplorer.compute(ci.InputParams(fc2, "delta_a", "pulse", 2.0, 2.0))
    plot, _ = e._sets["lateral"]
    np.testing.assert_allclose(plot.short.lines["p"].get_ydata(), s.x_short[:, 1])
    assert "pulse of δa" in e.summary()
    e.close()
    y = explorers.yaw_damper(backend="image")
    y.controls["gain"].value = -1.2
    st = yd.YawDamperExplorer.compute(yd.YawDamperParams(y.params().fc, -1.2, 3.0))
    np.testing.assert_allclose(y.closed_plot.lines["r"].get_ydata(), st.closed_loop[:, 1])
    y.controls["washout"].value = 0.0
    assert "no washout" in y.summary() and y.last_error is None
    y.close()


@pytest.mark.parametrize("gain", [-3.0, -1.2, -0.2, 0.0])
def test_yaw_damper_limits_hold_both_responses(gain):
    """The doublet responses with (solid) and without (grey) the damper share their axes:
    at every gain, the ends of the slider included, the y-limits hold both curves (at K =
    -3 the closed loop is a third of the open loop's size, and its limits once clipped the
    grey curves), also after the slider moved there from another gain."""
    for start in (gain, -0.7):
        y = explorers.yaw_damper(backend="image", gain=start)
        try:
            y.controls["gain"].value = gain
            s = y.state
            for k, ax in enumerate(y.closed_plot.axes):
                lo, hi = ax.get_ylim()
                for x in (s.open_loop[:, k], s.closed_loop[:, k]):
                    assert lo <= x.min() and x.max() <= hi, (start, gain, k)
        finally:
            y.close()


def test_yaw_damper_gain_sweep_blits_every_move():
    """The response limits hold the open loop, which the gain does not change, and the
    locus view is the condition's: across the whole gain slider every move is a blit, no
    axes are redrawn and no full draw is needed."""
    y = explorers.yaw_damper(backend="image")
    try:
        bm, slider = y.blit_manager, y.controls["gain"]
        values = [o[1] if isinstance(o, tuple) else o for o in slider.options]
        blits, axes, full = bm.blits, bm.axes_draws, bm.full_draws
        moves = 0
        for v in values[::12] + values[-1:]:
            moves += v != slider.value
            slider.value = v
            y.flush()
        assert (bm.blits - blits, bm.axes_draws, bm.full_draws) == (moves, axes, full)
    finally:
        y.close()


def test_amplitude_within_a_scale_step_keeps_the_limits(fc2):
    """The response is linear in the amplitude: the y-limits hold the response to the
    amplitude rounded up to 2.5, 5 or 10 of either sign, so moving the amplitude within
    such a step (or flipping its sign) changes no limit: a blit, not a full redraw."""
    e = explorers.control_inputs(backend="image", amplitude=2.5)
    try:
        plot, _ = e._sets["longitudinal"]
        axes = [*plot.short.axes, *plot.long.axes]
        e.controls["amplitude"].value = 3.0  # rounds up to 5 deg
        limits = [ax.get_ylim() for ax in axes]
        for amp in (4.5, -5.0, 3.0, -3.5):  # all round up to 5 deg
            before = e.state
            e.controls["amplitude"].value = amp
            assert [ax.get_ylim() for ax in axes] == limits, amp
            assert not e.needs_full_redraw(e.state, before) and e.redraw() == "blit"
            for ax, x in zip(axes, [*e.state.x_short.T, *e.state.x_long.T]):
                lo, hi = ax.get_ylim()
                assert lo <= x.min() and x.max() <= hi  # the data are within the limits
        e.controls["amplitude"].value = 8.0  # rounds up to 10: the limits grow
        assert all(ax.get_ylim()[1] - ax.get_ylim()[0] > lim[1] - lim[0]
                   for ax, lim in zip(axes[:1], limits[:1]))
        # the default amplitude, 1 deg, and the first steps up from it share the 2.5 step
        e.controls["amplitude"].value = 1.0
        limits = [ax.get_ylim() for ax in axes]
        for amp in (1.5, 2.0, 2.5, -2.5, 0.5, 0.0, -1.0, -0.5):  # through zero too
            e.controls["amplitude"].value = amp
            assert [ax.get_ylim() for ax in axes] == limits, amp
        # the limits are those of the response to 2.5 deg, either sign, by linearity
        assert np.allclose(e.state.scale_short[1], 2.5 / -0.5 * e.state.x_short)
    finally:
        e.close()


def test_step_greys_out_the_duration_slider():
    # a step has no duration: moving that slider would change nothing, so it is disabled
    e = explorers.control_inputs(shape="step", backend="image")
    assert e.controls["duration"].disabled
    e.controls["shape"].value = "pulse"
    assert not e.controls["duration"].disabled
    e.controls["duration"].value = 3.0
    assert "3.0 s" in e.summary()
    e.controls["shape"].value = "step"
    assert e.controls["duration"].disabled
    e.close()


@pytest.mark.parametrize("make", [explorers.control_inputs, explorers.yaw_damper])
def test_explorers_fit_a_laptop_column(make):
    # the browser test's laptop fit (1366 x 768, file browser open), checked from Python:
    # figure <= 920 px (9.2 in x 100 dpi, as the other explorers) and every control
    # row within the 934 px explorer box (tests/layout_budget.py)
    from layout_budget import FIGURE_PX, check_fits

    e = make(backend="image")
    try:
        fig_px, rows = check_fits(e)
        assert fig_px == pytest.approx(FIGURE_PX) and len(rows) >= 2
    finally:
        e.close()
