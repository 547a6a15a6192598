"""The s-plane: grid, roots, phasor diagrams, root loci (Figs. 5.5, 5.7, 5.10-5.12).

Plot functions take ``ax`` (or make a new Figure) and return a plot object with the plot
protocol (:class:`~flightdyn.plotting.base.Drawn`): ``update(result)`` changes the same
artists in place. Re-exported by
:mod:`flightdyn.plotting`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, Rectangle
from matplotlib.transforms import ScaledTranslation

from ..loci import branch_names, locus_view
from .base import (
    GRID_COLOR,
    STATE_LABELS,
    UNSTABLE_COLOR,
    Drawn,
    as_complex,
    as_xy,
    mode_color,
    mode_linestyle,
    new_figure,
    nice_ceil,
    nice_step,
    parameter_label,
    state_color,
)

__all__ = ["SPlaneGrid", "RootsPlot", "PhasorPlot", "LocusPlot", "plot_roots", "plot_phasor",
           "plot_root_locus"]

_ZETA_GRID = (0.1, 0.2, 0.4, 0.6, 0.8, 0.95)
_ZETA_LABEL_PX = (22.0, 11.0)  # [px] room of one zeta label ("0.95" at 7 pt)
_N_CIRCLES = 6
_N_CRITICAL_LABELS = 8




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
        kw = dict(color=GRID_COLOR, lw=0.6, ls=":", zorder=0.5)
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
        step = nice_step(max(corners) / _N_CIRCLES) if corners else 1.0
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




@dataclass(eq=False, repr=False)
class RootsPlot(Drawn):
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

    @property
    def artists(self) -> list:
        return [self.points, self.label, *(self.grid.lines if self.grid is not None else ())]

    def update(self, eigenvalues, *, names=None, label: str | None = None) -> None:
        """Move the points to the roots ``eigenvalues`` [1/s]; rescale (in 1-2-2.5-5
        steps) only when they leave the view."""
        xy = as_xy(eigenvalues)
        self.points.set_offsets(xy)
        if names is not None:
            self.points.set_facecolors([mode_color(n) for n in names])
        if label is not None:
            self.label.set_text(label)
            self.label.set_color(UNSTABLE_COLOR if "unstable" in label else "#222222")
        if len(xy):
            r = max(float(np.max(-xy[:, 0])) / 1.6, float(np.max(xy[:, 0])) / 0.4,
                    float(np.max(np.abs(xy[:, 1]))), 1e-6)
        else:
            r = 1.0
        if r > 0.92 * self.extent or r < 0.2 * self.extent:
            self._set_extent(nice_ceil(r / 0.8))

    def _set_extent(self, R: float) -> None:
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
        ``.update(eigenvalues, names=..., label=...)`` moves the same points.
    """
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(4.5, 4.0))
        ax = fig.add_subplot()
    z = as_complex(eigenvalues)
    colors = [mode_color(n) for n in names] if names is not None else "#1f77b4"
    pts = ax.scatter(z.real, z.imag, s=60, marker="X", c=colors, edgecolors="k",
                     linewidths=0.6, zorder=4)
    ax.set_xlabel(r"Re($\lambda$) [1/s]")
    ax.set_ylabel(r"Im($\lambda$) [rad/s]")
    if title:
        ax.set_title(title, fontsize=10)
    text = ax.text(0.03, 0.96, label, transform=ax.transAxes, ha="left", va="top",
                   fontsize=10, zorder=5, bbox=dict(fc="white", ec="none", alpha=0.85, pad=2))
    ax.set_aspect("equal", adjustable="box")
    s_grid = SPlaneGrid(ax) if grid else None
    drawn = RootsPlot(ax.figure, ax, pts, text, s_grid, owns, extent=0.0)
    drawn.update(z, names=names, label=label)
    return drawn


# -- phasor diagrams ----------------------------------------------------------------------

_SMALL_PHASOR = 0.03


@dataclass(eq=False, repr=False)
class PhasorPlot(Drawn):
    """An arrow per state in the complex plane, largest component 1 (Figs. 5.5, 5.10).

    Attributes
    ----------
    figure : Figure
    ax : Axes
    arrows : dict
        State -> FancyArrowPatch (from 0 to the component; its ``get_path()``, in data
        coordinates, ends at the tip).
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
        # not the title: it changes only with the mode's name (short period <-> third
        # oscillatory), and a changed axes title is a full redraw (BlitManager)
        return [*self.arrows.values(), *self.labels.values(), self.note]

    @property
    def artists(self) -> list:
        return [*self.animated, self.title, self.circle]

    def update(self, phasor, *, states=None, title: str | None = None) -> None:
        """Move the same arrows to a new Phasor (or complex values in the same states)."""
        values, states_new = _phasor_values(phasor, states or self.states)
        if tuple(states_new) != tuple(self.states):
            raise ValueError(f"states: expected {self.states}, got {tuple(states_new)}")
        peak = float(np.max(np.abs(values))) if values.size else 1.0
        values = values / peak if peak > 0 else values
        self.values = values
        small = []
        for s, v in zip(self.states, values):
            self.arrows[s].set_positions((0.0, 0.0), (v.real, v.imag))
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
        if title is not None:
            self.title.set_text(title)


def _phasor_values(phasor, states=None):
    if hasattr(phasor, "values") and hasattr(phasor, "states"):
        return np.asarray(phasor.values, dtype=complex), tuple(phasor.states)
    values = as_complex(phasor)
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
    (circle,) = ax.plot(np.cos(th), np.sin(th), color=GRID_COLOR, lw=0.8, ls="--", zorder=0.5)
    ax.axhline(0.0, color="#909090", lw=0.6, zorder=0.4)
    ax.axvline(0.0, color="#909090", lw=0.6, zorder=0.4)
    arrows, labels = {}, {}
    for s in states:
        c = state_color(s)
        # a patch, not an annotation (the same arrow): a third of the drawing time
        arrows[s] = ax.add_patch(FancyArrowPatch(
            (0.0, 0.0), (1.0, 0.0), arrowstyle="-|>", color=c, lw=1.8, shrinkA=0,
            shrinkB=0, mutation_scale=14, zorder=3))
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
    drawn.update(values, states=states)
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
    """Polylines of the branches, one per run of a mode name, their colours and line
    styles (:func:`~flightdyn.plotting.base.mode_linestyle`).

    Branch j is cut where its mode name changes: step k (from ``ev[k, j]`` to
    ``ev[k + 1, j]``) is coloured by ``names[k, j]``, and consecutive runs share their
    end point, so the branch is drawn unbroken. A few polylines instead of one segment
    per step: a slider that moves the locus (the lateral explorer) redraws 4-8 paths,
    not 800.
    """
    N, n = ev.shape
    if N < 2:
        return [], []
    lines, colors, styles = [], [], []
    for j in range(n):
        xy = np.column_stack([ev[:, j].real, ev[:, j].imag])
        step_names = names[:-1, j]
        cuts = [0, *(np.flatnonzero(step_names[1:] != step_names[:-1]) + 1), N - 1]
        for a, b in zip(cuts[:-1], cuts[1:]):
            lines.append(xy[a:b + 1])
            colors.append(mode_color(step_names[a]))
            styles.append(mode_linestyle(step_names[a]))
    return lines, colors, styles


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
    return locus_view(ev)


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
            pts = as_complex(pts)
            if pts.size == 1 and pts[0].imag != 0:
                pts = np.array([pts[0], pts[0].conjugate()])
        out.append((as_complex(pts), str(label)))
    return out


@dataclass(eq=False, repr=False)
class LocusPlot(Drawn):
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
        The branches as polylines, one per run of a mode name along a branch, coloured
        (and styled) by that name (:func:`_segments`).
    start, end : PathCollection
        Roots at the first and last parameter value.
    arrows : list of FancyArrowPatch
        One per branch: the direction of increasing parameter index.
    current : PathCollection
        The roots at the current value (:meth:`update`).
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
    locus: object = None
    _critical_shown: object = None
    _view_given: object = None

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
        """Branches, start/end, arrows and critical markers (what a new locus moves)."""
        out = [self.branches, self.start, self.end, self.critical, *self.arrows,
               *self.critical_labels]
        if self.zoom_parts:
            zp = self.zoom_parts
            out += [zp["branches"], zp["start"], zp["end"], zp["critical"], *zp["arrows"]]
        return out

    @property
    def artists(self) -> list:
        """Every artist ``update`` changes in place. Not the legend: another sweep's mode
        names make a new one (``legend``; matplotlib has no public way to change a
        legend's entries)."""
        out = [*self.data_artists, self.current, self.value_text]
        if self.zoom_parts:
            out.append(self.zoom_parts["current"])
        return out

    def update(self, locus, *, current=None, names=None, value: float | None = None,
               text: str | None = None, critical=None, view=None,
               rescale: bool | str = True) -> None:
        """Show ``locus`` on the same artists and mark the roots at the current value.

        Given the locus it shows, only the markers, the text and (if given) the critical
        values change; another locus replaces the branches (a new sweep or condition).

        Parameters
        ----------
        locus : Locus
            From :func:`flightdyn.loci.sweep` (``.eigenvalues`` (N, n) [1/s],
            ``.mode_names``, ``.values``, ``.parameter``).
        current : array_like of complex, optional
            Roots [1/s] at the current value (both members of each pair).
        names : sequence of str, optional
            Mode of each current root (marker colour).
        value : float, optional
            The current parameter value, shown as '<parameter> = <value>'.
        text : str, optional
            Replaces that text.
        critical : sequence, optional
            Critical values to mark: (eigenvalues, label) pairs or CriticalValue-like
            objects (numbered 1, 2, ... beside their diamonds).
        view : ((x0, x1), (y0, y1)), optional
            Main-view limits [1/s], applied when they differ from the last ones given.
        rescale : True, False or 'grow'
            For another locus: fit the limits (and the zoom) to its branches, keep them,
            or only enlarge the main view when the branches leave it.
        """
        if locus is not self.locus:
            self._set_branches(locus, critical, rescale)
        elif critical is not None and critical is not self._critical_shown:
            self._set_critical(critical)
        if view is not None and view != self._view_given:
            self._view_given = view
            self._set_view(*view)
        if current is not None:
            xy = as_xy(current)
            targets = [self.current] + ([self.zoom_parts["current"]] if self.zoom_parts else [])
            for sc in targets:
                sc.set_offsets(xy)
                if names is not None:
                    sc.set_facecolors([mode_color(n) for n in names])
        if text is not None:
            self.value_text.set_text(text)
        elif value is not None:
            self.value_text.set_text(f"{parameter_label(self.parameter)} = {value:.4g}")

    def _set_view(self, xlim, ylim) -> None:
        """Main-view limits [1/s] (and its grid)."""
        xlim, ylim = tuple(map(float, xlim)), tuple(map(float, ylim))
        self.ax.set_xlim(*xlim)
        self.ax.set_ylim(*ylim)
        self.grids[0].set_view(xlim, ylim)

    def _set_critical(self, critical) -> None:
        """Mark critical values: pairs (eigenvalues, label) or CriticalValue-like objects.

        Up to ``len(critical_labels) // views`` values are numbered 1, 2, ... next to
        their diamond (the same Text artists are reused).
        """
        self._critical_shown = critical
        pts = _critical_points(critical)
        xy = (np.concatenate([as_xy(p) for p, _ in pts]) if pts else np.empty((0, 2)))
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
                t.set_position((z.real, z.imag))
                t.set_text(f"{k + 1}")
                t.set_visible(True)

    def _set_branches(self, locus, critical=None, rescale: bool | str = True) -> None:
        """Replace the branches: same artists, new data (see :meth:`update`)."""
        self.locus = locus
        ev, names, values = _locus_arrays(locus)
        self.parameter = getattr(locus, "parameter", self.parameter)
        segs, colors, styles = _segments(ev, names)
        parts = [(self.ax, self.branches, self.start, self.end)]
        if self.zoom_parts:
            zp = self.zoom_parts
            parts.append((self.zoom_ax, zp["branches"], zp["start"], zp["end"]))
        for _, br, st, en in parts:
            br.set_segments(segs)
            br.set_colors(colors)
            br.set_linestyles(styles)
            st.set_offsets(as_xy(ev[0]))
            st.set_edgecolors([mode_color(n) for n in names[0]])
            en.set_offsets(as_xy(ev[-1]))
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
            self._set_view((x0, x1), (y0, y1))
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
            box = (tuple(self.zoom_ax.get_xlim()), tuple(self.zoom_ax.get_ylim()))
            _place_arrows(self.zoom_parts["arrows"], ev, names, box)
        label = parameter_label(self.parameter)
        if values.size:
            title = f"root locus: {label} from {values[0]:.4g} to {values[-1]:.4g}"
            if title != self.ax.get_title():
                self.ax.set_title(title, fontsize=10)
        self._set_legend(names, values, bool(_critical_points(critical)))
        self._set_critical(critical)

    def _set_legend(self, names, values, has_critical: bool = True):
        """Mode colours (:func:`flightdyn.loci.branch_names`), start/end, and only the
        markers that are drawn."""
        order = list(branch_names(names))
        key = (tuple(order), f"{values[0]:.4g}" if values.size else "",
               f"{values[-1]:.4g}" if values.size else "", has_critical, self.show_current)
        if key == self.legend_key and self.legend is not None:
            return
        self.legend_key = key
        handles = [Line2D([], [], color=mode_color(n), ls=mode_linestyle(n), lw=2, label=n)
                   for n in order]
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


def _place_arrows(arrows, ev, names, box):
    for j, arrow in enumerate(arrows):
        pts = _arrow_points(ev[:, j], box) if j < ev.shape[1] else None
        if pts is None:
            arrow.set_visible(False)
            continue
        tail, head = pts
        arrow.set_visible(True)
        arrow.set_positions((tail.real, tail.imag), (head.real, head.imag))
        k = min(int(np.argmin(np.abs(ev[:, j] - head))), len(names) - 1)
        arrow.set_color(mode_color(names[k, j]))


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
    arrows = [ax.add_patch(FancyArrowPatch((0, 0), (0, 0), arrowstyle="-|>", lw=0.0,
                                           shrinkA=0, shrinkB=0, mutation_scale=16,
                                           zorder=4))
              for _ in range(n_branches)]
    return {"branches": br, "start": st, "end": en, "current": cur, "critical": crit,
            "arrows": arrows}


def plot_root_locus(locus, *, ax=None, zoom_ax=None, zoom="auto", zoom_fraction: float = 0.2,
                    current=None, current_names=None, value: float | None = None,
                    critical=None, grid: bool = True,
                    legend_loc: str | None = None, text_loc: str | None = None,
                    inset_bounds=(0.15, 0.56, 0.33, 0.4), view=None,
                    dynamic: bool = False) -> LocusPlot:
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
    view : ((x0, x1), (y0, y1)), optional
        Main-view limits [1/s] instead of the branches' own.
    dynamic : bool
        The branches move on every update (a locus of another parameter's value): list
        them in ``animated`` too.

    Returns
    -------
    LocusPlot
        ``.update(locus, current=..., names=..., value=...)`` moves the current marker,
        or, given another locus, swaps the branches on the same artists.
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
    ax.set_ylabel(r"Im($\lambda$) [rad/s]")
    ax.locator_params(axis="x", nbins=5)
    if zoom_ax is not None and zoom_ax.get_subplotspec() is not None:
        zoom_ax.set_xlabel(r"Re($\lambda$) [1/s]")
    labels = []
    for k in range(_N_CRITICAL_LABELS):
        for a in [ax] + ([zoom_ax] if zoom_ax is not None else []):
            # alternately above right and below left of the diamond: two close critical
            # values read "2 3", not "23"
            off = (4, 4) if k % 2 == 0 else (-10, -12)
            # a Text offset in points (matplotlib's offset transform), not an
            # annotation: a quarter of the drawing time on every move of a dynamic locus
            shift = ScaledTranslation(off[0] / 72.0, off[1] / 72.0,
                                      a.figure.dpi_scale_trans)
            labels.append(a.text(0.0, 0.0, "", transform=a.transData + shift, fontsize=7,
                                 color="#333333", zorder=6, clip_on=True, visible=False))
    drawn = LocusPlot(
        ax.figure, ax, zoom_ax, layer["branches"], layer["start"], layer["end"], arrows,
        layer["current"], layer["critical"], labels, value_text, zoom_parts, grids, zoom_box,
        None, getattr(locus, "parameter", ""), zoom, zoom_fraction, owns, legend_loc,
        dynamic=dynamic, show_current=current is not None)
    drawn.update(locus, critical=critical, current=current, names=current_names,
                 value=value, view=view)
    return drawn
