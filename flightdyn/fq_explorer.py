"""The lateral design-map explorer of notebook 06 (issue 14), on flightdyn.widgets.Explorer.

Sliders for C_l_beta and C_n_beta, a condition dropdown and the flight-phase category.
The figure shows (a) the worst lateral level over the (C_l_beta, C_n_beta) plane at the
condition (:func:`flightdyn.flying_qualities_map`, memoised per condition and category)
with the nominal point, the loci of Figs. 5.11/5.12 through it and the current point;
(b) the lateral roots on the s-plane over the Dutch-roll Level 1/2 regions
(:func:`flightdyn.plot_levels.plot_level_regions`). The status line names each lateral
mode's level; the summary prints the level table. No physics here.
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import plot_levels, plotting
from .aircraft import Aircraft, FlightCondition, load_aircraft
from .errors import InputError
from .flying_qualities import (
    CATEGORIES,
    LATERAL_MODES,
    flying_qualities,
    flying_qualities_map,
    level_name,
)
from .widgets import (
    Explorer,
    ExplorerState,
    condition_key,
    exact_options,
    exact_slider,
    exact_values,
    memo,
)

__all__ = ["DesignMapParams", "DesignMapState", "DesignMapExplorer", "design_map_explorer",
           "MAP_RANGES", "MAP_POINTS"]

#: Ranges of the map and the sliders [1/rad] (Figs. 5.11 and 5.12 span these), extended
#: to include a condition's own values.
MAP_RANGES = {"Cl_beta": (-0.561, 0.0), "Cn_beta": (-0.07, 0.69)}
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


def _ranges(fc):
    out = {}
    for name, (lo, hi) in MAP_RANGES.items():
        out[name] = (min(lo, fc[name]), max(hi, fc[name]))
    return out


def _options(fc):
    return {name: exact_options(exact_values(lo, hi, 3, [fc[name]]))
            for name, (lo, hi) in _ranges(fc).items()}


def _level_map(fc, category):
    def make():
        r = _ranges(fc)
        return flying_qualities_map(fc, "Cl_beta", np.linspace(*r["Cl_beta"], MAP_POINTS),
                                    "Cn_beta", np.linspace(*r["Cn_beta"], MAP_POINTS), category)
    return memo(("fq map", condition_key(fc), category), make)


class _Points:
    """Marker artists moved on every update (for the blitting base)."""

    stale_static = False

    def __init__(self, *artists):
        self.artists = list(artists)

    @property
    def animated(self) -> list:
        return self.artists


class DesignMapExplorer(Explorer):
    """Dihedral effect and weathercock stability against MIL-F-8785C (Section 5.3.5)."""

    title = "design map"

    def __init__(self, aircraft="b747", condition=2, Cl_beta=None, Cn_beta=None,
                 category=None, *, backend: str = "auto"):
        import ipywidgets as W

        if isinstance(aircraft, str):
            aircraft = load_aircraft(aircraft)
        if not isinstance(aircraft, Aircraft):
            raise InputError(f"aircraft: expected a name such as 'b747' or an Aircraft, got "
                             f"{type(aircraft).__name__}")
        self.aircraft = aircraft
        fc = aircraft.condition(condition)
        cat = fc.category if category is None else category
        if cat not in CATEGORIES:
            raise InputError(f"category: expected 'A', 'B' or 'C', got {cat!r}")
        r = _ranges(fc)
        values = {}
        for name, given in (("Cl_beta", Cl_beta), ("Cn_beta", Cn_beta)):
            v = fc[name] if given is None else float(given)
            if not r[name][0] <= v <= r[name][1]:
                raise InputError(f"{name}: {v!r} is outside {r[name][0]} to {r[name][1]} per rad")
            values[name] = v
        super().__init__((9.2, 4.6), backend=backend)  # [in]: 920 px, a laptop column
        options = [(f"{c.number}: h = {c.altitude:,.0f} ft, M = {c.mach:.3g} ({c.category})",
                    c.number) for c in aircraft]
        self.add_control("condition", W.Dropdown(options=options, value=fc.number,
                                                 description="condition"))
        self.add_control("category", W.ToggleButtons(options=list(CATEGORIES), value=cat,
                                                     description="category"))
        for name, label in (("Cl_beta", "C_lβ"), ("Cn_beta", "C_nβ")):
            self.add_control(name, exact_slider(
                label, exact_values(*r[name], 3, [fc[name], values[name]]), values[name],
                width="420px"))
        self._drawn = None
        c = self.controls
        self.start([[c["Cl_beta"], c["Cn_beta"]], [c["condition"], c["category"]]])

    @property
    def fc(self) -> FlightCondition:
        return self.aircraft.condition(self.controls["condition"].value)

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
        lmap = _level_map(fc, cat)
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
            parts.append(f"{m} {level_name(lv)}{why}")
        values = f"C_lβ = {a:.3f}, C_nβ = {b:.3f}, Category {cat}"
        colour = plot_levels.LEVEL_COLORS[worst] if worst > 1 else "#1b5e20"
        status = (f"<b>{html.escape(values)}</b> — <span style='color:{colour}'>"
                  f"{html.escape('; '.join(parts))}</span>")
        summary = "\n".join([
            f"{fc.label}: Cl_beta = {a:.4f}, Cn_beta = {b:.4f} (nominal {fc['Cl_beta']:.4f}, "
            f"{fc['Cn_beta']:.4f}), Category {cat}",
            f"worst lateral level here: {level_name(worst)}; on the map: "
            f"{100 * lmap.fraction(1):.1f} % Level 1, {100 * lmap.fraction(2):.1f} % Level 2 "
            "or better",
            "lateral levels: " + "; ".join(parts),
        ])
        return DesignMapState(
            params=params, fc=fcv, fq=fq, level_map=lmap, roots=roots, names=names,
            levels=levels, headline=f"{fc.label}, Cl_beta = {a:.4f}, Cn_beta = {b:.4f}, "
            f"Category {cat}", summary=summary, status_html=status,
            mode_table_text=fq.table(), mode_table_html=fq._repr_html_())

    def build(self, fig, s):
        from matplotlib.ticker import MultipleLocator

        ax_map, ax_s = fig.subplots(1, 2, width_ratios=[1.15, 1.0])
        fig.subplots_adjust(left=0.08, right=0.985, bottom=0.115, top=0.925, wspace=0.25)
        fc = s.params.fc
        self.map_plot = plot_levels.plot_design_map(
            s.level_map, ax=ax_map, loci={"Cl_beta": MAP_RANGES["Cl_beta"],
                                          "Cn_beta": MAP_RANGES["Cn_beta"]})
        current, = ax_map.plot([s.params.Cl_beta], [s.params.Cn_beta], "o", ms=8,
                               mfc="white", mec="k", mew=1.5, zorder=5)
        ax_s.axhline(0.0, color="0.6", lw=0.6)
        ax_s.axvline(0.0, color="0.3", lw=0.8)
        self.regions = plot_levels.plot_level_regions(ax_s, "dutch roll", s.params.category,
                                                      fc=fc)
        colours = [plotting.mode_color(n) for n in s.names]
        roots = ax_s.scatter(s.roots.real, s.roots.imag, s=60, marker="X", c=colours,
                             edgecolors="k", linewidths=0.6, zorder=4)
        ax_s.set_xlim(-1.6, 0.4)
        ax_s.xaxis.set_major_locator(MultipleLocator(0.5))  # 920 px: ticks 0.25 apart crowd
        ax_s.set_ylim(-1.6, 1.6)
        ax_s.set_xlabel("Re λ [1/s]")
        ax_s.set_ylabel("Im λ [rad/s]")
        ax_s.set_title("(b) lateral roots, Dutch-roll Level 1 / 2 regions", fontsize="medium")
        ax_s.legend(handles=self.regions.legend_handles(), loc="upper left", fontsize="small")
        self.current, self.roots_artist = current, roots
        self._drawn = (fc.number, s.params.category)
        self.points = _Points(current, roots)
        return [self.map_plot, self.points, self.regions]

    def draw(self, s):
        key = (s.params.fc.number, s.params.category)
        if key != self._drawn:
            self.map_plot.update(s.level_map)
            self.regions.update(fc=s.params.fc, category=s.params.category)
            self._drawn = key
        self.current.set_data([s.params.Cl_beta], [s.params.Cn_beta])
        self.roots_artist.set_offsets(np.column_stack([s.roots.real, s.roots.imag]))
        self.roots_artist.set_facecolor([plotting.mode_color(n) for n in s.names])


def design_map_explorer(aircraft="b747", condition=2, Cl_beta=None, Cn_beta=None,
                        category=None, *, backend: str = "auto") -> DesignMapExplorer:
    """The lateral design map with C_l_beta / C_n_beta sliders (notebook 06).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str
    Cl_beta, Cn_beta : float, optional
        Start values [1/rad]; default the condition's own.
    category : {'A', 'B', 'C'}, optional
        Default the condition's own.
    backend : {'auto', 'ipympl', 'image'}
    """
    return DesignMapExplorer(aircraft, condition, Cl_beta, Cn_beta, category, backend=backend)
