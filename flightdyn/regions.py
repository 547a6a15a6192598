"""MIL-F-8785C Level regions: where in the s-plane (or on the CAP chart) a mode's roots
meet each level's limits.

The geometry of the criteria of :mod:`flightdyn.flying_qualities`, as polygons: a
second-order mode's roots lambda = -zeta wn +/- i wn sqrt(1 - zeta^2) (Eq. 5.21) with
zeta and wn within a level's limits, a first-order mode's band of Re lambda, and the CAP
"thumbprint" of Figs. 1-3. :func:`level_regions` returns them as one frozen
:class:`LevelRegionSet` per (mode, category, class, condition), which
:mod:`flightdyn.plotting.levels` draws (``regions.plot(ax)``) and an explorer computes
once per condition. Compute only: no matplotlib.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .aircraft import FlightCondition
from .errors import InputError
from .flying_qualities import (
    Specification,
    check_criteria,
    check_mode_category,
    flying_qualities,
    n_alpha,
)

__all__ = ["LevelRegionSet", "level_regions", "level_region_vertices", "cap_region_vertices"]

_RADIUS = 50.0  # [1/s] outer edge of the regions (a plot clips them to its axes)
_N_ARC = 121



def _limits(spec: Specification, mode, category, aircraft_class, fc):
    """Per level k (0-2): dict of the s-plane limits of a mode.

    zeta (lo, hi), wn (lo, hi) [rad/s], zwn_lo (function of wn) [rad/s], re (lo, hi) [1/s].
    """
    out = [dict(zeta=(-math.inf, math.inf), wn=(0.0, math.inf), zwn=None,
                re=(-math.inf, math.inf)) for _ in range(3)]
    na = n_alpha(fc) if fc is not None else None
    phi_beta = 0.0
    if fc is not None and mode == "dutch roll":
        pb = flying_qualities(fc, category, aircraft_class, spec).phi_beta
        phi_beta = 0.0 if not math.isfinite(pb) else pb
    for c, lim in spec.applicable(mode, aircraft_class, category):
        for k, (lo, hi) in enumerate(lim.levels):
            o = out[k]
            if c.quantity == "zeta":
                o["zeta"] = (max(o["zeta"][0], lo), min(o["zeta"][1], hi))
            elif c.quantity == "wn":
                o["wn"] = (max(o["wn"][0], lo), min(o["wn"][1], hi))
            elif c.quantity == "CAP" and na is not None:
                w_lo = math.sqrt(max(lo, 0.0) * na) if math.isfinite(lo) else 0.0
                w_hi = math.sqrt(hi * na) if math.isfinite(hi) else math.inf
                o["wn"] = (max(o["wn"][0], w_lo), min(o["wn"][1], w_hi))  # wn^2 = CAP n/a
            elif c.quantity == "zeta_wn":
                slope = c.phi_beta_slope[k] if c.phi_beta_threshold is not None else 0.0
                thr = c.phi_beta_threshold or 0.0
                cap = c.zeta_need_not_exceed.get(aircraft_class)

                def zwn(w, lo=lo, slope=slope, thr=thr, cap=cap):
                    m = lo + slope * np.maximum(w**2 * phi_beta - thr, 0.0)  # 3.3.1.1
                    return np.minimum(m, cap * w) if cap is not None else m
                o["zwn"] = zwn
            elif c.quantity == "tau":
                o["re"] = (-math.inf, -1.0 / hi if math.isfinite(hi) else 0.0)  # Re = -1/tau
            elif c.quantity == "t_double":
                o["re"] = (-math.inf, math.log(2.0) / lo if lo > 0 else math.inf)
    return out


def level_region_vertices(mode: str, category: str, level: int, aircraft_class: str = "III",
                          fc=None, criteria: Specification | None = None,
                          radius: float = _RADIUS) -> list[np.ndarray]:
    """Polygons (in the s-plane: x = Re lambda [1/s], y = Im lambda [rad/s]) of the
    region where a mode's roots meet the limits of ``level`` (1, 2 or 3).

    Second-order modes (short period, phugoid, Dutch roll): the set of roots
    lambda = -zeta wn +/- i wn sqrt(1 - zeta^2) (Eq. 5.21) with zeta and wn within the
    limits (the short period's CAP range becomes a wn range sqrt(CAP n/alpha) when
    ``fc`` gives n/alpha; the Dutch roll's zeta*wn minimum uses fc's |phi/beta|, else 0),
    as two polygons (upper and lower half-planes). First-order modes: a band of Re
    lambda (roll: Re <= -1/tau_R max; spiral: Re <= ln 2 / T_2 min). Empty list if the
    level's limits leave no complex root.
    """
    check_mode_category(mode, category)
    level = _check_level(level)
    lim = _limits(check_criteria(criteria), mode, category, aircraft_class, fc)[level - 1]
    if mode in ("roll", "spiral"):
        hi = min(lim["re"][1], radius)
        return [np.array([[-radius, -radius], [hi, -radius], [hi, radius], [-radius, radius]])]
    z_lo, z_hi = max(lim["zeta"][0], 0.0), min(lim["zeta"][1], 1.0)
    w_lo, w_hi = max(lim["wn"][0], 1e-9), min(lim["wn"][1], radius)
    if z_lo >= z_hi or w_lo >= w_hi:
        return []
    w = np.geomspace(w_lo, w_hi, _N_ARC)
    zl = np.full_like(w, z_lo)
    if lim["zwn"] is not None:
        zl = np.maximum(zl, lim["zwn"](w) / w)
    keep = zl < z_hi
    if not keep.any():
        return []
    w, zl = w[keep], zl[keep]
    # boundary in (wn, zeta): lower edge out, the arc at the largest wn, upper edge back,
    # the arc at the smallest wn
    arc_hi = np.linspace(zl[-1], z_hi, _N_ARC // 4)
    arc_lo = np.linspace(z_hi, zl[0], _N_ARC // 4)
    W = np.concatenate([w, np.full(arc_hi.size, w[-1]), w[::-1], np.full(arc_lo.size, w[0])])
    Z = np.concatenate([zl, arc_hi, np.full(w.size, z_hi), arc_lo])
    x = -Z * W  # Eq. (5.21): Re = -zeta wn
    y = W * np.sqrt(np.clip(1.0 - Z**2, 0.0, None))
    upper = np.column_stack([x, y])
    lower = np.column_stack([x, -y])
    return [upper, lower]


def _check_level(level) -> int:
    """``level`` as an int, or InputError unless it is 1, 2 or 3."""
    if isinstance(level, bool) or level not in (1, 2, 3):
        raise InputError(f"level: expected 1, 2 or 3, got {level!r}")
    return int(level)


def cap_region_vertices(category: str, level: int, aircraft_class: str = "III",
                        criteria: Specification | None = None,
                        n_alpha_range=(1.0, 100.0)) -> np.ndarray:
    """Polygon (x = n/alpha [g/rad], y = omega_sp [rad/s]) of the CAP thumbprint region
    of ``level`` (1, 2 or 3): CAP_min <= omega^2 / (n/alpha) <= CAP_max and omega >= the
    omega_sp floor, for n/alpha over ``n_alpha_range`` [g/rad] (two positive numbers).

    Raises
    ------
    InputError
        Naming ``category``, ``level`` or ``n_alpha_range``.
    """
    check_mode_category("short period", category)
    level = _check_level(level)
    try:
        na_lo, na_hi = (float(v) for v in n_alpha_range)
    except (TypeError, ValueError):
        na_lo = na_hi = math.nan
    if not (0.0 < na_lo < na_hi < math.inf):
        raise InputError("n_alpha_range: expected (low, high) n/alpha [g/rad] with "
                         f"0 < low < high, got {n_alpha_range!r}")
    lim = {"CAP": (0.0, math.inf), "wn": (0.0, math.inf)}
    for c, li in check_criteria(criteria).applicable("short period", aircraft_class, category):
        if c.quantity in lim:
            lo, hi = li.levels[level - 1]
            lim[c.quantity] = (max(lo, 0.0), hi)
    (c_lo, c_hi), (w_lo, _) = lim["CAP"], lim["wn"]
    x = np.geomspace(na_lo, na_hi, 200)
    lower = np.maximum(np.sqrt(c_lo * x), w_lo)
    upper = np.sqrt(c_hi * x) if math.isfinite(c_hi) else np.full_like(x, 1e3)
    keep = upper > lower
    x, lower, upper = x[keep], lower[keep], upper[keep]
    return np.column_stack([np.concatenate([x, x[::-1]]), np.concatenate([lower, upper[::-1]])])


@dataclass(frozen=True, eq=False)
class LevelRegionSet:
    """The Level regions of one mode in the s-plane (:func:`level_regions`).

    Attributes
    ----------
    mode, category, aircraft_class : str
    label : str
        The condition the limits were evaluated at ('' without one).
    polygons : dict
        ``{level: (vertices, ...)}``, each an (N, 2) array of (Re lambda [1/s],
        Im lambda [rad/s]); a second-order mode has an upper and a lower polygon, a
        first-order mode one band; an empty tuple where the level leaves no root.
    """

    mode: str
    category: str
    aircraft_class: str
    label: str
    polygons: dict

    @property
    def levels(self) -> tuple:
        return tuple(self.polygons)

    def plot(self, ax=None, **kwargs):
        """Shade the regions (:func:`flightdyn.plotting.plot_level_regions`); returns the
        :class:`~flightdyn.plotting.LevelRegions` (``.update(regions)``)."""
        from .plotting import plot_level_regions

        return plot_level_regions(self, ax, **kwargs)


def level_regions(mode: str, fc: FlightCondition | None = None, category: str | None = None,
                  aircraft_class: str | None = None, *, criteria: Specification | None = None,
                  levels=(1, 2)) -> LevelRegionSet:
    """The Level regions of ``mode`` in the s-plane, as :func:`level_region_vertices`.

    Parameters
    ----------
    mode : str
        'short period', 'phugoid', 'dutch roll', 'roll' or 'spiral'.
    fc : FlightCondition, optional
        Gives n/alpha (the short period's CAP limits as an omega_sp range) and |phi/beta|
        (the Dutch roll's zeta omega_n minimum, 3.3.1.1), and the defaults of ``category``
        and ``aircraft_class`` (its data file's).
    category : {'A', 'B', 'C'}, optional
        Default ``fc.category``, else 'B'.
    aircraft_class : {'I', 'II', 'III', 'IV'}, optional
        Default ``fc.aircraft_class``, else 'III'.
    levels : tuple of int

    Raises
    ------
    InputError
        An unknown mode, category, class or level, or ``fc`` not a FlightCondition.
    """
    if fc is not None and not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition or None, got {type(fc).__name__}")
    if category is None:
        category = (fc.category if fc is not None else "") or "B"
    if aircraft_class is None:
        aircraft_class = (fc.aircraft_class if fc is not None else "") or "III"
    check_mode_category(mode, category)
    polygons = {int(lv): tuple(level_region_vertices(mode, category, lv, aircraft_class, fc,
                                                     criteria))
                for lv in levels}
    return LevelRegionSet(mode, category, aircraft_class, fc.label if fc is not None else "",
                          polygons)
