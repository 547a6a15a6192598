"""flightdyn.explorers: each explorer's compute() on its own, then the wiring (Agg, Image).

compute() is called directly with a params dataclass (no widgets) and checked against
the package's physics computed here independently. The wiring tests set each control
and check that the artists hold exactly what an independent computation gives for that
value, that the figure is the same object (updated, not rebuilt), and that the text
outputs (mode table, summary, status line) follow.
"""

import inspect
import os
import re
import subprocess
import sys
from pathlib import Path

import ipywidgets
import matplotlib
import numpy as np
import pytest

import flightdyn as fd
from flightdyn import explorers, loci, phasors, plotting, ranges, response
from flightdyn.errors import InputError
from flightdyn.explorers import base, controls
from flightdyn.explorers import lateral_explorer as ex_lat
from flightdyn.explorers import longitudinal_explorer as ex_lon
from flightdyn.explorers import root_locus_explorer as ex_rl
from flightdyn.explorers import spring_mass_damper_explorer as ex_smd

REPO = Path(__file__).resolve().parents[1]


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
    """The widget's CSS classes, as its synced state sends them to the front end
    (``Widget.get_state``, public; ``add_class`` writes them)."""
    return set(w.get_state("_dom_classes")["_dom_classes"])


def _values(slider):
    return [v for _, v in slider.options]


def _from_browser(slider, value):
    """What a front-end move sends: the integer index of the option (ipywidgets 8)."""
    slider.set_state({"index": _values(slider).index(value)})


# -- the layer itself ----------------------------------------------------------------------

def test_no_private_library_internals_in_the_package():
    """Issue 12: none of the private names of ipywidgets/ipympl/matplotlib it listed."""
    names = ["_property_lock", "_kernel_set", "_stale_echo", "_is_echo", "_float_noise",
             "_snap", "_slider_value", "get_diff_image", "_closed", "syncing_data_url",
             "_png_is_old", "_force_full", "_last_buff", "diff_frame", "FigureManager",
             "_pylab_helpers"]
    assert not (REPO / "flightdyn" / "_png.py").exists()
    for path in (REPO / "flightdyn").rglob("*.py"):
        text = path.read_text()
        found = [n for n in names if re.search(rf"\b{re.escape(n)}\b", text)]
        assert not found, f"{path.name}: {found}"


def test_base_class_is_small_and_compute_is_static():
    src = inspect.getsource(base.Explorer)
    assert len(src.splitlines()) <= 200
    for cls in (ex_smd.SpringMassDamperExplorer, ex_lon.LongitudinalExplorer,
                ex_lat.LateralExplorer, ex_rl.RootLocusExplorer):
        assert isinstance(inspect.getattr_static(cls, "compute"), staticmethod)


def test_exact_values_are_the_decimal_floats():
    v = controls.exact_values(-0.05, 0.30, 3, extra=[0.22105])
    assert v[0] == -0.05 and v[-1] == 0.3 and 0.05 in v and 0.221 in v and 0.22105 in v
    assert len(v) == 351 + 1
    assert all(b > a for a, b in zip(v, v[1:]))
    opts = controls.exact_options([0.001, 0.22105, 1.0])
    assert opts == [("0.001", 0.001), ("0.22105", 0.22105), ("1.000", 1.0)]


def test_backend_detection(monkeypatch):
    # tests run on Agg (or another non-ipympl backend): the Image fallback
    assert plotting.active_backend() == "image"
    for name in ("module://ipympl.backend_nbagg", "widget", "ipympl"):
        monkeypatch.setitem(matplotlib.rcParams, "backend", name)
        assert plotting.active_backend() == "ipympl"
    monkeypatch.undo()
    with pytest.raises(InputError, match="backend"):
        explorers.spring_mass_damper(backend="tk")
    with pytest.raises(InputError, match="needs the ipympl backend"):
        explorers.spring_mass_damper(backend="ipympl")


def test_per_condition_caches_are_bounded_lru_caches(fc2):
    """The explorers' caches are functools.lru_cache on the (hashable) FlightCondition."""
    from flightdyn.explorers import lateral_explorer, longitudinal_explorer

    for f in (longitudinal_explorer._longitudinal_condition, lateral_explorer._lat_locus):
        assert f.cache_info().maxsize == base.CACHE_SIZE
    one = longitudinal_explorer._longitudinal_condition(fc2)
    again = longitudinal_explorer._longitudinal_condition(fc2.replace(Cl_beta=fc2["Cl_beta"]))
    assert again is one  # an equal condition (a new object) is a hit


# -- compute() alone, no widgets --------------------------------------------------------------

@pytest.mark.parametrize("zeta, case", [(0.7, "underdamped"), (1.0, "critically damped"),
                                        (2.0, "overdamped"), (0.0, "undamped")])
def test_smd_compute(zeta, case):
    s = ex_smd.SpringMassDamperExplorer.compute(ex_smd.SpringMassDamperParams(zeta, 2.0))
    # Eq. (5.10): s = -zeta wn +- wn sqrt(zeta^2 - 1), by hand
    d = np.sqrt(complex(zeta**2 - 1.0))
    _same_points(_xy(s.roots), [-zeta * 2.0 + 2.0 * d, -zeta * 2.0 - 2.0 * d])
    assert s.case == case and f"damping case: {case}" in s.summary
    if zeta == 0.0:  # undamped: x = cos(wn t) (Eq. 5.8 with c = 0)
        np.testing.assert_allclose(s.x[:, 0], np.cos(2.0 * s.t), atol=1e-12)
    if zeta == 1.0:  # critical: x = (1 + wn t) exp(-wn t)
        np.testing.assert_allclose(s.x[:, 0], (1 + 2.0 * s.t) * np.exp(-2.0 * s.t), atol=1e-12)
    with pytest.raises(AttributeError):
        s.case = "x"  # frozen


def test_longitudinal_compute(fc2):
    s = ex_lon.LongitudinalExplorer.compute(ex_lon.LongitudinalParams(fc2, 0.05))
    plant = fd.longitudinal(fc2.with_static_margin(0.05))
    _same_points(_xy(s.roots), np.linalg.eigvals(plant.A), atol=1e-10)
    scaled = plant.scaled()  # Eq. (5.59)
    x0 = response.unit_perturbation(scaled, "alpha")
    from scipy.linalg import expm

    t = s.t_short[100]
    np.testing.assert_allclose(s.x_short[100], expm(scaled.A * t) @ x0, atol=1e-9)
    # Fig. 5.7 spans 0.22 -> -0.05; condition 2's nominal 0.22105 is the top
    assert s.locus.values[0] == pytest.approx(fc2.static_margin)
    assert s.locus.values[-1] == pytest.approx(-0.05)
    assert [c.value for c in s.critical] == pytest.approx(
        [c.value for c in loci.critical_values(fc2, "static_margin", (fc2.static_margin, -0.05))])
    assert "static margin = 0.0500 (nominal 0.2211)" in s.summary
    assert "static margin = 0.050" in s.status_html
    # the per-condition part is computed once
    assert ex_lon.LongitudinalExplorer.compute(
        ex_lon.LongitudinalParams(fc2, 0.1)).locus is s.locus


def test_lateral_compute(fc2):
    s = ex_lat.LateralExplorer.compute(ex_lat.LateralParams(fc2, -0.4, 0.3))
    fcv = fc2.replace(Cl_beta=-0.4, Cn_beta=0.3)
    _same_points(_xy(s.roots), np.linalg.eigvals(fd.lateral(fcv).A), atol=1e-10)
    la, _ = s.loci["Cl_beta"]
    lb, _ = s.loci["Cn_beta"]
    # each locus sweeps one coefficient at the other's current value (so runs through it)
    ref = loci.sweep(fcv, "Cn_beta", lb.values, axis="lateral")
    np.testing.assert_allclose(lb.eigenvalues, ref.eigenvalues)
    assert la.values[0] == pytest.approx(-0.041) and la.values[-1] == pytest.approx(-0.561)
    ph = phasors.phasor(fd.lateral(fcv).scaled(), "dutch roll")
    np.testing.assert_allclose(s.phasor.values, ph.values)
    assert "Cl_beta = -0.4000, Cn_beta = 0.3000" in s.summary


def test_root_locus_compute(fc2):
    p = ex_rl.RootLocusParams(fc2, "Cn_beta", -0.07, 0.69, 0.66)
    s = ex_rl.RootLocusExplorer.compute(p)
    assert "unstable: spiral" in s.status  # Fig. 5.12: spiral unstable above ~0.657
    _same_points(_xy(s.roots), np.linalg.eigvals(fd.lateral(fc2.replace(Cn_beta=0.66)).A),
                 atol=1e-10)
    assert "2. spiral: stability boundary at 0.6564 (becomes unstable)" in s.summary


# -- wiring: spring-mass-damper --------------------------------------------------------------

@pytest.fixture(scope="module")
def smd():
    ex = explorers.spring_mass_damper(zeta=0.3, wn=1.0)
    yield ex
    ex.close()


def test_smd_controls_css_and_display(smd):
    assert set(smd.controls) == {"zeta", "wn", "perturbation"}
    assert "flightdyn-explorer" in _classes(smd.widget)
    for name, w in smd.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)
    assert (_values(smd.controls["zeta"])[0], _values(smd.controls["zeta"])[-1]) == (0.0, 3.0)
    assert (_values(smd.controls["wn"])[0], _values(smd.controls["wn"])[-1]) == (0.1, 5.0)
    bundle = smd._repr_mimebundle_()  # IPython's display hook, as a cell's last line calls it
    view = bundle["application/vnd.jupyter.widget-view+json"]
    assert view["model_id"] == smd.widget.model_id and view["version_major"] == 2
    assert bundle["text/plain"].startswith("<SpringMassDamperExplorer: zeta = 0.30")
    assert smd.backend == "image" and smd.view.value[:4] == b"\x89PNG"


@pytest.mark.parametrize("zeta", [0.7, 1.0, 2.0, 0.0])
def test_smd_each_control_sets_the_artists(smd, zeta):
    fig, line = smd.figure, smd.response_plot.lines["x"]
    smd.controls["wn"].value = 2.0
    smd.controls["zeta"].value = zeta
    x, xd = response.spring_mass_damper_response(zeta, 2.0, smd.state.t, 1.0, 0.0)
    assert smd.figure is fig and smd.response_plot.lines["x"] is line
    np.testing.assert_array_equal(line.get_ydata(), x)
    np.testing.assert_array_equal(smd.response_plot.lines["xdot"].get_ydata(), xd)
    _same_points(smd.roots_plot.points.get_offsets(), fd.second_order_roots(zeta, 2.0))
    assert smd.roots_plot.label.get_text().startswith(fd.damping_case(zeta))
    assert smd.mode_table_text == fd.format_mode_table(fd.modes(fd.spring_mass_damper(zeta, 2.0)))
    assert f"ζ = {zeta:.2f}" in smd.status.value
    assert smd.last_error is None


def test_smd_velocity_perturbation(smd):
    smd.controls["zeta"].value = 0.3
    smd.controls["perturbation"].value = "velocity"
    assert smd.response_plot.lines["x"].get_ydata()[0] == 0.0
    assert smd.response_plot.lines["xdot"].get_ydata()[0] == pytest.approx(1.0)
    assert "x(0) = 0, dx/dt(0) = 1" in smd.summary()
    smd.controls["perturbation"].value = "displacement"


def test_smd_browser_moves_are_exact(smd):
    """A front-end move sends an option index: the value is exactly the grid value (the
    old float sliders got 0.9999999999999999 for 1.0 and needed an echo filter)."""
    _from_browser(smd.controls["zeta"], 1.0)
    assert smd.state.params.zeta == 1.0 and smd.state.case == "critically damped"
    # a cell sets two values; the last one set is what the figure shows
    smd.controls["zeta"].value = 0.5
    smd.controls["zeta"].value = 0.15
    assert smd.state.params.zeta == 0.15
    _from_browser(smd.controls["zeta"], 0.42)  # a user's move is never dropped
    assert smd.state.params.zeta == 0.42
    smd.controls["zeta"].value = 0.3


def test_smd_off_grid_and_out_of_range_values_are_refused(smd):
    from traitlets import TraitError

    for bad in (-1.0, 0.305, 3.5):
        with pytest.raises(TraitError):
            smd.controls["zeta"].value = bad
    assert smd.state.params.zeta == 0.3


def test_smd_slider_moves_are_blitted(smd):
    smd.controls["zeta"].value = 0.30
    blits = smd.blit_manager.blits
    png = smd.view.value
    smd.controls["zeta"].value = 0.31
    assert smd.blit_manager.blits == blits + 1 and smd.view.value != png


@pytest.mark.parametrize("make, name, at_least", [
    (lambda: explorers.longitudinal(backend="image"), "static_margin", 2),
    # (the yaw damper's gain moves no limits: tests/test_explorers_control.py)
    (lambda: explorers.control_inputs(backend="image"), "amplitude", 2),
    # condition 2: a locus legend changes with the response limits near C_n_beta = -0.03
    (lambda: explorers.lateral(backend="image"), "Cn_beta", 1),
    # an exaggeration rescales the path view alone (the time histories stay)
    (lambda: explorers.mode_animation(backend="image"), "exaggeration", 10),
    (lambda: explorers.mode_animation(axis="lateral", backend="image"), "exaggeration", 10),
])
def test_a_sweep_redraws_moved_axes_with_a_full_draws_pixels(make, name, at_least):
    """Across the whole slider range, every update that redraws only the axes whose
    limits or legend changed ('axes') shows exactly the pixels of a plain full draw of
    that state, and the Image widget is sent those pixels."""
    ex = make()
    try:
        bm, canvas, slider = ex.blit_manager, ex.figure.canvas, ex.controls[name]
        values = _values(slider) if hasattr(slider, "options") else list(
            np.linspace(slider.min, slider.max, 41))
        for v in values[:: max(1, len(values) // 24)] + values[-1:]:
            n = bm.axes_draws
            slider.value = v
            ex.flush()
            if bm.axes_draws == n:
                continue
            shown = np.asarray(canvas.buffer_rgba()).copy()
            assert ex.view.value == plotting.canvas_png(canvas)
            bm.draw(record_regions=True)  # keeps the regions for the next move
            np.testing.assert_array_equal(shown, np.asarray(canvas.buffer_rgba()),
                                          err_msg=f"{name} = {v}")
        assert bm.axes_draws >= at_least, "too few updates redrew only the moved axes"
    finally:
        ex.close()


# -- wiring: longitudinal ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def lon_ex():
    ex = explorers.longitudinal("b747", condition=2)
    yield ex
    ex.close()


def test_longitudinal_controls(lon_ex, fc2):
    v = _values(lon_ex.controls["static_margin"])
    assert v[0] == -0.05 and v[-1] == fc2.static_margin  # Fig. 5.7: 0.22 -> -0.05
    # the slider stops on Fig. 5.7's critical values (to the 4 decimals the notes print)
    assert 0.0158 in v and 0.0021 in v and 0.0 in v
    assert v[v.index(0.0158) - 1] == 0.015 and v[v.index(0.0158) + 1] == 0.016
    assert lon_ex.controls["static_margin"].value == fc2.static_margin
    assert set(lon_ex.controls) == {"static_margin", "aircraft", "condition", "levels"}
    assert lon_ex.controls["condition"].value == "2"
    for name, w in lon_ex.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)


def test_longitudinal_artists_hold_the_package_values(lon_ex, fc2, arrow_at):
    fig = lon_ex.figure
    n_axes = len(fig.axes)
    line = lon_ex.response_plot.short.lines["alpha"]
    current = lon_ex.locus_plot.current
    table_before = lon_ex.mode_table_text
    lon_ex.controls["static_margin"].value = 0.05
    plant = fd.longitudinal(fc2.with_static_margin(0.05))
    _same_points(current.get_offsets(), np.linalg.eigvals(plant.A), atol=1e-10)
    assert lon_ex.locus_plot.current is current
    scaled = plant.scaled()  # Eq. (5.59)
    x0 = response.unit_perturbation(scaled, "alpha")
    t = line.get_xdata()
    np.testing.assert_allclose(line.get_ydata(), response.free_response(scaled, x0, t)[:, 1],
                               rtol=1e-12, atol=1e-14)
    tl = lon_ex.response_plot.long.lines["theta"].get_xdata()
    np.testing.assert_allclose(lon_ex.response_plot.long.lines["theta"].get_ydata(),
                               response.free_response(scaled, x0, tl)[:, 3], atol=1e-12)
    ms = fd.modes(scaled)
    ph = phasors.phasor(scaled, ms[0])
    k = ph.states.index("q")
    assert arrow_at(lon_ex.phasor_plots[0].arrows["q"], (0.0, 0.0),
                    (ph.values[k].real, ph.values[k].imag))
    assert lon_ex.phasor_plots[1].title.get_text().startswith("phugoid")
    assert lon_ex.mode_table_text != table_before
    assert lon_ex.mode_table_text == fd.format_mode_table(ms)
    assert lon_ex.mode_table.value == base.TABLE_STYLE + fd.mode_table_html(ms)
    assert "padding" in base.TABLE_STYLE  # issue 12: cells padded
    assert "static margin = 0.0500" in lon_ex.summary()
    assert "static margin = 0.050" in lon_ex.status.value
    assert lon_ex.figure is fig and len(fig.axes) == n_axes
    assert lon_ex.response_plot.short.lines["alpha"] is line


def test_longitudinal_locus_is_the_sweep_over_the_slider(lon_ex, fc2, locus_steps):
    v = _values(lon_ex.controls["static_margin"])
    locus = lon_ex.state.locus
    assert locus.values[0] == pytest.approx(v[-1]) and locus.values[-1] == pytest.approx(v[0])
    ref = loci.sweep(fc2, "static_margin", locus.values)
    np.testing.assert_allclose(locus.eigenvalues, ref.eigenvalues)
    starts, _ = locus_steps(lon_ex.locus_plot.branches)
    assert len(starts) == (len(locus.values) - 1) * 4
    np.testing.assert_allclose(starts[:, 1], locus.eigenvalues[:-1].T.ravel().imag)
    lon_ex.controls["static_margin"].value = 0.1
    assert lon_ex.state.locus is locus  # not recomputed per slider move


def test_longitudinal_unstable_is_labelled_and_readable(lon_ex):
    lon_ex.controls["static_margin"].value = -0.04
    status = lon_ex.response_plot.long.status.get_text()
    assert status.startswith("unstable: phugoid, t_double = ")
    assert lon_ex.response_plot.long.clipped
    lo, hi = lon_ex.response_plot.long.axes[0].get_ylim()
    assert max(abs(lo), abs(hi)) < 10.0
    assert "unstable: phugoid" in lon_ex.summary()
    assert "third oscillatory" in lon_ex.mode_table_text


def test_longitudinal_condition_change_resets_the_slider(lon_ex, b747):
    fig = lon_ex.figure
    updates = lon_ex.updates
    lon_ex.controls["condition"].value = "5"
    assert lon_ex.updates == updates + 1  # one update for the condition and its reset
    fc5 = b747.condition(5)
    assert lon_ex.controls["static_margin"].value == fc5.static_margin
    assert lon_ex.state.locus.label == fc5.label
    _same_points(lon_ex.locus_plot.current.get_offsets(),
                 np.linalg.eigvals(fd.longitudinal(fc5).A), atol=1e-10)
    assert fd.format_mode_table(fd.modes(fd.longitudinal(fc5).scaled())) == \
        lon_ex.mode_table_text
    assert lon_ex.figure is fig
    lon_ex.controls["condition"].value = "2"


# -- wiring: lateral --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def lat_ex():
    ex = explorers.lateral("b747", condition=2)
    yield ex
    ex.close()


def test_lateral_slider_ranges_cover_figs_5_11_and_5_12(lat_ex):
    a, b = _values(lat_ex.controls["Cl_beta"]), _values(lat_ex.controls["Cn_beta"])
    assert a[0] <= -0.561 and a[-1] >= -0.041
    assert b[0] <= -0.07 and b[-1] >= 0.69
    assert set(lat_ex.controls) == {"Cl_beta", "Cn_beta", "aircraft", "condition", "levels"}


def test_lateral_artists_hold_the_package_values(lat_ex, fc2, arrow_at):
    fig = lat_ex.figure
    cn_locus = lat_ex.locus_plots["Cn_beta"]
    branches = cn_locus.branches
    table_before = lat_ex.mode_table_text
    lat_ex.controls["Cl_beta"].value = -0.4
    fcv = fc2.replace(Cl_beta=-0.4)
    plant = fd.lateral(fcv)
    for lp in lat_ex.locus_plots.values():
        _same_points(lp.current.get_offsets(), np.linalg.eigvals(plant.A), atol=1e-10)
    locus = lat_ex.state.loci["Cn_beta"][0]
    ref = loci.sweep(fcv, "Cn_beta", locus.values, axis="lateral")
    np.testing.assert_allclose(locus.eigenvalues, ref.eigenvalues)
    assert cn_locus.branches is branches
    seg = branches.get_segments()[0][0]
    assert seg == pytest.approx([ref.eigenvalues[0, 0].real, ref.eigenvalues[0, 0].imag])
    scaled = plant.scaled()
    line = lat_ex.response_plot.short.lines["phi"]
    x0 = response.unit_perturbation(scaled, "p")
    np.testing.assert_allclose(line.get_ydata(),
                               response.free_response(scaled, x0, line.get_xdata())[:, 2],
                               atol=1e-12)
    ph = phasors.phasor(scaled, "dutch roll")
    k = ph.states.index("beta")
    assert arrow_at(lat_ex.phasor_plot.arrows["beta"], (0.0, 0.0),
                    (ph.values[k].real, ph.values[k].imag))
    assert lat_ex.mode_table_text != table_before
    assert lat_ex.mode_table_text == fd.format_mode_table(fd.modes(scaled))
    assert "C_lβ = -0.400" in lat_ex.status.value
    assert lat_ex.figure is fig


def test_lateral_unstable_spiral_and_dutch_roll(lat_ex):
    lat_ex.controls["Cl_beta"].value = -0.221
    lat_ex.controls["Cn_beta"].value = 0.69  # Fig. 5.12: spiral unstable above ~0.657
    assert "unstable: spiral" in lat_ex.summary()
    lat_ex.controls["Cn_beta"].value = 0.15
    lat_ex.controls["Cl_beta"].value = -0.561  # Fig. 5.11: dutch roll unstable below ~-0.532
    assert "unstable: dutch roll" in lat_ex.summary()
    crit = lat_ex.state.loci["Cl_beta"][1]
    assert any(c.mode == "dutch roll" and c.kind == "stability boundary" for c in crit)


def test_lateral_condition_change(lat_ex, b747):
    fig = lat_ex.figure
    lat_ex.controls["condition"].value = "10"  # cruise, M = 0.9: an unstable spiral
    fc10 = b747.condition(10)
    assert lat_ex.controls["Cl_beta"].value == fc10["Cl_beta"]
    assert lat_ex.controls["Cn_beta"].value == fc10["Cn_beta"]
    _same_points(lat_ex.locus_plots["Cn_beta"].current.get_offsets(),
                 np.linalg.eigvals(fd.lateral(fc10).A), atol=1e-10)
    assert lat_ex.state.loci["Cl_beta"][0].label == fc10.label
    assert "unstable: spiral" in lat_ex.summary()
    assert lat_ex.figure is fig


# -- wiring: root locus -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def rl_ex():
    ex = explorers.root_locus("b747", condition=2, parameter="static_margin")
    yield ex
    ex.close()


def test_root_locus_critical_values_listed_and_marked(rl_ex, fc2):
    assert set(rl_ex.controls) == {"parameter", "range", "value", "aircraft", "condition", "levels"}
    for name, w in rl_ex.controls.items():
        assert f"flightdyn-control-{name}" in _classes(w)
    crit = loci.critical_values(fc2, "static_margin", (0.22, -0.05))  # Fig. 5.7's range
    assert [c.value for c in rl_ex.state.critical] == pytest.approx([c.value for c in crit])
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
    assert rl_ex.controls["range"].value == (-0.07, 0.69)
    assert rl_ex.controls["value"].value == 0.15
    crit = loci.critical_values(fc2, "Cn_beta", (-0.07, 0.69), axis="lateral")
    assert [c.value for c in rl_ex.state.critical] == pytest.approx([c.value for c in crit])
    assert "spiral: stability boundary at 0.6564" in rl_ex.summary()  # Fig. 5.12: ~0.6567
    rl_ex.controls["range"].value = (0.0, 0.4)
    assert rl_ex.state.locus.values[0] == 0.0 and rl_ex.state.locus.values[-1] == 0.4
    assert _values(rl_ex.controls["value"])[-1] == 0.4
    rl_ex.controls["value"].value = 0.3
    _same_points(rl_ex.locus_plot.current.get_offsets(),
                 np.linalg.eigvals(fd.lateral(fc2.replace(Cn_beta=0.3)).A), atol=1e-10)
    rl_ex.controls["range"].value = (0.2, 0.2)  # zero width: widened by one step
    assert rl_ex.controls["range"].value == (0.2, 0.201)
    assert rl_ex.figure is fig
    rl_ex.controls["condition"].value = "7"
    fc7 = rl_ex.fc
    assert fc7.number == "7" and rl_ex.state.locus.label == fc7.label
    assert rl_ex.controls["value"].value == pytest.approx(fc7["Cn_beta"], abs=5e-4)
    assert rl_ex.state.params.value == rl_ex.controls["value"].value


# -- arguments and the ipympl path ---------------------------------------------------------------

@pytest.mark.parametrize("make, message", [
    (lambda: explorers.longitudinal("no_such_plane"), "aircraft: unknown aircraft"),
    (lambda: explorers.longitudinal("b747", condition=3), "condition:"),
    (lambda: explorers.longitudinal(static_margin=0.9), "static_margin: 0.9 is outside"),
    (lambda: explorers.lateral(Cl_beta=0.2), "Cl_beta: 0.2 is outside"),
    (lambda: explorers.root_locus(parameter="Cm_q"), "parameter: expected one of"),
    (lambda: explorers.root_locus(parameter="Cl_beta", value=0.0), "value: 0.0 is outside"),
    (lambda: explorers.spring_mass_damper(zeta=-0.1), "zeta: -0.1 is outside"),
    (lambda: explorers.spring_mass_damper(wn=10), "wn: 10.0 is outside"),
])
def test_bad_arguments_raise_input_error(make, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(")):
        make()


def test_an_off_grid_initial_value_is_exact():
    ex = explorers.longitudinal("b747", condition=2, static_margin=0.1234)
    try:
        assert ex.controls["static_margin"].value == 0.1234
        assert "static margin = 0.1234" in ex.summary()
    finally:
        ex.close()


IPYMPL_SCRIPT = r"""
import numpy as np, matplotlib.pyplot as plt
from ipympl.backend_nbagg import Canvas
import flightdyn as fd
from flightdyn import response
ex = fd.explorers.spring_mass_damper()
canvas = ex.figure.canvas
assert ex.backend == "ipympl" and isinstance(canvas, Canvas)
assert canvas in ex.widget.children, "the canvas widget is in the box"
assert canvas.header_visible is False and canvas.resizable is False
assert ex.blit_manager.full_draws == 1 and ex.blit_manager.blits == 0   # a draw_idle request
canvas.draw()                                             # the front end's draw
requests = []
canvas.draw_idle = lambda *a, **k: requests.append(1)
canvas.draw()
assert not requests, f"a draw requested {len(requests)} more draws (draw -> draw_idle loop)"
assert not ex.figure.stale, "drawn: pyplot's post-execute draw_all must not redraw it"
ex.controls["zeta"].value = 0.5
assert ex.blit_manager.blits == 1, "a slider move blits"
draws = []
canvas.mpl_connect("draw_event", lambda event: draws.append(1))
assert ex.redraw(full=True) == "full" and draws == [1], "drawn once the canvas has drawn"
assert not requests, "a full redraw after the first frame: no draw_idle round trip"
x, _ = response.spring_mass_damper_response(0.5, 1.0, ex.state.t)
np.testing.assert_array_equal(ex.response_plot.lines["x"].get_ydata(), x)
n = len(plt.get_fignums())
ex.close()
assert len(plt.get_fignums()) == n - 1, "close() releases the pyplot figure"
# a bad argument of any explorer raises before a figure is made: none is left open
e = fd.explorers
bad = [lambda: e.spring_mass_damper(zeta=-1.0), lambda: e.longitudinal(static_margin=9.0),
       lambda: e.lateral(aircraft="nope"), lambda: e.root_locus(parameter="Cx"),
       lambda: e.design_map(condition=99), lambda: e.control_inputs(amplitude=1e9),
       lambda: e.yaw_damper(washout=5.5), lambda: e.mode_animation(axis="vertical")]
for make in bad:
    n = len(plt.get_fignums())
    try:
        make().close()
    except fd.InputError:
        pass
    else:
        raise AssertionError("accepted a bad argument")
    assert len(plt.get_fignums()) == n, "a figure left open by a refused explorer"
print("ok")
"""


def test_ipympl_figure_is_made_the_documented_way():
    pytest.importorskip("ipympl")
    env = dict(os.environ, MPLBACKEND="module://ipympl.backend_nbagg")
    out = subprocess.run([sys.executable, "-c", IPYMPL_SCRIPT], capture_output=True,
                         text=True, env=env, timeout=120)
    assert out.returncode == 0 and out.stdout.strip().endswith("ok"), out.stderr[-2000:]


def test_changes_in_a_running_event_loop_are_coalesced(smd):
    """In the kernel (a running asyncio loop) a drag's queued values cost one update, of
    the latest value; reading the state runs a pending update first (a cell that sets a
    value and prints the summary sees the new value)."""
    import asyncio

    async def drag():
        before = smd.updates
        for z in (0.40, 0.41, 0.42, 0.43):
            smd.controls["zeta"].value = z
        assert smd.updates == before  # pending, not computed yet
        await asyncio.sleep(0)  # the loop runs the scheduled update
        assert smd.updates == before + 1 and smd.state.params.zeta == 0.43
        smd.controls["zeta"].value = 0.5
        assert "zeta = 0.50" in smd.summary()  # flushed by reading it
        assert smd.updates == before + 2
        await asyncio.sleep(0)
        assert smd.updates == before + 2  # nothing left to do

    asyncio.run(drag())
    smd.controls["zeta"].value = 0.3


# -- MIL-F-8785C level regions and levels (issue 14, "Where students see it") ---------------------

@pytest.mark.parametrize("condition, sm", [("2", 0.05), ("9", 0.15)])
def test_longitudinal_compute_levels(b747, condition, sm):
    fc = b747.condition(condition)
    s = ex_lon.LongitudinalExplorer.compute(ex_lon.LongitudinalParams(fc, sm))
    ref = fd.flying_qualities(fc.with_static_margin(sm)).levels  # independent call
    assert s.levels == {m: ref[m] for m in ("short period", "phugoid")}
    text = ", ".join(f"{m} L{v}" for m, v in s.levels.items())  # e.g. "short period L3, ..."
    assert text in s.status_html
    assert s.summary.splitlines()[-1] == (
        f"MIL-F-8785C (Class III, Category {fc.category}): {text}")
    assert s.params.levels is False  # the checkbox's default


@pytest.mark.parametrize("a, b", [(-0.4, 0.3), (-0.1, 0.05)])
def test_lateral_and_root_locus_compute_levels(fc2, a, b):
    s = ex_lat.LateralExplorer.compute(ex_lat.LateralParams(fc2, a, b))
    ref = fd.flying_qualities(fc2.replace(Cl_beta=a, Cn_beta=b)).levels
    assert s.levels == {m: ref[m] for m in ("dutch roll", "roll", "spiral")}
    assert s.summary.splitlines()[-1].endswith(
        ", ".join(f"{m} L{v}" for m, v in s.levels.items()))
    r = ex_rl.RootLocusExplorer.compute(ex_rl.RootLocusParams(fc2, "Cn_beta", -0.07, 0.69, b))
    ref = fd.flying_qualities(fc2.replace(Cn_beta=b)).levels
    assert r.levels == {m: ref[m] for m in ("dutch roll", "roll", "spiral")}


def test_levels_text_names_beyond_level_3():
    assert controls.levels_text({"short period": 1, "phugoid": fd.BEYOND_LEVEL_3}) == \
        "short period L1, phugoid beyond L3"


def _region_xy(regions):
    return [np.asarray(p.get_xy(), dtype=float) for p in regions.artists]


def _same_regions(regions, mode, fc):
    """The overlay's patches are those of fresh Level regions for fc (own figure)."""
    from matplotlib.figure import Figure

    ref = fd.level_regions(mode, fc, fc.category).plot(Figure().add_subplot())
    assert regions.category == fc.category
    for got, want in zip(_region_xy(regions), _region_xy(ref), strict=True):
        np.testing.assert_allclose(got, want)


def _check_toggle(ex, regions, ax):
    fig = ex.figure
    assert all(r.ax is a for r, a in zip(regions, ax))
    assert not any(r.visible for r in regions)  # off by default
    assert "flightdyn-control-levels" in _classes(ex.controls["levels"])
    full, blits = ex.blit_manager.full_draws, ex.blit_manager.blits
    ex.controls["levels"].value = True  # static artists: a full redraw, not a blit
    assert (ex.blit_manager.full_draws, ex.blit_manager.blits) == (full + 1, blits)
    assert all(r.visible for r in regions) and ex.state.params.levels is True
    assert all(all(p.get_visible() for p in r.artists) for r in regions)
    ex.controls["levels"].value = False
    assert not any(p.get_visible() for r in regions for p in r.artists)
    assert ex.figure is fig and all(r.ax.figure is fig for r in regions)


def test_longitudinal_level_regions_toggle_and_follow_the_condition(b747):
    ex = explorers.longitudinal("b747", condition=2, backend="image")
    try:
        _check_toggle(ex, [ex.regions], [ex.locus_ax])
        assert ex.regions.mode == "short period"
        _same_regions(ex.regions, "short period", b747.condition(2))
        before = _region_xy(ex.regions)
        ex.controls["levels"].value = True
        ex.controls["condition"].value = "9"  # Category B, another n/alpha: a new CAP band
        _same_regions(ex.regions, "short period", b747.condition(9))
        assert any(a.shape != b.shape or not np.allclose(a, b)
                   for a, b in zip(before, _region_xy(ex.regions)))
        assert ex.regions.visible  # still on after the condition change
        # a slider move with the regions on keeps blitting (regions are static)
        blits = ex.blit_manager.blits
        ex.controls["static_margin"].value = 0.1
        assert ex.blit_manager.blits == blits + 1
    finally:
        ex.close()


def test_lateral_level_regions_toggle_and_follow_the_condition(b747):
    ex = explorers.lateral("b747", condition=2, backend="image")
    try:
        regions = list(ex.regions.values())
        _check_toggle(ex, regions, [lp.ax for lp in ex.locus_plots.values()])
        assert {r.mode for r in regions} == {"dutch roll"}
        ex.controls["condition"].value = "10"
        for r in regions:
            _same_regions(r, "dutch roll", b747.condition(10))
    finally:
        ex.close()


def test_root_locus_level_regions_are_drawn_when_ticked(b747):
    # every region patch on the locus axes is one of ex.regions' (no orphan set left
    # drawn), and ticking the checkbox changes the rendered pixels
    from matplotlib.patches import Polygon

    ex = explorers.root_locus("b747", condition=2, parameter="static_margin",
                              backend="image")
    try:
        ax = ex.locus_plot.ax
        ours = {id(p) for r in ex.regions.values() for p in r.artists}
        drawn = [p for p in ax.patches if isinstance(p, Polygon) and "Level" in p.get_label()]
        assert drawn and {id(p) for p in drawn} == ours
        assert not any(p.get_visible() for p in drawn)  # off by default

        def pixels():
            ex.figure.canvas.draw()
            return np.asarray(ex.figure.canvas.buffer_rgba()).copy()

        before = pixels()
        ex.controls["levels"].value = True
        changed = (pixels() != before).any(axis=2).sum()
        assert changed > 1000, changed
    finally:
        ex.close()


def test_root_locus_level_regions_follow_the_parameter(b747):
    ex = explorers.root_locus("b747", condition=2, parameter="static_margin",
                                     levels=True, backend="image")
    try:
        sp, dr = ex.regions["short period"], ex.regions["dutch roll"]
        assert sp.visible and not dr.visible and sp.ax is ex.locus_plot.ax
        ex.controls["parameter"].value = "Cl_beta"
        assert dr.visible and not sp.visible
        ex.controls["condition"].value = "5"
        _same_regions(dr, "dutch roll", b747.condition(5))
        ex.controls["parameter"].value = "static_margin"
        _same_regions(sp, "short period", b747.condition(5))
        ex.controls["levels"].value = False
        assert not sp.visible and not dr.visible
    finally:
        ex.close()


@pytest.mark.parametrize("make", [ex_lon.LongitudinalExplorer, ex_lat.LateralExplorer,
                                  ex_rl.RootLocusExplorer])
def test_explorers_with_the_checkbox_fit_a_laptop_column(make):
    # tests/layout_budget.py: figure <= 920 px, every control row <= 934 px
    from layout_budget import FIGURE_PX, check_fits

    ex = make(backend="image")
    try:
        fig_px, widths = check_fits(ex)
        assert fig_px == pytest.approx(FIGURE_PX)  # 9.2 in, unchanged
        assert any(ex.controls["levels"] in r.children
                   for r in ex.widget.children if hasattr(r, "children"))
    finally:
        ex.close()


def test_flight_conditions_are_hashable_and_equal_ones_hash_alike(fc2):
    """Issue 19: the explorers' caches key on a FlightCondition (functools.lru_cache)."""
    a, b = fc2.replace(Cl_beta=-0.3), fc2.replace(Cl_beta=-0.3)
    assert a == b and hash(a) == hash(b) and a is not b
    assert a != fc2 and len({fc2, a, b}) == 2
    assert fc2.with_static_margin(0.1) == fc2.with_static_margin(0.1)
    assert hash(fc2.with_static_margin(0.1)) == hash(fc2.with_static_margin(0.1))


# -- names: the mode table, the status line and the locus legend agree ------------------

def _legend_names(locus, ms, value):
    """The names the locus gives the roots of ``ms`` at ``value``: the branches (columns)
    they sit on at the nearest sample, as the legend colours them, matched one root to one
    column by least squares (scipy's linear_sum_assignment), per mode the set of names."""
    from scipy.optimize import linear_sum_assignment

    i = int(np.argmin(np.abs(locus.values - value)))
    roots, _ = fd.mode_roots(ms)
    rows, cols = linear_sum_assignment(np.abs(locus.eigenvalues[i][None, :]
                                              - roots[:, None]) ** 2)
    col = dict(zip(rows, cols))
    out, k = [], 0
    for m in ms:
        out.append({str(locus.mode_names[i, col[k + j]]) for j in range(len(m.roots))})
        k += len(m.roots)
    return out


@pytest.mark.parametrize("parameter", ["static_margin", "Cl_beta", "Cn_beta"])
@pytest.mark.parametrize("condition", ["2", "5", "7", "9", "10"])
def test_table_and_legend_agree_at_every_slider_position(b747, condition, parameter):
    """Issue 19: the root-locus explorer's mode table, status line and legend name the
    same roots alike, at every value of the value slider over the default sweep
    (Figs. 5.7, 5.11, 5.12). Every slider position through the naming step the
    explorer's compute uses (current_modes); compute() itself at every 25th position,
    both ends and the nominal (its mode levels cost ~20 ms a position)."""
    fc = b747.condition(condition)
    start, stop = ranges.default_sweep(fc, parameter)
    locus, _ = ex_rl._sweep(fc, parameter, start, stop)
    legend = {str(n) for n in locus.mode_names.ravel()}
    _, value_options = ex_rl._locus_options(fc, parameter, min(start, stop), max(start, stop))
    values = [v for _, v in value_options]
    assert len(values) > 200
    disagree = []
    for v in values:
        _, _, ms = ex_rl.current_modes(locus, fc, parameter, v)
        for m, where in zip(ms, _legend_names(locus, ms, v)):
            assert m.name in legend, (v, m.name, legend)
            # one branch name: the table says it; a pair formed between the samples from
            # two branches of different names gets the name of the new pair
            if len(where) == 1 and where != {m.name}:
                disagree.append((v, m.name, where))
    assert not disagree, disagree[:5]
    nominal = ranges.nominal_value(fc, parameter)
    for v in {*values[::25], values[0], values[-1],
              min(max(nominal, values[0]), values[-1])}:
        s = ex_rl.RootLocusExplorer.compute(
            ex_rl.RootLocusParams(fc, parameter, start, stop, v))
        names = [m.name for m in s.modes]
        assert set(names) <= legend
        assert set(s.names) == set(names)  # the current marker's colours
        table_names = [re.match(r"(\S+(?: \S+)*)\s{2,}", line).group(1)
                       for line in s.mode_table_text.splitlines()[2:]]
        assert sorted(table_names) == sorted(names), (v, table_names, names)
        for m in s.unstable:
            assert m.name in s.status and m.name in legend
        assert s.status == fd.unstable_text(s.modes)
        # the level line names the table's modes; a longitudinal root doubling within 55 s
        # (numpy's eigenvalues) is beyond Level 3 under whatever name the table gives it
        assert list(s.levels) == list(dict.fromkeys(names)), (v, s.levels, names)
        for m in s.modes:
            grow = max(np.real(m.roots))
            if parameter == "static_margin" and grow > np.log(2) / 55.0:
                assert s.levels[m.name] == 4, (v, m.name, s.levels)


# -- the template explorer of docs/DEVELOPING.md ("Writing an explorer") ---------------

def _template():
    """Run the DEVELOPING.md template's code block; returns its namespace."""
    text = (REPO / "docs" / "DEVELOPING.md").read_text()
    section = text[text.index("## Writing an explorer"):]
    code = section[section.index("```python\n") + 10:]
    code = code[:code.index("```")]
    namespace: dict = {}
    exec(compile(code, "DEVELOPING.md", "exec"), namespace)  # noqa: S102 (our own doc)
    return namespace


def test_template_explorer_without_widgets():
    ns = _template()
    cls, params = ns["DampingExplorer"], ns["DampingParams"]
    fig = plotting.new_figure(figsize=(6.0, 3.0), layout="none")
    ex = cls.draw_on(fig, params(0.2), params(0.7))  # build at 0.2, then draw 0.7
    t = np.linspace(0.0, 20.0, 401)
    want, _ = fd.spring_mass_damper_response(0.7, 1.0, t, 1.0, 0.0)
    line = ex.plot.lines["x"]
    assert np.allclose(line.get_ydata(), want)
    # an independent reference: x(t) = e^(-zeta t)(cos wd t + zeta/sqrt(1-zeta^2) sin wd t)
    wd = np.sqrt(1 - 0.7 ** 2)
    closed = np.exp(-0.7 * t) * (np.cos(wd * t) + 0.7 / wd * np.sin(wd * t))
    assert np.allclose(line.get_ydata(), closed, atol=1e-9)
    fig.canvas.draw()


def test_template_explorer_with_widgets():
    ns = _template()
    ex = ns["DampingExplorer"](zeta=0.3, backend="image")
    try:
        ex.controls["zeta"].value = 1.0
        assert ex.summary().startswith("zeta = 1.00: x(20 s) = ")
        t = np.linspace(0.0, 20.0, 401)
        assert np.allclose(ex.plot.lines["x"].get_ydata(), (1 + t) * np.exp(-t))  # critical
        assert ex.updates == 2 and ex.last_error is None
        image = [w for w in ex.widget.children if isinstance(w, ipywidgets.Image)]
        assert len(image) == 1 and len(image[0].value) > 1000  # the image backend's PNG
    finally:
        ex.close()
    with pytest.raises(fd.InputError, match="zeta"):
        ns["DampingExplorer"](zeta=5.0, backend="image")
