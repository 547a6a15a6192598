"""The design-map explorer (notebook 06): dihedral effect and weathercock stability
against MIL-F-8785C (Section 5.3.5): the worst lateral Level over the (C_l_beta, C_n_beta)
plane of a condition, the current point, and the lateral roots over the Dutch-roll Level
regions."""

from __future__ import annotations

import functools
import html
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import plotting, regions
from ..aircraft import FlightCondition
from ..errors import InputError
from ..flying_qualities import (
    CATEGORIES,
    LATERAL_MODES,
    flying_qualities,
    flying_qualities_map,
    level_name,
)
from ..ranges import default_sweep, parameter_range
from .base import CACHE_SIZE, AircraftExplorer, ExplorerState, in_range
from .controls import (
    ALERT_COLOR,
    STABLE_COLOR,
    exact_options,
    exact_slider,
    exact_values,
)

__all__ = ["DesignMapParams", "DesignMapState", "DesignMapExplorer", "design_map", "MAP_POINTS"]

#: Grid points per axis of the map.
MAP_POINTS = 121


@dataclass(frozen=True)
class DesignMapParams:
    """The nominal condition, C_l_beta and C_n_beta [1/rad], category ('A', 'B', 'C')."""

    fc: FlightCondition
    Cl_beta: float
    Cn_beta: float
    category: str


@dataclass(frozen=True, kw_only=True)
class DesignMapState(ExplorerState):
    """The level map of the nominal condition, the ratings at the current point, and the
    lateral roots [1/s] with their mode names."""

    params: DesignMapParams
    fc: FlightCondition
    fq: Any
    level_map: Any
    roots: np.ndarray
    names: tuple
    levels: dict
    regions: Any = None  # the Dutch roll's Level regions (flightdyn.level_regions)


def _ranges(fc):
    """The map's and the sliders' ranges [1/rad] (:func:`flightdyn.ranges.parameter_range`)."""
    return {name: parameter_range(fc, name, "map") for name in ("Cl_beta", "Cn_beta")}


def _options(fc):
    return {name: exact_options(exact_values(lo, hi, 3, [fc[name]]))
            for name, (lo, hi) in _ranges(fc).items()}


@functools.lru_cache(maxsize=CACHE_SIZE)
def _level_map(fc, category):
    """The worst-level map over the sliders' ranges (:func:`flightdyn.flying_qualities_map`)
    and the Dutch roll's Level regions of the condition and category (cached)."""
    r = _ranges(fc)
    lmap = flying_qualities_map(fc, "Cl_beta", np.linspace(*r["Cl_beta"], MAP_POINTS),
                                "Cn_beta", np.linspace(*r["Cn_beta"], MAP_POINTS), category)
    return lmap, regions.level_regions("dutch roll", fc, category)


class DesignMapExplorer(AircraftExplorer):
    """Dihedral effect and weathercock stability against MIL-F-8785C (Section 5.3.5)."""

    title = "design map"
    redraw_when = ("params.fc", "level_map")  # another condition or category: a new map

    def __init__(self, aircraft="b747", condition=None, Cl_beta=None, Cn_beta=None,
                 category=None, *, backend: str = "auto"):
        import ipywidgets as W

        super().__init__((9.2, 4.6), backend=backend)  # [in]: 920 px, a laptop column
        fc = self._setup_aircraft(aircraft, condition, category=True)
        cat = fc.category if category is None else category
        if cat not in CATEGORIES:
            raise InputError(f"category: expected 'A', 'B' or 'C', got {cat!r}")
        r = _ranges(fc)
        values = {}
        for name, given in (("Cl_beta", Cl_beta), ("Cn_beta", Cn_beta)):
            values[name] = in_range(fc[name] if given is None else given, *r[name], name,
                                    "per rad")
        self.add_control("category", W.ToggleButtons(options=list(CATEGORIES), value=cat,
                                                     description="category"))
        for name, label in (("Cl_beta", "C_lβ"), ("Cn_beta", "C_nβ")):
            self.add_control(name, exact_slider(
                label, exact_values(*r[name], 3, [fc[name], values[name]]), values[name],
                width="420px"))
        c = self.controls
        self.start([[c["Cl_beta"], c["Cn_beta"]], [c["condition"], c["category"]]])

    def params(self) -> DesignMapParams:
        c = self.controls
        return DesignMapParams(self.fc, c["Cl_beta"].value, c["Cn_beta"].value,
                               c["category"].value)

    def linked(self, name, value):
        if name != "condition":
            return {}
        fc = self.aircraft.condition(value)
        opts = _options(fc)
        return {"Cl_beta": (opts["Cl_beta"], fc["Cl_beta"]),
                "Cn_beta": (opts["Cn_beta"], fc["Cn_beta"]),
                "category": (list(CATEGORIES), fc.category)}

    @staticmethod
    def compute(params: DesignMapParams) -> DesignMapState:
        fc, a, b, cat = params.fc, params.Cl_beta, params.Cn_beta, params.category
        lmap, dr_regions = _level_map(fc, cat)
        fcv = fc.replace(Cl_beta=a, Cn_beta=b)
        fq = flying_qualities(fcv, cat)
        lat = [m for m in fq.modes if m.name in (*LATERAL_MODES, "roll-spiral")]
        roots = np.array([r for m in lat for r in m.roots], dtype=complex)
        names = tuple(m.name for m in lat for _ in m.roots)
        levels = {m: fq.levels[m] for m in LATERAL_MODES}
        worst = max(levels.values())
        parts = []
        for m, lv in levels.items():
            why = f" ({fq.limiting(m).quantity})" if lv > 1 else ""
            parts.append(f"{m} {level_name(int(lv), 'short')}{why}")
        values = f"C_lβ = {a:.3f}, C_nβ = {b:.3f}, Category {cat}"
        colour = ALERT_COLOR if worst > 1 else STABLE_COLOR
        status = (f"<b>{html.escape(values)}</b> — <span style='color:{colour}'>"
                  f"{html.escape('; '.join(parts))}</span>")
        summary = "\n".join([
            f"{fc.label}: Cl_beta = {a:.4f}, Cn_beta = {b:.4f} (nominal {fc['Cl_beta']:.4f}, "
            f"{fc['Cn_beta']:.4f}), Category {cat}",
            f"worst lateral level here: {level_name(int(worst), 'short')}; on the map: "
            f"{100 * lmap.fraction(1):.1f} % Level 1, {100 * lmap.fraction(2):.1f} % Level 2 "
            "or better",
            "lateral levels: " + "; ".join(parts),
        ])
        return DesignMapState(
            params=params, fc=fcv, fq=fq, level_map=lmap, roots=roots, names=names,
            regions=dr_regions,
            levels=levels, headline=f"{fc.label}, Cl_beta = {a:.4f}, Cn_beta = {b:.4f}, "
            f"Category {cat}", summary=summary, status_html=status,
            mode_table_text=fq.table(),
            mode_table_html=f"<pre>{html.escape(fq.table())}</pre>")

    def build(self, fig, s):
        ax_map, ax_s = fig.subplots(1, 2, width_ratios=[1.15, 1.0])
        fig.subplots_adjust(left=0.08, right=0.985, bottom=0.115, top=0.925, wspace=0.25)
        fc = s.params.fc
        self.map_plot = plotting.plot_design_map(
            s.level_map, ax=ax_map, loci={name: sorted(default_sweep(fc, name))
                                          for name in ("Cl_beta", "Cn_beta")})
        self.point_plot = plotting.plot_design_point(
            ax_map, ax_s, (s.params.Cl_beta, s.params.Cn_beta), s.roots, s.names, s.regions)
        self.regions = self.point_plot.regions
        return [self.map_plot, self.point_plot, self.regions]

    def draw(self, s, previous):
        point = (s.params.Cl_beta, s.params.Cn_beta)
        self.map_plot.update(s.level_map)
        self.regions.update(s.regions)
        self.point_plot.update(point, roots=s.roots, names=s.names)


def design_map(aircraft="b747", condition=None, Cl_beta=None, Cn_beta=None,
                        category=None, *, backend: str = "auto") -> DesignMapExplorer:
    """The lateral design map with C_l_beta / C_n_beta sliders (notebook 06).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str, optional
        Default: 2 if the aircraft has it (the 747's), else its first condition.
    Cl_beta, Cn_beta : float, optional
        Start values [1/rad]; default the condition's own.
    category : {'A', 'B', 'C'}, optional
        Default the condition's own.
    backend : {'auto', 'ipympl', 'image'}
    """
    return DesignMapExplorer(aircraft, condition, Cl_beta, Cn_beta, category, backend=backend)
