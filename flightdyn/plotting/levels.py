"""Flying-qualities figures: Level regions on the s-plane, the CAP thumbprint, the
lateral design map (issue 14).

Plot functions take flightdyn's results (:class:`flightdyn.LevelMap`,
:class:`flightdyn.FlyingQualities`, :class:`flightdyn.LevelRegionSet`); they compute no
physics. They draw on the axes given or on a new
:class:`matplotlib.figure.Figure` outside pyplot, and return an object holding what they
drew, with the plot protocol of :class:`~flightdyn.plotting.base.Drawn` (``update(result)``,
``artists``, ``animated``) and, for the region overlay, ``set_visible`` so an explorer
can switch it on and off. The regions' geometry is :mod:`flightdyn.regions`'.

Level colours: Level 1 blue, Level 2 orange, Level 3 rose, beyond Level 3 brown
(:data:`LEVEL_COLORS`, colour-blind safe: tests/test_colours.py), and a second cue, a hatch
per level (:data:`LEVEL_HATCHES`), so no level is told by colour alone. Region patches are
light tints (the level colour at strength 0.35 over white, drawn opaque, so Level 1 drawn
over Level 2 shows its own tint and hatch), under the roots and loci (zorder 0.5), added
without changing the axes' data limits.

Importing this module changes no global state (no rcParams, no style, no pyplot).
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap, to_rgb
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Polygon

from ..errors import InputError
from ..flying_qualities import (
    BEYOND_LEVEL_3,
    FlyingQualities,
    LevelMap,
    Specification,
    check_mode_category,
    level_name,
)
from ..regions import LevelRegionSet, cap_region_vertices
from .base import Drawn, mode_color, new_figure

__all__ = [
    "LEVEL_COLORS",
    "LEVEL_HATCHES",
    "LevelRegions",
    "CapPlot",
    "DesignMapPlot",
    "DesignPointPlot",
    "plot_design_point",
    "plot_level_regions",
    "plot_cap",
    "plot_design_map",
]

#: Fill colour of each level (4: beyond Level 3): Okabe-Ito's blue and orange, Paul Tol's
#: rose, ColorBrewer YlOrBr's darkest brown. As shown together (solid in a legend, the
#: design map's cells, the region tints with the white around them) they stay >= 15 apart
#: in CAM02-UCS for normal vision and under simulated full protanopia and deuteranopia
#: (tests/test_colours.py).
LEVEL_COLORS = {1: "#0072B2", 2: "#E69F00", 3: "#EE6677", BEYOND_LEVEL_3: "#662506"}
#: Hatch of each level: the second cue beside the colour (regions, CAP, design map).
LEVEL_HATCHES = {1: "\\\\", 2: "//", 3: "xx", BEYOND_LEVEL_3: ".."}
_MAP_HATCHES = {1: "", 2: "/", 3: "x", BEYOND_LEVEL_3: "."}  # over the design map's cells
_HATCH_COLOR = "#333333"


def _tint(color, strength: float):
    """``color`` at ``strength`` (0-1) over white, as an opaque RGB."""
    return tuple(strength * c + 1.0 - strength for c in to_rgb(color))


def _axes(ax, figsize):
    if ax is not None:
        return ax, False
    return new_figure(figsize).add_subplot(), True


# -- level regions on the s-plane -------------------------------------------------------

class LevelRegions(Drawn):
    """Level 1 / 2 regions of one mode on an s-plane axes (an overlay), drawn from a
    :class:`flightdyn.regions.LevelRegionSet`.

    Attributes
    ----------
    ax : Axes
    regions : LevelRegionSet
        What is drawn (``update`` with another one moves the same patches).
    patches : dict
        {level: [Polygon, ...]}.
    artists : list
        Every patch (``set_visible`` toggles them all).
    """

    def __init__(self, ax, owns, regions: LevelRegionSet, alpha):
        if not isinstance(regions, LevelRegionSet):
            raise InputError("regions: expected a LevelRegionSet (fd.level_regions(...)), "
                             f"got {type(regions).__name__}")
        self.ax, self.figure, self.owns_figure = ax, ax.figure, owns
        self.regions = None
        self.patches: dict[int, list] = {}
        mode = regions.mode
        for level in sorted(regions.levels, reverse=True):  # Level 1 drawn on top
            self.patches[level] = []
            for _ in range(2 if mode not in ("roll", "spiral") else 1):
                p = Polygon(np.zeros((3, 2)), closed=True,
                            facecolor=_tint(LEVEL_COLORS[level], alpha),
                            edgecolor=_tint(LEVEL_COLORS[level], 0.7), linewidth=0.6,
                            hatch=LEVEL_HATCHES[level], zorder=0.5,
                            label=f"{mode} Level {level}")
                ax.add_artist(p)  # add_artist: the region does not change the data limits
                p.set_clip_on(True)
                p.set_clip_path(ax.patch)
                self.patches[level].append(p)
        self.update(regions)

    @property
    def mode(self) -> str:
        return self.regions.mode

    @property
    def category(self) -> str:
        return self.regions.category

    @property
    def artists(self) -> list:
        return [p for ps in self.patches.values() for p in ps]

    def __iter__(self):
        return iter(self.artists)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the regions (no redraw; the caller draws)."""
        for p in self.artists:
            p.set_visible(bool(visible))

    @property
    def visible(self) -> bool:
        return bool(self.artists) and self.artists[0].get_visible()

    def update(self, regions: LevelRegionSet) -> None:
        """The same patches, another :class:`LevelRegionSet` of the same mode and levels
        (another condition or category); nothing to do for the one already drawn."""
        if regions is self.regions:
            return
        if not isinstance(regions, LevelRegionSet):
            raise InputError("regions: expected a LevelRegionSet (fd.level_regions(...)), "
                             f"got {type(regions).__name__}")
        if self.regions is not None and (regions.mode != self.regions.mode
                                         or set(regions.levels) != set(self.patches)):
            raise InputError(f"regions: expected the {self.regions.mode} regions of levels "
                             f"{sorted(self.patches)}, got {regions.mode} {list(regions.levels)}")
        for level, ps in self.patches.items():
            polys = regions.polygons[level]
            for k, p in enumerate(ps):
                p.set_xy(polys[k] if k < len(polys) else np.zeros((3, 2)))  # empty region
        self.regions = regions

    def legend_handles(self) -> list:
        ps = {lv: ps[0] for lv, ps in self.patches.items() if ps}
        return [Patch(facecolor=p.get_facecolor(), edgecolor=p.get_edgecolor(),
                      hatch=p.get_hatch(), label=f"{self.mode} {level_name(lv)}")
                for lv, p in sorted(ps.items())]


def plot_level_regions(regions: LevelRegionSet, ax=None, *, alpha: float = 0.35) -> LevelRegions:
    """Shade the Level regions of one mode (``fd.level_regions(mode, fc)``) on an s-plane.

    Short period: the zeta sector (Table IV) within the omega_sp limits (floors and CAP
    = omega^2 / (n/alpha), Figs. 1-3); Dutch roll: the zeta ray, the zeta*omega_n line
    and the omega_n circle of Table VI; roll: Re lambda <= -1/tau_R (Table VII);
    spiral: Re lambda <= ln 2 / T_2 (Table VIII, right half-plane); phugoid: the zeta
    sector (3.2.1.2). The geometry is :func:`flightdyn.level_regions`'; this draws it.

    Parameters
    ----------
    regions : LevelRegionSet
        From :func:`flightdyn.level_regions` (also ``regions.plot(ax)``).
    ax : Axes, optional
        An existing s-plane (e.g. of :func:`flightdyn.plotting.plot_roots` or
        :func:`~flightdyn.plotting.plot_root_locus`); the regions do not change its
        limits. Default: a new figure.
    alpha : float
        Strength of the tints: each level's colour at ``alpha`` over white, drawn opaque
        (Level 1 over Level 2 shows its own tint and hatch).

    Returns
    -------
    LevelRegions
        ``.artists`` (patches), ``.set_visible(bool)``, ``.update(regions)``.
    """
    ax, owns = _axes(ax, (6.0, 4.5))
    drawn = LevelRegions(ax, owns, regions, alpha)
    if owns:
        ax.set_xlabel(r"Re($\lambda$) [1/s]")
        ax.set_ylabel(r"Im($\lambda$) [rad/s]")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvline(0, color="0.6", lw=0.6)
        ax.set_xlim(-2.0, 0.5)
        ax.set_ylim(-2.0, 2.0)
        ax.set_title(f"{regions.mode}: Class {regions.aircraft_class}, "
                     f"Category {regions.category}")
        ax.legend(handles=drawn.legend_handles(), loc="upper left", fontsize="small")
    return drawn


# -- CAP thumbprint ----------------------------------------------------------------------

class CapPlot(Drawn):
    """omega_sp vs n/alpha with the CAP level regions and the current point.

    ``update(fq)`` moves the point to another rating; a rating of another class or
    category also moves the regions (and the title) to that class's and category's."""

    def __init__(self, ax, owns, point, regions, label, frame):
        self.ax, self.figure, self.owns_figure = ax, ax.figure, owns
        self.point, self.regions, self.label = point, regions, label
        #: (aircraft class, category, criteria, n/alpha range) the regions show
        self.frame = frame

    @property
    def animated(self) -> list:
        return [self.point, self.label]

    @property
    def artists(self) -> list:
        return [self.point, self.label, *self.regions.values()]

    def update(self, fq) -> None:
        """Move the point to another rating (a :class:`flightdyn.FlyingQualities`)."""
        x, y, cap = _cap_point(fq)
        cls, cat, criteria, na_range = self.frame
        if (fq.aircraft_class, fq.category) != (cls, cat):
            for level, patch in self.regions.items():
                patch.set_xy(cap_region_vertices(fq.category, level, fq.aircraft_class,
                                                 criteria, na_range))
            self.ax.set_title(f"CAP, Class {fq.aircraft_class}, Category {fq.category}")
            self.frame = (fq.aircraft_class, fq.category, criteria, na_range)
        self.point.set_data([x], [y])
        self.label.set_position((x, y))
        self.label.set_text(f"  CAP = {cap:.3f}")


def _cap_point(fq):
    """(n/alpha [g/rad], omega_sp [rad/s], CAP [1/(g s^2)]) of a rating, all the rating's
    own (no physics here); omega_sp at 0 where it has none (two real roots of opposite
    sign: CAP <= 0)."""
    if not isinstance(fq, FlyingQualities):
        raise InputError(f"fq: expected a FlyingQualities (fd.flying_qualities(fc)), got "
                         f"{type(fq).__name__}")
    w = fq.omega_sp if math.isfinite(fq.omega_sp) else 0.0
    return fq.n_alpha, w, fq.cap


def plot_cap(fq=None, ax=None, category: str | None = None, aircraft_class: str | None = None,
             criteria: Specification | None = None, n_alpha_range=(1.0, 100.0),
             wn_range=(0.1, 10.0)) -> CapPlot:
    """The CAP "thumbprint" of MIL-F-8785C Figs. 1-3: omega_sp [rad/s] against n/alpha
    [g/rad], log-log, the Level 1 and 2 regions (lines of constant CAP = omega_sp^2 /
    (n/alpha) and the omega_sp floors), and the condition's point.

    Parameters
    ----------
    fq : FlyingQualities, optional
        The rating whose point is drawn (:func:`flightdyn.flying_qualities`: its n/alpha
        and CAP); its category is the default.
    category : {'A', 'B', 'C'}, optional
        Default: the rating's.
    aircraft_class : str, optional
        Default: the rating's, else 'III'.
    """
    cat = category if category is not None else (fq.category if fq is not None else "")
    if aircraft_class is None:
        aircraft_class = fq.aircraft_class if fq is not None else "III"
    check_mode_category("short period", cat)
    ax, owns = _axes(ax, (5.5, 4.5))
    regions = {}
    for level in (2, 1):
        xy = cap_region_vertices(cat, level, aircraft_class, criteria, n_alpha_range)
        p = Polygon(xy, closed=True, facecolor=_tint(LEVEL_COLORS[level], 0.35),
                    edgecolor=_tint(LEVEL_COLORS[level], 0.7), lw=1.0,
                    hatch=LEVEL_HATCHES[level], zorder=0.5, label=f"Level {level}")
        ax.add_patch(p)
        regions[level] = p
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(*n_alpha_range)
    ax.set_ylim(*wn_range)
    ax.set_xlabel("n/α [g/rad]")
    ax.set_ylabel("ω_sp [rad/s]")
    ax.set_title(f"CAP, Class {aircraft_class}, Category {cat}")
    point, = ax.plot([], [], "o", color="k", ms=6, zorder=3, label="condition")
    label = ax.text(1, 1, "", fontsize="small", va="center", zorder=3)
    plot = CapPlot(ax, owns, point, regions, label, (aircraft_class, cat, criteria, n_alpha_range))
    if fq is not None:
        plot.update(fq)
    ax.legend(loc="lower right", fontsize="small")
    return plot


# -- the lateral design map ----------------------------------------------------------------

class DesignMapPlot(Drawn):
    """Worst level over a plane of two coefficients, the nominal point and the loci."""

    def __init__(self, ax, owns, level_map, image, nominal, lines, marks, hatches=None):
        self.ax, self.figure, self.owns_figure = ax, ax.figure, owns
        self.level_map = level_map
        self.image, self.nominal, self.lines, self.marks = image, nominal, lines, marks
        self.hatches = hatches  # the hatch per level over the cells (a ContourSet)

    @property
    def animated(self) -> list:
        return [self.nominal]

    @property
    def artists(self) -> list:
        return [self.image, self.nominal, *self.lines, *self.marks]

    def update(self, level_map: LevelMap, *, point=None) -> None:
        """Show another map's levels on the same grid (a full redraw is due), or, given
        the map it shows, only move the point to ``point`` (x, y) (blittable; default the
        map's nominal point)."""
        if level_map is not self.level_map:
            self.image.set_array(np.asarray(level_map.levels).ravel())
            if self.hatches is not None:
                self.hatches.remove()
                self.hatches = _hatch_map(self.ax, level_map)
            x0, y0 = level_map.nominal
            for ln in self.lines:  # the loci run through the nominal point
                if np.ptp(ln.get_ydata()) == 0:
                    ln.set_ydata([y0, y0])
                else:
                    ln.set_xdata([x0, x0])
            for m in self.marks:  # boundaries belong to the old map
                m.set_visible(False)
            self.ax.set_title(_map_title(level_map), fontsize="medium")
            self.level_map = level_map
        point = level_map.nominal if point is None else point
        self.nominal.set_data([point[0]], [point[1]])


_CMAP = ListedColormap([LEVEL_COLORS[k] for k in (1, 2, 3, BEYOND_LEVEL_3)])
_NORM = BoundaryNorm([0.5, 1.5, 2.5, 3.5, 4.5], _CMAP.N)


def _hatch_map(ax, level_map):
    """The hatch of each level over the map's cells (the second cue beside the colour)."""
    cs = ax.contourf(level_map.values1, level_map.values2,
                     np.asarray(level_map.levels, dtype=float), levels=_NORM.boundaries,
                     colors="none", hatches=[_MAP_HATCHES[k] for k in (1, 2, 3, BEYOND_LEVEL_3)],
                     zorder=0.6)
    if hasattr(cs, "set_hatchcolor"):  # matplotlib >= 3.11 (3.10 hatches in black)
        cs.set_hatchcolor(_HATCH_COLOR)
    return cs


def _label(name: str) -> str:
    base, _, sub = name.partition("_")
    return f"$C_{{{base[1:]}_{{\\{sub}}}}}$" if sub in ("beta", "alpha") else name


def _map_title(level_map) -> str:
    return (f"worst {level_map.axis} level, Class {level_map.aircraft_class}, "
            f"Category {level_map.category}")


def plot_design_map(level_map: LevelMap, ax=None, loci=None, boundaries=(),
                    alpha: float = 0.6) -> DesignMapPlot:
    """The worst level over the plane of two coefficients (Section 5.3.5 as a picture).

    Parameters
    ----------
    level_map : LevelMap
        From :func:`flightdyn.flying_qualities_map`.
    ax : Axes, optional
    loci : dict, optional
        {parameter: (lo, hi)}: the sweeps of Figs. 5.11 / 5.12 drawn as lines through the
        nominal point (a sweep of the x parameter is a horizontal line).
    boundaries : iterable of LevelBoundary
        Marked on the loci lines (from :func:`flightdyn.level_boundaries`).
    """
    if not isinstance(level_map, LevelMap):
        raise InputError(f"level_map: expected a LevelMap, got {type(level_map).__name__}")
    ax, owns = _axes(ax, (6.5, 5.0))
    v1, v2 = level_map.values1, level_map.values2
    image = ax.pcolormesh(v1, v2, level_map.levels, cmap=_CMAP, norm=_NORM, alpha=alpha,
                          shading="nearest", zorder=0.5, rasterized=True)
    hatches = _hatch_map(ax, level_map)
    p1, p2 = level_map.parameters
    x0, y0 = level_map.nominal
    lines, marks = [], []
    for name, (lo, hi) in (loci or {}).items():
        if name == p1:
            ln = ax.plot([lo, hi], [y0, y0], "-", color="k", lw=1.2, zorder=2)[0]
        elif name == p2:
            ln = ax.plot([x0, x0], [lo, hi], "-", color="k", lw=1.2, zorder=2)[0]
        else:
            raise InputError(f"loci: {name!r} is not one of the map's parameters {p1}, {p2}")
        lines.append(ln)
    for b in boundaries:
        xy = (b.value, y0) if b.parameter == p1 else (x0, b.value)
        marks.append(ax.plot(*xy, "|" if b.parameter == p1 else "_", color="k", ms=10,
                             mew=1.5, zorder=3)[0])
    nominal, = ax.plot([x0], [y0], "*", color="k", ms=12, zorder=4, label="nominal")
    ax.set_xlim(v1.min(), v1.max())
    ax.set_ylim(v2.min(), v2.max())
    ax.set_xlabel(_label(p1))
    ax.set_ylabel(_label(p2))
    ax.set_title(_map_title(level_map), fontsize="medium")
    handles = [Patch(facecolor=LEVEL_COLORS[k], alpha=alpha, hatch=_MAP_HATCHES[k],
                     edgecolor=_HATCH_COLOR, linewidth=0,
                     label=level_name(k))
               for k in (1, 2, 3, BEYOND_LEVEL_3)]
    handles.append(Line2D([], [], marker="*", color="k", ls="", ms=10, label="nominal"))
    ax.legend(handles=handles, loc="best", fontsize="small", framealpha=0.85)
    return DesignMapPlot(ax, owns, level_map, image, nominal, lines, marks, hatches)


class DesignPointPlot(Drawn):
    """The current point on a design map and the lateral roots on an s-plane beside it,
    over the Dutch-roll Level regions (notebook 06's explorer). ``update(point, roots=,
    names=)`` moves the point and the roots (both animated); ``regions`` is the
    :class:`LevelRegions` object (``regions.update(level_regions)``)."""

    def __init__(self, ax_map, ax_s, point, roots, names, regions: LevelRegionSet):
        from matplotlib.ticker import MultipleLocator

        self.figure, self.owns_figure = ax_map.figure, False
        self.ax_map, self.ax = ax_map, ax_s
        self.point, = ax_map.plot([point[0]], [point[1]], "o", ms=8, mfc="white", mec="k",
                                  mew=1.5, zorder=5)
        ax_s.axhline(0.0, color="0.6", lw=0.6)
        ax_s.axvline(0.0, color="0.3", lw=0.8)
        self.regions = plot_level_regions(regions, ax_s)
        roots = np.asarray(roots, dtype=complex)
        self.roots = ax_s.scatter(roots.real, roots.imag, s=60, marker="X",
                                  c=[mode_color(n) for n in names], edgecolors="k",
                                  linewidths=0.6, zorder=4)
        ax_s.set_xlim(-1.6, 0.4)
        ax_s.xaxis.set_major_locator(MultipleLocator(0.5))  # 920 px: ticks 0.25 apart crowd
        ax_s.set_ylim(-1.6, 1.6)
        ax_s.set_xlabel(r"Re($\lambda$) [1/s]")
        ax_s.set_ylabel(r"Im($\lambda$) [rad/s]")
        ax_s.set_title("(b) lateral roots, Dutch-roll Level 1 / 2 regions", fontsize="medium")
        ax_s.legend(handles=self.regions.legend_handles(), loc="upper left", fontsize="small")

    @property
    def animated(self) -> list:
        return [self.point, self.roots]

    @property
    def artists(self) -> list:
        return [self.point, self.roots, *self.regions.artists]

    def update(self, point, *, roots, names) -> None:
        """Move the point (x, y) and the roots [1/s] (coloured by their mode ``names``)."""
        roots = np.asarray(roots, dtype=complex)
        self.point.set_data([point[0]], [point[1]])
        self.roots.set_offsets(np.column_stack([roots.real, roots.imag]))
        self.roots.set_facecolor([mode_color(n) for n in names])


def plot_design_point(ax_map, ax_s, point, roots, names,
                      regions: LevelRegionSet) -> DesignPointPlot:
    """Mark ``point`` on the design map ``ax_map`` and the roots on ``ax_s`` over the
    Dutch-roll Level ``regions`` (``fd.level_regions('dutch roll', fc, category)``): a
    :class:`DesignPointPlot`."""
    return DesignPointPlot(ax_map, ax_s, point, roots, names, regions)

