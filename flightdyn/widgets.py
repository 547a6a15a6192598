"""Interactive explorers: sliders that redraw responses, phasors and loci in place.

Each explorer is one call in a notebook cell; the cell shows it when it ends in it::

    from flightdyn.widgets import longitudinal_explorer
    ex = longitudinal_explorer("b747", condition=2)
    ex                                                   # sliders + figure + mode table

and a following cell can drive it and print what the figure now holds (that text is
what nbval compares; widget views and images are not)::

    ex.controls["static_margin"].value = 0.05
    print(ex.summary())

Every explorer has ``.controls`` (name -> widget), ``.figure`` (the matplotlib
Figure, never rebuilt), ``.widget`` (the ipywidgets box), ``.mode_table_text``,
``.summary()``, ``.state`` (what the last update computed), ``.compute()`` (the
computation alone, for tests and benchmarks) and ``.close()``. CSS hooks: the outer box
has the class ``flightdyn-explorer``, each control ``flightdyn-control-<name>``.

No physics here: every number comes from flightdyn (plants, modes, responses,
phasors, loci). A slider move recomputes, puts the new data in the *same* artists
(``set_data``, ``set_offsets``, ``set_text``) and redraws by blitting (cached
background + ``draw_artist``), with a full redraw only when axes limits change.

Backends. With ipympl active (``%matplotlib widget``) the figure's canvas is an ipympl
widget inside the box (a subclass of ``ipympl.backend_nbagg.Canvas`` built outside
pyplot, so it is never displayed twice and never leaks into pyplot's figure list).
Its draws, blits and frames, and every explorer update, hold one lock: JupyterLab 4.4+
delivers widget messages on a kernel subshell thread while the canvas's own draw
requests come on the main thread. It is not drawn before a front end has connected
(ipympl 0.10 would leave the browser with a broken image). Otherwise (inline backend,
other front ends, Agg in tests) the figure is drawn on an Agg canvas and shown as PNG
bytes in an ``ipywidgets.Image``; an update redraws into the same buffer and replaces
the image's value. An Image widget rather than ``Output`` + ``display(fig)``: outputs
sent into an Output widget reach nbval as cell outputs (comm routing is a front-end
job), an Image's value is widget state only.
"""

from __future__ import annotations

import abc
import html
import itertools
import math
import threading
import time
from collections import OrderedDict

import numpy as np

from . import _png, loci, phasors, plotting, response
from ._checks import number
from .aircraft import Aircraft, FlightCondition, available_aircraft, load_aircraft
from .errors import DataError, InputError
from .modal import damping_case, modes, second_order_roots
from .report import format_mode_table, format_roots, mode_table_html
from .statespace import lateral, longitudinal, spring_mass_damper

__all__ = [
    "Explorer",
    "SpringMassDamperExplorer",
    "LongitudinalExplorer",
    "LateralExplorer",
    "RootLocusExplorer",
    "spring_mass_damper_explorer",
    "longitudinal_explorer",
    "lateral_explorer",
    "root_locus_explorer",
    "active_backend",
]

#: Slider bounds and sweep ranges. Static margin: Fig. 5.7 (0.22 to -0.05, extended
#: to 0.30); C_l_beta: Fig. 5.11 (-0.041 to -0.561); C_n_beta: Fig. 5.12 (-0.07 to 0.69).
SM_RANGE = (0.30, -0.05)
CL_BETA_RANGE = (-0.041, -0.561)
CN_BETA_RANGE = (-0.07, 0.69)
#: Root-locus explorer: (axis, default sweep (start, stop), outer bounds, slider step).
#: Steps of 0.001: a browser slider snaps its value to min + k step and sends the
#: snapped value back, so every value of Tables 5.3/5.4 (thousandths) must be on the grid.
LOCUS_PARAMETERS = {
    "static_margin": ("longitudinal", SM_RANGE, (-0.20, 0.50), 0.001),
    "Cl_beta": ("lateral", CL_BETA_RANGE, (-0.80, 0.10), 0.001),
    "Cn_beta": ("lateral", CN_BETA_RANGE, (-0.20, 0.90), 0.001),
}
_N_SHORT = 401
_N_LONG = 601
_SHORT_WINDOWS = (5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0)
_LONG_WINDOWS = (60.0, 120.0, 180.0, 240.0, 300.0, 400.0, 600.0, 900.0, 1200.0)
_figure_numbers = itertools.count(1)
#: Fixed subplot margins of the explorers' figures (fractions of the figure). A fixed
#: layout rather than constrained layout: the layout engine cost more than the whole
#: draw, on every full redraw.
_MARGINS = {
    "smd": dict(left=0.065, right=0.985, bottom=0.11, top=0.93, wspace=0.2, hspace=0.3),
    "longitudinal": dict(left=0.068, right=0.978, bottom=0.07, top=0.962, wspace=0.36,
                         hspace=0.32),
    "lateral": dict(left=0.068, right=0.978, bottom=0.07, top=0.962, wspace=0.25,
                    hspace=0.32),
    "locus": dict(left=0.075, right=0.99, bottom=0.115, top=0.93, wspace=0.17),
}


# -- backend and figure ---------------------------------------------------------------

def active_backend() -> str:
    """'ipympl' if matplotlib's backend is ipympl (``%matplotlib widget``), else 'image'."""
    import matplotlib

    try:
        name = matplotlib.get_backend(auto_select=False)
    except TypeError:  # matplotlib < 3.10
        name = dict.__getitem__(matplotlib.rcParams, "backend")
    name = str(name or "").lower()
    return "ipympl" if ("ipympl" in name or name == "widget") else "image"


def _resolve_backend(backend: str) -> str:
    if backend == "auto":
        return active_backend()
    if backend not in ("ipympl", "image"):
        raise InputError(f"backend: expected 'auto', 'ipympl' or 'image', got {backend!r}")
    return backend


def _make_figure(figsize, backend: str):
    """(Figure, view widget): an ipympl canvas widget, or an Agg figure + Image widget."""
    import ipywidgets as W
    from matplotlib.figure import Figure

    if backend == "ipympl":
        from ipympl.backend_nbagg import FigureManager

        fig = Figure(figsize=figsize, layout="none")
        canvas = _locked_canvas_class()(fig)
        canvas.draw_lock = threading.RLock()
        FigureManager(canvas, next(_figure_numbers))
        canvas.header_visible = False
        canvas.footer_visible = False
        canvas.resizable = False
        canvas.toolbar_position = "left"
        canvas._closed = False
        return fig, canvas
    fig = plotting.new_figure(figsize=figsize, layout="none")
    view = W.Image(format="png")
    view.layout.max_width = "100%"
    return fig, view


_LOCKED_CANVAS = None


def _locked_canvas_class():
    """An ipympl Canvas whose draws, blits and frames hold ``canvas.draw_lock``.

    JupyterLab >= 4.4 sends widget messages on a kernel subshell (a thread of its own),
    while the canvas's own messages (the draws the front end asks for) arrive on the
    main shell. Unserialised, one thread cleared the Agg buffer while the other was
    encoding a frame from it: JupyterLab showed a blank or half-drawn figure after a
    slider or dropdown change. Explorer updates hold the same lock.
    """
    global _LOCKED_CANVAS
    if _LOCKED_CANVAS is None:
        from ipympl.backend_nbagg import Canvas

        class LockedCanvas(Canvas):
            def draw(self):
                with self.draw_lock:
                    super().draw()

            def blit(self, bbox=None):
                with self.draw_lock:
                    super().blit(bbox)

            def get_diff_image(self):
                with self.draw_lock:
                    return _png.diff_frame(self) or super().get_diff_image()

        _LOCKED_CANVAS = LockedCanvas
    return _LOCKED_CANVAS


def _png_of_buffer(canvas) -> bytes:
    """PNG of what the Agg canvas buffer holds now (after a draw or a blit)."""
    return _png.encode_rgba(np.asarray(canvas.buffer_rgba()))


# -- argument checks ------------------------------------------------------------------

def _aircraft(aircraft) -> Aircraft:
    if isinstance(aircraft, Aircraft):
        return aircraft
    if not isinstance(aircraft, str):
        raise InputError(f"aircraft: expected a name such as 'b747' or an Aircraft, "
                         f"got {type(aircraft).__name__}")
    if aircraft in available_aircraft() or aircraft.endswith(".toml") or "/" in aircraft:
        return load_aircraft(aircraft)
    try:
        return load_aircraft(aircraft)
    except DataError:
        raise InputError(f"aircraft: unknown aircraft {aircraft!r}; available: "
                         + ", ".join(available_aircraft())) from None


def _condition(ac: Aircraft, condition) -> FlightCondition:
    try:
        return ac.condition(condition)
    except InputError as exc:
        raise InputError(f"condition: {exc}") from None


def _in_range(value, lo: float, hi: float, name: str, what: str = "") -> float:
    v = number(value, name)
    lo, hi = min(lo, hi), max(lo, hi)
    if not lo - 1e-12 <= v <= hi + 1e-12:
        extra = f" ({what})" if what else ""
        raise InputError(f"{name}: {v!r} is outside the slider range [{lo:g}, {hi:g}]{extra}")
    return min(max(v, lo), hi)


def _slider_value(slider) -> float:
    """A slider's value without the float noise of the front end's step arithmetic.

    A browser slider sends back 0.9999999999999999 for 1.0 (noUiSlider works in
    percent of the range); a value within 1e-9 steps of the step grid is put on it, so
    that zeta = 1 stays critically damped. Other values (a condition's own static
    margin, set from the kernel) are kept as they are.
    """
    v = float(slider.value)
    step = float(getattr(slider, "step", 0) or 0)
    if step > 0:
        k = (v - float(slider.min)) / step
        if abs(k - round(k)) < 1e-9:
            v = round(float(slider.min) + round(k) * step, 12)
    return v


def _snap(value, slider):
    """``value`` (a number or a range tuple) put on the slider's step grid, as the
    browser's slider puts a value the kernel sets."""
    step = float(getattr(slider, "step", 0) or 0)
    if step <= 0:
        return value
    lo = float(slider.min)

    def one(v):
        return lo + round((float(v) - lo) / step) * step

    if isinstance(value, (tuple, list)):
        return tuple(one(v) for v in value)
    try:
        return one(value)
    except (TypeError, ValueError):
        return value


def _is_echo(value, sent, slider) -> bool:
    """``value`` from the browser is its copy of ``sent`` (a value set from Python):
    float noise of it, or of it snapped to the step grid, or the snapped value itself."""
    snapped = _snap(sent, slider)
    if _float_noise(value, sent) or _float_noise(value, snapped):
        return True
    return snapped != sent and value == snapped


def _float_noise(a, b) -> bool:
    """a differs from b (numbers or tuples) by float rounding only, and is not equal."""
    aa = a if isinstance(a, (tuple, list)) else (a,)
    bb = b if isinstance(b, (tuple, list)) else (b,)
    if len(aa) != len(bb):
        return False
    try:
        pairs = [(float(x), float(y)) for x, y in zip(aa, bb)]
    except (TypeError, ValueError):
        return False
    close = all(abs(x - y) <= 1e-9 * max(1.0, abs(y)) for x, y in pairs)
    return close and any(x != y for x, y in pairs)


def _nearest(value: float, options) -> float:
    return min(options, key=lambda o: abs(o - value))


def _unstable(ms):
    lam = max((abs(m.eigenvalue) for m in ms), default=0.0)
    tol = response.NEUTRAL_TOL * max(1.0, lam)
    return [m for m in ms if m.eigenvalue.real > tol]


def _roots_and_names(ms):
    roots, names = [], []
    for m in ms:
        for r in m.roots:
            roots.append(complex(r))
            names.append(m.name)
    return np.array(roots, dtype=complex), names


def _free(plant, x0, t):
    """free_response, cut where an unstable mode would overflow (NaN beyond)."""
    try:
        return response.free_response(plant, x0, t)
    except InputError:
        growth = float(np.max(np.linalg.eigvals(plant.A).real))
        keep = t <= t[0] + 600.0 / max(growth, 1e-12)
        out = np.full((t.size, plant.n), np.nan)
        out[keep] = response.free_response(plant, x0, t[keep])
        return out


def _critical_text(c) -> str:
    """'short period: critical damping at 0.0158 (pair becomes real)': fixed decimals
    (a boundary at a static margin of 0 comes out as +-1e-17, which must not print)."""
    value = 0.0 if abs(c.value) < 5e-9 else c.value
    return f"{c.mode}: {c.kind} at {value:.4f} ({c.direction})"


def _windows(ms, fast_names, slow_names):
    """Short and long time windows [s] from the nominal modes (fixed per condition)."""
    def scale(m):
        if m.oscillatory:
            return m.period
        return 1.0 / max(abs(m.eigenvalue.real), 1e-6)

    fast = [scale(m) for m in ms if m.name in fast_names] or [5.0]
    slow = [scale(m) for m in ms if m.name in slow_names] or [60.0]
    t_short = _nearest(2.2 * max(fast), _SHORT_WINDOWS)
    t_long = _nearest(8.0 * max(slow) if any(m.oscillatory for m in ms if m.name in slow_names)
                      else 5.0 * max(slow), _LONG_WINDOWS)
    return t_short, max(t_long, 3 * t_short)


def _condition_options(ac: Aircraft):
    return [(f"{fc.number}: h = {fc.altitude:,.0f} ft, M = {fc.mach:.3g}", fc.number)
            for fc in ac]


# -- the common explorer ----------------------------------------------------------------

class Explorer(abc.ABC):
    """Common behaviour: controls, figure, redraw by blitting, display, summary.

    Subclasses build their controls and plots, and implement ``compute()`` (physics by
    flightdyn, returns a dict) and ``_apply(state)`` (put it in the artists).

    Attributes
    ----------
    controls : dict
        Control name -> ipywidgets widget.
    figure : matplotlib.figure.Figure
    widget : ipywidgets.VBox
        The displayable box (CSS class ``flightdyn-explorer``).
    state : dict
        What the last update computed.
    backend : str
        'ipympl' or 'image'.
    timings : dict
        Seconds spent by the last update: 'compute', 'apply', 'draw'.
    last_error : str or None
        The message of an error raised by the last update (shown in the status line).
    """

    title = "explorer"

    def __init__(self, figsize, backend: str = "auto"):
        self.backend = _resolve_backend(backend)
        self.controls: dict = {}
        self.figure, self._view = _make_figure(figsize, self.backend)
        # the canvas's own lock (ipympl: its draws may come from another thread)
        self._lock = getattr(self.figure.canvas, "draw_lock", None) or threading.RLock()
        self._plots: list = []
        self._blit = None
        self._suspend = False
        self._restoring = False
        self._echoes: dict = {}
        self.state: dict = {}
        self.timings = {"compute": 0.0, "apply": 0.0, "draw": 0.0}
        self.last_error: str | None = None
        self.updates = 0
        import ipywidgets as W

        self._W = W
        self.mode_table = W.HTML(value="")
        self.mode_table.add_class("flightdyn-mode-table")
        self.status = W.HTML(value="")
        self.status.add_class("flightdyn-status")

    # -- building
    def _control(self, name: str, widget):
        widget.add_class(f"flightdyn-control-{name}")
        self.controls[name] = widget
        return widget

    def _finish(self, rows, side=None):
        """Assemble the box, start blitting, observe the controls, draw once."""
        W = self._W
        animated = []
        for p in self._plots:
            animated.extend(p.animated)
        self._blit = plotting.BlitManager(self.figure.canvas, animated)
        body = [self._view]
        if side is not None:
            body.append(side)
        self.widget = W.VBox([*rows, self.status, W.HBox(body), self.mode_table])
        self.widget.add_class("flightdyn-explorer")
        for name, w in self.controls.items():
            w.observe(self._make_handler(name), names="value")
            self._kernel_set(name, w.value)  # the browser echoes the first value too
        self.update(full=True)

    def _make_handler(self, name):
        def handler(change):
            widget = self.controls[name]
            if self._restoring or "value" not in getattr(widget, "_property_lock", {}):
                self._kernel_set(name, change["new"])  # set from Python, not the browser
            elif self._stale_echo(name, change["new"]):
                return
            if self._suspend:
                return
            self._on_control(name, change)
        return handler

    # A browser slider answers each value the kernel sets with its own float-rounded
    # copy (ipywidgets 8 / noUiSlider: 1.0 comes back as 0.9999999999999999). When a
    # cell sets a slider twice, the copy of the first value can reach the kernel after
    # the second value was set, and would win: the explorer would not show what the
    # notebook printed. Values set from Python are remembered (the last 8, for 120 s); a
    # value from the browser that is float noise of one of them, or that value put on the
    # slider's step grid (a condition's own static margin 0.22105 comes back as 0.221 +
    # noise), is that copy (an exact copy is never sent back). Of the latest value it is
    # accepted (the computation removes the noise); of an older one it is stale, and the slider is
    # put back to the latest.
    _ECHO_MEMORY = 8
    _ECHO_SECONDS = 120.0

    def _kernel_set(self, name, value):
        memory = self._echoes.setdefault(name, [])
        memory.append((value, time.monotonic()))
        del memory[: -self._ECHO_MEMORY]

    def _stale_echo(self, name, value) -> bool:
        memory = self._echoes.get(name, [])
        now = time.monotonic()
        memory[:] = [(v, t) for v, t in memory if now - t < self._ECHO_SECONDS]
        slider = self.controls[name]
        for i, (v, _) in enumerate(memory):
            if _is_echo(value, v, slider):
                latest, is_latest = memory[-1][0], i == len(memory) - 1
                del memory[: i + 1]  # consumed, with everything set before it
                if is_latest:  # the copy of the latest value: accept it
                    return False
                self._restoring, self._suspend = True, True
                try:
                    self.controls[name].value = latest
                finally:
                    self._restoring, self._suspend = False, False
                return True
        memory.clear()  # a move by the user: nothing set before it can come back now
        return False

    def _on_control(self, name, change):
        self.update()

    # -- updating
    @abc.abstractmethod
    def compute(self) -> dict:
        """The physics for the current control values (no drawing)."""

    @abc.abstractmethod
    def _apply(self, state: dict) -> None:
        """Put a computed state into the existing artists (no drawing)."""

    def update(self, full: bool = False) -> None:
        """Recompute for the current control values and redraw the same artists."""
        with self._lock:  # one update at a time, never during a draw of the canvas
            t0 = time.perf_counter()
            try:
                state = self.compute()
            except InputError as exc:  # shown, not raised: an observer cannot raise usefully
                self.last_error = str(exc)
                self.status.value = (f"<span style='color:#b00020'>{html.escape(str(exc))}"
                                     "</span>")
                return
            self.last_error = None
            t1 = time.perf_counter()
            self.state = state
            self._apply(state)
            self.mode_table.value = state.get("mode_table_html", "")
            self.status.value = state.get("status_html", "")
            t2 = time.perf_counter()
            self.redraw(full)
            t3 = time.perf_counter()
            self.timings = {"compute": t1 - t0, "apply": t2 - t1, "draw": t3 - t2}
            self.updates += 1

    def redraw(self, full: bool = False) -> str:
        """Blit the changed artists (full draw if limits/static artists changed).

        Returns 'blit', 'full', or 'deferred': an ipympl canvas that no front end has
        shown yet is not drawn (the artists hold the data; the front end asks for a
        full draw when it connects). Drawing it earlier would set the canvas's initial
        image (``_data_url``) to bare base64, which ipympl 0.10's front end cannot load.
        """
        full = full or any(p.stale_static for p in self._plots)
        for p in self._plots:
            p.stale_static = False
        with self._lock:
            if self.backend == "ipympl" and getattr(self.figure.canvas, "syncing_data_url",
                                                    False):
                self._blit.invalidate()
                return "deferred"
            how = self._blit.update(full)
            if self.backend == "image":
                self._view.value = _png_of_buffer(self.figure.canvas)
            return how

    # -- outputs
    @property
    def mode_table_text(self) -> str:
        """The current mode table as fixed-decimal text (:func:`format_mode_table`)."""
        return self.state.get("mode_table_text", "")

    def summary(self) -> str:
        """Plain text: what the figure shows now (parameters, eigenvalues, status)."""
        return self.state.get("summary", "")

    def close(self) -> None:
        """Close the widgets and release the figure."""
        if self._blit is not None:
            self._blit.disconnect()
        for w in self.controls.values():
            w.close()
        self.mode_table.close()
        self.status.close()
        toolbar = getattr(self._view, "toolbar", None)  # ipympl's toolbar widget
        if toolbar is not None and hasattr(toolbar, "close"):
            toolbar.close()
        self._view.close()
        for child in getattr(self.widget, "children", ()):
            child.close()
        self.widget.close()

    def __repr__(self) -> str:
        return f"<{type(self).__name__}: {self.state.get('headline', self.title)}>"

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        bundle = self.widget._repr_mimebundle_(include=include, exclude=exclude, **kwargs)
        bundle = dict(bundle)
        bundle["text/plain"] = repr(self)
        return bundle

    def _ipython_display_(self):
        from IPython.display import display

        display(self._repr_mimebundle_(), raw=True)


# -- spring-mass-damper ---------------------------------------------------------------------

class SpringMassDamperExplorer(Explorer):
    """x'' + 2 zeta wn x' + wn^2 x = 0 (Eq. 5.8): response and roots as zeta, wn move.

    Controls: ``zeta`` [0, 3], ``wn`` [0.1, 5] rad/s, ``perturbation``
    ('displacement': x(0) = 1; 'velocity': dx/dt(0) = 1). The figure shows x(t) and
    dx/dt(t) over 0-20 s (closed forms, Eqs. 5.11-5.24) and the two roots in the
    s-plane (Eq. 5.10), labelled with the damping case.
    """

    title = "spring-mass-damper"
    ZETA = (0.0, 3.0)
    WN = (0.1, 5.0)
    T_END = 20.0

    def __init__(self, zeta: float = 0.3, wn: float = 1.0, perturbation: str = "displacement",
                 *, backend: str = "auto"):
        zeta = _in_range(zeta, *self.ZETA, "zeta")
        wn = _in_range(wn, *self.WN, "wn", "rad/s")
        if perturbation not in ("displacement", "velocity"):
            raise InputError(f"perturbation: expected 'displacement' or 'velocity', "
                             f"got {perturbation!r}")
        super().__init__(figsize=(10.0, 4.2), backend=backend)
        W = self._W
        self._control("zeta", W.FloatSlider(
            value=zeta, min=self.ZETA[0], max=self.ZETA[1], step=0.01, description="ζ",
            readout_format=".2f", continuous_update=True))
        self._control("wn", W.FloatSlider(
            value=wn, min=self.WN[0], max=self.WN[1], step=0.05, description="ω_n [rad/s]",
            readout_format=".2f", continuous_update=True,
            style={"description_width": "initial"}))
        self._control("perturbation", W.ToggleButtons(
            options=[("x(0) = 1", "displacement"), ("ẋ(0) = 1", "velocity")],
            value=perturbation, description="perturbation"))
        self.t = np.linspace(0.0, self.T_END, 1001)
        state = self.compute()
        self._build(state)
        self._finish([W.HBox([self.controls["zeta"], self.controls["wn"]]),
                      self.controls["perturbation"]])

    def _build(self, state):
        fig = self.figure
        gs = fig.add_gridspec(2, 2, width_ratios=[1.6, 1.0], **_MARGINS["smd"])
        ax_x = fig.add_subplot(gs[0, 0])
        ax_v = fig.add_subplot(gs[1, 0], sharex=ax_x)
        ax_r = fig.add_subplot(gs[:, 1])
        self.response_plot = plotting.plot_response(
            self.t, state["x"], states=("x", "xdot"), units=("", "1/s"), axes=(ax_x, ax_v),
            separate=True)
        self.roots_plot = plotting.plot_roots(state["roots"], ax=ax_r, label=state["case"],
                                              title="roots in the s-plane")
        self._plots = [self.response_plot, self.roots_plot]

    def compute(self) -> dict:
        zeta = _slider_value(self.controls["zeta"])
        wn = _slider_value(self.controls["wn"])
        pert = self.controls["perturbation"].value
        x0, xd0 = (1.0, 0.0) if pert == "displacement" else (0.0, 1.0)
        x, xd = response.spring_mass_damper_response(zeta, wn, self.t, x0, xd0)
        roots = np.array(second_order_roots(zeta, wn), dtype=complex)  # Eq. (5.10)
        case = damping_case(zeta)
        ms = modes(spring_mass_damper(zeta, wn))
        table = format_mode_table(ms)
        roots_text = format_roots([r for r in roots if r.imag >= 0]).replace("\n", ", ")
        init = "x(0) = 1, dx/dt(0) = 0" if pert == "displacement" else "x(0) = 0, dx/dt(0) = 1"
        headline = f"zeta = {zeta:.2f}, wn = {wn:.2f} rad/s"
        summary = "\n".join([
            f"spring-mass-damper: {headline}, {pert} perturbation ({init})",
            f"damping case: {case}",
            f"roots [1/s]: {roots_text}",
            f"figure: x(t) and dx/dt(t) over 0-{self.T_END:g} s; the roots in the s-plane",
        ])
        return {
            "zeta": zeta, "wn": wn, "perturbation": pert, "x0": (x0, xd0),
            "x": np.column_stack([x, xd]), "roots": roots, "case": case, "modes": ms,
            "mode_table_text": table, "mode_table_html": mode_table_html(ms),
            "headline": headline, "summary": summary,
            "status_html": f"<b>{html.escape(case)}</b> — roots: {html.escape(roots_text)} 1/s",
        }

    def _apply(self, state):
        self.response_plot.update(self.t, state["x"], status="", unstable=False)
        self.roots_plot.update(state["roots"], label=f"{state['case']} (ζ = {state['zeta']:.2f})")


def spring_mass_damper_explorer(zeta: float = 0.3, wn: float = 1.0,
                                perturbation: str = "displacement", *,
                                backend: str = "auto") -> SpringMassDamperExplorer:
    """Sliders for zeta and wn of the spring-mass-damper (Figs. 5.2, 5.3; Eq. 5.8).

    Parameters
    ----------
    zeta : float
        Damping ratio in [0, 3] [-].
    wn : float
        Undamped natural frequency in [0.1, 5] [rad/s].
    perturbation : {'displacement', 'velocity'}
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        A value outside the slider range or an unknown perturbation.
    """
    return SpringMassDamperExplorer(zeta, wn, perturbation, backend=backend)


# -- aircraft explorers: shared parts ------------------------------------------------------

class _AircraftExplorer(Explorer):
    """Aircraft, condition dropdown and per-condition caches."""

    def _setup_aircraft(self, aircraft, condition):
        self.aircraft = _aircraft(aircraft)
        self.fc = _condition(self.aircraft, condition)
        W = self._W
        return self._control("condition", W.Dropdown(
            options=_condition_options(self.aircraft), value=self.fc.number,
            description="condition"))

    def _set_slider(self, slider, lo, hi, value):
        lo, hi = min(lo, hi), max(lo, hi)
        with slider.hold_trait_notifications():
            slider.max = max(hi, slider.max, value)
            slider.min = min(lo, slider.min, value)
            slider.value = value
            slider.min, slider.max = lo, hi


def _phasor_title(ph) -> str:
    """The mode's name: its roots are in the mode table below the figure.

    A title that changed with every move would be redrawn on every blit (a text costs
    more to draw than all the arrows); this one changes with the mode only.
    """
    return ph.mode


def _pick(ms, *names):
    for name in names:
        for m in ms:
            if m.name == name:
                return m
    return None


# -- longitudinal ----------------------------------------------------------------------------

class LongitudinalExplorer(_AircraftExplorer):
    """Static margin and flight condition: response, phasors, locus, mode table.

    Controls: ``static_margin`` (slider from 0.30, or the nominal value if larger, to
    -0.05; C_m_alpha = -C_L_alpha SM) and ``condition``. The figure shows the response
    of the scaled plant (Eq. 5.59) to a unit alpha perturbation on two time scales
    (Fig. 5.6), the phasors of the short period and phugoid (Fig. 5.5), and the locus
    of the roots over the slider's range (Fig. 5.7, computed once per condition) with
    the current roots marked.
    """

    title = "longitudinal"
    STEP = 0.001

    def __init__(self, aircraft="b747", condition=2, static_margin=None, *,
                 backend: str = "auto"):
        super().__init__(figsize=(10.6, 7.0), backend=backend)
        cond = self._setup_aircraft(aircraft, condition)
        lo, hi = self._range(self.fc)
        sm = self.fc.static_margin if static_margin is None else static_margin
        sm = _in_range(sm, lo, hi, "static_margin", "fraction of the mean chord")
        W = self._W
        self._control("static_margin", W.FloatSlider(
            value=sm, min=lo, max=hi, step=self.STEP, description="static margin",
            readout_format=".3f", continuous_update=True,
            style={"description_width": "initial"}, layout=W.Layout(width="420px")))
        self._cache: dict = {}
        state = self.compute()
        self._build(state)
        self._finish([W.HBox([self.controls["static_margin"], cond])])

    @staticmethod
    def _range(fc):
        hi = max(SM_RANGE[0], math.ceil(fc.static_margin / 0.05) * 0.05)
        return SM_RANGE[1], hi

    def _condition_data(self, fc):
        """Time windows, locus and critical values of one condition (computed once)."""
        key = fc.number
        if key not in self._cache:
            lo, hi = self._range(fc)
            nominal = modes(longitudinal(fc))
            ts, tl = _windows(nominal, ("short period",), ("phugoid",))
            n = int(round((hi - lo) / 0.0025)) + 1
            locus = loci.sweep(fc, "static_margin", np.linspace(hi, lo, n))
            crit = loci.critical_values(fc, "static_margin", (hi, lo))
            self._cache[key] = {
                "t_short": np.linspace(0.0, ts, _N_SHORT),
                "t_long": np.linspace(0.0, tl, _N_LONG),
                "locus": locus, "critical": crit,
            }
        return self._cache[key]

    def _build(self, s):
        fig = self.figure
        gs = fig.add_gridspec(2, 4, height_ratios=[1.0, 1.15], width_ratios=[0.8, 0.8, 1.2, 1.0],
                              **_MARGINS["longitudinal"])
        a_short = fig.add_subplot(gs[0, 0:2])
        a_long = fig.add_subplot(gs[0, 2:4])
        p1 = fig.add_subplot(gs[1, 0])
        p2 = fig.add_subplot(gs[1, 1])
        loc = fig.add_subplot(gs[1, 2])
        zoom = fig.add_subplot(gs[1, 3])
        self.response_plot = plotting.plot_two_time_scales(
            (s["t_short"], s["x_short"]), (s["t_long"], s["x_long"]),
            states=s["states"], units=s["units"], axes=(a_short, a_long),
            titles=("(a) α(0) = 1 rad: short period time scale",
                    "(b) α(0) = 1 rad: phugoid time scale"))
        self.phasor_plots = [
            plotting.plot_phasor(s["phasors"][0], ax=p1, title=_phasor_title(s["phasors"][0])),
            plotting.plot_phasor(s["phasors"][1], ax=p2, title=_phasor_title(s["phasors"][1])),
        ]
        self.locus_plot = plotting.plot_root_locus(
            s["locus"], ax=loc, zoom_ax=zoom, current=s["roots"], current_names=s["names"],
            critical=s["critical"])  # the value is in the status line above
        self._plots = [self.response_plot, *self.phasor_plots, self.locus_plot]

    def _on_control(self, name, change):
        if name == "condition":
            self.fc = _condition(self.aircraft, change["new"])
            lo, hi = self._range(self.fc)
            self._suspend = True
            try:
                self._set_slider(self.controls["static_margin"], lo, hi,
                                 min(max(self.fc.static_margin, lo), hi))
            finally:
                self._suspend = False
            self.update(full=True)
            return
        self.update()

    def compute(self) -> dict:
        fc = self.fc
        cd = self._condition_data(fc)
        sm = _slider_value(self.controls["static_margin"])
        fcv = fc.with_static_margin(sm)  # C_m_alpha = -C_L_alpha SM (Fig. 5.7)
        plant = longitudinal(fcv).scaled()  # Eq. (5.59)
        ms = modes(plant)
        x0 = response.unit_perturbation(plant, "alpha")  # Fig. 5.6
        x_short = _free(plant, x0, cd["t_short"])
        x_long = _free(plant, x0, cd["t_long"])
        m1 = _pick(ms, "short period", "third oscillatory") or ms[0]
        m2 = _pick(ms, "phugoid") or ms[-1]
        phs = (phasors.phasor(plant, m1), phasors.phasor(plant, m2))
        roots, names = _roots_and_names(ms)
        unstable = _unstable(ms)
        status = plotting.status_label(unstable)
        table = format_mode_table(ms)
        t_s, t_l = cd["t_short"][-1], cd["t_long"][-1]
        headline = f"{fc.label}, static margin = {sm:.4f}"
        locus = cd["locus"]
        crit = "; ".join(_critical_text(c) for c in cd["critical"]) or "none"
        summary = "\n".join([
            f"{fc.label}: static margin = {sm:.4f} (nominal {fc.static_margin:.4f})",
            f"response to alpha(0) = 1 rad over 0-{t_s:g} s and 0-{t_l:g} s: "
            + (status or "stable"),
            f"phasors: {phs[0].mode}, {phs[1].mode}",
            f"locus: static margin from {locus.values[0]:.4g} to {locus.values[-1]:.4g}, "
            "current roots marked",
            f"critical values: {crit}",
            table,
        ])
        color = "#b00020" if unstable else "#1b5e20"
        return {
            "fc": fcv, "static_margin": sm, "plant": plant, "modes": ms, "x0": x0,
            "t_short": cd["t_short"], "t_long": cd["t_long"], "x_short": x_short,
            "x_long": x_long, "states": plant.states, "units": plant.state_units,
            "phasors": phs, "roots": roots, "names": names, "status": status,
            "locus": locus, "critical": cd["critical"], "condition": fc.number,
            "mode_table_text": table, "mode_table_html": mode_table_html(ms),
            "headline": headline, "summary": summary,
            "status_html": (f"<b>static margin = {sm:.3f}</b> — <span style='color:{color}'>"
                            f"{html.escape(status or 'stable')}</span>"),
        }

    def _apply(self, s):
        lp = self.locus_plot
        if lp.parameter != "static_margin" or s["condition"] != getattr(self, "_shown", None):
            lp.set_locus(s["locus"], s["critical"], rescale=True)
            self._shown = s["condition"]
        self.response_plot.update((s["t_short"], s["x_short"]), (s["t_long"], s["x_long"]),
                                  status=s["status"], unstable=bool(s["status"]))
        for plot, ph in zip(self.phasor_plots, s["phasors"]):
            plot.update(ph, title=_phasor_title(ph))
        lp.update(s["roots"], s["names"])


def longitudinal_explorer(aircraft="b747", condition=2, static_margin=None, *,
                          backend: str = "auto") -> LongitudinalExplorer:
    """Static-margin slider for the longitudinal modes (Figs. 5.5-5.7).

    Parameters
    ----------
    aircraft : str or Aircraft
        A name in ``data/`` ('b747').
    condition : int or str
        Flight condition label (2, 5, 7, 9, 10 for the 747).
    static_margin : float, optional
        Initial static margin [fraction of cbar], default the condition's own
        (-C_m_alpha / C_L_alpha); within [-0.05, 0.30].
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft or condition, or a static margin outside the slider range.
    """
    return LongitudinalExplorer(aircraft, condition, static_margin, backend=backend)


# -- lateral/directional ------------------------------------------------------------------------

class LateralExplorer(_AircraftExplorer):
    """Dihedral effect and weathercock stability: response, Dutch-roll phasor, loci.

    Controls: ``Cl_beta`` (-0.561 to -0.041, Fig. 5.11), ``Cn_beta`` (-0.07 to 0.69,
    Fig. 5.12), both extended to include the condition's own value, and ``condition``.
    The figure shows the response of the scaled plant (Eq. 5.100) to a unit roll rate
    on two time scales (Fig. 5.9), the Dutch-roll phasor (Fig. 5.10) and the loci in
    C_l_beta (at the current C_n_beta) and in C_n_beta (at the current C_l_beta) with
    the current roots marked; a locus is recomputed (and cached) when the *other*
    coefficient moves, so the current point always lies on both.
    """

    title = "lateral"
    STEP = 0.001
    #: Points of the loci and samples of critical_values (which refines each event to
    #: 1e-10 whatever the sampling): few enough that recomputing the locus of the other
    #: coefficient stays within a few ms per slider move.
    N_LOCUS = 91
    N_CRITICAL = 51
    CACHE = 128

    def __init__(self, aircraft="b747", condition=2, Cl_beta=None, Cn_beta=None, *,
                 backend: str = "auto"):
        super().__init__(figsize=(10.6, 7.0), backend=backend)
        cond = self._setup_aircraft(aircraft, condition)
        (a0, a1), (b0, b1) = self._ranges(self.fc)
        a = _in_range(self.fc["Cl_beta"] if Cl_beta is None else Cl_beta, a0, a1, "Cl_beta",
                      "per rad")
        b = _in_range(self.fc["Cn_beta"] if Cn_beta is None else Cn_beta, b0, b1, "Cn_beta",
                      "per rad")
        W = self._W
        style = {"description_width": "initial"}
        self._control("Cl_beta", W.FloatSlider(
            value=a, min=min(a0, a1), max=max(a0, a1), step=self.STEP, description="C_lβ",
            readout_format=".3f", continuous_update=True, style=style))
        self._control("Cn_beta", W.FloatSlider(
            value=b, min=min(b0, b1), max=max(b0, b1), step=self.STEP, description="C_nβ",
            readout_format=".3f", continuous_update=True, style=style))
        self._loci: OrderedDict = OrderedDict()
        self._windows: dict = {}
        self._windows_views: dict = {}
        state = self.compute()
        self._build(state)
        self._finish([W.HBox([self.controls["Cl_beta"], self.controls["Cn_beta"], cond])])

    @staticmethod
    def _ranges(fc):
        a, b = fc["Cl_beta"], fc["Cn_beta"]
        ra = (max(CL_BETA_RANGE[0], a), min(CL_BETA_RANGE[1], a))
        rb = (min(CN_BETA_RANGE[0], b), max(CN_BETA_RANGE[1], b))
        return ra, rb

    def _locus(self, fc, parameter, other_value, critical: bool = True):
        """Locus of one coefficient at a value of the other, and its critical values."""
        other = "Cn_beta" if parameter == "Cl_beta" else "Cl_beta"
        key = (fc.number, parameter, round(float(other_value), 9))
        if key in self._loci:
            self._loci.move_to_end(key)
            return self._loci[key]
        if not critical:
            ra, rb = self._ranges(fc)
            start, stop = ra if parameter == "Cl_beta" else rb
            base = fc.replace(**{other: other_value})
            return (loci.sweep(base, parameter, np.linspace(start, stop, self.N_LOCUS),
                               axis="lateral"), None)
        ra, rb = self._ranges(fc)
        start, stop = ra if parameter == "Cl_beta" else rb
        base = fc.replace(**{other: other_value})
        locus = loci.sweep(base, parameter, np.linspace(start, stop, self.N_LOCUS),
                           axis="lateral")
        crit = loci.critical_values(base, parameter, (start, stop), axis="lateral",
                                    n=self.N_CRITICAL)
        self._loci[key] = (locus, crit)
        while len(self._loci) > self.CACHE:
            self._loci.popitem(last=False)
        return locus, crit

    def _views(self, fc):
        """Fixed main-view limits of both loci for one condition: the union of the loci
        at both ends and the middle of the other coefficient's range, so that moving a
        slider redraws the branches without rescaling (blitting stays valid)."""
        if fc.number not in self._windows_views:
            ra, rb = self._ranges(fc)
            views = {}
            for name, other in (("Cl_beta", rb), ("Cn_beta", ra)):
                boxes = [plotting.locus_view(self._locus(fc, name, v, critical=False)[0]
                                             .eigenvalues)
                         for v in (other[0], 0.5 * (other[0] + other[1]), other[1])]
                views[name] = ((min(b[0][0] for b in boxes), max(b[0][1] for b in boxes)),
                               (min(b[1][0] for b in boxes), max(b[1][1] for b in boxes)))
            self._windows_views[fc.number] = views
        return self._windows_views[fc.number]

    def _time(self, fc):
        if fc.number not in self._windows:
            nominal = modes(lateral(fc))
            ts, tl = _windows(nominal, ("dutch roll", "roll"), ("spiral", "roll-spiral"))
            self._windows[fc.number] = (np.linspace(0.0, ts, _N_SHORT),
                                        np.linspace(0.0, tl, _N_LONG))
        return self._windows[fc.number]

    def _build(self, s):
        fig = self.figure
        gs = fig.add_gridspec(2, 3, height_ratios=[1.0, 1.2], width_ratios=[0.8, 1.1, 1.1],
                              **_MARGINS["lateral"])
        a_short = fig.add_subplot(gs[0, 0:2])
        a_long = fig.add_subplot(gs[0, 2])
        ph = fig.add_subplot(gs[1, 0])
        la = fig.add_subplot(gs[1, 1])
        lb = fig.add_subplot(gs[1, 2])
        self.response_plot = plotting.plot_two_time_scales(
            (s["t_short"], s["x_short"]), (s["t_long"], s["x_long"]),
            states=s["states"], units=s["units"], axes=(a_short, a_long),
            titles=("(a) p(0) = 1 rad/s: roll and Dutch roll time scale",
                    "(b) p(0) = 1 rad/s: spiral time scale"))
        self.phasor_plot = plotting.plot_phasor(s["phasor"], ax=ph,
                                                title=_phasor_title(s["phasor"]))
        self.locus_plots = {}
        for ax, name in ((la, "Cl_beta"), (lb, "Cn_beta")):
            locus, crit = s["loci"][name]
            lp = plotting.plot_root_locus(locus, ax=ax, critical=crit, current=s["roots"],
                                          current_names=s["names"])
            lp.dynamic = True
            self.locus_plots[name] = lp
        self._plots = [self.response_plot, self.phasor_plot, *self.locus_plots.values()]

    def _on_control(self, name, change):
        if name == "condition":
            self.fc = _condition(self.aircraft, change["new"])
            (a0, a1), (b0, b1) = self._ranges(self.fc)
            self._suspend = True
            try:
                self._set_slider(self.controls["Cl_beta"], a0, a1, self.fc["Cl_beta"])
                self._set_slider(self.controls["Cn_beta"], b0, b1, self.fc["Cn_beta"])
            finally:
                self._suspend = False
            self._fresh = True
            self.update(full=True)
            return
        self.update()

    def compute(self) -> dict:
        fc = self.fc
        a = _slider_value(self.controls["Cl_beta"])
        b = _slider_value(self.controls["Cn_beta"])
        fcv = fc.replace(Cl_beta=a, Cn_beta=b)
        plant = lateral(fcv).scaled()  # Eq. (5.100)
        ms = modes(plant)
        ts, tl = self._time(fc)
        x0 = response.unit_perturbation(plant, "p")  # Fig. 5.9
        x_short, x_long = _free(plant, x0, ts), _free(plant, x0, tl)
        dr = _pick(ms, "dutch roll", "roll-spiral") or next(
            (m for m in ms if m.oscillatory), ms[0])
        ph = phasors.phasor(plant, dr)
        roots, names = _roots_and_names(ms)
        unstable = _unstable(ms)
        status = plotting.status_label(unstable)
        table = format_mode_table(ms)
        loci_now = {"Cl_beta": self._locus(fc, "Cl_beta", b),
                    "Cn_beta": self._locus(fc, "Cn_beta", a)}

        def crit_text(name):
            return "; ".join(_critical_text(c) for c in loci_now[name][1]) or "none"

        la, lb = loci_now["Cl_beta"][0], loci_now["Cn_beta"][0]
        headline = f"{fc.label}, Cl_beta = {a:.4f}, Cn_beta = {b:.4f}"
        summary = "\n".join([
            f"{fc.label}: Cl_beta = {a:.4f}, Cn_beta = {b:.4f} "
            f"(nominal {fc['Cl_beta']:.4f}, {fc['Cn_beta']:.4f})",
            f"response to p(0) = 1 rad/s over 0-{ts[-1]:g} s and 0-{tl[-1]:g} s: "
            + (status or "stable"),
            f"phasor: {ph.mode}",
            f"locus 1: Cl_beta from {la.values[0]:.4g} to {la.values[-1]:.4g} at "
            f"Cn_beta = {b:.4f}; critical values: {crit_text('Cl_beta')}",
            f"locus 2: Cn_beta from {lb.values[0]:.4g} to {lb.values[-1]:.4g} at "
            f"Cl_beta = {a:.4f}; critical values: {crit_text('Cn_beta')}",
            table,
        ])
        color = "#b00020" if unstable else "#1b5e20"
        return {
            "fc": fcv, "Cl_beta": a, "Cn_beta": b, "plant": plant, "modes": ms, "x0": x0,
            "t_short": ts, "t_long": tl, "x_short": x_short, "x_long": x_long,
            "states": plant.states, "units": plant.state_units, "phasor": ph,
            "roots": roots, "names": names, "status": status, "loci": loci_now,
            "condition": fc.number, "mode_table_text": table,
            "mode_table_html": mode_table_html(ms), "headline": headline, "summary": summary,
            "status_html": (f"<b>C_lβ = {a:.3f}, C_nβ = {b:.3f}</b> — "
                            f"<span style='color:{color}'>{html.escape(status or 'stable')}"
                            "</span>"),
        }

    def _apply(self, s):
        fresh = getattr(self, "_fresh", False) or not getattr(self, "_applied", False)
        views = self._views(self.fc)
        for name, lp in self.locus_plots.items():
            locus, crit = s["loci"][name]
            if fresh or getattr(lp, "shown_locus", None) is not locus:
                lp.set_locus(locus, crit, rescale=True if fresh else "grow")
                lp.shown_locus = locus
            if fresh:
                lp.set_view(*views[name])
            other = "Cn_beta" if name == "Cl_beta" else "Cl_beta"
            # the locus holds the other coefficient fixed: say at what (the current
            # values themselves are in the status line above)
            lp.update(s["roots"], s["names"],
                      text=f"at {plotting.parameter_label(other, plain=True)} = {s[other]:.3f}")
        self._fresh, self._applied = False, True
        self.response_plot.update((s["t_short"], s["x_short"]), (s["t_long"], s["x_long"]),
                                  status=s["status"], unstable=bool(s["status"]))
        self.phasor_plot.update(s["phasor"], title=_phasor_title(s["phasor"]))


def lateral_explorer(aircraft="b747", condition=2, Cl_beta=None, Cn_beta=None, *,
                     backend: str = "auto") -> LateralExplorer:
    """C_l_beta and C_n_beta sliders for the lateral/directional modes (Figs. 5.9-5.12).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str
    Cl_beta, Cn_beta : float, optional
        Initial values [per rad], default the condition's own; within
        [-0.561, -0.041] and [-0.07, 0.69].
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft or condition, or a value outside its slider range.
    """
    return LateralExplorer(aircraft, condition, Cl_beta, Cn_beta, backend=backend)


# -- root locus ---------------------------------------------------------------------------------

class RootLocusExplorer(_AircraftExplorer):
    """Choose a parameter, its range and a value: the locus, its critical values, the roots.

    Controls: ``parameter`` (static_margin, Cl_beta, Cn_beta), ``range`` (the sweep,
    a range slider within the parameter's bounds), ``value`` (the current value, within
    the range) and ``condition``. The critical values found by
    :func:`flightdyn.loci.critical_values` (critical damping, stability boundaries)
    are listed and marked (numbered diamonds) on the locus.
    """

    title = "root locus"
    N_LOCUS = 201

    def __init__(self, aircraft="b747", condition=2, parameter="static_margin", values=None,
                 value=None, *, backend: str = "auto"):
        if parameter not in LOCUS_PARAMETERS:
            raise InputError(f"parameter: expected one of {', '.join(LOCUS_PARAMETERS)}, "
                             f"got {parameter!r}")
        super().__init__(figsize=(10.4, 4.6), backend=backend)
        cond = self._setup_aircraft(aircraft, condition)
        self.parameter = parameter
        axis, default, bounds, step = LOCUS_PARAMETERS[parameter]
        start, stop = self._check_values(parameter, default if values is None else values)
        nominal = self._nominal(self.fc, parameter)
        v = min(max(nominal, min(start, stop)), max(start, stop)) if value is None else value
        v = _in_range(v, start, stop, "value", f"the sweep of {parameter}")
        W = self._W
        style = {"description_width": "initial"}
        self._control("parameter", W.Dropdown(
            options=[("static margin", "static_margin"), ("C_lβ (dihedral effect)", "Cl_beta"),
                     ("C_nβ (weathercock stability)", "Cn_beta")],
            value=parameter, description="parameter"))
        self._control("range", W.FloatRangeSlider(
            value=(min(start, stop), max(start, stop)), min=bounds[0], max=bounds[1],
            step=step, description="range", readout_format=".3f", continuous_update=False,
            style=style, layout=W.Layout(width="420px")))
        self._control("value", W.FloatSlider(
            value=v, min=min(start, stop), max=max(start, stop), step=step,
            description="value", readout_format=".3f", continuous_update=True, style=style,
            layout=W.Layout(width="420px")))
        self._descending = start > stop
        self.critical_html = W.HTML(value="")
        self.critical_html.add_class("flightdyn-critical-values")
        self._cache: dict = {}
        state = self.compute()
        self._build(state)
        self._finish([W.HBox([self.controls["parameter"], cond]),
                      W.HBox([self.controls["range"], self.controls["value"]]),
                      self.critical_html])

    @staticmethod
    def _nominal(fc, parameter):
        return fc.static_margin if parameter == "static_margin" else fc[parameter]

    @staticmethod
    def _check_values(parameter, values):
        try:
            start, stop = (float(x) for x in values)
        except (TypeError, ValueError):
            raise InputError(f"values: expected (start, stop), two numbers, got {values!r}") \
                from None
        lo, hi = LOCUS_PARAMETERS[parameter][2]
        for x in (start, stop):
            if not (math.isfinite(x) and lo <= x <= hi):
                raise InputError(f"values: {x!r} is outside the bounds [{lo:g}, {hi:g}] of "
                                 f"{parameter}")
        if start == stop:
            raise InputError(f"values: start == stop == {start!r}; give two different values")
        return start, stop

    def _sweep(self):
        """(start, stop) in sweep order: the range slider's ends, in the default direction."""
        lo, hi = self.controls["range"].value
        return (hi, lo) if self._descending else (lo, hi)

    def _locus(self, fc, parameter, start, stop):
        key = (fc.number, parameter, round(start, 9), round(stop, 9))
        if key not in self._cache:
            axis = LOCUS_PARAMETERS[parameter][0]
            locus = loci.sweep(fc, parameter, np.linspace(start, stop, self.N_LOCUS), axis=axis)
            crit = loci.critical_values(fc, parameter, (start, stop), axis=axis)
            if len(self._cache) > 32:
                self._cache.clear()
            self._cache[key] = (locus, crit)
        return self._cache[key]

    def _build(self, s):
        fig = self.figure
        ax, zoom = fig.subplots(1, 2, width_ratios=[1.4, 1.0], gridspec_kw=_MARGINS["locus"])
        self.locus_plot = plotting.plot_root_locus(
            s["locus"], ax=ax, zoom_ax=zoom, current=s["roots"], current_names=s["names"],
            critical=s["critical"])  # the value is in the status line above
        self._plots = [self.locus_plot]

    def _on_control(self, name, change):
        c = self.controls
        if name in ("parameter", "condition"):
            if name == "condition":
                self.fc = _condition(self.aircraft, change["new"])
            self.parameter = c["parameter"].value
            _, default, bounds, step = LOCUS_PARAMETERS[self.parameter]
            lo, hi = min(default), max(default)
            self._descending = default[0] > default[1]
            v = min(max(self._nominal(self.fc, self.parameter), lo), hi)
            self._suspend = True
            try:
                rng = c["range"]
                with rng.hold_trait_notifications():
                    rng.min, rng.max = min(bounds[0], rng.min), max(bounds[1], rng.max)
                    rng.value = (lo, hi)
                    rng.min, rng.max, rng.step = bounds[0], bounds[1], step
                self._set_slider(c["value"], lo, hi, v)
                c["value"].step = step
            finally:
                self._suspend = False
            self.update(full=True)
            return
        if name == "range":
            lo, hi = c["range"].value
            if hi - lo < 1e-9:  # a zero-width sweep: widen by one step
                hi = lo + c["range"].step
            v = min(max(c["value"].value, lo), hi)
            self._suspend = True
            try:
                self._set_slider(c["value"], lo, hi, v)
            finally:
                self._suspend = False
            self.update(full=True)
            return
        self.update()

    def compute(self) -> dict:
        fc, p = self.fc, self.parameter
        axis = LOCUS_PARAMETERS[p][0]
        start, stop = self._sweep()
        if start == stop:
            stop = start + LOCUS_PARAMETERS[p][3]
        locus, crit = self._locus(fc, p, start, stop)
        v = _slider_value(self.controls["value"])
        fcv = fc.with_static_margin(v) if p == "static_margin" else fc.replace(**{p: v})
        plant = (longitudinal if axis == "longitudinal" else lateral)(fcv)
        ms = modes(plant)
        roots, names = _roots_and_names(ms)
        unstable = _unstable(ms)
        status = plotting.status_label(unstable)
        table = format_mode_table(ms)
        lines = [f"{k + 1}. {_critical_text(c)}" for k, c in enumerate(crit)]
        headline = f"{fc.label}, {p} = {v:.4f}"
        summary = "\n".join([
            f"{fc.label}: {p} = {v:.4f} (nominal {self._nominal(fc, p):.4f}), {axis} plant",
            f"locus: {p} from {start:.4g} to {stop:.4g}, current roots marked: "
            + (status or "stable"),
            "critical values:" + ("" if lines else " none"),
            *[f"  {line}" for line in lines],
            table,
        ])
        items = ("".join(f"<li>{html.escape(_critical_text(c))}</li>" for c in crit)
                 or "<li>none</li>")
        color = "#b00020" if unstable else "#1b5e20"
        return {
            "fc": fcv, "parameter": p, "value": v, "start": start, "stop": stop,
            "plant": plant, "modes": ms, "roots": roots, "names": names, "status": status,
            "locus": locus, "critical": crit, "condition": fc.number,
            "critical_html": f"<b>critical values</b> (numbered on the locus)<ol>{items}</ol>",
            "mode_table_text": table, "mode_table_html": mode_table_html(ms),
            "headline": headline, "summary": summary,
            "status_html": (f"<b>{html.escape(p)} = {v:.4f}</b> — <span style='color:{color}'>"
                            f"{html.escape(status or 'stable')}</span>"),
        }

    def _apply(self, s):
        lp = self.locus_plot
        key = (s["condition"], s["parameter"], s["start"], s["stop"])
        if key != getattr(self, "_shown", None):
            lp.set_locus(s["locus"], s["critical"], rescale=True)
            self._shown = key
        lp.update(s["roots"], s["names"])
        self.critical_html.value = s["critical_html"]


def root_locus_explorer(aircraft="b747", condition=2, parameter="static_margin", values=None,
                        value=None, *, backend: str = "auto") -> RootLocusExplorer:
    """A root locus in one parameter with its critical values (Figs. 5.7, 5.11, 5.12).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str
    parameter : {'static_margin', 'Cl_beta', 'Cn_beta'}
    values : (start, stop), optional
        The sweep; default Fig. 5.7 (0.30 to -0.05), Fig. 5.11 (-0.041 to -0.561) or
        Fig. 5.12 (-0.07 to 0.69). Bounds: static margin [-0.2, 0.5], C_l_beta
        [-0.8, 0.1], C_n_beta [-0.2, 0.9].
    value : float, optional
        Current value (default the condition's own, clipped to the sweep).
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft, condition or parameter, a sweep outside the bounds, or a
        value outside the sweep.
    """
    return RootLocusExplorer(aircraft, condition, parameter, values, value, backend=backend)
