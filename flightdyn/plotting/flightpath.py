"""Pictures of where the airplane goes: side view, ground track, view from behind, animation.

Draws :class:`flightdyn.flightpath.FlightPath` results (it computes no physics):

* :func:`plot_vertical_path` -- the flight path in the vertical plane, height against
  distance flown, with an exaggerated height scale (set as the axes' aspect ratio and
  stated on the height axis) and small side-view aircraft symbols at intervals at their
  pitch attitude;
* :func:`plot_ground_track` -- the path seen from above (cross-track scale exaggerated
  the same way, right of track downwards as seen from above) with planform symbols at
  their heading;
* :func:`plot_rear_view` -- the aircraft seen from behind at intervals along a time
  axis, rolled by its bank angle;
* :func:`plot_mode_motion` -- one figure with these views and the time histories, a
  moving aircraft symbol and a time cursor (``update(path, k=k)``), which is what the
  animation (:func:`animate_mode`, :func:`mode_animation_html`) and the mode-shape
  explorer move.

Symbols are drawn in data coordinates: with a height (or cross-track) exaggeration E the
axes' aspect is E (one foot of height is drawn E times as long as one foot of distance),
and a symbol's nose points along the data direction (1, tan theta) (or (1, tan psi)),
so that it is tangent-consistent with the exaggerated path -- the angle between the
nose and the path is the angle of attack (or sideslip), exaggerated alike. On the
screen the symbol is undistorted; its drawn angle is arctan(E tan theta). The view
from behind is not exaggerated: its symbols are rolled by phi itself.

Every plot function takes ``ax=None`` (or ``fig=None``): given, it draws there; else on
a new Figure with an Agg canvas (never pyplot's). It returns an object holding the
artists with the plot protocol of :class:`~flightdyn.plotting.base.Drawn`:
``update(path, ...)`` (same artists, new data), ``artists`` and ``animated`` (the
artists that change with a time step). Importing this module changes no global state.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.patches import Polygon
from matplotlib.transforms import Affine2D, ScaledTranslation

from ..errors import InputError
from ..flightpath import FlightPath
from .base import Drawn, new_figure, nice_step, state_color

__all__ = [
    "SIDE_VIEW", "TOP_VIEW", "REAR_VIEW",
    "VerticalPathPlot", "GroundTrackPlot", "RearViewPlot", "ModeMotionPlot",
    "plot_vertical_path", "plot_ground_track", "plot_rear_view", "plot_mode_motion",
    "nice_exaggeration", "animate_mode", "mode_animation_html", "TRACE_STYLES",
]

#: Side-view outline [-]: (forward, up), nose at (0.5, 0), length 1.
SIDE_VIEW = np.array([
    (0.50, 0.00), (0.44, 0.035), (0.30, 0.05), (-0.30, 0.05), (-0.44, 0.22),
    (-0.50, 0.22), (-0.47, 0.03), (-0.50, -0.01), (-0.30, -0.04), (0.40, -0.04),
])
#: Planform outline [-]: (forward, right), nose at (0.5, 0), span 0.9, length 1.
_HALF_TOP = [(0.50, 0.00), (0.42, 0.04), (0.12, 0.04), (-0.12, 0.45), (-0.20, 0.45),
             (-0.05, 0.04), (-0.36, 0.04), (-0.45, 0.17), (-0.50, 0.17), (-0.48, 0.0)]
TOP_VIEW = np.array(_HALF_TOP + [(f, -r) for f, r in reversed(_HALF_TOP[1:-1])])
#: Rear-view outline [-]: (right, up), wing span 1 along the first axis, fin upwards.
_HALF_REAR = [(0.0, 0.30), (0.015, 0.30), (0.02, 0.06), (0.05, 0.03), (0.50, 0.01),
              (0.50, -0.01), (0.05, -0.02), (0.03, -0.05), (0.0, -0.06)]
REAR_VIEW = np.array(_HALF_REAR + [(-r, u) for r, u in reversed(_HALF_REAR[1:-1])])

_PATH_COLOR = "#1f77b4"
_SYMBOL_COLOR = "#555555"
_MARKER_COLOR = "#d62728"
#: Line style of each time history, beside its colour (the states' own, STATE_COLORS):
#: the four lines of one view differ in both
TRACE_STYLES = {"u/u0": "-", "alpha": "--", "theta": "-.", "gamma": ":",
                "beta": "-", "phi": "--", "psi": "-.", "chi": ":"}
_TRACE_LABELS = {"u/u0": r"$u/u_0$ [-]", "alpha": r"$\alpha$ [rad]", "theta": r"$\theta$ [rad]",
                 "gamma": r"$\gamma$ [rad]", "beta": r"$\beta$ [rad]", "phi": r"$\phi$ [rad]",
                 "psi": r"$\psi$ [rad]", "chi": r"$\chi$ [rad]"}


def _check_path(fp, name: str = "fp") -> FlightPath:
    if not isinstance(fp, FlightPath):
        raise InputError(f"{name}: expected a FlightPath from fd.flight_path, "
                         f"got {type(fp).__name__}")
    return fp


def nice_exaggeration(length, offset, fill: float = 0.2) -> float:
    """A round scale factor E (1, 2, 5 x 10^k, >= 1) for offsets drawn against a length.

    The largest round E with E * ptp(offset) <= fill * ptp(length): an offset that is
    small against the distance flown is drawn, at aspect E, at most ``fill`` as tall
    as the distance is wide (so it fits a wide axes without widening its distance
    range); 1 if the offsets are already that large (or zero).
    """
    span = float(np.ptp(np.asarray(length, dtype=float)))
    off = float(np.ptp(np.asarray(offset, dtype=float)))
    if not (np.isfinite(span) and np.isfinite(off)) or off <= 0 or span <= 0:
        return 1.0
    need = fill * span / off
    return 1.0 if need <= 1.0 else nice_step(need)


def _exaggeration(value, length, offset) -> float:
    if value is None:
        return nice_exaggeration(length, offset)
    try:
        e = float(value)
    except (TypeError, ValueError):
        raise InputError(f"exaggeration: expected a positive number, got {value!r}") from None
    if not np.isfinite(e) or e <= 0:
        raise InputError(f"exaggeration: expected a positive number, got {value!r}")
    return e


def _symbol_xy(outline: np.ndarray, x: float, y: float, angle: float, size: float,
               aspect: float) -> np.ndarray:
    """Outline placed at (x, y) in data units of an axes with aspect ``aspect``.

    The nose direction in data coordinates is (1, tan(angle)) (the data angle is
    ``angle``); on the screen the outline is undistorted, ``size`` data-x units long.
    """
    a = math.atan(aspect * math.tan(angle))  # drawn angle on the screen
    c, s = math.cos(a), math.sin(a)
    f, u = outline[:, 0] * size, outline[:, 1] * size
    X = f * c - u * s
    Y = f * s + u * c
    return np.column_stack([x + X, y + Y / aspect])  # screen units -> data units


def _sample_indices(n_points: int, symbols: int) -> np.ndarray:
    if symbols <= 0 or n_points == 0:
        return np.zeros(0, dtype=int)
    return np.unique(np.linspace(0, n_points - 1, symbols).round().astype(int))


def _check_symbols(symbols) -> int:
    if isinstance(symbols, bool) or not isinstance(symbols, (int, np.integer)) or symbols < 0:
        raise InputError(f"symbols: expected a whole number >= 0, got {symbols!r}")
    return int(symbols)


class _SymbolsPlot(Drawn):
    """A view with aircraft symbols at ``symbols`` samples of ``fp`` and an optional moving
    ``marker`` (what the path views and the view from behind share)."""

    fp: FlightPath
    symbols: int
    marker: Polygon | None

    @property
    def animated(self) -> list:
        return [self.marker] if self.marker is not None else []

    @property
    def sample_indices(self) -> np.ndarray:
        """Indices into ``fp.t`` of the times where symbols are drawn."""
        return _sample_indices(self.fp.t.size, self.symbols)


class _PathPlot(_SymbolsPlot):
    """A path in a plane (along-track distance against an offset) with symbols."""

    outline: np.ndarray
    axis: str
    offset_name: str
    angle_name: str
    invert: bool = False

    def __init__(self, ax, fp, exaggeration, symbols, size, marker, owns):
        self.figure, self.ax, self.owns_figure = ax.figure, ax, owns
        self.symbols = _check_symbols(symbols)
        self.size_fraction = float(size)
        self._fixed_e = exaggeration
        (self.line,) = ax.plot([], [], color=_PATH_COLOR, lw=1.5, zorder=2)
        self.reference = ax.axhline(0.0, color="#999999", lw=0.8, ls="--", zorder=1)
        self.symbol_patches: list[Polygon] = []
        self.marker = None
        if marker:
            self.marker = Polygon(np.zeros((3, 2)), closed=True, fc=_MARKER_COLOR,
                                  ec="black", lw=0.6, zorder=5)
            ax.add_patch(self.marker)
        ax.ticklabel_format(axis="both", style="plain", useOffset=False)
        ax.margins(0.03, 0.15)
        ax.set_xlabel("distance flown [ft]")
        if self.invert:
            ax.invert_yaxis()
        self.fp = None
        self.update(fp, exaggeration=exaggeration)

    # the data of one path
    def _offset(self, fp) -> np.ndarray:
        return getattr(fp, self.offset_name)

    def _angle(self, fp) -> np.ndarray:
        return getattr(fp, self.angle_name)

    @property
    def artists(self) -> list:
        return [self.line, *self.symbol_patches, *self.animated]

    def update(self, fp=None, *, exaggeration=None, k: int | None = None):
        """Draw a new path (or the same one at a new exaggeration) on the same artists,
        with the marker at sample ``k`` (default 0). Given the path it shows at the same
        exaggeration, only the marker moves (blit-cheap)."""
        fp = self.fp if fp is None else _check_path(fp)
        if fp is self.fp and (exaggeration is None or exaggeration == self._fixed_e):
            self._set_time(0 if k is None else k)
            return self
        if fp.axis != self.axis:
            raise InputError(f"fp: this view shows a {self.axis} path, got a {fp.axis} one")
        if exaggeration is None:
            exaggeration = self._fixed_e
        else:
            self._fixed_e = exaggeration
        along, off = fp.along, self._offset(fp)
        self.exaggeration = _exaggeration(exaggeration, along, off)
        self.fp = fp
        E, ax = self.exaggeration, self.ax
        self.line.set_data(along, off)
        lo, hi = float(np.min(along)), float(np.max(along))
        span = max(hi - lo, 1.0)
        self.size = self.size_fraction * span
        idx = self.sample_indices
        while len(self.symbol_patches) < idx.size:
            p = Polygon(np.zeros((3, 2)), closed=True, fc=_SYMBOL_COLOR, ec="none",
                        alpha=0.8, zorder=3)
            ax.add_patch(p)
            self.symbol_patches.append(p)
        for p in self.symbol_patches[idx.size:]:
            p.set_visible(False)
        angle = self._angle(fp)
        for p, k in zip(self.symbol_patches, idx):
            p.set_xy(_symbol_xy(self.outline, along[k], off[k], angle[k], self.size, E))
            p.set_visible(True)
        if self.marker is not None:
            self._set_time(0)  # on this path before the limits are taken
        # limits from the visible data (path, symbols, marker) with margins; the aspect E
        # then widens one of them to fill the axes (adjustable='datalim')
        ax.relim(visible_only=True)
        ax.autoscale_view()
        ax.set_aspect(E, adjustable="datalim")
        ax.set_ylabel(self._ylabel(E))
        if k is not None:
            self._set_time(k)
        return self

    def _set_time(self, k: int):
        """Move the marker symbol to sample k of the path."""
        if self.marker is None:
            return self
        fp = self.fp
        k = int(np.clip(k, 0, fp.t.size - 1))
        self.marker.set_xy(_symbol_xy(self.outline, fp.along[k], self._offset(fp)[k],
                                      self._angle(fp)[k], self.size, self.exaggeration))
        return self

    def symbol_angle(self, i: int) -> float:
        """Data-coordinate angle [rad] of symbol i's nose (tail-to-nose direction)."""
        return _nose_angle(self.symbol_patches[i].get_xy()[:len(self.outline)], self.outline)


def _nose_angle(xy: np.ndarray, outline: np.ndarray) -> float:
    """Angle of the forward axis of a placed outline, in the coordinates of ``xy``.

    The placement is affine, xy = outline M + b; the forward unit vector (1, 0) maps
    to the first row of M (found by least squares from the vertices).
    """
    X = np.column_stack([outline, np.ones(len(outline))])
    coef, *_ = np.linalg.lstsq(X, np.asarray(xy, dtype=float), rcond=None)
    return math.atan2(coef[0, 1], coef[0, 0])


class VerticalPathPlot(_PathPlot):
    """Side view: height h [ft] against distance flown [ft], symbols at pitch attitude.

    Attributes: ``figure``, ``ax``, ``line`` (the path), ``symbol_patches`` (Polygons at
    ``sample_indices``), ``marker`` (the moving symbol or None), ``reference`` (the
    undisturbed path h = 0), ``exaggeration`` E (the axes' aspect), ``fp``.
    """

    outline = SIDE_VIEW
    axis = "longitudinal"
    offset_name = "h"
    angle_name = "theta"

    @staticmethod
    def _ylabel(E: float) -> str:
        return f"height h [ft]\n(height scale \u00d7{E:g})"


class GroundTrackPlot(_PathPlot):
    """Top view: cross-track y [ft] (right of track, drawn downwards) against distance.

    Planform symbols at their heading psi. Attributes as :class:`VerticalPathPlot`.
    """

    outline = TOP_VIEW
    axis = "lateral"
    offset_name = "y"
    angle_name = "psi"
    invert = True

    @staticmethod
    def _ylabel(E: float) -> str:
        return f"y, right of track [ft]\n(cross-track scale \u00d7{E:g})"


def _axes(ax, figsize):
    if ax is None:
        fig = new_figure(figsize)
        return fig.add_subplot(), True
    return ax, False


def _plot_path(cls, fp, ax, exaggeration, symbols, size, marker, wrong_axis: str):
    """What plot_vertical_path and plot_ground_track share: a ``cls`` of ``fp``
    (whose axis must be ``cls.axis``, else InputError 'fp: <wrong_axis>')."""
    fp = _check_path(fp)
    if fp.axis != cls.axis:
        raise InputError(f"fp: {wrong_axis}")
    ax, owns = _axes(ax, (8.0, 3.2))
    return cls(ax, fp, exaggeration, symbols, size, marker, owns)


def plot_vertical_path(fp, *, ax=None, exaggeration=None, symbols: int = 9,
                       size: float = 0.07, marker: bool = False) -> VerticalPathPlot:
    """The flight path in the vertical plane (side view), with aircraft symbols.

    Parameters
    ----------
    fp : FlightPath
        A longitudinal path from ``fd.flight_path(lon, ...)``.
    ax : matplotlib Axes, optional
    exaggeration : float, optional
        Height scale factor E (the axes' aspect: 1 ft of height drawn E times as long as
        1 ft of distance); stated on the height axis. Default: a round value that makes
        the height range at most a fifth of the distance (:func:`nice_exaggeration`,
        ``fill`` = 0.2).
    symbols : int
        Number of side-view symbols, at equally spaced samples (0 for none). Each
        points along (1, tan theta) in data coordinates: at the pitch attitude,
        exaggerated like the path.
    size : float
        Symbol length as a fraction of the distance flown.
    marker : bool
        Add a highlighted symbol that ``update(path, k=k)`` moves.

    Returns
    -------
    VerticalPathPlot
    """
    return _plot_path(VerticalPathPlot, fp, ax, exaggeration, symbols, size, marker,
                      "a lateral path has no height change to first order; "
                      "use plot_ground_track / plot_rear_view")


def plot_ground_track(fp, *, ax=None, exaggeration=None, symbols: int = 9,
                      size: float = 0.07, marker: bool = False) -> GroundTrackPlot:
    """The ground track seen from above, with planform symbols at their heading.

    The flight direction is to the right and starboard (y > 0) downwards, as seen
    from above. Parameters as :func:`plot_vertical_path` (the exaggeration applies to
    the cross-track offset y; each symbol points along (1, tan psi) in data
    coordinates).

    Returns
    -------
    GroundTrackPlot
    """
    return _plot_path(GroundTrackPlot, fp, ax, exaggeration, symbols, size, marker,
                      "a longitudinal path has no cross-track motion to first order; "
                      "use plot_vertical_path")


class RearViewPlot(_SymbolsPlot):
    """The aircraft seen from behind at intervals along a time axis, banked by phi.

    Each symbol is drawn in display space (so it is undistorted whatever the axes'
    scales) at (t_k, 0), rolled clockwise by phi_k x ``angle_scale`` (right wing down
    for phi > 0). Attributes: ``figure``, ``ax``, ``symbol_patches``, ``marker``,
    ``fp``, ``angle_scale``.
    """

    outline = REAR_VIEW

    def __init__(self, ax, fp, symbols, size_in, angle_scale, marker, owns):
        self.figure, self.ax, self.owns_figure = ax.figure, ax, owns
        self.symbols = _check_symbols(symbols)
        self.size_in = float(size_in)
        self.angle_scale = float(angle_scale)
        self.symbol_patches: list[Polygon] = []
        self.horizon = ax.axhline(0.0, color="#999999", lw=0.8, ls="--", zorder=1)
        self.marker = None
        if marker:
            self.marker = Polygon(self.outline, closed=True, fc=_MARKER_COLOR, ec="black",
                                  lw=0.6, zorder=5)
            ax.add_patch(self.marker)
        ax.set_xlabel("time [s]")
        ax.set_yticks([])
        ax.set_ylim(-1.0, 1.0)
        ax.set_ylabel("view from behind")
        self.fp = None
        self.update(fp)

    def _transform(self, t: float, phi: float):
        # inches -> display pixels -> translated to the data point (t, 0)
        rot = Affine2D().scale(self.size_in).rotate(-self.angle_scale * phi)  # clockwise
        return rot + self.figure.dpi_scale_trans + ScaledTranslation(t, 0.0, self.ax.transData)

    @property
    def artists(self) -> list:
        return [*self.symbol_patches, *self.animated]

    def update(self, fp=None, *, k: int | None = None):
        """A new path's bank angles on the same symbols, the marker at sample ``k``
        (default 0); given the path it shows, only the marker moves."""
        fp = self.fp if fp is None else _check_path(fp)
        if fp is self.fp:
            self._set_time(0 if k is None else k)
            return self
        self.fp = fp
        idx = self.sample_indices
        while len(self.symbol_patches) < idx.size:
            p = Polygon(self.outline, closed=True, fc=_SYMBOL_COLOR, ec="none", alpha=0.8,
                        zorder=3)
            self.ax.add_patch(p)
            self.symbol_patches.append(p)
        for p in self.symbol_patches[idx.size:]:
            p.set_visible(False)
        for p, k in zip(self.symbol_patches, idx):
            p.set_transform(self._transform(fp.t[k], fp.phi[k]))
            p.set_visible(True)
        t0, t1 = float(fp.t[0]), float(fp.t[-1])
        pad = 0.06 * max(t1 - t0, 1e-9)
        self.ax.set_xlim(t0 - pad, t1 + pad)
        if self.marker is not None:
            self._set_time(0 if k is None else k)
        return self

    def _set_time(self, k: int):
        if self.marker is None:
            return self
        k = int(np.clip(k, 0, self.fp.t.size - 1))
        self.marker.set_transform(self._transform(self.fp.t[k], self.fp.phi[k]))
        return self

    def symbol_angle(self, i: int) -> float:
        """Angle [rad] of symbol i's wing (left to right tip) on the screen."""
        return _wing_angle(self.symbol_patches[i])

    @staticmethod
    def symbol_angle_of(patch) -> float:
        """Screen angle [rad] of the wing of any rear-view symbol (e.g. ``marker``)."""
        return _wing_angle(patch)


def _wing_angle(patch) -> float:
    """Screen angle [rad] of the wing axis (left to right) of a rear-view symbol."""
    (x0, y0), (x1, y1) = patch.get_transform().transform([(0.0, 0.0), (1.0, 0.0)])
    return math.atan2(y1 - y0, x1 - x0)


def plot_rear_view(fp, *, ax=None, symbols: int = 9, size: float = 0.6,
                   angle_scale: float = 1.0, marker: bool = False) -> RearViewPlot:
    """The aircraft seen from behind at equally spaced times, rolled by its bank angle.

    Parameters
    ----------
    fp : FlightPath
        A lateral path.
    ax : matplotlib Axes, optional
    symbols : int
        Number of symbols (0 for none).
    size : float
        Wing span of a symbol [in].
    angle_scale : float
        Factor on the drawn bank angle (1: true bank).
    marker : bool
        Add a highlighted symbol that ``update(path, k=k)`` moves.
    """
    fp = _check_path(fp)
    if fp.axis != "lateral":
        raise InputError("fp: a longitudinal path has no bank; use plot_vertical_path")
    scale = float(angle_scale)
    if not np.isfinite(scale) or scale <= 0:
        raise InputError(f"angle_scale: expected a positive number, got {angle_scale!r}")
    ax, owns = _axes(ax, (8.0, 1.8))
    return RearViewPlot(ax, fp, symbols, size, scale, marker, owns)


# -- the combined figure and the animation ----------------------------------------------

def _traces(fp: FlightPath) -> dict[str, np.ndarray]:
    if fp.axis == "longitudinal":
        return {"u/u0": fp.u / fp.u0, "alpha": fp.alpha, "theta": fp.theta, "gamma": fp.gamma}
    return {"beta": fp.beta, "phi": fp.phi, "psi": fp.psi, "chi": fp.chi}


class ModeMotionPlot(Drawn):
    """Path view(s) with a moving aircraft symbol, and time histories with a cursor.

    Longitudinal: side view over the time histories of u/u0, alpha, theta, gamma.
    Lateral: ground track, view from behind, and beta, phi, psi, chi.
    ``update(fp, k=k)`` with the path it shows moves the symbols and the cursor to sample
    k (blit-cheap: only ``animated`` changes); with another path (or
    ``exaggeration=``) it redraws the path on the same artists.

    Attributes: ``figure``, ``views`` (the path plots), ``history_ax``, ``history_lines``
    {name: Line2D}, ``cursor`` (Line2D), ``time_text``, ``k`` (current sample).
    """

    def __init__(self, fig, fp, exaggeration, symbols, owns, margins=None):
        self.figure, self.owns_figure = fig, owns
        lateral = fp.axis == "lateral"
        kw = dict(margins or {})
        if lateral:
            gs = fig.add_gridspec(3, 1, height_ratios=[2.2, 1.0, 1.6], **kw)
            ax_top = fig.add_subplot(gs[0])
            ax_rear = fig.add_subplot(gs[1])
            self.history_ax = fig.add_subplot(gs[2])
            self.views = [plot_ground_track(fp, ax=ax_top, exaggeration=exaggeration,
                                            symbols=symbols, marker=True),
                          plot_rear_view(fp, ax=ax_rear, symbols=symbols, marker=True)]
        else:
            gs = fig.add_gridspec(2, 1, height_ratios=[2.0, 1.6], **kw)
            ax_side = fig.add_subplot(gs[0])
            self.history_ax = fig.add_subplot(gs[1])
            self.views = [plot_vertical_path(fp, ax=ax_side, exaggeration=exaggeration,
                                             symbols=symbols, marker=True)]
        ax = self.history_ax
        self.history_lines = {}
        for name, values in _traces(fp).items():
            (line,) = ax.plot(fp.t, values, color=state_color(name), ls=TRACE_STYLES[name],
                              lw=1.2, label=_TRACE_LABELS[name])
            self.history_lines[name] = line
        self.cursor = ax.axvline(fp.t[0], color="black", lw=1.0, zorder=5)
        self.time_text = ax.text(0.99, 0.96, "", transform=ax.transAxes, ha="right",
                                 va="top", fontsize=9)
        ax.axhline(0.0, color="#999999", lw=0.6)
        ax.set_xlabel("time [s]")
        ax.legend(loc="upper left", fontsize=8, ncols=4, frameon=False)
        self.fp = fp
        self.k = 0
        self._limits()
        self._set_time(0)

    @property
    def animated(self) -> list:
        out = [self.cursor, self.time_text]
        for v in self.views:
            out += v.animated
        return out

    @property
    def artists(self) -> list:
        out = [*self.history_lines.values(), self.cursor, self.time_text]
        for v in self.views:
            out += v.artists
        return out

    @property
    def exaggeration(self) -> float:
        """The path view's exaggeration E (ground track for a lateral path)."""
        return self.views[0].exaggeration

    def _limits(self):
        fp, ax = self.fp, self.history_ax
        ax.set_xlim(float(fp.t[0]), float(fp.t[-1]))
        vals = np.concatenate([v for v in _traces(fp).values()])
        lo, hi = min(float(vals.min()), 0.0), max(float(vals.max()), 0.0)
        pad = 0.15 * max(hi - lo, 1e-12)
        ax.set_ylim(lo - pad, hi + 2 * pad)

    def _set_time(self, k: int):
        """Move the aircraft symbols and the cursor to sample k of the path."""
        fp = self.fp
        k = int(np.clip(k, 0, fp.t.size - 1))
        self.k = k
        for v in self.views:
            v._set_time(k)
        self.cursor.set_xdata([fp.t[k], fp.t[k]])
        self.time_text.set_text(f"t = {fp.t[k]:.1f} s")
        return self

    def update(self, fp=None, *, exaggeration=None, k: int | None = None):
        """A new path (same axis) and/or exaggeration, on the same artists, at sample
        ``k`` (default: the current one); given the path it shows at the same
        exaggeration, only the symbols and the cursor move (blit-cheap)."""
        fp = self.fp if fp is None else _check_path(fp)
        if fp is self.fp and (exaggeration is None or exaggeration == self.views[0]._fixed_e):
            self._set_time(self.k if k is None else k)
            return self
        if fp.axis != self.fp.axis:
            raise InputError(f"fp: this figure shows a {self.fp.axis} path, got a "
                             f"{fp.axis} one; make a new plot")
        for v in self.views:
            if isinstance(v, _PathPlot):
                v.update(fp, exaggeration=exaggeration)
            else:
                v.update(fp)
        self.fp = fp
        for name, values in _traces(fp).items():
            self.history_lines[name].set_data(fp.t, values)
        self._limits()
        self._set_time(min(self.k if k is None else k, fp.t.size - 1))
        return self


def plot_mode_motion(fp, *, fig=None, exaggeration=None, symbols: int = 7,
                     figsize=None, margins=None) -> ModeMotionPlot:
    """The motion of a flight path: path view(s) with a moving symbol, time histories.

    Parameters
    ----------
    fp : FlightPath
    fig : matplotlib Figure, optional
        An empty figure to draw in (else a new one with an Agg canvas).
    exaggeration : float, optional
        Exaggeration of the height (side view) or cross-track offset (ground track);
        default from :func:`nice_exaggeration`.
    symbols : int
        Static symbols per view.
    figsize : (float, float), optional
        Size [in] of a new figure.
    margins : dict, optional
        Fixed subplot margins (``left``, ``right``, ``bottom``, ``top``, ``hspace``:
        fractions of the figure) for a figure without a layout engine.

    Returns
    -------
    ModeMotionPlot
    """
    fp = _check_path(fp)
    owns = fig is None
    if owns:
        fig = new_figure(figsize or ((9.0, 6.4) if fp.axis == "lateral" else (9.0, 5.0)))
    return ModeMotionPlot(fig, fp, exaggeration, symbols, owns, margins)


def animate_mode(fp, *, frames: int = 40, interval: float = 100.0, exaggeration=None,
                 figsize=None, dpi: float = 72.0) -> FuncAnimation:
    """A matplotlib animation of a flight path's motion (a mode's, or any).

    ``fd.plotting.animate_mode(fd.flight_path(lon.scaled(), "phugoid", amplitude=0.1))``
    (the mode's own span by default) or ``fd.plotting.animate_mode(fd.flight_path(lat,
    x0, t))``.

    Parameters
    ----------
    fp : FlightPath
        From :func:`flightdyn.flight_path` (the plot computes no physics).
    frames : int
        Number of animation frames (samples of the path, equally spaced).
    interval : float
        Delay between frames [ms].
    exaggeration : float, optional
        Height / cross-track exaggeration of the path view.
    figsize : (float, float), optional
    dpi : float
        Resolution of the frames [dots per inch] (72: about 75 kB a lateral frame as PNG).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure (``anim.plot.figure``) is not a pyplot figure. Also set:
        ``anim.plot`` (the :class:`ModeMotionPlot`), ``anim.samples`` (frame i shows
        sample ``samples[i]`` of the path), ``anim.show_frame(i)`` (the frame
        function). Show it with ``anim.to_jshtml()`` (:func:`mode_animation_html`).
    """
    fp = _check_path(fp)
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 1:
        raise InputError(f"frames: expected a whole number >= 1, got {frames!r}")
    dpi = float(dpi)
    if not np.isfinite(dpi) or dpi <= 0:
        raise InputError(f"dpi: expected a positive number, got {dpi!r}")
    plot = plot_mode_motion(fp, exaggeration=exaggeration, figsize=figsize)
    plot.figure.set_dpi(dpi)
    samples = _sample_indices(fp.t.size, int(frames))

    def step(i):
        plot.update(fp, k=int(samples[i]))
        return plot.animated

    anim = FuncAnimation(plot.figure, step, frames=samples.size, interval=float(interval),
                         blit=False, repeat=True)
    anim.plot = plot  # the ModeMotionPlot
    anim.samples = samples  # frame i shows sample samples[i] of the path
    anim.show_frame = step  # the frame function: show frame i
    return anim


def mode_animation_html(fp, **kwargs) -> str:
    """A self-contained HTML/JavaScript animation for slides: ``animate_mode(...).to_jshtml()``.

    Same arguments as :func:`animate_mode`. In a notebook: ``IPython.display.HTML(
    fd.plotting.mode_animation_html(fd.flight_path(lat.scaled(), "dutch roll", amplitude=0.1)))``;
    or write the string to an ``.html`` file.
    """
    return animate_mode(fp, **kwargs).to_jshtml()
