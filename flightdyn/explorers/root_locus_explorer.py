"""The root-locus explorer (notebook 04): a parameter, its sweep and a value; the locus,
its critical values and the current roots (Figs. 5.7, 5.11, 5.12)."""

from __future__ import annotations

import functools
import html
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import loci, plotting, regions
from ..aircraft import FlightCondition
from ..errors import InputError
from ..modal import mode_roots, modes, unstable_modes, unstable_text
from ..ranges import PARAMETER_AXES, default_sweep, locus_bounds, nominal_value
from ..report import format_mode_table, mode_table_html
from ..statespace import lateral, longitudinal
from .base import (
    CACHE_SIZE,
    AircraftExplorer,
    ExplorerState,
    critical_text,
    in_range,
    mode_levels,
    nearest,
)
from .controls import (
    category_text,
    exact_options,
    exact_slider,
    exact_values,
    levels_checkbox,
    levels_text,
    status_html,
    value_label,
    with_levels,
)

__all__ = ["RootLocusParams", "RootLocusState", "RootLocusExplorer", "root_locus"]

#: Points of a locus.
N_LOCUS = 201
#: Fixed subplot margins (fractions of the figure): a layout engine cost more than the
#: whole draw, on every full redraw.
_MARGINS = dict(left=0.08, right=0.99, bottom=0.12, top=0.925, wspace=0.2)


@dataclass(frozen=True)
class RootLocusParams:
    """Nominal condition, parameter name, sweep (start, stop) and current value."""

    fc: FlightCondition
    parameter: str
    start: float
    stop: float
    value: float
    levels: bool = False  # the "Level regions" checkbox


@dataclass(frozen=True, kw_only=True)
class RootLocusState(ExplorerState):
    """Plant at the current value, modes, roots [1/s], locus, critical values (HTML)."""

    params: RootLocusParams
    fc: FlightCondition
    plant: Any
    modes: tuple
    roots: np.ndarray
    names: tuple
    status: str
    unstable: tuple  # the unstable modes (flightdyn.unstable_modes)
    locus: Any
    critical: tuple
    critical_html: str
    regions: dict = field(default_factory=dict)  # {mode: flightdyn.level_regions(...)}
    levels: dict = field(default_factory=dict)  # {mode: MIL-F-8785C level}


def _locus_options(fc, parameter, lo, hi, extra=()):
    """(range options over the bounds, value options within [lo, hi] + the nominal)."""
    b0, b1 = locus_bounds(parameter, fc)
    nominal = nominal_value(fc, parameter)
    inside = [v for v in (nominal, *extra) if lo <= v <= hi]
    return (exact_options(exact_values(b0, b1, 3, [lo, hi])),
            exact_options(exact_values(lo, hi, 3, inside)))


@functools.lru_cache(maxsize=CACHE_SIZE)
def _sweep(fc, parameter, start, stop):
    """The locus (N_LOCUS points) and the critical values of one sweep (cached)."""
    axis = PARAMETER_AXES[parameter]
    locus = loci.sweep(fc, parameter, np.linspace(start, stop, N_LOCUS), axis=axis)
    return locus, tuple(loci.critical_values(fc, parameter, (start, stop), axis=axis))


#: The mode whose level regions the locus of each parameter shows.
REGION_MODES = {"static_margin": "short period", "Cl_beta": "dutch roll", "Cn_beta": "dutch roll"}


@functools.lru_cache(maxsize=CACHE_SIZE)
def _regions(fc):
    """The Level regions of the short period and the Dutch roll at ``fc`` (cached)."""
    return {mode: regions.level_regions(mode, fc) for mode in dict.fromkeys(REGION_MODES.values())}


def current_modes(locus, fc, parameter: str, value: float):
    """(condition, plant, modes) at ``value`` of the sweep ``locus`` of ``fc``: the modes
    carry the locus's tracked names (:func:`flightdyn.tracked_modes`, loci's naming rule),
    so the mode table, the status line and the locus legend name each root alike."""
    fcv = loci.condition_at(fc, parameter, value)
    plant = (longitudinal if PARAMETER_AXES[parameter] == "longitudinal" else lateral)(fcv)
    return fcv, plant, loci.tracked_modes(locus, modes(plant), value)


class RootLocusExplorer(AircraftExplorer):
    """Choose a parameter, its range and a value: the locus, its critical values, the roots.

    Controls: ``parameter`` (static_margin, Cl_beta, Cn_beta), ``range`` (the sweep, a
    range slider in 0.001 steps within the parameter's bounds), ``value`` (the current
    value, within the range) and ``condition``. The critical values found by
    :func:`flightdyn.loci.critical_values` (critical damping, stability boundaries) are
    listed and marked (numbered diamonds) on the locus.
    """

    title = "root locus"
    REGION_MODES = REGION_MODES
    #: another sweep (parameter, range or condition) or the checkbox redraws all
    redraw_when = ("params.fc", "locus", "params.parameter", "params.levels")

    def __init__(self, aircraft="b747", condition=None, parameter="static_margin", values=None,
                 value=None, *, levels: bool = False, backend: str = "auto"):
        import ipywidgets as W

        if parameter not in PARAMETER_AXES:
            raise InputError(f"parameter: expected one of {', '.join(PARAMETER_AXES)}, "
                             f"got {parameter!r}")
        super().__init__((9.2, 4.3), backend=backend)
        fc = self._setup_aircraft(aircraft, condition)
        default = default_sweep(fc, parameter)
        start, stop = self._check_values(parameter, default if values is None else values, fc)
        lo, hi = min(start, stop), max(start, stop)
        v = min(max(nominal_value(fc, parameter), lo), hi) if value is None else value
        v = in_range(v, lo, hi, "value", f"the sweep of {parameter}")
        self._descending = start > stop
        self.add_control("parameter", W.Dropdown(
            options=[("static margin", "static_margin"), ("C_lβ (dihedral effect)", "Cl_beta"),
                     ("C_nβ (weathercock stability)", "Cn_beta")],
            value=parameter, description="parameter"))
        range_options, value_options = _locus_options(fc, parameter, lo, hi, [v])
        self.add_control("range", W.SelectionRangeSlider(
            options=range_options, value=(lo, hi), description="range",
            continuous_update=False, style={"description_width": "initial"},
            layout=W.Layout(width="420px")))
        self.add_control("value", exact_slider("value", [o[1] for o in value_options], v,
                                               width="420px"))
        self.add_control("levels", levels_checkbox(levels))
        self.critical_html = W.HTML(value="")
        self.critical_html.add_class("flightdyn-critical-values")
        c = self.controls
        self.start([[c["parameter"], c["condition"], c["levels"]], [c["range"], c["value"]]],
                   extra=[self.critical_html])

    @staticmethod
    def _check_values(parameter, values, fc=None):
        try:
            start, stop = (float(x) for x in values)
        except (TypeError, ValueError):
            raise InputError(f"values: expected (start, stop), two numbers, got {values!r}") \
                from None
        lo, hi = locus_bounds(parameter, fc)
        for x in (start, stop):
            if not (math.isfinite(x) and lo <= x <= hi):
                raise InputError(f"values: {x!r} is outside the bounds [{lo:g}, {hi:g}] of "
                                 f"{parameter}")
        if start == stop:
            raise InputError(f"values: start == stop == {start!r}; give two different values")
        return start, stop

    def params(self) -> RootLocusParams:
        c = self.controls
        lo, hi = c["range"].value
        start, stop = (hi, lo) if self._descending else (lo, hi)
        return RootLocusParams(self.fc, c["parameter"].value, start, stop, c["value"].value,
                               c["levels"].value)

    def linked(self, name, value):
        c = self.controls
        if name in ("parameter", "condition"):
            fc = self.aircraft.condition(c["condition"].value)
            p = c["parameter"].value
            default = default_sweep(fc, p)
            self._descending = default[0] > default[1]
            lo, hi = min(default), max(default)
            range_options, value_options = _locus_options(fc, p, lo, hi)
            v = min(max(nominal_value(fc, p), lo), hi)
            return {"range": (range_options, (lo, hi)),
                    "value": (value_options, nearest(v, [o[1] for o in value_options]))}
        if name == "range":
            lo, hi = value
            if lo == hi:  # a zero-width sweep: widen by one step
                options = [o[1] for o in c["range"].options]
                k = options.index(hi)
                lo, hi = (options[k - 1], hi) if k + 1 == len(options) else (lo, options[k + 1])
            _, value_options = _locus_options(self.fc, c["parameter"].value, lo, hi,
                                              [c["value"].value])
            v = nearest(c["value"].value, [o[1] for o in value_options])
            out = {"value": (value_options, v)}
            if (lo, hi) != tuple(value):
                out["range"] = (c["range"].options, (lo, hi))
            return out
        return {}

    @staticmethod
    def compute(params: RootLocusParams) -> RootLocusState:
        fc, p, v = params.fc, params.parameter, params.value
        start, stop = params.start, params.stop
        axis = PARAMETER_AXES[p]
        locus, crit = _sweep(fc, p, start, stop)
        fcv, plant, ms = current_modes(locus, fc, p, v)
        roots, names = mode_roots(ms)
        status = unstable_text(ms)
        table = format_mode_table(ms)
        lines = [f"{k + 1}. {critical_text(c)}" for k, c in enumerate(crit)]
        lv = mode_levels(fcv, axis, ms)
        summary = "\n".join([
            f"{fc.label}: {p} = {v:.4f} (nominal {nominal_value(fc, p):.4f}), {axis} plant",
            f"locus: {p} from {start:.4g} to {stop:.4g}, current roots marked: "
            + (status or "stable"),
            "critical values:" + ("" if lines else " none"),
            *[f"  {line}" for line in lines],
            table,
            f"MIL-F-8785C ({category_text(fc)}): {levels_text(lv)}",
        ])
        items = ("".join(f"<li>{html.escape(critical_text(c))}</li>" for c in crit)
                 or "<li>none</li>")
        return RootLocusState(
            params=params, fc=fcv, plant=plant, modes=ms, roots=roots, names=names,
            status=status, unstable=unstable_modes(ms), locus=locus, critical=crit,
            regions=_regions(fc),
            critical_html=f"<b>critical values</b> (numbered on the locus)<ol>{items}</ol>",
            headline=f"{fc.label}, {p} = {v:.4f}", summary=summary, mode_table_text=table,
            mode_table_html=mode_table_html(ms), levels=lv,
            status_html=with_levels(status_html(f"{p} = {value_label(v)}", status), lv))

    def build(self, fig, s):
        ax, zoom = fig.subplots(1, 2, width_ratios=[1.4, 1.0], gridspec_kw=_MARGINS)
        self.locus_plot = plotting.plot_root_locus(
            s.locus, ax=ax, zoom_ax=zoom, current=s.roots, current_names=s.names,
            critical=s.critical)
        # MIL-F-8785C regions of the parameter's mode: short period for the static
        # margin, Dutch roll for C_l_beta / C_n_beta (one shown at a time; static). One set
        # per mode (two parameters share the Dutch roll's: a second, orphaned set would
        # stay drawn over the short period's)
        self.regions = {mode: r.plot(ax) for mode, r in s.regions.items()}
        return [self.locus_plot, *self.regions.values()]

    def draw(self, s, previous):
        self.locus_plot.update(s.locus, critical=s.critical, current=s.roots, names=s.names)
        shown = self.REGION_MODES[s.params.parameter]
        for mode, r in self.regions.items():
            r.update(s.regions[mode])
            r.set_visible(s.params.levels and mode == shown)
        self.critical_html.value = s.critical_html


def root_locus(aircraft="b747", condition=None, parameter="static_margin", values=None,
                        value=None, *, levels: bool = False,
                        backend: str = "auto") -> RootLocusExplorer:
    """A root locus in one parameter with its critical values (Figs. 5.7, 5.11, 5.12).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str, optional
        Default: 2 if the aircraft has it (the 747's), else its first condition.
    parameter : {'static_margin', 'Cl_beta', 'Cn_beta'}
    values : (start, stop), optional
        The sweep; default :func:`flightdyn.ranges.default_sweep`: for the 747 the
        notes' figure, Fig. 5.7 (0.22 to -0.05), Fig. 5.11 (-0.041 to -0.561) or Fig.
        5.12 (-0.07 to 0.69), for another aircraft the figure carried over by the rule of
        :mod:`flightdyn.ranges`. Bounds (:func:`flightdyn.ranges.locus_bounds`): for the
        747 static margin [-0.2, 0.5], C_l_beta [-0.8, 0.1], C_n_beta [-0.2, 0.9].
    value : float, optional
        Current value (default the condition's own, clipped to the sweep).
    levels : bool
        Start with the "Level regions" checkbox on (MIL-F-8785C Level 1/2 regions of
        the short period, or of the Dutch roll for C_l_beta / C_n_beta, on the locus).
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft, condition or parameter, a sweep outside the bounds, or a
        value outside the sweep.
    """
    return RootLocusExplorer(aircraft, condition, parameter, values, value, levels=levels,
                             backend=backend)
