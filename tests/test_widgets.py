"""flightdyn.widgets: drive every explorer without a browser (Agg, Image fallback).

After each control change the artists must hold exactly what the package computes for
that value, the figure must be the same object (updated, not rebuilt), and the text
outputs (mode table, summary) must follow.
"""

import io
import threading

import matplotlib
import numpy as np
import pytest

import flightdyn as fd
from flightdyn import loci, phasors, response, widgets
from flightdyn.errors import InputError


def _xy(z):
    z = np.asarray(z, dtype=complex)
    return np.column_stack([z.real, z.imag])


def _same_points(offsets, roots, atol=1e-9):
    """The marker offsets are these roots (as a multiset, any order)."""
    off = np.asarray(offsets, dtype=float)
    want = _xy(roots)
    assert off.shape == want.shape
    key = lambda a: np.lexsort((np.round(a[:, 1], 7), np.round(a[:, 0], 7)))  # noqa: E731
    np.testing.assert_allclose(off[key(off)], want[key(want)], atol=atol)


def _classes(w):
    return set(w._dom_classes)


def test_backend_detection(monkeypatch):
    # tests run on Agg (or another non-ipympl backend): the Image fallback
    assert widgets.active_backend() == "image"
    for name in ("module://ipympl.backend_nbagg", "widget", "ipympl"):
        monkeypatch.setitem(matplotlib.rcParams, "backend", name)
        assert widgets.active_backend() == "ipympl"
    with pytest.raises(InputError, match="backend"):
        widgets.spring_mass_damper_explorer(backend="tk")


# -- spring-mass-damper ------------------------------------------------------------------

@pytest.fixture(scope="module")
def smd():
    ex = widgets.spring_mass_damper_explorer(zeta=0.3, wn=1.0)
    yield ex
    ex.close()


def test_smd_controls_css_and_display(smd):
    assert set(smd.controls) == {"zeta", "wn", "perturbation"}
    assert "flightdyn-explorer" in _classes(smd.widget)
    for name, w in smd.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)
    assert (smd.controls["zeta"].min, smd.controls["zeta"].max) == (0.0, 3.0)
    assert (smd.controls["wn"].min, smd.controls["wn"].max) == (0.1, 5.0)
    bundle = smd._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert bundle["text/plain"].startswith("<SpringMassDamperExplorer: zeta = 0.30")
    assert smd.backend == "image" and smd._view.value[:4] == b"\x89PNG"


@pytest.mark.parametrize("zeta, case", [(0.7, "underdamped"), (1.0, "critically damped"),
                                        (2.0, "overdamped"), (0.0, "undamped")])
def test_smd_each_damping_case(smd, zeta, case):
    fig, line = smd.figure, smd.response_plot.lines["x"]
    smd.controls["wn"].value = 2.0
    smd.controls["zeta"].value = zeta
    x, xd = response.spring_mass_damper_response(zeta, 2.0, smd.t, 1.0, 0.0)
    assert smd.figure is fig and smd.response_plot.lines["x"] is line
    np.testing.assert_array_equal(line.get_ydata(), x)
    np.testing.assert_array_equal(smd.response_plot.lines["xdot"].get_ydata(), xd)
    _same_points(smd.roots_plot.points.get_offsets(), fd.second_order_roots(zeta, 2.0))
    assert smd.roots_plot.label.get_text().startswith(case)
    assert f"damping case: {case}" in smd.summary()
    assert smd.mode_table_text == fd.format_mode_table(fd.modes(fd.spring_mass_damper(zeta, 2.0)))
    assert smd.last_error is None


def test_smd_velocity_perturbation(smd):
    smd.controls["zeta"].value = 0.3
    smd.controls["perturbation"].value = "velocity"
    x = smd.response_plot.lines["x"].get_ydata()
    assert x[0] == 0.0
    assert smd.response_plot.lines["xdot"].get_ydata()[0] == pytest.approx(1.0)
    assert "x(0) = 0, dx/dt(0) = 1" in smd.summary()
    smd.controls["perturbation"].value = "displacement"


def test_smd_float_noise_from_the_front_end_is_removed(smd):
    smd.controls["zeta"].value = 0.9999999999999999  # what a browser slider sends for 1.0
    assert smd.state["zeta"] == 1.0 and smd.state["case"] == "critically damped"
    smd.controls["zeta"].value = 0.3


def test_smd_stale_browser_echo_is_ignored(smd):
    """A cell sets zeta twice; the browser's float copy of the first arrives last."""
    zeta = smd.controls["zeta"]
    zeta.value = 1.0
    zeta.value = 0.15
    zeta.set_state({"value": 0.9999999999999999})  # as a front-end message does
    assert zeta.value == 0.15 and smd.state["zeta"] == 0.15
    zeta.set_state({"value": 0.15000000000000002})  # the copy of the latest: harmless
    assert smd.state["zeta"] == 0.15
    zeta.set_state({"value": 0.5})  # a move by the user
    assert smd.state["zeta"] == 0.5
    zeta.value = 0.3


def test_smd_slider_is_clamped_to_physical_values(smd):
    smd.controls["zeta"].value = -1.0
    assert smd.controls["zeta"].value == 0.0
    smd.controls["wn"].value = 0.0
    assert smd.controls["wn"].value == pytest.approx(0.1)


def test_smd_slider_moves_are_blitted(smd):
    smd.controls["zeta"].value = 0.30
    blits = smd._blit.blits
    smd.controls["zeta"].value = 0.31
    assert smd._blit.blits == blits + 1


# -- longitudinal -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def lon_ex():
    ex = widgets.longitudinal_explorer("b747", condition=2)
    yield ex
    ex.close()


def test_longitudinal_controls(lon_ex, fc2):
    sm = lon_ex.controls["static_margin"]
    assert sm.min <= -0.05 and sm.max >= 0.30
    assert sm.value == pytest.approx(fc2.static_margin)
    assert set(lon_ex.controls) == {"static_margin", "condition"}
    assert lon_ex.controls["condition"].value == "2"
    for name, w in lon_ex.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)
    assert "flightdyn-explorer" in _classes(lon_ex.widget)


def test_longitudinal_artists_hold_the_package_values(lon_ex, fc2):
    fig = lon_ex.figure
    n_axes = len(fig.axes)
    line = lon_ex.response_plot.short.lines["alpha"]
    current = lon_ex.locus_plot.current
    table_before = lon_ex.mode_table_text
    lon_ex.controls["static_margin"].value = 0.05
    plant = fd.longitudinal(fc2.with_static_margin(0.05))
    # the current-point marker holds the eigenvalues of the plant at that static margin
    _same_points(current.get_offsets(), np.linalg.eigvals(plant.A), atol=1e-10)
    assert lon_ex.locus_plot.current is current
    # the response lines hold free_response of the scaled plant (Eq. 5.59), unit alpha
    scaled = plant.scaled()
    x0 = response.unit_perturbation(scaled, "alpha")
    t = line.get_xdata()
    np.testing.assert_allclose(line.get_ydata(), response.free_response(scaled, x0, t)[:, 1],
                               rtol=1e-12, atol=1e-14)
    tl = lon_ex.response_plot.long.lines["theta"].get_xdata()
    np.testing.assert_allclose(lon_ex.response_plot.long.lines["theta"].get_ydata(),
                               response.free_response(scaled, x0, tl)[:, 3], atol=1e-12)
    # phasors of both modes
    ms = fd.modes(scaled)
    ph = phasors.phasor(scaled, ms[0])
    arrow = lon_ex.phasor_plots[0].arrows["q"]
    k = ph.states.index("q")
    assert arrow.xy == pytest.approx((ph.values[k].real, ph.values[k].imag))
    assert lon_ex.phasor_plots[1].title.get_text().startswith("phugoid")
    # the mode table changed and is the package's
    assert lon_ex.mode_table_text != table_before
    assert lon_ex.mode_table_text == fd.format_mode_table(ms)
    assert lon_ex.mode_table.value == fd.mode_table_html(ms)
    assert "static margin = 0.0500" in lon_ex.summary()
    # the same figure, updated
    assert lon_ex.figure is fig and len(fig.axes) == n_axes
    assert lon_ex.response_plot.short.lines["alpha"] is line


def test_longitudinal_locus_is_the_sweep_over_the_slider(lon_ex, fc2, locus_steps):
    sm = lon_ex.controls["static_margin"]
    locus = lon_ex.state["locus"]
    assert locus.values[0] == pytest.approx(sm.max) and locus.values[-1] == pytest.approx(sm.min)
    ref = loci.sweep(fc2, "static_margin", locus.values)
    np.testing.assert_allclose(locus.eigenvalues, ref.eigenvalues)
    starts, _ = locus_steps(lon_ex.locus_plot.branches)
    assert len(starts) == (len(locus.values) - 1) * 4
    np.testing.assert_allclose(starts[:, 1], locus.eigenvalues[:-1].T.ravel().imag)
    # not recomputed per slider move
    sm.value = 0.1
    assert lon_ex.state["locus"] is locus


def test_longitudinal_unstable_is_labelled_and_readable(lon_ex):
    lon_ex.controls["static_margin"].value = -0.04
    status = lon_ex.response_plot.long.status.get_text()
    assert status.startswith("unstable: phugoid, t_double = ")
    assert lon_ex.response_plot.long.clipped
    lo, hi = lon_ex.response_plot.long.axes[0].get_ylim()
    assert max(abs(lo), abs(hi)) < 10.0
    assert "unstable: phugoid" in lon_ex.summary()
    assert "third oscillatory" in lon_ex.mode_table_text


def test_longitudinal_condition_change(lon_ex, b747):
    fig = lon_ex.figure
    lon_ex.controls["condition"].value = "5"
    fc5 = b747.condition(5)
    assert lon_ex.controls["static_margin"].value == pytest.approx(fc5.static_margin)
    assert lon_ex.state["locus"].label == fc5.label
    _same_points(lon_ex.locus_plot.current.get_offsets(),
                 np.linalg.eigvals(fd.longitudinal(fc5).A), atol=1e-10)
    assert fd.format_mode_table(fd.modes(fd.longitudinal(fc5).scaled())) == \
        lon_ex.mode_table_text
    assert lon_ex.figure is fig
    lon_ex.controls["condition"].value = "2"


# -- lateral ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def lat_ex():
    ex = widgets.lateral_explorer("b747", condition=2)
    yield ex
    ex.close()


def test_lateral_slider_ranges_cover_figs_5_11_and_5_12(lat_ex):
    a, b = lat_ex.controls["Cl_beta"], lat_ex.controls["Cn_beta"]
    assert a.min <= -0.561 and a.max >= -0.041
    assert b.min <= -0.07 and b.max >= 0.69
    assert set(lat_ex.controls) == {"Cl_beta", "Cn_beta", "condition"}
    for name, w in lat_ex.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)


def test_lateral_artists_hold_the_package_values(lat_ex, fc2):
    fig = lat_ex.figure
    cn_locus = lat_ex.locus_plots["Cn_beta"]
    branches = cn_locus.branches
    table_before = lat_ex.mode_table_text
    lat_ex.controls["Cl_beta"].value = -0.4
    fcv = fc2.replace(Cl_beta=-0.4)
    plant = fd.lateral(fcv)
    for lp in lat_ex.locus_plots.values():
        _same_points(lp.current.get_offsets(), np.linalg.eigvals(plant.A), atol=1e-10)
    # the C_n_beta locus now runs through the current point: swept at C_l_beta = -0.4
    locus = lat_ex.state["loci"]["Cn_beta"][0]
    ref = loci.sweep(fcv, "Cn_beta", locus.values, axis="lateral")
    np.testing.assert_allclose(locus.eigenvalues, ref.eigenvalues)
    assert cn_locus.branches is branches
    seg = branches.get_segments()[0][0]
    assert seg == pytest.approx([ref.eigenvalues[0, 0].real, ref.eigenvalues[0, 0].imag])
    # response to a unit roll rate (Fig. 5.9) and the Dutch-roll phasor (Fig. 5.10)
    scaled = plant.scaled()
    line = lat_ex.response_plot.short.lines["phi"]
    x0 = response.unit_perturbation(scaled, "p")
    np.testing.assert_allclose(line.get_ydata(),
                               response.free_response(scaled, x0, line.get_xdata())[:, 2],
                               atol=1e-12)
    ph = phasors.phasor(scaled, "dutch roll")
    k = ph.states.index("beta")
    assert lat_ex.phasor_plot.arrows["beta"].xy == pytest.approx(
        (ph.values[k].real, ph.values[k].imag))
    assert lat_ex.mode_table_text != table_before
    assert lat_ex.mode_table_text == fd.format_mode_table(fd.modes(scaled))
    assert lat_ex.figure is fig


def test_lateral_unstable_spiral_and_dutch_roll(lat_ex):
    lat_ex.controls["Cl_beta"].value = -0.221
    lat_ex.controls["Cn_beta"].value = 0.69  # Fig. 5.12: spiral unstable above ~0.657
    assert "unstable: spiral" in lat_ex.summary()
    lat_ex.controls["Cn_beta"].value = 0.15
    lat_ex.controls["Cl_beta"].value = -0.561  # Fig. 5.11: dutch roll unstable below ~-0.532
    assert "unstable: dutch roll" in lat_ex.summary()
    crit = lat_ex.state["loci"]["Cl_beta"][1]
    assert any(c.mode == "dutch roll" and c.kind == "stability boundary" for c in crit)


def test_lateral_condition_change(lat_ex, b747):
    fig = lat_ex.figure
    lat_ex.controls["condition"].value = "10"  # cruise, M = 0.9: an unstable spiral
    fc10 = b747.condition(10)
    assert lat_ex.controls["Cl_beta"].value == pytest.approx(fc10["Cl_beta"])
    assert lat_ex.controls["Cn_beta"].value == pytest.approx(fc10["Cn_beta"])
    _same_points(lat_ex.locus_plots["Cn_beta"].current.get_offsets(),
                 np.linalg.eigvals(fd.lateral(fc10).A), atol=1e-10)
    locus = lat_ex.state["loci"]["Cl_beta"][0]
    assert locus.label == fc10.label
    assert "unstable: spiral" in lat_ex.summary()
    assert lat_ex.figure is fig


# -- root locus ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def rl_ex():
    ex = widgets.root_locus_explorer("b747", condition=2, parameter="static_margin")
    yield ex
    ex.close()


def test_root_locus_critical_values_listed_and_marked(rl_ex, fc2):
    assert set(rl_ex.controls) == {"parameter", "range", "value", "condition"}
    for name, w in rl_ex.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)
    crit = loci.critical_values(fc2, "static_margin", (0.30, -0.05))
    assert [c.value for c in rl_ex.state["critical"]] == pytest.approx([c.value for c in crit])
    html = rl_ex.critical_html.value
    assert "short period: critical damping at 0.0158 (pair becomes real)" in html  # Fig. 5.7
    assert "phugoid: stability boundary at 0.0000 (becomes unstable)" in html  # not 1e-17
    marked = rl_ex.locus_plot.critical.get_offsets()
    assert len(marked) == sum(2 if c.eigenvalue.imag else 1 for c in crit)
    rl_ex.controls["value"].value = 0.1
    _same_points(rl_ex.locus_plot.current.get_offsets(),
                 np.linalg.eigvals(fd.longitudinal(fc2.with_static_margin(0.1)).A), atol=1e-10)
    assert "static_margin = 0.1000" in rl_ex.summary()


def test_root_locus_parameter_and_range(rl_ex, fc2):
    fig = rl_ex.figure
    rl_ex.controls["parameter"].value = "Cn_beta"
    assert rl_ex.controls["range"].value == pytest.approx((-0.07, 0.69))
    assert rl_ex.controls["value"].value == pytest.approx(0.15)
    crit = loci.critical_values(fc2, "Cn_beta", (-0.07, 0.69), axis="lateral")
    assert [c.value for c in rl_ex.state["critical"]] == pytest.approx([c.value for c in crit])
    assert "spiral: stability boundary at 0.6564" in rl_ex.summary()  # Fig. 5.12: ~0.6567
    rl_ex.controls["range"].value = (0.0, 0.4)
    assert rl_ex.state["locus"].values[0] == pytest.approx(0.0)
    assert rl_ex.state["locus"].values[-1] == pytest.approx(0.4)
    assert rl_ex.controls["value"].max == pytest.approx(0.4)
    rl_ex.controls["value"].value = 0.3
    _same_points(rl_ex.locus_plot.current.get_offsets(),
                 np.linalg.eigvals(fd.lateral(fc2.replace(Cn_beta=0.3)).A), atol=1e-10)
    assert rl_ex.figure is fig
    rl_ex.controls["condition"].value = "7"
    fc7 = rl_ex.fc
    assert fc7.number == "7" and rl_ex.state["locus"].label == fc7.label
    assert rl_ex.controls["value"].value == pytest.approx(fc7["Cn_beta"])
    _same_points(rl_ex.locus_plot.current.get_offsets(), np.linalg.eigvals(fd.lateral(fc7).A),
                 atol=1e-10)


# -- arguments and the ipympl path ---------------------------------------------------------------

@pytest.mark.parametrize("make, message", [
    (lambda: widgets.longitudinal_explorer("no_such_plane"), "aircraft: unknown aircraft"),
    (lambda: widgets.longitudinal_explorer("b747", condition=3), "condition:"),
    (lambda: widgets.longitudinal_explorer(static_margin=0.9), "static_margin: 0.9 is outside"),
    (lambda: widgets.lateral_explorer(Cl_beta=0.2), "Cl_beta: 0.2 is outside"),
    (lambda: widgets.root_locus_explorer(parameter="Cm_q"), "parameter: expected one of"),
    (lambda: widgets.root_locus_explorer(parameter="Cl_beta", value=0.0), "value: 0.0 is outside"),
    (lambda: widgets.spring_mass_damper_explorer(zeta=-0.1), "zeta: -0.1 is outside"),
    (lambda: widgets.spring_mass_damper_explorer(wn=10), "wn: 10.0 is outside"),
])
def test_bad_arguments_raise_input_error(make, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(")):
        make()


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # ipympl's Toolbar and traitlets
def test_ipympl_canvas_is_the_figure_widget():
    pytest.importorskip("ipympl")
    from ipympl.backend_nbagg import Canvas
    from matplotlib._pylab_helpers import Gcf

    ex = widgets.spring_mass_damper_explorer(backend="ipympl")
    try:
        assert isinstance(ex.figure.canvas, Canvas)
        # draws and explorer updates are serialised by the canvas's lock (JupyterLab
        # may deliver slider messages and the canvas's draw requests on two threads)
        canvas = ex.figure.canvas
        assert ex._lock is canvas.draw_lock
        canvas.syncing_data_url = False  # as if a front end had connected
        with canvas.draw_lock:
            worker = threading.Thread(target=canvas.draw)
            worker.start()
            worker.join(0.2)
            assert worker.is_alive()  # waits for the lock
        worker.join(10)
        assert not worker.is_alive()
        assert ex.figure.canvas in ex.widget.children[-2].children
        assert not Gcf.figs  # not registered with pyplot: no double display, no leak
        ex.controls["zeta"].value = 0.5
        x, _ = response.spring_mass_damper_response(0.5, 1.0, ex.t)
        np.testing.assert_array_equal(ex.response_plot.lines["x"].get_ydata(), x)
        # frames go out through flightdyn._png (4x faster than matplotlib's encoding)
        # and hold the canvas's pixels
        from PIL import Image

        canvas._png_is_old, canvas._force_full = True, True
        frame = canvas.get_diff_image()
        assert canvas._current_image_mode == "full"
        np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(frame))),
                                      np.asarray(canvas.buffer_rgba()))
    finally:
        ex.close()


def test_stale_echo_of_an_off_grid_initial_value_is_ignored():
    """Found by the browser test: the slider starts at the condition's own static margin
    0.22105 (off the 0.001 grid); the browser answers with 0.221 + noise, which can reach
    the kernel after a notebook cell has set 0.01 and must not win."""
    ex = widgets.longitudinal_explorer("b747", condition=2, backend="image")
    try:
        sm = ex.controls["static_margin"]
        ex.controls["static_margin"].value = 0.01
        sm.set_state({"value": 0.22100000000000009})  # the late copy of the first value
        assert sm.value == 0.01 and ex.state["static_margin"] == pytest.approx(0.01)
        sm.set_state({"value": 0.2})  # a real move by the user still works
        assert ex.state["static_margin"] == pytest.approx(0.2)
    finally:
        ex.close()
