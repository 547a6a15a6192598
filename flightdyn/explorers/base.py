"""The explorer base: controls -> ``compute`` -> plot objects -> redraw.

Each explorer is one call in a notebook cell; the cell shows it when it ends in it::

    ex = fd.explorers.longitudinal("b747", condition=2)
    ex                                                   # sliders + figure + mode table

and a following cell can drive it and print what the figure now holds (that text is
what nbval compares; widget views and images are not)::

    ex.controls["static_margin"].value = 0.05
    print(ex.summary())

Every explorer has ``.controls`` (name -> widget), ``.figure`` (the matplotlib Figure,
never rebuilt), ``.widget`` (the ipywidgets box), ``.state`` (the frozen dataclass the
last update computed), ``.summary()``, ``.mode_table_text`` and ``.close()``. CSS hooks:
the outer box has the class ``flightdyn-explorer``, each control
``flightdyn-control-<name>``, the status line ``flightdyn-status``.

No physics here: every number comes from flightdyn (plants, modes, responses, phasors,
loci); the drawing is :mod:`flightdyn.plotting`'s.

The controls (exact sliders, the aircraft and condition dropdowns, the level checkbox,
the status line) are :mod:`flightdyn.explorers.controls`'. Every aircraft explorer
(:class:`AircraftExplorer`) has an ``aircraft`` dropdown beside its ``condition``
dropdown, in a row of their own above the explorer's other controls; choosing another
aircraft is a condition change of the new aircraft (:meth:`AircraftExplorer.linked`'s
resets, the ranges of :mod:`flightdyn.ranges`), so the figure is updated in place.

Backends. With ipympl active (``%matplotlib widget``) the figure is made the
documented way: ``plt.figure`` under ``plt.ioff()`` (not displayed by itself), its
canvas widget placed in the box; the first frame by ``canvas.draw_idle()`` (the front end
asks for it once its view is ready), later full redraws by ``canvas.draw()`` (the frame
goes out at once, no round trip), slider moves by matplotlib's public blitting API
(:class:`flightdyn.plotting.BlitManager`: ``copy_from_bbox``, ``restore_region``,
``draw_artist``, ``blit``; where a move rescales some axes, only those are drawn
again). Otherwise (inline backend, other front ends, Agg in tests) the figure is an Agg
figure outside pyplot, shown as PNG bytes in an ``ipywidgets.Image`` (widget state
only, so nbval never sees a stray output).

Threading (decision). JupyterLab 4.4-4.6 sends comm messages to a kernel subshell by
default (setting "Kernel Comms over subshells", ``commsOverSubshells`` in
``@jupyterlab/apputils-extension:kernels-settings``: ``perCommTarget``); with ipykernel
>= 7 widget callbacks then run on that subshell's thread, concurrently with cells on the
main shell. JupyterLab 4.7 changed the default to ``disabled`` because matplotlib is not
thread-safe (jupyterlab#19719, ipympl#610). With ``perCommTarget`` every widget comm,
the sliders' and the ipympl canvas's, goes to the *same* subshell, so a slider callback
and the front end's frame requests are serialised with each other; what is left is a
cell driving an explorer while the front end asks for a frame. This module does not
subclass the canvas to lock that: each explorer serialises its own updates with a lock
(:meth:`Explorer.update`), and the kit's supported setting is ``commsOverSubshells =
"disabled"`` (JupyterLab 4.7's default; set it in ``overrides.json`` or Settings ->
Kernel on 4.4-4.6). ipykernel 6 has no subshells: the question does not arise. Tested
by the browser test: JupyterLab 4.4 + ipykernel 6.31 (oldest stack), 4.7 + ipykernel 7.4
with ``disabled`` (newest) and with ``perCommTarget`` (newest, FLIGHTDYN_BROWSER_COMMS).
"""

from __future__ import annotations

import abc
import asyncio
import functools
import html
import threading
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import plotting, statespace
from .._checks import number
from ..aircraft import Aircraft, FlightCondition, available_aircraft, load_aircraft
from ..errors import DataError, InputError
from ..flying_qualities import flying_qualities
from .controls import (
    ALERT_COLOR,
    aircraft_choices,
    aircraft_dropdown,
    condition_dropdown,
    condition_options,
)

__all__ = [
    "Explorer", "ExplorerState", "AircraftExplorer", "resolve_aircraft", "resolve_condition",
    "in_range", "CACHE_SIZE", "critical_text", "nearest",
    "time_windows", "pick", "mode_levels", "default_condition", "scaled_plant",
]

#: Cell padding of the mode table in the explorer (a widget's HTML gets none of the
#: notebook's table styles: the headers ran together, "t_half [s]t_double [s]N_half").
TABLE_STYLE = ("<style>.flightdyn-mode-table table.flightdyn-modes td,"
               ".flightdyn-mode-table table.flightdyn-modes th{padding:1px 0.9em;"
               "text-align:right;white-space:nowrap}"
               ".flightdyn-mode-table table.flightdyn-modes td:first-child,"
               ".flightdyn-mode-table table.flightdyn-modes th:first-child"
               "{text-align:left;padding-left:0}</style>")
_N_SHORT = 401
_N_LONG = 601
_SHORT_WINDOWS = (5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0)
_LONG_WINDOWS = (60.0, 120.0, 180.0, 240.0, 300.0, 400.0, 600.0, 900.0, 1200.0)

#: Entries of each explorer's per-condition cache (functools.lru_cache on a hashable
#: FlightCondition): loci, time windows, maps.
CACHE_SIZE = 64


@functools.lru_cache(maxsize=CACHE_SIZE)
def scaled_plant(fc: FlightCondition, axis: str):
    """The condition's scaled plant of ``axis`` (Eqs. 5.59, 5.100), cached per condition:
    what the explorers that do not change a coefficient (inputs, yaw damper, mode
    animation) draw from."""
    build = statespace.longitudinal if axis == "longitudinal" else statespace.lateral
    return build(fc).scaled()  # Eq. (5.59) / (5.100)


def _make_view(figsize, backend: str):
    """(Figure, view widget, backend): the ipympl canvas, or an Agg figure + Image."""
    import ipywidgets as W

    fig, backend = plotting.explorer_figure(figsize, backend)
    if backend == "ipympl":
        return fig, fig.canvas, backend
    view = W.Image(format="png")
    view.layout.max_width = "100%"
    return fig, view, backend


# -- the base class --------------------------------------------------------------------------

@dataclass(frozen=True, kw_only=True)
class ExplorerState:
    """What every explorer's ``compute`` returns (subclasses add their physics fields).

    Attributes
    ----------
    headline : str
        One line for ``repr``.
    summary : str
        Plain text of what the figure shows (:meth:`Explorer.summary`; fixed decimals).
    status_html : str
        The status line above the figure (names the current values).
    mode_table_text, mode_table_html : str
        The mode table (:func:`flightdyn.report.format_mode_table` / ``mode_table_html``).
    """

    headline: str
    summary: str
    status_html: str = ""
    mode_table_text: str = ""
    mode_table_html: str = ""


class Explorer(abc.ABC):
    """Controls -> ``compute`` -> artists -> redraw. Subclass it for a new explorer.

    A subclass writes seven things (docs/DEVELOPING.md, "Writing an explorer", with a
    template): frozen ``Params`` and ``State`` (an :class:`ExplorerState`) dataclasses,
    ``compute(params) -> State`` (a ``@staticmethod``, physics only), ``__init__``
    (checks, :meth:`add_control` per control, :meth:`start`), ``params()``,
    ``build(fig, state) -> [plot objects]`` and ``draw(state, previous)`` (each plot's
    ``update(result)``); optionally ``linked(name, value) -> {control: (options,
    value)}`` (resets) and :attr:`redraw_when`.

    A control change runs :meth:`update` (under a lock; in the kernel right after its
    message, so the controls one cell sets cost one update): compute, draw, blit. What is
    redrawn is decided here, once (:meth:`needs_full_redraw`): everything when a field of
    :attr:`redraw_when` changed between the two states (or BlitManager finds that axes
    limits moved), else the plots' ``animated`` artists. Reading ``state``/``summary()``
    runs a pending update (``flush()``). An ``InputError`` from ``compute`` goes to the
    status line and ``last_error``. Also: ``controls``, ``figure``, ``view`` (its widget),
    ``widget``, ``blit_manager``, ``backend`` ('ipympl'/'image'), ``timings`` [s], ``updates``.
    """

    title = "explorer"
    #: State fields (dotted, ``"params.fc"``) whose change redraws the whole figure: what
    #: the plots draw outside ``animated`` (another condition's locus; an overlay shown).
    redraw_when: tuple = ()

    def __init__(self, figsize, *, backend: str = "auto"):
        import ipywidgets as W
        self._figsize, self.backend = figsize, backend  # the figure: start(), after the checks
        self.controls, self.plots, self._lock = {}, [], threading.RLock()
        # _pending: a control changed since the last update; _quiet: resets under way
        self._state, self._pending, self._scheduled, self._quiet = None, False, False, False
        self.timings, self.updates = {"compute": 0.0, "apply": 0.0, "draw": 0.0}, 0
        self.last_error = self.blit_manager = self.widget = self.figure = self.view = None
        self.status = W.HTML(value="")
        self.status.add_class("flightdyn-status")
        self.mode_table = W.HTML(value="")
        self.mode_table.add_class("flightdyn-mode-table")

    def add_control(self, name: str, widget):
        """Declare a control (CSS class ``flightdyn-control-<name>``); returns it."""
        widget.add_class(f"flightdyn-control-{name}")
        self.controls[name] = widget
        return widget

    @classmethod
    def draw_on(cls, fig, first, *more):
        """Without widgets: build on ``fig`` (a plain Figure) for the params ``first``,
        then draw each of ``more``. Returns the object holding the plots (no controls)."""
        self = cls.__new__(cls)  # our own class: build/draw need only the plot attributes
        self.controls, self.figure, self.widget = {}, fig, None
        self._state = cls.compute(first)
        self.plots = list(self.build(fig, self._state))
        self.draw(self._state, None)
        for params in more:
            previous, self._state = self._state, cls.compute(params)
            self.draw(self._state, previous)
        return self

    def start(self, rows, extra=()) -> None:
        """Build the plots and the box, observe the controls, draw once."""
        import ipywidgets as W
        state = self.compute(self.params())
        self.figure, self.view, self.backend = _make_view(self._figsize, self.backend)
        self.plots = list(self.build(self.figure, state))
        animated = [a for p in self.plots for a in p.animated]
        draw = "draw_idle" if self.backend == "ipympl" else "draw"
        self.blit_manager = plotting.BlitManager(self.figure.canvas, animated, full_draw=draw)
        boxes = [r if isinstance(r, W.Widget) else W.HBox(list(r)) for r in rows]
        self.widget = W.VBox([*boxes, self.status, self.view, self.mode_table, *extra])
        self.widget.add_class("flightdyn-explorer")
        for w in self.controls.values():
            w.observe(self._on_change, names="value")
        self._show(state, time.perf_counter())

    # -- the hooks
    def params(self) -> Any:
        """The current control values (default: ``{name: widget.value}``)."""
        return {name: w.value for name, w in self.controls.items()}

    @staticmethod
    @abc.abstractmethod
    def compute(params) -> ExplorerState:
        """The physics for ``params`` (no widgets, no matplotlib)."""

    @abc.abstractmethod
    def build(self, fig, state) -> list:
        """Create the axes and plots for the first state; return the plot objects."""

    @abc.abstractmethod
    def draw(self, state, previous) -> None:
        """Put a computed state into the existing artists (no drawing); ``previous`` is
        the state drawn before (None the first time)."""

    def linked(self, name: str, value) -> dict:
        """Controls to reset when ``name`` changes: ``{control: (options, value)}``."""
        return {}

    def needs_full_redraw(self, state, previous) -> bool:
        """True the first time, or when a field of :attr:`redraw_when` changed."""
        return previous is None or any(not _same(_field(state, f), _field(previous, f))
                                       for f in self.redraw_when)

    def _resets(self, name: str, value) -> dict:  # -- the wiring (AircraftExplorer adds one)
        return self.linked(name, value)

    def _on_change(self, change) -> None:
        """Reset linked controls; update now, or after this message in the kernel's loop
        (one update for what a cell sets; a browser drag sends a value per update: see
        docs/DEVELOPING.md, "Slider messages")."""
        if self._quiet:
            return
        name = next(n for n, w in self.controls.items() if w is change["owner"])
        with self._lock:
            self._quiet = True
            try:
                for other, (options, value) in self._resets(name, change["new"]).items():
                    self.controls[other].options, self.controls[other].value = options, value
            finally:
                self._quiet = False
            self._pending = True
            try:
                loop = asyncio.get_running_loop()
            except RuntimeError:  # no event loop (tests, scripts): update now
                return self.flush()
            if not self._scheduled:
                self._scheduled = True
                loop.call_soon(self.flush)

    def flush(self) -> None:
        """Run the update a control change left pending (reading any output does)."""
        with self._lock:
            self._scheduled, pending, self._pending = False, self._pending, False
            if pending:
                self.update()

    @property
    def state(self) -> ExplorerState:
        """What the last update computed (after a pending update has run)."""
        self.flush()
        return self._state

    def update(self) -> None:
        """Recompute for the current control values and redraw the same artists."""
        with self._lock:
            t0 = time.perf_counter()
            try:
                state = self.compute(self.params())
            except InputError as exc:  # shown, not raised: an observer cannot raise usefully
                self.last_error = msg = str(exc)
                self.status.value = f"<span style='color:{ALERT_COLOR}'>{html.escape(msg)}</span>"
                return
            self._show(state, t0)

    def _show(self, state, t0: float) -> None:
        t1 = time.perf_counter()
        self.last_error = None
        previous, self._state = self._state, state
        self.draw(state, previous)
        t2 = time.perf_counter()
        self.redraw(self.needs_full_redraw(state, previous))
        self.timings = {"compute": t1 - t0, "apply": t2 - t1, "draw": time.perf_counter() - t2}
        # after the frame, whose message then reaches the browser first
        self.mode_table.value, self.status.value = (TABLE_STYLE + state.mode_table_html,
                                                    state.status_html)
        self.updates += 1

    def redraw(self, full: bool = False) -> str:
        """Blit ('blit'; 'axes': moved axes redrawn first) or redraw all ('full')."""
        with self._lock:
            how = self.blit_manager.update(full)
            if self.backend == "image":
                self.view.value = plotting.canvas_png(self.figure.canvas)
            return how

    # -- outputs
    @property
    def mode_table_text(self) -> str:
        """The mode table as fixed-decimal text (:func:`format_mode_table`)."""
        return self.state.mode_table_text

    def summary(self) -> str:
        """Plain text: what the figure shows (parameters, eigenvalues, status)."""
        return self.state.summary

    def close(self) -> None:
        """Close the widgets and release the figure."""
        self.blit_manager.disconnect()
        for w in [*self.controls.values(), *self.widget.children, self.view, self.widget]:
            w.close()
        plotting.close_figure(self.figure, self.backend)

    def __repr__(self) -> str:
        head = self._state.headline if self._state is not None else self.title
        return f"<{type(self).__name__}: {head}>"

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        """The box as a widget view (public ``Widget.get_view_spec()``), the headline as text."""
        return {"application/vnd.jupyter.widget-view+json": self.widget.get_view_spec(),
                "text/plain": repr(self)}


# -- shared helpers -----------------------------------------------------------------------

def _field(state, path: str):
    """``state.<path>`` for a dotted path ('params.fc')."""
    for name in path.split("."):
        state = getattr(state, name)
    return state


def _same(a, b) -> bool:
    """The same value for :meth:`Explorer.needs_full_redraw`: the same object, or equal
    values (arrays and other objects without a plain ``==`` compare by identity)."""
    if a is b:
        return True
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return False
    try:
        return bool(a == b)
    except (TypeError, ValueError):
        return False


def resolve_aircraft(aircraft) -> Aircraft:
    """An explorer's ``aircraft`` argument: an Aircraft, or a name for :func:`load_aircraft`
    (an unknown name is an InputError listing the available aircraft)."""
    if isinstance(aircraft, Aircraft):
        return aircraft
    if not isinstance(aircraft, str):
        raise InputError(f"aircraft: expected a name such as 'b747' or an Aircraft, "
                         f"got {type(aircraft).__name__}")
    try:
        return load_aircraft(aircraft)
    except DataError:
        if aircraft in available_aircraft() or aircraft.endswith(".toml") or "/" in aircraft:
            raise
        raise InputError(f"aircraft: unknown aircraft {aircraft!r}; available: "
                         + ", ".join(available_aircraft())) from None


def resolve_condition(ac: Aircraft, condition) -> FlightCondition:
    """An explorer's ``condition`` argument (a condition number, int or str) of ``ac``."""
    try:
        return ac.condition(condition)
    except InputError as exc:
        raise InputError(f"condition: {exc}") from None


def in_range(value, lo: float, hi: float, name: str, what: str = "") -> float:
    v = number(value, name)
    lo, hi = min(lo, hi), max(lo, hi)
    if not lo - 1e-12 <= v <= hi + 1e-12:
        extra = f" ({what})" if what else ""
        raise InputError(f"{name}: {v!r} is outside the slider range [{lo:g}, {hi:g}]{extra}")
    return min(max(v, lo), hi)


def critical_text(c) -> str:
    """'short period: critical damping at 0.0158 (pair becomes real)': fixed decimals
    (a boundary at a static margin of 0 comes out as +-1e-17, which must not print)."""
    value = 0.0 if abs(c.value) < 5e-9 else c.value
    return f"{c.mode}: {c.kind} at {value:.4f} ({c.direction})"


def nearest(value: float, options) -> float:
    return min(options, key=lambda o: abs(o - value))


def time_windows(ms, fast_names, slow_names):
    """Short and long time windows [s] from the nominal modes (fixed per condition)."""
    def scale(m):
        return m.period if m.oscillatory else 1.0 / max(abs(m.eigenvalue.real), 1e-6)

    fast = [scale(m) for m in ms if m.name in fast_names] or [5.0]
    slow = [scale(m) for m in ms if m.name in slow_names] or [60.0]
    t_short = nearest(2.2 * max(fast), _SHORT_WINDOWS)
    slow_osc = any(m.oscillatory for m in ms if m.name in slow_names)
    t_long = nearest((8.0 if slow_osc else 5.0) * max(slow), _LONG_WINDOWS)
    return (np.linspace(0.0, t_short, _N_SHORT),
            np.linspace(0.0, max(t_long, 3 * t_short), _N_LONG))


def pick(ms, *names):
    return next((m for name in names for m in ms if m.name == name), None)


def mode_levels(fc: FlightCondition, axis: str, named=None) -> dict:
    """MIL-F-8785C levels ``{mode: level}`` of the modes of ``axis`` at ``fc``
    (:func:`flightdyn.flying_qualities` of that axis, category and class from the data
    file), keyed by the names of ``named`` (the explorer's tracked modes of the same
    plant: :meth:`~flightdyn.FlyingQualities.levels_named`) when given, so that the level
    line names the modes as the mode table does; ``{}`` when the data file gives no
    category for the condition."""
    if not fc.category:
        return {}
    fq = flying_qualities(fc, axis=axis)
    return fq.levels_named(named) if named is not None else dict(fq.levels)


def default_condition(ac: Aircraft, preferred) -> str:
    """The condition an explorer starts at when none is given: ``preferred`` (the 747's
    condition of the explorer's notebook) if ``ac`` has it, else its first condition."""
    key = str(preferred)
    return key if key in ac.conditions else next(iter(ac.conditions))


class AircraftExplorer(Explorer):
    """An ``aircraft`` dropdown (every available aircraft) and a ``condition`` dropdown.

    Choosing another aircraft selects the same condition number if the new aircraft has
    it, else its first condition, and then resets the other controls exactly as a
    condition change does (the subclass's :meth:`linked` for ``'condition'``: the new
    sliders' options from :mod:`flightdyn.ranges`), followed by a full redraw of the
    same figure.
    """

    #: The condition the explorer starts at when ``condition=None``, if the aircraft has
    #: it (:func:`default_condition`).
    preferred_condition = 2
    #: Another condition (or aircraft) redraws the whole figure.
    redraw_when = ("params.fc",)

    def _setup_aircraft(self, aircraft, condition, category: bool = False):
        self.aircraft = resolve_aircraft(aircraft)
        if condition is None:
            condition = default_condition(self.aircraft, self.preferred_condition)
        fc = resolve_condition(self.aircraft, condition)
        self._category = category
        self.aircraft_choices = aircraft_choices(
            self.aircraft, aircraft if isinstance(aircraft, str) else None)
        self.add_control("aircraft", aircraft_dropdown(self.aircraft_choices, self.aircraft))
        self.add_control("condition", condition_dropdown(self.aircraft, fc, category))
        return fc

    def start(self, rows, extra=()) -> None:
        """:meth:`Explorer.start` with the aircraft and condition dropdowns in a first row
        of their own (taken out of the subclass's rows: each row stays within the box)."""
        import ipywidgets as W

        pair = (self.controls["aircraft"], self.controls["condition"])
        rest = [r if isinstance(r, W.Widget) else [w for w in r if all(w is not p for p in pair)]
                for r in rows]
        super().start([list(pair), *(r for r in rest if isinstance(r, W.Widget) or r)], extra)

    def _resets(self, name: str, value) -> dict:
        if name != "aircraft":
            return self.linked(name, value)
        self.aircraft = self.aircraft_choices[value]
        cond = self.controls["condition"]
        number = default_condition(self.aircraft, cond.value)
        options = condition_options(self.aircraft, self._category)
        cond.options, cond.value = options, number  # observers quiet: reset below
        return {"condition": (options, number), **self.linked("condition", number)}

    @property
    def fc(self) -> FlightCondition:
        """The nominal flight condition the dropdown selects."""
        return self.aircraft.condition(self.controls["condition"].value)


