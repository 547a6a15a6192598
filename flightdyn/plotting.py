"""Figures of the chapter: time responses, damping families, phasors, root loci.

Matplotlib lives here and nowhere else in the package. Plot functions take arrays or
flightdyn's result dataclasses (they compute no physics), draw on ``ax`` (or ``axes`` /
``fig`` for several panels) when one is given and otherwise on a new
:class:`matplotlib.figure.Figure` (never pyplot's current figure), and return a small
object holding what they drew. Each returned object has an ``update(...)`` method that
changes the same artists in place (``set_data``, ``set_offsets``, ``set_text``), which is
what the explorers of :mod:`flightdyn.widgets` call on a slider move, and an
``animated`` list of the artists that change, for :class:`BlitManager`.

Figures drawn: spring-mass-damper families in dimensionless time (Figs. 5.2, 5.3), time
responses with one or two time scales (Figs. 5.4, 5.6, 5.8, 5.9), phasor diagrams
(Figs. 5.5, 5.10), root loci with an s-plane grid and a zoom on the slow roots
(Figs. 5.7, 5.11, 5.12). Colours are fixed per mode name (:data:`MODE_COLORS`) and per
state (:data:`STATE_COLORS`), so a mode has the same colour in every figure.

Importing this module changes no global state (no rcParams, no style, no pyplot).
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

__all__ = [
    "MODE_COLORS",
    "STATE_COLORS",
    "STATE_LABELS",
    "PARAMETER_LABELS",
    "PARAMETER_TEXT",
    "mode_color",
    "state_color",
    "state_label",
    "parameter_label",
    "status_label",
    "new_figure",
    "BlitManager",
    "SPlaneGrid",
    "TimeResponsePlot",
    "TwoTimeScalePlot",
    "FamilyPlot",
    "RootsPlot",
    "PhasorPlot",
    "LocusPlot",
    "plot_response",
    "plot_two_time_scales",
    "plot_damping_family",
    "plot_roots",
    "plot_phasor",
    "plot_root_locus",
    "locus_view",
]

#: Colour of each mode name (the same in every figure of the package).
MODE_COLORS = {
    "short period": "#1f77b4",
    "phugoid": "#ff7f0e",
    "third oscillatory": "#2ca02c",
    "dutch roll": "#d62728",
    "roll": "#9467bd",
    "spiral": "#8c564b",
    "roll-spiral": "#e377c2",
    "oscillatory": "#17becf",
    "real": "#7f7f7f",
}
_OTHER_COLOR = "#bcbd22"

#: Colour of each state (scaled and dimensional names share one).
STATE_COLORS = {
    "u/u0": "#1f77b4", "u": "#1f77b4",
    "alpha": "#d62728", "w": "#d62728",
    "q": "#2ca02c",
    "theta": "#9467bd",
    "beta": "#d62728", "v": "#d62728",
    "p": "#2ca02c",
    "phi": "#9467bd",
    "r": "#ff7f0e",
    "x": "#1f77b4",
    "xdot": "#ff7f0e",
}

#: Mathtext label of each state name.
STATE_LABELS = {
    "u/u0": r"$u/u_0$", "u": r"$u$", "w": r"$w$", "alpha": r"$\alpha$", "q": r"$q$",
    "theta": r"$\theta$", "v": r"$v$", "beta": r"$\beta$", "p": r"$p$", "phi": r"$\phi$",
    "r": r"$r$", "x": r"$x$", "xdot": r"$\dot{x}$",
}

#: Mathtext label of each locus parameter.
PARAMETER_LABELS = {
    "static_margin": "static margin",
    "Cl_beta": r"$C_{l_\beta}$",
    "Cn_beta": r"$C_{n_\beta}$",
    "zeta": r"$\zeta$",
    "wn": r"$\omega_n$",
}
#: The same without mathtext, for texts that change on every slider move: a changed
#: mathtext string is parsed again (11 ms a label on a slow 2-core machine), Unicode text is not.
PARAMETER_TEXT = {
    "static_margin": "static margin",
    "Cl_beta": "C\u2097\u1d66",  # C, subscript l, subscript beta
    "Cn_beta": "C\u2099\u1d66",  # C, subscript n, subscript beta
    "zeta": "\u03b6",
    "wn": "\u03c9\u2099",
}

_UNSTABLE_COLOR = "#b00020"
_GRID_COLOR = "#b0b0b0"
_ZETA_GRID = (0.1, 0.2, 0.4, 0.6, 0.8, 0.95)
_ZETA_LABEL_PX = (22.0, 11.0)  # [px] room of one zeta label ("0.95" at 7 pt)
_N_CIRCLES = 6
_N_CRITICAL_LABELS = 8


# -- small helpers ---------------------------------------------------------------

def mode_color(name: str) -> str:
    """The colour of a mode name (:data:`MODE_COLORS`; an unknown name gets a fixed one)."""
    return MODE_COLORS.get(str(name), _OTHER_COLOR)


def state_color(name: str) -> str:
    """The colour of a state name (:data:`STATE_COLORS`)."""
    return STATE_COLORS.get(str(name), _OTHER_COLOR)


def state_label(name: str, unit: str | None = None) -> str:
    """'$\\alpha$ [rad]' from 'alpha' and 'rad'; an empty unit is left out."""
    label = STATE_LABELS.get(name, name)
    return f"{label} [{unit}]" if unit else label


def parameter_label(name: str, plain: bool = False) -> str:
    """Display label of a locus parameter ('static margin', '$C_{l_\\beta}$', ...).

    With ``plain``, the Unicode form without mathtext (:data:`PARAMETER_TEXT`).
    """
    return (PARAMETER_TEXT if plain else PARAMETER_LABELS).get(name, name)


def status_label(unstable_modes=(), clipped: bool = False) -> str:
    """'unstable: phugoid, t_double = 12.3 s' for the unstable modes, '' if there are none.

    Parameters
    ----------
    unstable_modes : sequence of Mode (anything with ``.name`` and ``.t_double`` [s])
        or of str (names only).
    clipped : bool
        Append '(y-range clipped)' when the plotted range was limited.
    """
    parts = []
    for m in unstable_modes or ():
        if isinstance(m, str):
            parts.append(m)
            continue
        name = getattr(m, "name", "") or "mode"
        t2 = getattr(m, "t_double", None)
        parts.append(f"{name}, t_double = {t2:.3g} s" if t2 else name)
    if not parts:
        return ""
    text = "unstable: " + "; ".join(parts)
    return text + " (y-range clipped)" if clipped else text


def _nice_ceil(x: float) -> float:
    """Smallest of 1, 2, 2.5, 5 x 10^k that is >= x (x > 0)."""
    if not np.isfinite(x) or x <= 0:
        return 1.0
    k = math.floor(math.log10(x))
    for m in (1.0, 2.0, 2.5, 5.0, 10.0):
        v = m * 10.0**k
        if v >= x * (1 - 1e-12):
            return v
    return 10.0 ** (k + 1)


def _nice_step(x: float) -> float:
    """Largest of 1, 2, 5 x 10^k that is <= x (x > 0)."""
    if not np.isfinite(x) or x <= 0:
        return 1.0
    k = math.floor(math.log10(x))
    for m in (5.0, 2.0, 1.0):
        if m * 10.0**k <= x * (1 + 1e-12):
            return m * 10.0**k
    return 10.0**k


def _readable_ylim(values: np.ndarray, cap: float | None) -> tuple[tuple[float, float], bool]:
    """Y-limits on a quantised grid (so small data changes keep them), limited to +-cap.

    Returns ``((lo, hi), clipped)``.
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (-1.0, 1.0), False
    hi, lo = max(float(v.max()), 0.0), min(float(v.min()), 0.0)
    clipped = False
    if cap is not None and cap > 0:
        if hi > cap or lo < -cap:
            clipped = True
        hi, lo = min(hi, cap), max(lo, -cap)
    span = hi - lo
    if span <= 1e-12:
        span = max(abs(hi), abs(lo), 1e-3)
        hi, lo = hi + span, lo - span
        span = hi - lo
    step = _nice_step(span / 4.0)
    pad = 0.04 * span
    top = step * math.ceil((hi + pad) / step - 1e-9) if hi > 0 else (step if lo >= 0 else 0.0)
    bottom = step * math.floor((lo - pad) / step + 1e-9) if lo < 0 else 0.0
    if top <= 0 and bottom < 0:
        top = step
    if bottom >= 0 and top > 0:
        bottom = -step
    return (bottom, top), clipped


def _sticky(current, wanted, values, cap):
    """The current limits if the data still fit in them and fill 40 % of them."""
    lo, hi = map(float, current)
    w_lo, w_hi = wanted
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0 or hi <= lo:
        return wanted
    v_lo, v_hi = min(float(v.min()), 0.0), max(float(v.max()), 0.0)
    if cap is not None:
        v_lo, v_hi = max(v_lo, -cap), min(v_hi, cap)
    fits = lo <= v_lo and v_hi <= hi
    if fits and (w_hi - w_lo) >= 0.4 * (hi - lo):
        return lo, hi
    return wanted


def new_figure(figsize=(8.0, 4.5), dpi: float = 100.0, **kwargs) -> Figure:
    """A Figure with an Agg canvas and constrained layout, outside pyplot (no leaks)."""
    fig = Figure(figsize=figsize, dpi=dpi, layout=kwargs.pop("layout", "constrained"), **kwargs)
    FigureCanvasAgg(fig)
    return fig


def _png(fig: Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


def _as_t_x(t, x=None):
    """(t, x) from a Response-like object (``.t``, ``.x``) or from arrays."""
    if x is None and hasattr(t, "t") and hasattr(t, "x"):
        return np.asarray(t.t, dtype=float), np.asarray(t.x, dtype=float)
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.shape[0] != t.shape[0] and x.shape[1] == t.shape[0]:
        x = x.T
    if x.shape[0] != t.shape[0]:
        raise ValueError(f"x: expected {t.shape[0]} rows to match t, got shape {x.shape}")
    return t, x


def _response_meta(resp, states, units):
    if states is None:
        states = getattr(resp, "states", None)
    if units is None:
        units = getattr(resp, "state_units", None)
    return states, units


def _response_status(resp, clipped: bool) -> str:
    """Status text of a Response: its ``message`` when unstable ('unstable: ...')."""
    message = getattr(resp, "message", "")
    if getattr(resp, "stable", True) is False and message:
        return message + (" (y-range clipped)" if clipped else "")
    unstable = getattr(resp, "unstable_modes", None)
    if not unstable and getattr(resp, "stable", True) is False:
        unstable = ("a mode",)
    return status_label(unstable or (), clipped)


class _Drawn:
    """Common behaviour of the returned plot objects."""

    figure: Figure
    owns_figure: bool
    #: Set when a change touched an artist outside ``animated`` (limits, titles, legend):
    #: a blitting caller must do a full redraw, then reset it.
    stale_static: bool = False

    @property
    def animated(self) -> list:
        """The artists that ``update`` changes (candidates for blitting)."""
        return []

    def _repr_png_(self):
        # A figure we created is shown by showing this object; a caller's figure is theirs.
        if getattr(self, "owns_figure", False):
            return _png(self.figure)
        return None

    def __repr__(self) -> str:
        return f"<{type(self).__name__}>"


# -- blitting --------------------------------------------------------------------

class BlitManager:
    """Redraw only the changing artists over a cached background.

    The artists are marked animated, so a full ``canvas.draw()`` leaves them out; after
    every full draw (``draw_event``) the background is cached and the artists drawn on
    top. :meth:`update` then restores the background, draws the artists and blits,
    unless the view changed (axes limits or positions, figure size) or ``full=True``,
    in which case it does a full draw. Saving the figure (``savefig``) draws animated
    artists as usual and invalidates the cached background.

    Parameters
    ----------
    canvas : FigureCanvas with ``copy_from_bbox`` (Agg, ipympl)
    artists : iterable of Artist
    full_draw : {'draw', 'draw_idle'}
        How a full redraw is done: ``canvas.draw()`` now, or ``canvas.draw_idle()``
        (ipympl: the front end asks for the frame; the background is cached when that
        draw happens, and until then every update is a ``draw_idle``).
    """

    def __init__(self, canvas, artists=(), full_draw: str = "draw"):
        if full_draw not in ("draw", "draw_idle"):
            raise ValueError(f"full_draw: expected 'draw' or 'draw_idle', got {full_draw!r}")
        self.full_draw = full_draw
        self.canvas = canvas
        self.figure = canvas.figure
        self._artists: list = []
        self._background = None
        self._view = None
        self.full_draws = 0
        self.blits = 0
        for a in artists:
            self.add(a)
        self._cid = canvas.mpl_connect("draw_event", self._on_draw)

    @property
    def artists(self) -> list:
        return list(self._artists)

    def add(self, artist) -> None:
        """Animate one more artist (it must belong to this figure)."""
        if artist.figure is not self.figure:
            raise ValueError("BlitManager.add: the artist is not in this figure")
        artist.set_animated(True)
        self._artists.append(artist)

    def disconnect(self) -> None:
        """Stop listening to draw events and draw the artists normally again."""
        self.canvas.mpl_disconnect(self._cid)
        for a in self._artists:
            a.set_animated(False)
        self._background = None

    def invalidate(self) -> None:
        """Forget the cached background: the next :meth:`update` is a full draw."""
        self._background = None

    def _view_state(self) -> np.ndarray:
        """Figure size, dpi, and every axes' limits, position and visibility."""
        fig = self.figure
        state = [*fig.bbox.bounds, fig.dpi, len(fig.axes)]
        for ax in fig.axes:
            state += [*ax.get_xlim(), *ax.get_ylim(), *ax.get_position().bounds,
                      float(ax.get_visible())]
        return np.array(state, dtype=float)

    def _view_changed(self) -> bool:
        now = self._view_state()
        old = self._view
        # constrained layout moves axes by ~1e-16 between draws: compare with a tolerance
        return old is None or old.shape != now.shape or not np.allclose(
            now, old, rtol=1e-9, atol=1e-9)

    def _on_draw(self, event):
        canvas = event.canvas if event is not None else self.canvas
        if canvas is not self.canvas or canvas.is_saving():
            self._background = None
            return
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        self._draw_animated()
        self._view = self._view_state()
        # drawn: what the canvas shows matches the artists. (Drawing the animated artists
        # marks some children stale; left so, pyplot's post-execute draw_all, which ipykernel
        # also runs after every comm message, would request another draw: a draw loop.)
        self.figure.stale = False

    def _draw_animated(self):
        for a in self._artists:
            if a.get_visible():
                self.figure.draw_artist(a)

    def update(self, full: bool = False) -> str:
        """Show the current state of the artists; returns 'blit' or 'full'."""
        if full or self._background is None or self._view_changed():
            if self.full_draw == "draw_idle":
                self._background = None
                self.canvas.draw_idle()
            else:
                self.canvas.draw()
            self.full_draws += 1
            return "full"
        self.canvas.restore_region(self._background)
        self._draw_animated()
        self.canvas.blit(self.figure.bbox)
        self.figure.stale = False  # shown (see _on_draw)
        self.blits += 1
        return "blit"


# -- s-plane grid ------------------------------------------------------------------

class SPlaneGrid:
    """Constant-damping rays and constant-natural-frequency arcs in the s-plane.

    Rays at zeta = 0.1, 0.2, 0.4, 0.6, 0.8, 0.95 (angle arccos(zeta) from the negative
    real axis, Eq. 5.55) and circles |lambda| = wn at round values filling the view; the
    imaginary axis (the stability boundary) is drawn darker. :meth:`set_view` moves
    the same lines when the axes limits change.
    """

    def __init__(self, ax, zetas: Sequence[float] = _ZETA_GRID, labels: bool | str = True):
        self.ax = ax
        self.zetas = tuple(zetas)
        kw = dict(color=_GRID_COLOR, lw=0.6, ls=":", zorder=0.5)
        self.rays = [ax.plot([], [], **kw)[0] for _ in self.zetas]
        self.circles = [ax.plot([], [], **kw)[0] for _ in range(_N_CIRCLES)]
        self.imag_axis = ax.axvline(0.0, color="#606060", lw=0.8, zorder=0.6)
        self.real_axis = ax.axhline(0.0, color="#909090", lw=0.6, zorder=0.6)
        tk = dict(fontsize=7, color="#808080", zorder=0.7, clip_on=True)
        self.zeta_labels = ([ax.text(0, 0, f"{z:g}", ha="center", va="center", **tk)
                             for z in self.zetas] if labels else [])
        self.wn_labels = ([ax.text(0, 0, "", ha="right", va="top", **tk)
                           for _ in range(_N_CIRCLES)] if labels is True else [])
        self.set_view(ax.get_xlim(), ax.get_ylim())

    def set_view(self, xlim, ylim) -> None:
        """Fit the grid to these limits (data units [1/s])."""
        x0, x1 = sorted(map(float, xlim))
        y0, y1 = sorted(map(float, ylim))
        corners = [math.hypot(a, b) for a in (x0, x1) for b in (y0, y1)]
        R = max(corners) if corners else 1.0
        R = R if R > 0 else 1.0
        ymax = max(abs(y0), abs(y1)) or R
        placed = []  # label positions as fractions of the view
        order = sorted(range(len(self.zetas)), key=lambda k: -self.zetas[k])
        for k in order:
            z, line = self.zetas[k], self.rays[k]
            lab = self.zeta_labels[k] if self.zeta_labels else None
            s = math.sqrt(max(1.0 - z * z, 0.0))
            line.set_data([0.0, -z * R, np.nan, 0.0, -z * R], [0.0, s * R, np.nan, 0.0, -s * R])
            if lab is not None:
                # label where the ray leaves the upper view, or at the left edge; not
                # within a label's width of one already placed (rays near the imaginary
                # axis end close together: "0.20.1")
                r_lab = 0.9 * min(ymax / s if s > 0 else R, -x0 / z if z > 0 and x0 < 0 else R)
                x, y = -z * r_lab, s * r_lab
                fx, fy = (x - x0) / ((x1 - x0) or 1.0), (y - y0) / ((y1 - y0) or 1.0)
                gx = _ZETA_LABEL_PX[0] / max(self.ax.bbox.width, 1.0)  # [fraction]
                gy = _ZETA_LABEL_PX[1] / max(self.ax.bbox.height, 1.0)
                free = all(abs(fx - px) > gx or abs(fy - py) > gy for px, py in placed)
                show = x0 < x < x1 and y0 < y < y1 and free
                lab.set_position((x, y))
                lab.set_visible(show)
                if show:
                    placed.append((fx, fy))
        step = _nice_step(max(corners) / _N_CIRCLES) if corners else 1.0
        theta = np.linspace(math.pi / 2, 3 * math.pi / 2, 91)
        for k, line in enumerate(self.circles):
            r = step * (k + 1)
            line.set_data(r * np.cos(theta), r * np.sin(theta))
            line.set_visible(r <= 1.0001 * R)
            if self.wn_labels:
                lab = self.wn_labels[k]
                lab.set_text(f"{r:g}")
                lab.set_position((-r, 0.0))
                lab.set_visible(r <= 1.0001 * R and x0 < -r < x1)

    @property
    def lines(self) -> list:
        return [*self.rays, *self.circles, self.imag_axis, self.real_axis]


# -- time responses ------------------------------------------------------------------

@dataclass(eq=False, repr=False)
class TimeResponsePlot(_Drawn):
    """Time histories of the states, one overlaid panel or one panel per state.

    Attributes
    ----------
    figure : Figure
    axes : tuple of Axes
    lines : dict
        State name -> Line2D (x: t [s], y: the state in its units).
    states, units : tuple of str
    status : Text
        'unstable: <mode>, t_double = ... s' when a mode is unstable, else ''.
    growth : float
        When unstable, the y-range is limited to ``growth`` times the largest initial
        value (keeps the early motion readable); the lines run off the axes.
    clipped : bool
        True if the last update limited the y-range.
    """

    figure: Figure
    axes: tuple
    lines: dict
    states: tuple
    units: tuple
    status: object
    owns_figure: bool = False
    growth: float = 5.0
    clipped: bool = False
    _panel_of: dict = field(default_factory=dict)
    #: Keep the current y-limits while the new data fit and fill at least 40 % of them
    #: (fewer rescales, so fewer full redraws, while a slider is dragged).
    sticky: bool = True

    @property
    def animated(self) -> list:
        return [*self.lines.values(), self.status]

    def update(self, t, x=None, *, status: str | None = None, unstable: bool | None = None,
               rescale_t: bool = True) -> None:
        """Put new data in the same lines, rescale readably, set the status text.

        Parameters
        ----------
        t : array_like [s] or Response
            Times, or a Response (``.t``, ``.x``, ``.unstable_modes``/``.stable``).
        x : array_like, shape (len(t), n), optional
            States in the plot's order (omit when ``t`` is a Response).
        status : str, optional
            Status text; by default built from the Response's unstable modes.
        unstable : bool, optional
            Limit the y-range growth (default: a non-empty status or an unstable Response).
        """
        resp = t if x is None else None
        t_arr, x_arr = _as_t_x(t, x)
        if x_arr.shape[1] != len(self.states):
            raise ValueError(f"x: expected {len(self.states)} columns, got {x_arr.shape[1]}")
        if unstable is None:
            if resp is not None:
                unstable = getattr(resp, "stable", True) is False or bool(
                    getattr(resp, "unstable_modes", ()))
            else:
                unstable = bool(status) and "unstable" in status
        for j, s in enumerate(self.states):
            self.lines[s].set_data(t_arr, x_arr[:, j])
        if rescale_t and t_arr.size > 1:
            for ax in self.axes:
                ax.set_xlim(float(t_arr[0]), float(t_arr[-1]))
        self.clipped = False
        x0 = np.abs(x_arr[0]) if x_arr.shape[0] else np.zeros(len(self.states))
        overall = float(np.nanmax(x0)) if x0.size and np.nanmax(x0) > 0 else 0.0
        if overall == 0.0 and x_arr.size:
            head = x_arr[: max(2, x_arr.shape[0] // 10)]
            overall = float(np.nanmax(np.abs(head))) or 1.0
        for ax in self.axes:
            cols = [j for j, s in enumerate(self.states) if self._panel_of[s] is ax]
            ref = float(np.nanmax(x0[cols])) if cols else 0.0
            ref = ref if ref > 0 else overall
            cap = self.growth * ref if unstable else None
            ylim, clipped = _readable_ylim(x_arr[:, cols], cap)
            self.clipped |= clipped
            if self.sticky:
                ylim = _sticky(ax.get_ylim(), ylim, x_arr[:, cols], cap)
            ax.set_ylim(*ylim)
        if status is None:
            status = _response_status(resp, self.clipped) if resp is not None else ""
        elif self.clipped and status and "clipped" not in status:
            status = status + " (y-range clipped)"
        self.status.set_text(status)
        self.status.set_color(_UNSTABLE_COLOR if "unstable" in status else "#333333")


def plot_response(t, x=None, *, states=None, units=None, ax=None, axes=None,
                  separate: bool = False, title: str | None = None, status: str | None = None,
                  growth: float = 5.0, legend: bool = True) -> TimeResponsePlot:
    """Time histories of the states (Figs. 5.4, 5.8, 5.9).

    Parameters
    ----------
    t : array_like [s] or Response
        Times, or a :class:`flightdyn.response.Response` (then ``x``, ``states``
        and ``units`` come from it).
    x : array_like, shape (len(t), n)
        State histories, e.g. (u/u0 [-], alpha [rad], q [rad/s], theta [rad]).
    states, units : sequence of str
        State names and units (legend / axis labels).
    ax : Axes, optional
        One axes for all states overlaid (``separate=False``).
    axes : sequence of Axes, optional
        One axes per state (``separate=True``).
    separate : bool
        One panel per state instead of one overlaid panel.
    title, status : str, optional
    growth : float
        Y-range limit for an unstable response, times the largest initial value.

    Returns
    -------
    TimeResponsePlot
        ``.update(t, x)`` (or ``.update(response)``) changes the same lines.
    """
    t_arr, x_arr = _as_t_x(t, x)
    states, units = _response_meta(t if x is None else None, states, units)
    n = x_arr.shape[1]
    states = tuple(states) if states is not None else tuple(f"x{i + 1}" for i in range(n))
    units = tuple(units) if units is not None else ("",) * n
    if len(states) != n:
        raise ValueError(f"states: expected {n} names, got {len(states)}")
    owns = False
    if separate:
        if axes is None:
            fig = new_figure(figsize=(7.0, 1.6 * n + 0.6))
            axes = tuple(fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0])
            owns = True
        axes = tuple(axes)
        if len(axes) != n:
            raise ValueError(f"axes: expected {n} axes (one per state), got {len(axes)}")
        panel_of = dict(zip(states, axes))
    else:
        if ax is None:
            fig = new_figure(figsize=(7.0, 4.0))
            ax = fig.add_subplot()
            owns = True
        axes = (ax,)
        panel_of = dict.fromkeys(states, ax)
    fig = axes[0].figure
    lines = {}
    for s, u in zip(states, units):
        a = panel_of[s]
        (lines[s],) = a.plot([], [], color=state_color(s), lw=1.4, label=state_label(s, u))
    for a in axes:
        a.axhline(0.0, color="#909090", lw=0.6, zorder=0.5)
        a.grid(True, lw=0.4, alpha=0.5)
        if separate:
            s = next(s for s in states if panel_of[s] is a)
            a.set_ylabel(state_label(s, units[states.index(s)]))
    axes[-1].set_xlabel("t [s]")
    if legend and not separate:
        # right half only: the traces start at t = 0 on the left (issue 12: legends over
        # the traces at t = 0)
        axes[0].legend(loc="upper right", fontsize=8, ncols=min(n, 2), framealpha=0.85)
    if title:
        axes[0].set_title(title, fontsize=10)
    status_text = axes[0].text(0.01, 0.02, "", transform=axes[0].transAxes, fontsize=8,
                               ha="left", va="bottom", color=_UNSTABLE_COLOR, zorder=5,
                               bbox=dict(fc="white", ec="none", alpha=0.8, pad=1.5))
    drawn = TimeResponsePlot(fig, axes, lines, states, units, status_text, owns, growth,
                             _panel_of=panel_of)
    if x is None:
        drawn.update(t, status=status)
    else:
        drawn.update(t_arr, x_arr, status=status)
    return drawn


@dataclass(eq=False, repr=False)
class TwoTimeScalePlot(_Drawn):
    """The same response on two time scales (Figs. 5.6 a/b; roll vs spiral, Figs. 5.8/5.9).

    Attributes
    ----------
    figure : Figure
    short, long : TimeResponsePlot
        The fast (seconds) and slow (minutes) views.
    """

    figure: Figure
    short: TimeResponsePlot
    long: TimeResponsePlot
    owns_figure: bool = False

    @property
    def axes(self) -> tuple:
        return (*self.short.axes, *self.long.axes)

    @property
    def lines(self) -> dict:
        """'short' / 'long' -> dict state -> Line2D."""
        return {"short": self.short.lines, "long": self.long.lines}

    @property
    def animated(self) -> list:
        return [*self.short.animated, *self.long.animated]

    def update(self, short, long, *, status: str | None = None,
               unstable: bool | None = None) -> None:
        """New data in both views: ``short``/``long`` are Responses or (t, x) pairs."""
        for view, data in ((self.short, short), (self.long, long)):
            if isinstance(data, tuple):
                view.update(*data, status=status, unstable=unstable)
            else:
                view.update(data, status=status, unstable=unstable)


def plot_two_time_scales(short, long, *, states=None, units=None, axes=None,
                         titles=("(a) short time scale", "(b) long time scale"),
                         separate: bool = False, status: str | None = None,
                         growth: float = 5.0) -> TwoTimeScalePlot:
    """A response on a short and a long time scale side by side (Fig. 5.6).

    Parameters
    ----------
    short, long : Response or (t, x)
        The response sampled over a short window (e.g. 0-20 s, short period or roll)
        and a long one (e.g. 0-600 s, phugoid or spiral).
    states, units : sequence of str, optional
        Taken from the Responses when omitted.
    axes : (Axes, Axes) or two sequences of per-state Axes, optional
        Where to draw; by default a new figure with two columns.
    separate : bool
        One panel per state in each column.

    Returns
    -------
    TwoTimeScalePlot
        ``.update(short, long)`` changes the same lines.
    """
    def split(d):
        return (d, None) if not isinstance(d, tuple) else d

    ts, xs = split(short)
    n = _as_t_x(ts, xs)[1].shape[1]
    owns = False
    if axes is None:
        owns = True
        if separate:
            fig = new_figure(figsize=(10.0, 1.5 * n + 0.8))
            grid = fig.subplots(n, 2, squeeze=False)
            axes = (tuple(grid[:, 0]), tuple(grid[:, 1]))
        else:
            fig = new_figure(figsize=(10.0, 3.8))
            axes = tuple(fig.subplots(1, 2))
    a_short, a_long = axes
    kw = dict(states=states, units=units, separate=separate, status=status, growth=growth)
    if separate:
        p_short = plot_response(ts, xs, axes=a_short, title=titles[0], **kw)
        tl, xl = split(long)
        p_long = plot_response(tl, xl, axes=a_long, title=titles[1], **kw)
    else:
        p_short = plot_response(ts, xs, ax=a_short, title=titles[0], **kw)
        tl, xl = split(long)
        p_long = plot_response(tl, xl, ax=a_long, title=titles[1], legend=False, **kw)
    return TwoTimeScalePlot(p_short.figure, p_short, p_long, owns)


# -- spring-mass-damper family ----------------------------------------------------------

@dataclass(eq=False, repr=False)
class FamilyPlot(_Drawn):
    """One curve per damping ratio against dimensionless time (Figs. 5.2, 5.3).

    Attributes
    ----------
    figure : Figure
    ax : Axes
    lines : list of Line2D
        One per zeta, in the order given.
    zetas : tuple of float
    """

    figure: Figure
    ax: object
    lines: list
    zetas: tuple
    owns_figure: bool = False

    @property
    def animated(self) -> list:
        return list(self.lines)

    def update(self, t_hat, responses, zetas=None) -> None:
        """New curves (same number) in the same lines; relabels if ``zetas`` given."""
        t_hat = np.asarray(t_hat, dtype=float)
        responses = np.atleast_2d(np.asarray(responses, dtype=float))
        if responses.shape[0] != len(self.lines):
            raise ValueError(f"responses: expected {len(self.lines)} rows, "
                             f"got {responses.shape[0]}")
        for line, y in zip(self.lines, responses):
            line.set_data(t_hat, y)
        if zetas is not None:
            self.zetas = tuple(float(z) for z in zetas)
            for line, z in zip(self.lines, self.zetas):
                line.set_label(rf"$\zeta$ = {z:g}")
        self.ax.set_xlim(float(t_hat[0]), float(t_hat[-1]))
        self.ax.set_ylim(*_readable_ylim(responses, None)[0])


def plot_damping_family(t_hat, responses, zetas, *, ax=None,
                        perturbation: str = "displacement", title: str | None = None,
                        legend: bool = True) -> FamilyPlot:
    """Spring-mass-damper responses x(t_hat) for several zeta (Figs. 5.2, 5.3).

    Parameters
    ----------
    t_hat : array_like
        Dimensionless time t_hat = wn t (Eq. 5.15).
    responses : array_like, shape (len(zetas), len(t_hat))
        x(t_hat) for each zeta, e.g. from ``spring_mass_damper_family``.
    zetas : sequence of float
        Damping ratios (labels).
    perturbation : {'displacement', 'velocity'}
        Only names the initial condition in the title: x(0) = 1 or dx/dt(0) = 1.

    Returns
    -------
    FamilyPlot
        ``.update(t_hat, responses)`` changes the same lines.
    """
    if perturbation not in ("displacement", "velocity"):
        raise ValueError(f"perturbation: expected 'displacement' or 'velocity', "
                         f"got {perturbation!r}")
    responses = np.atleast_2d(np.asarray(responses, dtype=float))
    zetas = tuple(float(z) for z in zetas)
    if responses.shape[0] != len(zetas):
        raise ValueError(f"responses: expected {len(zetas)} rows (one per zeta), "
                         f"got {responses.shape[0]}")
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(6.0, 4.0))
        ax = fig.add_subplot()
    cmap_vals = np.linspace(0.0, 0.85, max(len(zetas), 2))
    import matplotlib as mpl  # colormap registry only (no state change)

    cmap = mpl.colormaps["viridis"]
    lines = [ax.plot([], [], color=cmap(c), lw=1.4, label=rf"$\zeta$ = {z:g}")[0]
             for z, c in zip(zetas, cmap_vals)]
    ax.axhline(0.0, color="#909090", lw=0.6, zorder=0.5)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlabel(r"$\hat{t} = \omega_n t$")
    ax.set_ylabel(r"$x$")
    if title is None:
        title = (r"displacement perturbation: $x(0) = 1$, $\dot{x}(0) = 0$"
                 if perturbation == "displacement"
                 else r"velocity perturbation: $\dot{x}(0) = 1$, $x(0) = 0$")
    ax.set_title(title, fontsize=10)
    drawn = FamilyPlot(ax.figure, ax, lines, zetas, owns)
    drawn.update(t_hat, responses)
    if legend:
        ax.legend(loc="upper right", fontsize=8)
    return drawn


# -- roots in the s-plane ------------------------------------------------------------------

def _as_complex(values) -> np.ndarray:
    return np.atleast_1d(np.asarray(values, dtype=complex)).ravel()


def _xy(values) -> np.ndarray:
    z = _as_complex(values)
    return np.column_stack([z.real, z.imag]) if z.size else np.empty((0, 2))


@dataclass(eq=False, repr=False)
class RootsPlot(_Drawn):
    """Roots as points in the s-plane with a constant-zeta / constant-wn grid.

    Attributes
    ----------
    figure : Figure
    ax : Axes
    points : PathCollection
        Offsets (Re, Im) [1/s] of the roots.
    label : Text
        A caption (damping case, 'unstable', ...).
    grid : SPlaneGrid or None
    """

    figure: Figure
    ax: object
    points: object
    label: object
    grid: SPlaneGrid | None
    owns_figure: bool = False
    extent: float = 1.0

    @property
    def animated(self) -> list:
        return [self.points, self.label]

    def update(self, eigenvalues, names=None, label: str | None = None) -> None:
        """Move the points; rescale (in 1-2-2.5-5 steps) only when they leave the view."""
        xy = _xy(eigenvalues)
        self.points.set_offsets(xy)
        if names is not None:
            self.points.set_facecolors([mode_color(n) for n in names])
        if label is not None:
            self.label.set_text(label)
            self.label.set_color(_UNSTABLE_COLOR if "unstable" in label else "#222222")
        if len(xy):
            r = max(float(np.max(-xy[:, 0])) / 1.6, float(np.max(xy[:, 0])) / 0.4,
                    float(np.max(np.abs(xy[:, 1]))), 1e-6)
        else:
            r = 1.0
        if r > 0.92 * self.extent or r < 0.2 * self.extent:
            self.set_extent(_nice_ceil(r / 0.8))

    def set_extent(self, R: float) -> None:
        """View [-1.6 R, 0.4 R] x [-R, R] [1/s] (equal scales: zeta rays at true angles)."""
        self.extent = float(R)
        self.ax.set_xlim(-1.6 * R, 0.4 * R)
        self.ax.set_ylim(-R, R)
        if self.grid is not None:
            self.grid.set_view(self.ax.get_xlim(), self.ax.get_ylim())


def plot_roots(eigenvalues, *, ax=None, names=None, label: str = "", grid: bool = True,
               title: str | None = None) -> RootsPlot:
    """Roots lambda [1/s] as points in the s-plane (the spring-mass-damper, Eq. 5.10).

    Parameters
    ----------
    eigenvalues : array_like of complex
        Roots to mark (both members of a conjugate pair).
    names : sequence of str, optional
        Mode name of each root (colours, :data:`MODE_COLORS`).
    label : str
        Caption, e.g. the damping case.

    Returns
    -------
    RootsPlot
        ``.update(eigenvalues, names, label)`` moves the same points.
    """
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(4.5, 4.0))
        ax = fig.add_subplot()
    z = _as_complex(eigenvalues)
    colors = [mode_color(n) for n in names] if names is not None else "#1f77b4"
    pts = ax.scatter(z.real, z.imag, s=60, marker="X", c=colors, edgecolors="k",
                     linewidths=0.6, zorder=4)
    ax.set_xlabel(r"Re($\lambda$) [1/s]")
    ax.set_ylabel(r"Im($\lambda$) [1/s]")
    if title:
        ax.set_title(title, fontsize=10)
    text = ax.text(0.03, 0.96, label, transform=ax.transAxes, ha="left", va="top",
                   fontsize=10, zorder=5, bbox=dict(fc="white", ec="none", alpha=0.85, pad=2))
    ax.set_aspect("equal", adjustable="box")
    s_grid = SPlaneGrid(ax) if grid else None
    drawn = RootsPlot(ax.figure, ax, pts, text, s_grid, owns, extent=0.0)
    drawn.update(z, names, label)
    return drawn


# -- phasor diagrams ----------------------------------------------------------------------

_SMALL_PHASOR = 0.03


@dataclass(eq=False, repr=False)
class PhasorPlot(_Drawn):
    """An arrow per state in the complex plane, largest component 1 (Figs. 5.5, 5.10).

    Attributes
    ----------
    figure : Figure
    ax : Axes
    arrows : dict
        State -> Annotation (an arrow from 0 to the component; ``.xy`` is the tip).
    labels : dict
        State -> Text at the tip.
    circle : Line2D
        The unit circle (the largest component's length).
    note : Text
        Names of components too small to see (|.| < 0.03), as in Fig. 5.5.
    title : Text
    values : ndarray of complex
        The components drawn.
    """

    figure: Figure
    ax: object
    arrows: dict
    labels: dict
    circle: object
    note: object
    title: object
    states: tuple
    values: np.ndarray
    owns_figure: bool = False

    @property
    def animated(self) -> list:
        # the title is not here: it changes only with the mode's name (update marks
        # stale_static then), and a text costs as much to draw as all the arrows
        return [*self.arrows.values(), *self.labels.values(), self.note]

    def update(self, phasor, states=None, title: str | None = None) -> None:
        """Move the same arrows to a new Phasor (or complex values in the same states)."""
        values, states_new = _phasor_values(phasor, states or self.states)
        if tuple(states_new) != tuple(self.states):
            raise ValueError(f"states: expected {self.states}, got {tuple(states_new)}")
        peak = float(np.max(np.abs(values))) if values.size else 1.0
        values = values / peak if peak > 0 else values
        self.values = values
        small = []
        for s, v in zip(self.states, values):
            self.arrows[s].xy = (v.real, v.imag)
            self.arrows[s].set_visible(abs(v) >= _SMALL_PHASOR)
            lab = self.labels[s]
            mag = abs(v)
            direction = v / mag if mag > 0 else 1.0
            pos = v + 0.13 * direction
            lab.set_position((pos.real, pos.imag))
            lab.set_visible(mag >= _SMALL_PHASOR)
            if mag < _SMALL_PHASOR:
                small.append(f"{STATE_LABELS.get(s, s)} ({mag:.3f})")
        self.note.set_text("too small to see: " + ", ".join(small) if small else "")
        if title is not None and title != self.title.get_text():
            self.title.set_text(title)
            self.stale_static = True


def _phasor_values(phasor, states=None):
    if hasattr(phasor, "values") and hasattr(phasor, "states"):
        return np.asarray(phasor.values, dtype=complex), tuple(phasor.states)
    values = _as_complex(phasor)
    if states is None:
        states = tuple(f"x{i + 1}" for i in range(values.size))
    return values, tuple(states)


def plot_phasor(phasor, *, states=None, ax=None, title: str = "") -> PhasorPlot:
    """Phasor diagram of one mode (Figs. 5.5, 5.10).

    Parameters
    ----------
    phasor : Phasor or array_like of complex
        A :class:`flightdyn.phasors.Phasor` (``.values`` with the largest magnitude 1,
        ``.states``) or the complex components themselves (rescaled here so that the
        largest has length 1).
    states : sequence of str, optional
        Needed with plain values.
    title : str
        E.g. 'short period'.

    Returns
    -------
    PhasorPlot
        ``.update(phasor)`` moves the same arrows.
    """
    values, states = _phasor_values(phasor, states)
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(4.2, 4.2))
        ax = fig.add_subplot()
    th = np.linspace(0, 2 * np.pi, 181)
    (circle,) = ax.plot(np.cos(th), np.sin(th), color=_GRID_COLOR, lw=0.8, ls="--", zorder=0.5)
    ax.axhline(0.0, color="#909090", lw=0.6, zorder=0.4)
    ax.axvline(0.0, color="#909090", lw=0.6, zorder=0.4)
    arrows, labels = {}, {}
    for s in states:
        c = state_color(s)
        arrows[s] = ax.annotate(
            "", xy=(1.0, 0.0), xytext=(0.0, 0.0), xycoords="data", textcoords="data",
            arrowprops=dict(arrowstyle="-|>", color=c, lw=1.8, shrinkA=0, shrinkB=0,
                            mutation_scale=14), zorder=3)
        labels[s] = ax.text(1.0, 0.0, STATE_LABELS.get(s, s), color=c, fontsize=11,
                            ha="center", va="center", zorder=4)
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    title_text = ax.set_title(title, fontsize=10)
    note = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=7, ha="left",
                   va="bottom", color="#555555")
    drawn = PhasorPlot(ax.figure, ax, arrows, labels, circle, note, title_text,
                       tuple(states), values, owns)
    drawn.update(values, states)
    return drawn


# -- root locus ---------------------------------------------------------------------------

def _locus_arrays(locus):
    ev = np.asarray(locus.eigenvalues, dtype=complex)
    if ev.ndim == 1:
        ev = ev[:, None]
    names = getattr(locus, "mode_names", None)
    names = (np.asarray(names, dtype=object) if names is not None
             else np.full(ev.shape, "", dtype=object))
    values = np.asarray(getattr(locus, "values", np.arange(ev.shape[0])), dtype=float)
    return ev, names, values


def _segments(ev: np.ndarray, names: np.ndarray):
    """Polylines of the branches, one per run of a mode name, and their colours.

    Branch j is cut where its mode name changes: step k (from ``ev[k, j]`` to
    ``ev[k + 1, j]``) is coloured by ``names[k, j]``, and consecutive runs share their
    end point, so the branch is drawn unbroken. A few polylines instead of one segment
    per step: a slider that moves the locus (the lateral explorer) redraws 4-8 paths,
    not 800.
    """
    N, n = ev.shape
    if N < 2:
        return [], []
    lines, colors = [], []
    for j in range(n):
        xy = np.column_stack([ev[:, j].real, ev[:, j].imag])
        step_names = names[:-1, j]
        cuts = [0, *(np.flatnonzero(step_names[1:] != step_names[:-1]) + 1), N - 1]
        for a, b in zip(cuts[:-1], cuts[1:]):
            lines.append(xy[a:b + 1])
            colors.append(mode_color(step_names[a]))
    return lines, colors


def _arrow_points(z: np.ndarray, box=None):
    """Tail and head of a direction arrow half-way (by arc length) along a branch.

    With ``box`` ((x0, x1), (y0, y1)), only the longest run of the branch inside it.
    """
    if box is not None:
        (x0, x1), (y0, y1) = box
        inside = (z.real >= x0) & (z.real <= x1) & (z.imag >= y0) & (z.imag <= y1)
        best, run, start = (0, 0), 0, 0
        for i, flag in enumerate(np.append(inside, False)):
            if flag:
                if run == 0:
                    start = i
                run += 1
            else:
                if run > best[1] - best[0]:
                    best = (start, start + run)
                run = 0
        z = z[best[0]:best[1]]
    d = np.abs(np.diff(z))
    total = float(d.sum())
    if z.size < 2 or not np.isfinite(total) or total <= 0:
        return None
    cum = np.concatenate([[0.0], np.cumsum(d)])
    k = int(np.searchsorted(cum, 0.5 * total))
    k = min(max(k, 1), z.size - 1)
    j = k
    # extend the head until the step is not negligible (direction well defined)
    while j < z.size - 1 and abs(z[j] - z[k - 1]) < 0.02 * total:
        j += 1
    return z[k - 1], z[j]


def _zoom_box(ev: np.ndarray, fraction: float):
    """Limits around the roots smaller than ``fraction`` of the largest, or None."""
    mag = np.abs(ev)
    finite = np.isfinite(mag)
    if not finite.any():
        return None
    r = fraction * float(mag[finite].max())
    small = ev[finite & (mag <= r)]
    if small.size == 0:
        return None
    x0, x1 = min(float(small.real.min()), 0.0), max(float(small.real.max()), 0.0)
    ymax = float(np.abs(small.imag).max())
    w = x1 - x0
    ymax = max(ymax, 0.35 * w, 1e-4)
    w = max(w, 0.5 * ymax)
    pad = 0.12 * w
    return (x0 - pad, x1 + pad), (-1.15 * ymax, 1.15 * ymax)


def _main_box(ev: np.ndarray):
    z = ev[np.isfinite(ev)]
    if z.size == 0:
        return (-1.0, 0.2), (-1.0, 1.0)
    x0, x1 = min(float(z.real.min()), 0.0), max(float(z.real.max()), 0.0)
    ymax = max(float(np.abs(z.imag).max()), 0.1 * (x1 - x0), 1e-3)
    w = max(x1 - x0, 1e-3)
    return (x0 - 0.08 * w, x1 + 0.08 * w), (-1.1 * ymax, 1.1 * ymax)


def locus_view(eigenvalues):
    """Main-view limits ((x0, x1), (y0, y1)) [1/s] that :func:`plot_root_locus` uses for
    these roots: all of them, the imaginary axis, symmetric in Im, with margins."""
    return _main_box(np.asarray(eigenvalues, dtype=complex))


def _critical_points(critical):
    """[(eigenvalues (complex array), label)] from pairs or CriticalValue-like objects."""
    out = []
    for item in critical or ():
        if isinstance(item, tuple) and len(item) == 2:
            pts, label = item
        else:
            pts = getattr(item, "eigenvalues", None)
            if pts is None:
                pts = getattr(item, "eigenvalue", None)
            label = f"{getattr(item, 'kind', '')} {getattr(item, 'mode', '')} " \
                    f"{getattr(item, 'value', float('nan')):.4g}".strip()
            if pts is None:
                continue
            pts = _as_complex(pts)
            if pts.size == 1 and pts[0].imag != 0:
                pts = np.array([pts[0], pts[0].conjugate()])
        out.append((_as_complex(pts), str(label)))
    return out


@dataclass(eq=False, repr=False)
class LocusPlot(_Drawn):
    """Root locus: tracked branches coloured by mode, markers, a zoom on the slow roots.

    Attributes
    ----------
    figure : Figure
    ax : Axes
        Main s-plane view.
    zoom_ax : Axes or None
        Zoom on the roots near the origin (phugoid, spiral); an inset of ``ax`` or a
        separate axes.
    branches : LineCollection
        One segment per step per branch, coloured by the mode name at its start.
    start, end : PathCollection
        Roots at the first and last parameter value.
    arrows : list of Annotation
        One per branch: the direction of increasing parameter index.
    current : PathCollection
        The roots at the current value (:meth:`update` / :meth:`set_current`).
    critical : PathCollection
        Roots at the critical values (diamonds), with ``critical_labels``.
    value_text : Text
        'static margin = 0.050' etc.
    zoom_parts : dict
        The zoom axes' own branches / start / end / current / critical artists.
    grids : list of SPlaneGrid
    zoom_box : Rectangle or None
        The zoomed region drawn on the main axes.
    """

    figure: Figure
    ax: object
    zoom_ax: object
    branches: object
    start: object
    end: object
    arrows: list
    current: object
    critical: object
    critical_labels: list
    value_text: object
    zoom_parts: dict
    grids: list
    zoom_box: object
    legend: object
    parameter: str
    zoom: object = "auto"
    zoom_fraction: float = 0.2
    owns_figure: bool = False
    legend_loc: str = "lower left"
    legend_key: tuple = ()
    dynamic: bool = False
    #: the legend lists 'current' only when a current marker is drawn
    show_current: bool = True

    @property
    def animated(self) -> list:
        """The current marker and its text; with ``dynamic``, every data artist too."""
        out = [self.current, self.value_text]
        if self.zoom_parts:
            out.append(self.zoom_parts["current"])
        if self.dynamic:
            out += self.data_artists
        return out

    @property
    def data_artists(self) -> list:
        """Branches, start/end, arrows and critical markers (what :meth:`set_locus` moves)."""
        out = [self.branches, self.start, self.end, self.critical, *self.arrows,
               *self.critical_labels]
        if self.zoom_parts:
            zp = self.zoom_parts
            out += [zp["branches"], zp["start"], zp["end"], zp["critical"], *zp["arrows"]]
        return out

    def update(self, eigenvalues, mode_names=None, value: float | None = None,
               text: str | None = None) -> None:
        """Mark the roots at the current parameter value (same scatter, new offsets).

        Parameters
        ----------
        eigenvalues : array_like of complex
            Roots [1/s] at the current value (both members of each pair).
        mode_names : sequence of str, optional
            Mode of each root (marker colour).
        value : float, optional
            The current parameter value, shown as '<parameter> = <value>'.
        text : str, optional
            Replaces that text.
        """
        xy = _xy(eigenvalues)
        targets = [self.current] + ([self.zoom_parts["current"]] if self.zoom_parts else [])
        for sc in targets:
            sc.set_offsets(xy)
            if mode_names is not None:
                sc.set_facecolors([mode_color(n) for n in mode_names])
        if text is not None:
            self.value_text.set_text(text)
        elif value is not None:
            self.value_text.set_text(f"{parameter_label(self.parameter)} = {value:.4g}")

    set_current = update

    def set_view(self, xlim, ylim) -> None:
        """Main-view limits [1/s] (and its grid); marks ``stale_static`` if they changed."""
        xlim, ylim = tuple(map(float, xlim)), tuple(map(float, ylim))
        if xlim != tuple(self.ax.get_xlim()) or ylim != tuple(self.ax.get_ylim()):
            self.stale_static = True
        self.ax.set_xlim(*xlim)
        self.ax.set_ylim(*ylim)
        self.grids[0].set_view(xlim, ylim)

    def set_critical(self, critical) -> None:
        """Mark critical values: pairs (eigenvalues, label) or CriticalValue-like objects.

        Up to ``len(critical_labels) // views`` values are numbered 1, 2, ... next to
        their diamond (the same Text artists are reused).
        """
        pts = _critical_points(critical)
        xy = (np.concatenate([_xy(p) for p, _ in pts]) if pts else np.empty((0, 2)))
        scatters = [self.critical] + ([self.zoom_parts["critical"]] if self.zoom_parts else [])
        for sc in scatters:
            sc.set_offsets(xy)
        views = 2 if self.zoom_parts else 1
        for t in self.critical_labels:
            t.set_visible(False)
        for k, (p, _label) in enumerate(pts[: len(self.critical_labels) // views]):
            z = p[np.argmax(p.imag)] if p.size else 0j
            for v in range(views):
                t = self.critical_labels[views * k + v]
                t.xy = (z.real, z.imag)
                t.set_text(f"{k + 1}")
                t.set_visible(True)

    def set_locus(self, locus, critical=None, rescale: bool | str = True) -> None:
        """Replace the branches: same artists, new data.

        Parameters
        ----------
        locus : Locus
        critical : sequence, optional
            As for :meth:`set_critical`.
        rescale : True, False or 'grow'
            Fit the limits (and the zoom) to the new branches; keep them; or only
            enlarge the main view when the branches leave it. Sets ``stale_static``
            when the limits, the title or the legend changed (a full redraw is due).
        """
        ev, names, values = _locus_arrays(locus)
        self.parameter = getattr(locus, "parameter", self.parameter)
        segs, colors = _segments(ev, names)
        parts = [(self.ax, self.branches, self.start, self.end)]
        if self.zoom_parts:
            zp = self.zoom_parts
            parts.append((self.zoom_ax, zp["branches"], zp["start"], zp["end"]))
        for _, br, st, en in parts:
            br.set_segments(segs)
            br.set_colors(colors)
            st.set_offsets(_xy(ev[0]))
            st.set_edgecolors([mode_color(n) for n in names[0]])
            en.set_offsets(_xy(ev[-1]))
            en.set_color([mode_color(n) for n in names[-1]])
        _place_arrows(self.arrows, ev, names, None)
        (x0, x1), (y0, y1) = _main_box(ev)
        if rescale == "grow":
            # enlarge (by a fifth more than needed, so the next moves fit) or keep
            (cx0, cx1), (cy0, cy1) = self.ax.get_xlim(), self.ax.get_ylim()
            w, h = cx1 - cx0, cy1 - cy0
            x0 = cx0 if x0 >= cx0 else x0 - 0.2 * w
            x1 = cx1 if x1 <= cx1 else x1 + 0.2 * w
            y0 = cy0 if y0 >= cy0 else y0 - 0.2 * h
            y1 = cy1 if y1 <= cy1 else y1 + 0.2 * h
        if rescale:
            self.set_view((x0, x1), (y0, y1))
        if self.zoom_parts:
            if rescale is True:
                box = (self.zoom if self.zoom not in ("auto", None, True)
                       else _zoom_box(ev, self.zoom_fraction))
                if box is None:
                    box = ((x0, x1), (y0, y1))
                (zx0, zx1), (zy0, zy1) = box
                self.zoom_ax.set_xlim(zx0, zx1)
                self.zoom_ax.set_ylim(zy0, zy1)
                self.grids[1].set_view((zx0, zx1), (zy0, zy1))
                if self.zoom_box is not None:
                    self.zoom_box.set_bounds(zx0, zy0, zx1 - zx0, zy1 - zy0)
                self.stale_static = True
            box = (tuple(self.zoom_ax.get_xlim()), tuple(self.zoom_ax.get_ylim()))
            _place_arrows(self.zoom_parts["arrows"], ev, names, box)
        label = parameter_label(self.parameter)
        if values.size:
            title = f"root locus: {label} from {values[0]:.4g} to {values[-1]:.4g}"
            if title != self.ax.get_title():
                self.ax.set_title(title, fontsize=10)
                self.stale_static = True
        self._set_legend(names, values, bool(_critical_points(critical)))
        self.set_critical(critical)

    def _set_legend(self, names, values, has_critical: bool = True):
        """Mode colours, start/end, and only the markers that are drawn."""
        seen = []
        for nm in names.ravel():
            if nm not in seen:
                seen.append(nm)
        order = [n for n in MODE_COLORS if n in seen] + [n for n in seen if n not in MODE_COLORS]
        order = [n for n in order if n]
        key = (tuple(order), f"{values[0]:.4g}" if values.size else "",
               f"{values[-1]:.4g}" if values.size else "", has_critical, self.show_current)
        if key == self.legend_key and self.legend is not None:
            return
        self.legend_key = key
        handles = [Line2D([], [], color=mode_color(n), lw=2, label=n) for n in order]
        if values.size:
            handles += [
                Line2D([], [], ls="", marker="o", mfc="none", mec="k",
                       label=f"start ({key[1]})"),
                Line2D([], [], ls="", marker="s", color="k", ms=4, label=f"end ({key[2]})"),
            ]
        if self.show_current:
            handles.append(Line2D([], [], ls="", marker="o", mfc="#dddddd", mec="k", ms=8,
                                  label="current"))
        if has_critical:
            handles.append(Line2D([], [], ls="", marker="D", mfc="#ffd700", mec="k", ms=6,
                                  label="critical"))
        if self.legend is not None:
            self.legend.remove()
        where = self.ax
        if self.legend_loc == "zoom" and self.zoom_ax is not None:
            where, loc = self.zoom_ax, "lower right"
        else:
            loc = "lower left" if self.legend_loc == "zoom" else self.legend_loc
        self.legend = where.legend(handles=handles, loc=loc, fontsize=7, framealpha=0.85)
        self.stale_static = True


def _place_arrows(arrows, ev, names, box):
    for j, arrow in enumerate(arrows):
        pts = _arrow_points(ev[:, j], box) if j < ev.shape[1] else None
        if pts is None:
            arrow.set_visible(False)
            continue
        tail, head = pts
        arrow.set_visible(True)
        arrow.xy = (head.real, head.imag)
        arrow.set_position((tail.real, tail.imag))
        k = min(int(np.argmin(np.abs(ev[:, j] - head))), len(names) - 1)
        arrow.arrow_patch.set_color(mode_color(names[k, j]))


def _locus_layer(ax, n_branches: int):
    """The artists of one locus view (no data yet)."""
    br = LineCollection([], linewidths=1.6, zorder=2)
    ax.add_collection(br, autolim=False)
    st = ax.scatter([], [], s=36, marker="o", facecolors="none", edgecolors="k",
                    linewidths=1.2, zorder=3)
    en = ax.scatter([], [], s=22, marker="s", c="k", zorder=3)
    cur = ax.scatter([], [], s=80, marker="o", c="#dddddd", edgecolors="k", linewidths=1.2,
                     zorder=5)
    crit = ax.scatter([], [], s=46, marker="D", c="#ffd700", edgecolors="k", linewidths=0.8,
                      zorder=4)
    arrows = [ax.annotate("", xy=(0, 0), xytext=(0, 0), xycoords="data", textcoords="data",
                          zorder=4, annotation_clip=True,
                          arrowprops=dict(arrowstyle="-|>", lw=0.0, shrinkA=0, shrinkB=0,
                                          mutation_scale=16))
              for _ in range(n_branches)]
    return {"branches": br, "start": st, "end": en, "current": cur, "critical": crit,
            "arrows": arrows}


def plot_root_locus(locus, *, ax=None, zoom_ax=None, zoom="auto", zoom_fraction: float = 0.2,
                    current=None, current_names=None, value: float | None = None,
                    critical=None, grid: bool = True,
                    legend_loc: str | None = None, text_loc: str | None = None,
                    inset_bounds=(0.15, 0.56, 0.33, 0.4)) -> LocusPlot:
    """Root locus of a parameter sweep (Figs. 5.7, 5.11, 5.12).

    Parameters
    ----------
    locus : Locus
        From :func:`flightdyn.loci.sweep`: ``.eigenvalues`` (N, n) tracked columns
        [1/s], ``.mode_names`` (N, n), ``.values`` (N,), ``.parameter``.
    ax : Axes, optional
        Main view; by default a new figure with the main view and a zoom side by side.
    zoom_ax : Axes, optional
        Where to draw the zoom on the slow roots; by default an inset of ``ax``
        (when ``ax`` is given) or the right-hand axes of the new figure.
    zoom : 'auto', False or ((x0, x1), (y0, y1))
        'auto' frames the roots smaller than ``zoom_fraction`` of the largest.
    current : array_like of complex, optional
        Roots at the current value (updatable marker).
    current_names : sequence of str, optional
        Their mode names (marker colours).
    value : float, optional
        The current parameter value (text).
    critical : sequence, optional
        Critical values: (eigenvalues, label) pairs or objects with ``.eigenvalues``.
    grid : bool
        Constant-zeta rays and constant-wn arcs.
    legend_loc : str, optional
        Legend location in ``ax``, or 'zoom' (lower right of a separate zoom axes,
        the default then).
    text_loc : str, optional
        Corner of the current-value text ('upper left', 'lower right', ...).
    inset_bounds : (x, y, w, h)
        Position of an inset zoom in axes fractions (default upper left, leaving room
        for its tick labels inside the main view).

    Returns
    -------
    LocusPlot
        ``.update(eigenvalues, names, value)`` moves the current marker;
        ``.set_locus(locus)`` swaps the branches; ``.set_critical(...)``.
    """
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(11.0, 4.6))
        if zoom is False:
            ax = fig.add_subplot()
        else:
            ax, zoom_ax = fig.subplots(1, 2, width_ratios=[1.4, 1.0])
    if zoom is not False and zoom_ax is None:
        zoom_ax = ax.inset_axes(list(inset_bounds))
        # a white backdrop under the inset and its tick labels: they are not drawn over
        # the main view's branches and grid (issue 12)
        bx, by, bw, bh = inset_bounds
        ax.add_patch(Rectangle((max(bx - 0.09, 0.0), max(by - 0.1, 0.0)), bw + 0.1, bh + 0.11,
                               transform=ax.transAxes, fc="white", ec="none", alpha=0.9,
                               zorder=4.6))
    separate_zoom = zoom_ax is not None and zoom_ax.get_subplotspec() is not None
    if legend_loc is None:
        legend_loc = "zoom" if separate_zoom else "lower left"
    if text_loc is None:
        text_loc = "upper left" if separate_zoom or zoom_ax is None else "lower right"
    n_branches = _locus_arrays(locus)[0].shape[1]
    layer = _locus_layer(ax, n_branches)
    arrows = layer["arrows"]
    grids = [SPlaneGrid(ax)] if grid else []
    zoom_parts, zoom_box = {}, None
    if zoom_ax is not None:
        zoom_parts = _locus_layer(zoom_ax, n_branches)
        if grid:
            grids.append(SPlaneGrid(zoom_ax, labels="zeta"))
        if separate_zoom:
            zoom_ax.set_title("zoom near the origin", fontsize=9)
        zoom_ax.tick_params(labelsize=7 if separate_zoom else 6)
        if not separate_zoom:
            zoom_ax.locator_params(nbins=4)
        zoom_box = Rectangle((0, 0), 0, 0, fill=False, ec="#555555", lw=0.8, ls="--",
                             zorder=1)
        ax.add_patch(zoom_box)
    if not grid:
        class _NoGrid:
            def set_view(self, *a):
                pass
        grids = [_NoGrid(), _NoGrid()]
    tx, ty, ha, va = {"upper left": (0.01, 0.99, "left", "top"),
                      "upper right": (0.99, 0.99, "right", "top"),
                      "lower right": (0.99, 0.01, "right", "bottom"),
                      "lower left": (0.01, 0.01, "left", "bottom")}[text_loc]
    value_text = ax.text(tx, ty, "", transform=ax.transAxes, ha=ha, va=va,
                         bbox=dict(fc="white", ec="none", alpha=0.8, pad=1.5),
                         fontsize=9, zorder=6)
    ax.set_xlabel(r"Re($\lambda$) [1/s]")
    ax.set_ylabel(r"Im($\lambda$) [1/s]")
    ax.locator_params(axis="x", nbins=5)
    if zoom_ax is not None and zoom_ax.get_subplotspec() is not None:
        zoom_ax.set_xlabel(r"Re($\lambda$) [1/s]")
    labels = []
    for k in range(_N_CRITICAL_LABELS):
        for a in [ax] + ([zoom_ax] if zoom_ax is not None else []):
            # alternately above right and below left of the diamond: two close critical
            # values read "2 3", not "23"
            off = (4, 4) if k % 2 == 0 else (-10, -12)
            labels.append(a.annotate("", (0, 0), xytext=off, textcoords="offset points",
                                     fontsize=7, color="#333333", zorder=6,
                                     annotation_clip=True, visible=False))
    drawn = LocusPlot(
        ax.figure, ax, zoom_ax, layer["branches"], layer["start"], layer["end"], arrows,
        layer["current"], layer["critical"], labels, value_text, zoom_parts, grids, zoom_box,
        None, getattr(locus, "parameter", ""), zoom, zoom_fraction, owns, legend_loc,
        show_current=current is not None)
    drawn.set_locus(locus, critical)
    if current is not None:
        drawn.update(current, current_names, value)
    return drawn


from .plot_flightpath import (  # noqa: E402,F401  (flight paths, issue 16)
    GroundTrackPlot,
    ModeMotionPlot,
    RearViewPlot,
    VerticalPathPlot,
    animate_mode,
    mode_animation_html,
    plot_ground_track,
    plot_mode_motion,
    plot_rear_view,
    plot_vertical_path,
)
from .plot_frequency import BodePlot, PoleZeroPlot, plot_bode, plot_pole_zero  # noqa: E402,F401
from .plot_levels import (  # noqa: E402,F401  (flying qualities, issue 14)
    CapPlot,
    DesignMapPlot,
    LevelRegions,
    plot_cap,
    plot_design_map,
    plot_level_regions,
)
