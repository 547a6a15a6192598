"""flightdyn.plotting: each plot returns its artists, updates them in place, leaks nothing."""

import subprocess
import sys

import matplotlib
import numpy as np
import pytest
from matplotlib.figure import Figure

import flightdyn as fd
from flightdyn import loci, phasors, plotting, response


def _rc():
    # a snapshot that does not resolve the 'backend' entry (reading it may import pyplot)
    return {k: dict.__getitem__(matplotlib.rcParams, k) for k in matplotlib.rcParams}


@pytest.fixture(autouse=True)
def _no_global_state():
    """No pyplot figure is created and no rcParam changes, in any test of this file."""
    before = _rc()
    nums = _pyplot_figures()
    yield
    assert _pyplot_figures() == nums
    assert _rc() == before


def _pyplot_figures() -> list:
    """pyplot's figure numbers (public ``pyplot.get_fignums``); none while this process
    has not imported pyplot, which is not imported here for the asking."""
    plt = sys.modules.get("matplotlib.pyplot")
    return plt.get_fignums() if plt is not None else []


def test_import_changes_no_rcparams_and_loads_no_pyplot():
    code = (
        "import matplotlib, sys\n"
        "rc = lambda: {k: dict.__getitem__(matplotlib.rcParams, k) for k in matplotlib.rcParams}\n"
        "before = rc()\n"
        "import flightdyn.plotting, flightdyn.explorers\n"
        "assert rc() == before, 'rcParams changed at import'\n"
        "assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported'\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


@pytest.fixture(scope="module")
def lon(fc2):
    return fd.longitudinal(fc2).scaled()


def _t_x(lon, t_end=20.0, n=201):
    t = np.linspace(0.0, t_end, n)
    return t, response.free_response(lon, response.unit_perturbation(lon, "alpha"), t)


def test_response_returns_named_lines_and_updates_the_same_ones(lon):
    t, x = _t_x(lon)
    drawn = plotting.plot_response(t, x, states=lon.states, units=lon.state_units)
    assert isinstance(drawn.figure, Figure) and drawn.owns_figure
    assert set(drawn.lines) == {"u/u0", "alpha", "q", "theta"}
    assert drawn.lines["alpha"].get_label() == r"$\alpha$ [rad]"
    assert drawn.lines["q"].get_label() == r"$q$ [rad/s]"
    np.testing.assert_array_equal(drawn.lines["alpha"].get_ydata(), x[:, 1])
    lines_before = dict(drawn.lines)
    x2 = 0.5 * x
    drawn.update((t, x2))
    for s, line in drawn.lines.items():
        assert line is lines_before[s]
    np.testing.assert_array_equal(drawn.lines["theta"].get_ydata(), x2[:, 3])
    assert drawn.status.get_text() == ""
    assert drawn.axes[0].get_xlim() == (0.0, 20.0)


def test_response_from_a_response_object_and_separate_panels(lon):
    t = np.linspace(0.0, 10.0, 101)
    r = response.simulate(lon, t, x0=response.unit_perturbation(lon, "alpha"))
    drawn = plotting.plot_response(r, separate=True)
    assert len(drawn.axes) == 4
    assert drawn.axes[1].get_ylabel() == r"$\alpha$ [rad]"
    assert drawn.lines["q"].axes is drawn.axes[2]
    np.testing.assert_array_equal(drawn.lines["q"].get_ydata(), r.x[:, 2])


def test_unstable_response_keeps_a_readable_range_and_says_so(fc2):
    plant = fd.longitudinal(fc2.with_static_margin(-0.04)).scaled()
    t = np.linspace(0.0, 400.0, 401)
    r = response.simulate(plant, t, x0=response.unit_perturbation(plant, "alpha"))
    assert not r.stable
    drawn = plotting.plot_response(r)
    lo, hi = drawn.axes[0].get_ylim()
    assert np.nanmax(np.abs(r.x)) > 1e3  # the data run far off ...
    assert max(abs(lo), abs(hi)) <= 6.0 * 1.0 * 1.25  # ... the view stays near growth * x0
    assert drawn.clipped
    text = drawn.status.get_text()
    assert text.startswith("unstable: phugoid, t_double = ") and text.count("clipped") == 1
    assert "clipped" in text


def test_status_label_from_modes(fc2):
    ms = fd.modes(fd.longitudinal(fc2.with_static_margin(-0.04)))
    unstable = [m for m in ms if not m.stable]
    text = plotting.status_label(unstable)
    assert text == f"unstable: phugoid, t_double = {unstable[0].t_double:.3g} s"
    assert plotting.status_label([]) == ""


def test_two_time_scales_have_their_own_windows(lon):
    ts, xs = _t_x(lon, 20.0)
    tl, xl = _t_x(lon, 600.0)
    drawn = plotting.plot_two_time_scales((ts, xs), (tl, xl), states=lon.states,
                                          units=lon.state_units)
    assert drawn.short.axes[0].get_xlim() == (0.0, 20.0)
    assert drawn.long.axes[0].get_xlim() == (0.0, 600.0)
    line = drawn.long.lines["theta"]
    drawn.update(((ts, xs), (tl, -xl)))
    assert drawn.long.lines["theta"] is line
    np.testing.assert_array_equal(line.get_ydata(), -xl[:, 3])


def test_spring_mass_damper_family_fig_5_3():
    zetas = [0.0, 0.1, 0.2, 0.4, 0.7]
    t_hat = np.linspace(0.0, 20.0, 201)
    family = response.spring_mass_damper_family(zetas, t_hat)
    drawn = plotting.plot_damping_family(t_hat, family, zetas)
    assert [ln.get_label() for ln in drawn.lines] == [rf"$\zeta$ = {z:g}" for z in zetas]
    assert drawn.ax.get_xlabel() == r"$\hat{t} = \omega_n t$"
    first = drawn.lines[0]
    velocity = response.spring_mass_damper_family(zetas, t_hat, "velocity")
    drawn.update((t_hat, velocity))
    assert drawn.lines[0] is first
    np.testing.assert_array_equal(first.get_ydata(), velocity[0])
    with pytest.raises(ValueError):
        drawn.update((t_hat, velocity[:2]))


def test_phasor_arrows_point_at_the_components(lon, arrow_at):
    ms = fd.modes(lon)
    ph = phasors.phasor(lon, ms[0])
    drawn = plotting.plot_phasor(ph, title="short period")
    for s, v in zip(ph.states, ph.values):
        if abs(v) >= 0.03:  # drawn
            assert arrow_at(drawn.arrows[s], (0.0, 0.0), (v.real, v.imag))
    assert drawn.circle.get_xydata()[:, 0].max() == pytest.approx(1.0)
    assert drawn.labels["alpha"].get_text() == r"$\alpha$"
    arrow = drawn.arrows["theta"]
    ph2 = phasors.phasor(lon, ms[1])
    drawn.update(ph2, title="phugoid")
    # the title changes only with the mode's name: not blitted (a changed axes title is
    # a full redraw, test_blit_manager_redraws_all_when_a_title_changes)
    assert drawn.title not in drawn.animated and set(drawn.animated) <= set(drawn.artists)
    assert drawn.title in drawn.artists
    assert drawn.arrows["theta"] is arrow
    k = ph2.states.index("theta")
    assert arrow_at(arrow, (0.0, 0.0), (ph2.values[k].real, ph2.values[k].imag))
    assert drawn.title.get_text() == "phugoid"
    assert drawn.note.get_text() == ""


def test_phasor_from_plain_values_is_scaled_to_the_largest(arrow_at):
    drawn = plotting.plot_phasor([2.0, 1j, -1.0 - 1.0j, 0.01], states=("beta", "p", "r", "phi"))
    assert arrow_at(drawn.arrows["beta"], (0.0, 0.0), (1.0, 0.0))
    assert not arrow_at(drawn.arrows["beta"], (0.0, 0.0), (0.98, 0.0))  # it can fail
    assert arrow_at(drawn.arrows["p"], (0.0, 0.0), (0.0, 0.5))
    # a component too small to see (cf. u/u0 in Fig. 5.5) is named, not drawn
    assert not drawn.arrows["phi"].get_visible()
    assert drawn.note.get_text() == r"too small to see: $\phi$ (0.005)"


@pytest.fixture(scope="module")
def lon_locus(fc2):
    return loci.sweep(fc2, "static_margin", np.linspace(0.30, -0.05, 141))


def test_root_locus_branches_coloured_by_mode_with_markers(fc2, lon_locus, locus_steps):
    crit = loci.critical_values(fc2, "static_margin", (0.30, -0.05))
    drawn = plotting.plot_root_locus(lon_locus, critical=crit)
    N, n = lon_locus.eigenvalues.shape
    # one polyline per run of a mode name (the short period becomes the third
    # oscillatory mode, Fig. 5.7): far fewer paths than steps
    assert n <= len(drawn.branches.get_segments()) < 4 * n
    starts, colors = locus_steps(drawn.branches)
    assert len(starts) == (N - 1) * n
    # every step k of every branch j starts at eigenvalues[k, j], in its mode's colour
    ev = lon_locus.eigenvalues
    np.testing.assert_allclose(starts[:, 0], ev[:-1].T.ravel().real)
    np.testing.assert_allclose(starts[:, 1], ev[:-1].T.ravel().imag)
    expected = [matplotlib.colors.to_rgba(plotting.mode_color(nm))
                for nm in lon_locus.mode_names[:-1].T.ravel()]
    np.testing.assert_allclose(colors, expected)
    np.testing.assert_allclose(drawn.start.get_offsets(),
                               np.column_stack([lon_locus.eigenvalues[0].real,
                                                lon_locus.eigenvalues[0].imag]))
    # a direction arrow per branch, pointing the way the parameter moves
    assert len(drawn.arrows) == n and all(a.get_visible() for a in drawn.arrows)
    # critical values: both roots of a pair marked, numbered labels
    n_points = sum(2 if c.eigenvalue.imag else 1 for c in crit)
    assert len(drawn.critical.get_offsets()) == n_points
    assert [t.get_text() for t in drawn.critical_labels if t.get_visible()][:2] == ["1", "1"]
    # the legend names the modes of Fig. 5.7
    labels = [t.get_text() for t in drawn.legend.get_texts()]
    assert {"short period", "phugoid", "third oscillatory"} <= set(labels)


def test_root_locus_zoom_frames_the_slow_roots(lon_locus):
    drawn = plotting.plot_root_locus(lon_locus)
    assert drawn.zoom_ax is not None
    x0, x1 = drawn.zoom_ax.get_xlim()
    y0, y1 = drawn.zoom_ax.get_ylim()
    phugoid = lon_locus.eigenvalues[0, 2]  # nominal-ish phugoid, |lambda| ~ 0.13
    assert x0 < phugoid.real < x1 and y0 < phugoid.imag < y1
    short = lon_locus.eigenvalues[0, 0]
    assert not (x0 < short.real < x1 and y0 < short.imag < y1)
    mx0, mx1 = drawn.ax.get_xlim()
    assert (x1 - x0) < 0.5 * (mx1 - mx0)
    # an inset when the caller gives one axes
    fig = plotting.new_figure()
    ax = fig.add_subplot()
    inset = plotting.plot_root_locus(lon_locus, ax=ax)
    assert inset.zoom_ax in ax.child_axes


def test_root_locus_current_point_moves_in_place(fc2, lon_locus):
    drawn = plotting.plot_root_locus(lon_locus)
    marker = drawn.current
    ms = fd.modes(fd.longitudinal(fc2.with_static_margin(0.05)))
    roots = [r for m in ms for r in m.roots]
    branches = drawn.branches.get_segments()
    drawn.update(lon_locus, current=roots, names=[m.name for m in ms for _ in m.roots],
                 value=0.05)
    assert drawn.current is marker
    # the locus it shows: the branches stay as they are
    assert all(np.array_equal(a, b) for a, b in zip(drawn.branches.get_segments(), branches))
    np.testing.assert_allclose(marker.get_offsets(),
                               np.column_stack([np.real(roots), np.imag(roots)]))
    np.testing.assert_allclose(drawn.zoom_parts["current"].get_offsets(),
                               marker.get_offsets())
    assert drawn.value_text.get_text() == "static margin = 0.05"


def test_another_locus_reuses_artists(fc2, lon_locus, b747, locus_steps):
    drawn = plotting.plot_root_locus(lon_locus)
    branches = drawn.branches
    other = loci.sweep(b747.condition(5), "static_margin", np.linspace(0.30, -0.05, 71))
    drawn.update(other)
    assert drawn.branches is branches and drawn.locus is other
    starts, _ = locus_steps(branches)
    assert len(starts) == 70 * 4
    np.testing.assert_allclose(starts[:, 0], other.eigenvalues[:-1].T.ravel().real)


def test_lateral_locus_fig_5_11(fc2):
    locus = loci.sweep(fc2, "Cl_beta", np.arange(-0.041, -0.5611, -0.04), axis="lateral")
    drawn = plotting.plot_root_locus(locus)
    assert "C_{l_\\beta}" in drawn.ax.get_title()
    labels = {t.get_text() for t in drawn.legend.get_texts()}
    assert {"dutch roll", "roll", "spiral"} <= labels


def test_mode_colours_are_fixed_per_name():
    assert plotting.mode_color("phugoid") == plotting.MODE_COLORS["phugoid"]
    assert len(set(plotting.MODE_COLORS.values())) == len(plotting.MODE_COLORS)
    assert plotting.mode_color("no such mode") == plotting.mode_color("another")


def test_roots_plot_rescales_in_steps():
    drawn = plotting.plot_roots([-0.3 + 0.95j, -0.3 - 0.95j], label="underdamped")
    assert drawn.extent == 2.0
    pts = drawn.points
    drawn.update([-0.35 + 0.9j, -0.35 - 0.9j])
    assert drawn.extent == 2.0  # small moves keep the view
    drawn.update([-29.0, -0.2], label="overdamped")
    assert drawn.points is pts and drawn.extent >= 29.0 / 1.6
    assert drawn.label.get_text() == "overdamped"


def test_sticky_ylim_keeps_grows_with_headroom_and_shrinks():
    """Response y-limits change as rarely as readability allows (each change is a full
    redraw of an explorer): kept while the data fit and fill 40 %; outgrown, enlarged by
    the headroom (the next few steps of growth fit); shrunk below 40 %, refitted."""
    from flightdyn.plotting.base import STICKY_HEADROOM, readable_ylim, sticky_ylim

    def lim(v, cap=None):
        return readable_ylim(np.asarray(v, dtype=float), cap)[0]

    cur = lim([-0.8, 1.0])
    assert sticky_ylim(cur, lim([-0.7, 0.9]), [-0.7, 0.9], None) == cur  # fits: kept
    grown = sticky_ylim(cur, lim([-0.8, 1.4]), [-0.8, 1.4], None)
    assert grown[1] >= STICKY_HEADROOM * 1.4 and grown[0] <= -STICKY_HEADROOM * 0.8
    # growth by less than the headroom then keeps the limits (a blit)
    assert sticky_ylim(grown, lim([-0.8, 1.6]), [-0.8, 1.6], None) == grown
    # shrunk to a tenth: refitted
    assert sticky_ylim(grown, lim([-0.08, 0.1]), [-0.08, 0.1], None) == lim([-0.08, 0.1])
    # an unstable response's cap bounds the growth: data beyond it give the same limits
    capped = sticky_ylim(cur, lim([-0.8, 5.0], 3.0), [-0.8, 5.0], 3.0)
    assert capped == sticky_ylim(cur, lim([-0.8, 50.0], 3.0), [-0.8, 50.0], 3.0)
    assert capped[1] < 5.0


def test_blitting_gives_the_same_pixels_as_a_full_draw(lon):
    t, x = _t_x(lon, n=101)
    drawn = plotting.plot_response(t, x, states=lon.states, units=lon.state_units)
    canvas = drawn.figure.canvas
    bm = plotting.BlitManager(canvas, drawn.animated)
    assert bm.update() == "full"
    lims = drawn.axes[0].get_ylim()
    x2 = x.copy()
    x2[:, 2] *= 0.9  # q: not the largest state, the limits stay
    drawn.update((t, x2))
    assert drawn.axes[0].get_ylim() == lims
    assert bm.update() == "blit"
    blitted = np.asarray(canvas.buffer_rgba()).copy()
    assert bm.update(full=True) == "full"
    np.testing.assert_array_equal(np.asarray(canvas.buffer_rgba()), blitted)
    drawn.update((t, 3.0 * x))  # the y-limits change: a full draw
    assert bm.update() == "full"
    # savefig still draws the animated lines
    png = drawn._repr_png_()
    assert png[:4] == b"\x89PNG"
    bm.disconnect()
    assert not drawn.lines["q"].get_animated()


def _two_panels(lon, **fig_kw):
    """A response in two side-by-side panels (axes 0: u, alpha; axes 1: q, theta)."""
    t, x = _t_x(lon, n=101)
    fig = plotting.new_figure(figsize=(8.0, 3.0), layout="none", **fig_kw)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.85, wspace=0.35)
    axes = fig.subplots(1, 2)
    panels = [plotting.plot_response(t, x[:, :2], states=lon.states[:2], ax=axes[0]),
              plotting.plot_response(t, x[:, 2:], states=lon.states[2:], ax=axes[1])]
    bm = plotting.BlitManager(fig.canvas, [a for p in panels for a in p.animated])
    return t, x, fig, panels, bm


def _full_draw_pixels(fig, bm=None):
    """The pixels of a plain full draw of ``fig`` as it is now (on a copy of its canvas
    buffer after canvas.draw(), which the BlitManager's draw_event handler leaves alone
    apart from drawing the animated artists on top, as a full update does). With ``bm``
    the draw is its ``draw(record_regions=True)``: the regions stay recorded, so the
    check changes nothing for the next update."""
    if bm is not None:
        bm.draw(record_regions=True)
    else:
        fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


def test_blit_manager_remembers_regions_per_view_until_a_full_draw(lon):
    """A panel rescaled back and forth between the same limits measures each region once
    (the regions are kept per axes view), and every redraw still shows the pixels of a
    full draw of the same state: those of a second, identical figure drawn in full (a
    full draw of the first would forget the regions)."""
    t, x, fig, panels, bm = _two_panels(lon)
    _, _, ref, ref_panels, _ = _two_panels(lon)
    x2 = x.copy()
    x2[:, 0] *= 8.0

    def show(scale):
        for ps in (panels, ref_panels):
            ps[0].update((t, scale * x2[:, :2]))
        how = bm.update()
        ref.canvas.draw()
        np.testing.assert_array_equal(np.asarray(fig.canvas.buffer_rgba()),
                                      np.asarray(ref.canvas.buffer_rgba()), err_msg=str(scale))
        return how

    assert bm.update() == "full"
    assert show(1.0) == "full"  # the first rescale records the regions
    scales = (0.05, 3.0, 40.0)
    assert [show(s) for s in scales] == ["axes"] * 3
    back_and_forth = (3.0, 0.05, 3.0, 40.0)  # from 40 to 40: the same views the second time
    assert [show(s) for s in back_and_forth] == ["axes"] * 4
    measured = bm.extents_measured
    assert [show(s) for s in back_and_forth] == ["axes"] * 4
    assert bm.extents_measured == measured, "a view seen before was measured again"
    bm.draw()  # a full draw forgets them
    assert show(3.0) == "full" and show(0.05) == "axes"
    assert bm.extents_measured > measured


def test_blit_manager_redraws_only_the_axes_whose_limits_moved(lon):
    """Limits moving in one panel: the first time a full draw (which records the panels'
    regions), then only that panel is redrawn ('axes'), and the pixels equal a plain full
    draw of the same state, as do those of the blits that follow."""
    t, x, fig, panels, bm = _two_panels(lon)
    assert bm.update() == "full"
    x2 = x.copy()
    x2[:, 0] *= 8.0  # u grows: panel 0's y-limits move, panel 1's stay
    panels[0].update((t, x2[:, :2]))
    assert bm.update() == "full"  # the regions were not recorded yet
    for scale in (0.05, 3.0, 40.0):  # tick labels of other widths too ("-0.05", "100")
        y0 = panels[1].axes[0].get_ylim()
        panels[0].update((t, scale * x2[:, :2]))
        assert panels[1].axes[0].get_ylim() == y0
        assert bm.update() == "axes"
        shown = np.asarray(fig.canvas.buffer_rgba()).copy()
        # the check's own full draw keeps the regions recorded
        np.testing.assert_array_equal(shown, _full_draw_pixels(fig, bm), err_msg=f"x {scale}")
        panels[1].update((t, 0.9 * x[:, 2:]))  # data only: a blit over the new background
        assert bm.update() == "blit"
        shown = np.asarray(fig.canvas.buffer_rgba()).copy()
        np.testing.assert_array_equal(shown, _full_draw_pixels(fig, bm))
    assert (bm.axes_draws, bm.blits) == (3, 3)


def test_blit_manager_draws_all_when_a_redrawn_region_is_shared(lon):
    """A figure-level title over a panel, every panel changed, a see-through figure face:
    each makes the update a full draw (only that gives a full draw's pixels)."""
    for case in ("suptitle", "both", "transparent"):
        kw = {"facecolor": "none"} if case == "transparent" else {}
        t, x, fig, panels, bm = _two_panels(lon, **kw)
        if case == "suptitle":
            fig.suptitle("a title across the figure", y=0.8, fontsize=20)
        bm.update()
        for scale in (5.0, 50.0):
            panels[0].update((t, scale * x[:, :2]))
            if case == "both":
                panels[1].update((t, scale * x[:, 2:]))
            assert bm.update() == "full", case


def test_blit_manager_redraws_an_inset_with_the_axes_under_it(lon):
    """An inset inside a panel shares its region: both are redrawn, in drawing order."""
    t, x, fig, panels, bm = _two_panels(lon)
    inset = panels[0].axes[0].inset_axes([0.55, 0.55, 0.4, 0.4])
    inset.plot([0, 1], [1, 0], color="k")
    bm.update()
    panels[0].update((t, 6.0 * x[:, :2]))
    bm.update()  # full: records the regions
    panels[0].update((t, 60.0 * x[:, :2]))
    assert bm.update() == "axes"
    shown = np.asarray(fig.canvas.buffer_rgba()).copy()
    np.testing.assert_array_equal(shown, _full_draw_pixels(fig))


def test_blit_manager_redraws_all_when_a_title_changes(lon):
    """A phasor's title (its mode's name) is static text: when it changes, the cached
    background is stale, so the update must be a full draw, and the pixels then equal a
    plain full draw of the new title."""
    ms = fd.modes(lon)
    drawn = plotting.plot_phasor(phasors.phasor(lon, ms[0]), title="short period")
    canvas = drawn.figure.canvas
    bm = plotting.BlitManager(canvas, drawn.animated)
    assert bm.update() == "full"
    drawn.update(phasors.phasor(lon, ms[0]).values * 0.9j, title="short period")
    assert bm.update() == "blit"  # same title: the arrows are blitted
    drawn.update(phasors.phasor(lon, ms[1]), title="phugoid")
    assert bm.update() == "full"
    shown = np.asarray(canvas.buffer_rgba()).copy()
    bm.disconnect()
    canvas.draw()
    np.testing.assert_array_equal(np.asarray(canvas.buffer_rgba()), shown)


def test_given_axes_are_used_and_not_owned(lon):
    fig = plotting.new_figure()
    ax = fig.add_subplot()
    t, x = _t_x(lon, n=51)
    drawn = plotting.plot_response(t, x, states=lon.states, ax=ax)
    assert drawn.axes == (ax,) and drawn.figure is fig and not drawn.owns_figure
    assert drawn._repr_png_() is None


def _overlaps(texts, renderer):
    boxes = [t.get_window_extent(renderer) for t in texts if t.get_visible() and t.get_text()]
    return [(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:] if a.overlaps(b)]


def test_explorer_labels_do_not_overlap(fc2):
    """Issue 12: zeta-ray labels ran together ('0.20.1'), critical numbers too ('23')."""
    from flightdyn import explorers

    for ex in (explorers.longitudinal(backend="image"),
               explorers.lateral(Cn_beta=0.5, backend="image")):
        fig = ex.figure
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        for lp in [getattr(ex, "locus_plot", None), *getattr(ex, "locus_plots", {}).values()]:
            if lp is None:
                continue
            for grid in lp.grids:
                assert not _overlaps(grid.zeta_labels, r)
            for v in range(2 if lp.zoom_parts else 1):
                assert not _overlaps(lp.critical_labels[v::2 if lp.zoom_parts else 1], r)
        ex.close()


def test_locus_legend_lists_only_drawn_markers(fc2):
    locus = loci.sweep(fc2, "static_margin", np.linspace(0.3, 0.1, 21))
    labels = lambda p: [t.get_text() for t in p.legend.get_texts()]  # noqa: E731
    bare = plotting.plot_root_locus(locus, zoom=False)
    assert "critical" not in labels(bare) and "current" not in labels(bare)
    crit = loci.critical_values(fc2, "static_margin", (0.3, -0.05))
    full = plotting.plot_root_locus(locus, zoom=False, critical=crit,
                                    current=locus.eigenvalues[0])
    assert "critical" in labels(full) and "current" in labels(full)


def test_response_legend_leaves_t0_free(lon):
    """Issue 12: the legend sat over the traces at t = 0 (four columns across the top)."""
    t = np.linspace(0, 20, 201)
    x = response.free_response(lon, response.unit_perturbation(lon, "alpha"), t)
    p = plotting.plot_response(t, x, states=lon.states, units=lon.state_units)
    fig = p.figure
    fig.canvas.draw()
    leg = p.axes[0].get_legend().get_window_extent(fig.canvas.get_renderer())
    x0 = p.axes[0].transData.transform((t[0], 0.0))[0]
    assert leg.x0 > x0 + 0.25 * p.axes[0].bbox.width


def _results(fc2):
    """One analysis result of each kind (a second of the same kind beside it)."""
    fc5 = fd.load_aircraft("b747").condition(5)
    lon = fd.longitudinal(fc2)
    lat = fd.lateral(fc2)
    t = np.linspace(0.0, 20.0, 101)
    ms = fd.modes(lon)
    tf = fd.transfer_function(lon, "delta_e", "q")
    tf2 = fd.transfer_function(lon, "delta_e", "theta")
    w = np.logspace(-2, 1, 50)
    lmap = fd.flying_qualities_map(fc2, "Cl_beta", np.linspace(-0.4, -0.1, 6), "Cn_beta",
                                   np.linspace(0.05, 0.3, 5))
    lmap2 = fd.flying_qualities_map(fc2, "Cl_beta", np.linspace(-0.4, -0.1, 6), "Cn_beta",
                                    np.linspace(0.05, 0.3, 5), "A")
    fp = fd.flight_path(lat.scaled(), "dutch roll", np.linspace(0.0, 30.0, 61), 0.1)
    fp2 = fd.flight_path(lat.scaled(), "spiral", np.linspace(0.0, 30.0, 61), 0.1)
    return {
        "Response": (fd.simulate(lon, t, x0=[0.0, 1.0, 0.0, 0.0]),
                     fd.simulate(lon, t, x0=[1.0, 0.0, 0.0, 0.0])),
        "Locus": (fd.sweep(fc2, "static_margin", np.linspace(0.2, 0.0, 21)),
                  fd.sweep(fc2, "static_margin", np.linspace(0.3, 0.1, 21))),
        "Phasor": (fd.phasor(lon, ms[0]), fd.phasor(lon, ms[1])),
        "FrequencyResponse": (fd.frequency_response(tf, w), fd.frequency_response(tf2, w)),
        "TransferFunction": (tf, tf2),
        "FlightPath": (fp, fp2),
        "FlyingQualities": (fd.flying_qualities(fc2), fd.flying_qualities(fc5, "A")),
        "LevelMap": (lmap, lmap2),
        "LevelRegionSet": (fd.level_regions("dutch roll", fc2),
                           fd.level_regions("dutch roll", fc2, "A")),
    }


def test_every_result_plots_itself_with_the_one_protocol(fc2):
    """A result's .plot() returns a plot object: update(another result) keeps every
    artist (same objects, new data) and changes the pixels, and .artists holds
    .animated."""
    for kind, (first, second) in _results(fc2).items():
        assert type(first).__name__ == kind
        drawn = first.plot()
        assert isinstance(drawn, plotting.Drawn), kind
        before = list(drawn.artists)
        assert before and set(map(id, drawn.animated)) <= set(map(id, before)), kind
        drawn.figure.canvas.draw()
        png_first = plotting.canvas_png(drawn.figure.canvas)
        drawn.update(second)
        after = list(drawn.artists)
        assert all(any(a is b for b in after) for a in before), kind  # no artist replaced
        drawn.figure.canvas.draw()
        assert plotting.canvas_png(drawn.figure.canvas) != png_first, kind  # it changed


def test_result_plot_draws_on_the_axes_given(fc2):
    fig = plotting.new_figure()
    ax = fig.add_subplot()
    drawn = fd.sweep(fc2, "static_margin", np.linspace(0.2, 0.0, 11)).plot(ax, zoom=False)
    assert drawn.ax is ax and drawn.figure is fig and not drawn.owns_figure
    resp = fd.simulate(fd.longitudinal(fc2), np.linspace(0, 5, 11), x0=[0, 1.0, 0, 0])
    assert resp.plot(ax).axes == (ax,)
    with pytest.raises(fd.InputError, match="view"):
        fd.flight_path(fd.lateral(fc2).scaled(), "roll", np.linspace(0, 5, 11)).plot(view="up")
