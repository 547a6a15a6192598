"""What every figure of flightdyn shares: colours, labels, the plot-object base, blitting.

Colours are fixed per mode name (:data:`MODE_COLORS`) and per state
(:data:`STATE_COLORS`), so a mode has the same colour in every figure. :class:`Drawn` is
the plot protocol (``update(result)`` in place, ``artists``, ``animated``);
:class:`BlitManager` redraws only the changing artists over a cached background
(matplotlib's public blitting API). The figure kinds live in :mod:`~flightdyn.plotting.time`,
:mod:`~flightdyn.plotting.splane`, :mod:`~flightdyn.plotting.levels`,
:mod:`~flightdyn.plotting.frequency` and :mod:`~flightdyn.plotting.flightpath`;
:mod:`flightdyn.plotting` re-exports them all. Importing this module changes no global state.
"""

from __future__ import annotations

import io
import math

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox

from ..modal import unstable_text
from ..report import ALERT_COLOR

__all__ = [
    "MODE_COLORS", "STATE_COLORS", "STATE_LABELS", "PARAMETER_LABELS", "PARAMETER_TEXT",
    "UNSTABLE_COLOR", "GRID_COLOR", "MODE_LINESTYLES", "mode_color", "mode_linestyle",
    "state_color", "state_label",
    "parameter_label", "status_label", "with_clipped", "nice_ceil", "nice_step", "readable_ylim",
    "sticky_ylim", "new_figure", "figure_png", "Drawn", "BlitManager", "as_complex", "as_xy",
    "active_backend", "explorer_figure", "canvas_png", "close_figure",
]

# -- colours: Paul Tol's "bright" qualitative scheme (colour-blind safe) plus black. Colours
# shown together (every aircraft mode; the states of one plant) stay >= 15 apart in
# CAM02-UCS (Delta E) for normal vision and under simulated full protanopia and
# deuteranopia (tests/test_colours.py computes it with colorspacious). The level
# colours are LEVEL_COLORS in flightdyn.plotting.levels.
_BLUE, _CYAN, _GREEN, _YELLOW = "#4477AA", "#66CCEE", "#228833", "#CCBB44"
_RED, _PURPLE, _GREY, _BLACK = "#EE6677", "#AA3377", "#BBBBBB", "#000000"

#: Colour of each mode name (the same in every figure of the package); the seven aircraft
#: modes and any other name (a joined one) differ (notebook 05 shows them together).
MODE_COLORS = {
    "short period": _BLUE,
    "phugoid": _RED,
    "third oscillatory": _PURPLE,
    "dutch roll": _GREEN,
    "roll": _CYAN,
    "spiral": _YELLOW,
    "roll-spiral": _BLACK,
    "oscillatory": "#0072B2",  # Okabe-Ito blue and vermilion: the generic names (a
    "real": "#D55E00",  # spring-mass-damper, any plant) are never shown with aircraft modes
}
_OTHER_COLOR = _GREY

#: Line style of each mode's locus branch, beside its colour (no mode told by colour
#: alone): the modes of one axis, and any other name, differ.
MODE_LINESTYLES = {
    "short period": "-", "phugoid": "--", "third oscillatory": ":",
    "dutch roll": "-", "roll": "--", "spiral": ":", "roll-spiral": "-.",
    "oscillatory": "-", "real": "--",
}
_OTHER_LINESTYLE = (0, (6, 2, 1, 2, 1, 2))  # dash-dot-dot

#: Colour of each state (scaled and dimensional names share one); the flight paths'
#: kinematic angles gamma, psi, chi too (shown beside u/u0, alpha, theta or beta, phi).
STATE_COLORS = {
    "u/u0": _BLUE, "u": _BLUE,
    "alpha": _RED, "w": _RED,
    "q": _GREEN,
    "theta": _PURPLE,
    "beta": _RED, "v": _RED,
    "p": _GREEN,
    "phi": _PURPLE,
    "r": _CYAN,
    "x": _BLUE,
    "xdot": _RED,
    "gamma": _GREEN, "psi": _CYAN, "chi": _GREEN,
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

UNSTABLE_COLOR = ALERT_COLOR
GRID_COLOR = "#b0b0b0"


def mode_color(name: str) -> str:
    """The colour of a mode name (:data:`MODE_COLORS`; an unknown name gets a fixed one)."""
    return MODE_COLORS.get(str(name), _OTHER_COLOR)


def mode_linestyle(name: str):
    """The line style of a mode name (:data:`MODE_LINESTYLES`; an unknown name gets a
    fixed one)."""
    return MODE_LINESTYLES.get(str(name), _OTHER_LINESTYLE)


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
    unstable_modes : sequence of Mode (:func:`flightdyn.unstable_text`) or of str (names
        only).
    clipped : bool
        Append '(y-range clipped)' when the plotted range was limited.
    """
    items = list(unstable_modes or ())
    if all(isinstance(m, str) for m in items):  # names only
        text = "unstable: " + "; ".join(items) if items else ""
    else:
        text = unstable_text([m for m in items if not isinstance(m, str)])
    return with_clipped(text, clipped)


def with_clipped(status: str, clipped: bool) -> str:
    """``status`` with ' (y-range clipped)' when the plotted range was limited (once)."""
    return status + " (y-range clipped)" if clipped and status and "clipped" not in status \
        else status


def nice_ceil(x: float) -> float:
    """Smallest of 1, 2, 2.5, 5 x 10^k that is >= x (x > 0)."""
    if not np.isfinite(x) or x <= 0:
        return 1.0
    k = math.floor(math.log10(x))
    for m in (1.0, 2.0, 2.5, 5.0, 10.0):
        v = m * 10.0**k
        if v >= x * (1 - 1e-12):
            return v
    return 10.0 ** (k + 1)


def nice_step(x: float) -> float:
    """Largest of 1, 2, 5 x 10^k that is <= x (x > 0)."""
    if not np.isfinite(x) or x <= 0:
        return 1.0
    k = math.floor(math.log10(x))
    for m in (5.0, 2.0, 1.0):
        if m * 10.0**k <= x * (1 + 1e-12):
            return m * 10.0**k
    return 10.0**k


def readable_ylim(values: np.ndarray, cap: float | None) -> tuple[tuple[float, float], bool]:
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
    step = nice_step(span / 4.0)
    pad = 0.04 * span
    top = step * math.ceil((hi + pad) / step - 1e-9) if hi > 0 else (step if lo >= 0 else 0.0)
    bottom = step * math.floor((lo - pad) / step + 1e-9) if lo < 0 else 0.0
    if top <= 0 and bottom < 0:
        top = step
    if bottom >= 0 and top > 0:
        bottom = -step
    return (bottom, top), clipped


#: When the data outgrow the y-limits, the new limits hold this much more
#: (:func:`sticky_ylim`): a slider that keeps enlarging the response then blits for a
#: while instead of rescaling (a full redraw) at every step.
STICKY_HEADROOM = 1.25


def sticky_ylim(current, wanted, values, cap):
    """Y-limits for new data that change as rarely as readability allows.

    The ``current`` limits are kept while the data fit in them and the ``wanted`` ones
    (:func:`readable_ylim` of the data) span at least 40 % of them. Data that no longer
    fit get :func:`readable_ylim` of the data enlarged by :data:`STICKY_HEADROOM`
    (within +-``cap``); data that shrank get ``wanted``.
    """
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
    if not fits:  # outgrown: room for more of the same growth
        return readable_ylim(np.array([v_lo, v_hi]) * STICKY_HEADROOM, cap)[0]
    return wanted


def new_figure(figsize=(8.0, 4.5), dpi: float = 100.0, **kwargs) -> Figure:
    """A Figure with an Agg canvas and constrained layout, outside pyplot (no leaks)."""
    fig = Figure(figsize=figsize, dpi=dpi, layout=kwargs.pop("layout", "constrained"), **kwargs)
    FigureCanvasAgg(fig)
    return fig


def figure_png(fig: Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


class Drawn:
    """The plot protocol: what every plot object of :mod:`flightdyn.plotting` is.

    A plot object is returned by a ``plot_*`` function, or by a result's
    ``.plot(ax=None)`` (:class:`~flightdyn.Response`, :class:`~flightdyn.Locus`,
    :class:`~flightdyn.Phasor`, :class:`~flightdyn.FrequencyResponse`,
    :class:`~flightdyn.TransferFunction`, :class:`~flightdyn.FlightPath`,
    :class:`~flightdyn.FlyingQualities`, :class:`~flightdyn.LevelMap`,
    :class:`~flightdyn.LevelRegionSet`), drawn on the axes given or on a new Figure
    (never pyplot's current one). It has

    * ``update(result, **options)``: another result of the same kind in the same
      artists (no new artists, no new axes); ``options`` are display-only (a status
      text, a title, the current point on a locus). Given the result it already shows,
      it changes only what the options change;
    * ``artists``: every artist it drew that ``update`` may change;
    * ``animated``: the part of ``artists`` that changes on every slider move (what
      :class:`BlitManager` redraws); the rest changes only with another frame (another
      condition, sweep or category), which needs a full redraw;
    * ``figure``.
    """

    figure: Figure
    owns_figure: bool

    @property
    def artists(self) -> list:
        """Every artist drawn that ``update`` may change."""
        return list(self.animated)

    @property
    def animated(self) -> list:
        """The artists that change on every slider move (candidates for blitting)."""
        return []

    def _repr_png_(self):
        # A figure we created is shown by showing this object; a caller's figure is theirs.
        if getattr(self, "owns_figure", False):
            return figure_png(self.figure)
        return None

    def __repr__(self) -> str:
        return f"<{type(self).__name__}>"


# -- blitting --------------------------------------------------------------------

def _axes_view(ax) -> tuple:
    """(limits, position and visibility [float array]; titles, axis labels and legend
    entries [tuple of str]) of one axes: what BlitManager compares between updates."""
    return (np.array([*ax.get_xlim(), *ax.get_ylim(), *ax.get_position().bounds,
                      float(ax.get_visible())], dtype=float),
            (*(ax.get_title(loc) for loc in ("left", "center", "right")),
             ax.get_xlabel(), ax.get_ylabel(), *_legend_texts(ax)))


def _legend_texts(ax) -> list:
    """The entries of the legends of ``ax`` and of its insets (``ax.child_axes``)."""
    out = []
    for a in (ax, *ax.child_axes):
        legend = a.get_legend()
        if legend is not None:
            out += [t.get_text() for t in legend.get_texts()]
    return out


class BlitManager:
    """Redraw only the changing artists over a cached background.

    The artists are marked animated, so a full ``canvas.draw()`` leaves them out; after
    every full draw (``draw_event``) the background is cached and the artists drawn on
    top. :meth:`update` then restores the background, draws the artists and blits.

    When the view of some axes changed (limits, position, visibility, titles, axis
    labels or legend entries), only those axes are drawn again into the background
    ('axes'): each one's region (its tight bounding box before and after the change,
    tick labels included) is painted with the figure's face and the axes drawn over it,
    so the pixels equal a full draw's (tests/test_plotting.py, tests/test_explorers.py).
    Axes whose regions overlap are redrawn together. The regions cost about a third of
    a full draw to measure, so they are recorded by the full draw of the first such
    change after any other full draw. A full draw is done instead when the figure itself
    changed (size, dpi, the list of axes), has a layout engine or a see-through face,
    when a figure-level artist (a suptitle, a figure legend) lies in a region, when
    every axes would be redrawn, or when ``full=True``. Saving the figure (``savefig``)
    draws the animated artists as usual and invalidates the cached background.

    Parameters
    ----------
    canvas : FigureCanvas with ``copy_from_bbox`` (Agg, ipympl)
    artists : iterable of Artist
    full_draw : {'draw', 'draw_idle'}
        How a full redraw is done: ``canvas.draw()`` now, or (ipympl) ``canvas.draw_idle()``
        until the canvas has drawn once, then ``canvas.draw()``. Before its first draw an
        ipympl canvas must not draw by itself (its front end may not have initialised the
        view: the front end asks for the first frame, and the background is cached when
        that draw happens); after it, a direct draw sends the frame without draw_idle's
        round trip to the front end and back.

    Attributes
    ----------
    full_draws, axes_draws, blits : int
        How many updates were full draws, redraws of some axes, and blits.
    extents_measured : int
        How many regions were measured (``get_tightbbox``); a region is remembered per
        axes view between full draws, so a slider moved back over the same views
        measures nothing again.
    """

    #: Margin [px] around an axes' tight bounding box in the region redrawn with it
    #: (antialiased edges reach about a pixel beyond the box), to which half the widest
    #: visible spine's stroke is added: a tight box holds a spine's path, not its stroke
    #: (a side without labels ends at the spine, whose stroke then reached a pixel column
    #: beyond the region, drawn twice: the mode animation's side view).
    PAD_PX = 1
    #: Regions remembered (per axes view) between two full draws, at most.
    EXTENT_CACHE = 512

    def __init__(self, canvas, artists=(), full_draw: str = "draw"):
        if full_draw not in ("draw", "draw_idle"):
            raise ValueError(f"full_draw: expected 'draw' or 'draw_idle', got {full_draw!r}")
        self.full_draw = full_draw
        self.canvas = canvas
        self.figure = canvas.figure
        self._artists: list = []
        self._background = None
        self._view = None
        self._extents: dict = {}  # axes -> its region as drawn last [px]
        self._extent_cache: dict = {}  # (axes, its view) -> region, since the last full draw
        self.extents_measured = 0
        self._want_extents = False  # record the regions at the next full draw
        self._drawn = False  # the canvas has drawn (a draw_event): direct draws are safe
        self.full_draws = 0
        self.axes_draws = 0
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

    def draw(self, record_regions: bool = False) -> None:
        """A full draw now (``canvas.draw()``), as :meth:`update` does when it must.

        ``record_regions``: also record each axes' region, as the full draw of the first
        rescale after any other full draw does, so that the next rescale redraws only the
        moved axes (a plain full draw forgets the regions: the next rescale is a full draw
        that records them). For a check that compares an update with a full draw of the
        same state without changing what the next update does.
        """
        self._want_extents = bool(record_regions)
        self.canvas.draw()

    def _view_state(self) -> tuple:
        """(figure size and dpi, the axes, each axes' (limits, position, visibility;
        titles, axis labels and legend entries)): static text a plot may change (a
        phasor's mode name, a mode animation's height scale, a locus's branch names)."""
        fig = self.figure
        axes = tuple(fig.axes)
        per_axes = [_axes_view(ax) for ax in axes]
        return np.array([*fig.bbox.bounds, fig.dpi], dtype=float), axes, per_axes

    def _changed_axes(self) -> list | None:
        """The axes whose view changed since the last draw; None if the figure's did."""
        if self._view is None:
            return None
        (fig_now, axes_now, now), (fig_old, axes_old, old) = self._view_state(), self._view
        if axes_now != axes_old or not np.allclose(fig_now, fig_old, rtol=1e-9, atol=1e-9):
            return None
        # constrained layout moves axes by ~1e-16 between draws: compare with a tolerance
        return [ax for ax, (a, ta), (b, tb) in zip(axes_now, now, old)
                if ta != tb or not np.allclose(a, b, rtol=1e-9, atol=1e-9)]

    def _extent(self, ax, renderer) -> Bbox:
        """The region [px] of ``ax`` without its animated artists: its tight bounding
        box (tick labels, titles, legend), padded by PAD_PX and half the widest spine's
        stroke, on whole pixels. Remembered per axes view until the next full draw: what
        an axes draws outside its animated artists changes only with its view (else
        the update would not redraw it at all) or at a full draw, and measuring costs
        about as much as drawing the axes (ticks and text laid out)."""
        numbers, texts = _axes_view(ax)
        key = (ax, tuple(numbers.tolist()), texts)
        box = self._extent_cache.get(key)
        if box is not None:
            return box
        static = [a for a in ax.get_children() if a.get_visible() and not a.get_animated()]
        bb = ax.get_tightbbox(renderer, bbox_extra_artists=static)
        if bb is None:  # an invisible axes: nothing drawn
            box = Bbox.from_extents(0, 0, 0, 0)
        else:
            stroke = max((sp.get_linewidth() for sp in ax.spines.values()
                          if sp.get_visible()), default=0.0) * self.figure.dpi / 72.0  # [px]
            p = self.PAD_PX + math.ceil(stroke / 2.0)
            box = Bbox.from_extents(math.floor(bb.x0) - p, math.floor(bb.y0) - p,
                                    math.ceil(bb.x1) + p, math.ceil(bb.y1) + p)
        if len(self._extent_cache) >= self.EXTENT_CACHE:
            self._extent_cache.clear()
        self._extent_cache[key] = box
        self.extents_measured += 1
        return box

    def _axes_to_redraw(self, changed) -> tuple[dict, dict] | None:
        """({axes: region to paint}, {changed axes: its region after the change}) for the
        ``changed`` axes, with any axes whose region overlaps theirs; None if only a full
        draw gives the right pixels."""
        fig = self.figure
        face = fig.patch
        if (fig.get_layout_engine() is not None or not face.get_visible()
                or to_rgba(face.get_facecolor())[3] < 1.0 or fig.subfigs):
            return None
        renderer = self.canvas.get_renderer()
        group, now = {}, {}
        for ax in changed:  # what it covered before the change and what it covers now
            now[ax] = self._extent(ax, renderer)
            group[ax] = Bbox.union([self._extents[ax], now[ax]])
        grown = True
        while grown:  # an axes overlapping a redrawn region is redrawn too
            grown = False
            for ax in fig.axes:
                if ax not in group and any(self._extents[ax].overlaps(r)
                                           for r in group.values()):
                    group[ax], grown = self._extents[ax], True
        if len(group) == len(fig.axes):
            return None
        for a in fig.get_children():  # figure-level artists: drawn only by a full draw
            if (a is face or isinstance(a, Axes) or not a.get_visible()
                    or a.get_animated()):
                continue
            box = a.get_window_extent(renderer)
            if any(box.overlaps(r) for r in group.values()):
                return None
        return group, now

    def _redraw_axes(self, group: dict) -> None:
        """Paint each region with the figure's face, then draw its axes (in the figure's
        drawing order: zorder, then the order of ``figure.axes``)."""
        fig, face = self.figure, self.figure.patch
        try:
            for region in group.values():
                face.set_clip_box(region)
                fig.draw_artist(face)
        finally:
            face.set_clip_box(None)
        order = {ax: k for k, ax in enumerate(fig.axes)}
        for ax in sorted(group, key=lambda a: (a.get_zorder(), order[a])):
            fig.draw_artist(ax)

    def _on_draw(self, event):
        canvas = event.canvas if event is not None else self.canvas
        if canvas is not self.canvas or canvas.is_saving():
            self._background = None
            return
        self._drawn = True
        self._extent_cache = {}  # a full draw may change what any axes draws
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        self._draw_animated()
        self._view = self._view_state()
        # the regions cost about a third of a full draw: recorded only after a full draw
        # that limits moving made (more such moves, a drag, usually follow)
        self._extents = {}
        if self._want_extents:
            renderer = canvas.get_renderer()
            self._extents = {ax: self._extent(ax, renderer) for ax in self.figure.axes}
        # drawn: what the canvas shows matches the artists. (Drawing the animated artists
        # marks some children stale; left so, pyplot's post-execute draw_all, which ipykernel
        # also runs after every comm message, would request another draw: a draw loop.)
        self.figure.stale = False

    def _draw_animated(self):
        for a in self._artists:
            if a.get_visible():
                self.figure.draw_artist(a)

    def update(self, full: bool = False) -> str:
        """Show the current state of the artists; returns 'blit', 'axes' (some axes
        redrawn, then a blit) or 'full'."""
        redraw, self._want_extents = ({}, {}), False
        if not full and self._background is not None:
            changed = self._changed_axes()
            if changed and not self._extents:  # a full draw, which records the regions
                changed, self._want_extents = None, True
            redraw = None if changed is None else (
                self._axes_to_redraw(changed) if changed else ({}, {}))
        if full or self._background is None or redraw is None:
            if self.full_draw == "draw_idle" and not self._drawn:
                self.canvas.draw_idle()
            else:
                self.canvas.draw()
            self.full_draws += 1
            return "full"
        group, now = redraw
        self.canvas.restore_region(self._background)
        if group:
            self._redraw_axes(group)
            self._background = self.canvas.copy_from_bbox(self.figure.bbox)
            self._view = self._view_state()
            self._extents.update(now)  # the regions now drawn
        self._draw_animated()
        self.canvas.blit(self.figure.bbox)
        self.figure.stale = False  # shown (see _on_draw)
        if group:
            self.axes_draws += 1
            return "axes"
        self.blits += 1
        return "blit"


# -- roots in the s-plane ------------------------------------------------------------------

def as_complex(values) -> np.ndarray:
    return np.atleast_1d(np.asarray(values, dtype=complex)).ravel()


def as_xy(values) -> np.ndarray:
    z = as_complex(values)
    return np.column_stack([z.real, z.imag]) if z.size else np.empty((0, 2))


# -- the explorers' figure (flightdyn.explorers puts it in a widget) ---------------------

def active_backend() -> str:
    """'ipympl' if matplotlib's backend is ipympl (``%matplotlib widget``), else 'image'."""
    import matplotlib

    name = str(matplotlib.get_backend(auto_select=False) or "").lower()
    return "ipympl" if ("ipympl" in name or name == "widget") else "image"


def explorer_figure(figsize, backend: str = "auto") -> tuple[Figure, str]:
    """(Figure, backend) for an explorer: pyplot's ipympl figure (made under ``plt.ioff()``,
    not displayed by itself; its canvas is the widget) or an Agg figure outside pyplot.

    Raises
    ------
    InputError
        ``backend`` not 'auto', 'ipympl' or 'image', or 'ipympl' while it is not active.
    """
    from ..errors import InputError

    if backend == "auto":
        backend = active_backend()
    if backend == "ipympl":
        if active_backend() != "ipympl":
            raise InputError("backend: 'ipympl' needs the ipympl backend active "
                             "(%matplotlib widget); use 'auto' or 'image'")
        import matplotlib.pyplot as plt

        with plt.ioff():
            fig = plt.figure(figsize=figsize, layout="none")
        # The explorer redraws itself (a blit or a full draw per update). In a kernel pyplot
        # redraws stale figures after each cell (IPython's post-execute draw_all, see
        # matplotlib's "Interactive figures"); BlitManager marks the figure drawn after
        # every blit, so that finds nothing to do.
        canvas = fig.canvas
        # no toolbar: on the left it covered the first axes' tick labels, and it costs
        # width a laptop does not have (the explorers are driven by their controls)
        canvas.header_visible = canvas.footer_visible = canvas.resizable = False
        canvas.toolbar_visible = False
        return fig, backend
    if backend != "image":
        raise InputError(f"backend: expected 'auto', 'ipympl' or 'image', got {backend!r}")
    return new_figure(figsize=figsize, layout="none"), backend


def canvas_png(canvas) -> bytes:
    """PNG of the Agg buffer as it is now (after a draw or a blit): Pillow, level 1."""
    from matplotlib.image import imsave

    buf = io.BytesIO()
    imsave(buf, np.asarray(canvas.buffer_rgba()), format="png",
           pil_kwargs={"compress_level": 1})
    return buf.getvalue()


def close_figure(fig, backend: str) -> None:
    """Release an explorer's figure (pyplot's, for 'ipympl')."""
    if backend == "ipympl":
        import matplotlib.pyplot as plt

        plt.close(fig)

