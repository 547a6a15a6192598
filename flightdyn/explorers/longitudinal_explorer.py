"""The longitudinal explorer (notebook 02): static margin and condition; response,
phasors, locus (Figs. 5.5-5.7), mode table."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import loci, phasors, plotting, regions, response, statespace
from ..aircraft import FlightCondition
from ..modal import mode_roots, modes, unstable_modes, unstable_text
from ..ranges import parameter_range
from ..report import format_mode_table, mode_table_html
from .base import (
    CACHE_SIZE,
    AircraftExplorer,
    ExplorerState,
    critical_text,
    in_range,
    mode_levels,
    pick,
    time_windows,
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

__all__ = ["LongitudinalParams", "LongitudinalState", "LongitudinalExplorer", "longitudinal"]

#: Fixed subplot margins (fractions of the figure): a layout engine cost more than the
#: whole draw, on every full redraw.
_MARGINS = dict(left=0.07, right=0.98, bottom=0.075, top=0.955, wspace=0.42, hspace=0.34)


@dataclass(frozen=True)
class LongitudinalParams:
    """The nominal condition and the static margin [fraction of the mean chord]."""

    fc: FlightCondition
    static_margin: float
    levels: bool = False  # the "Level regions" checkbox


@dataclass(frozen=True, kw_only=True)
class LongitudinalState(ExplorerState):
    """Plant (scaled, Eq. 5.59), modes, responses to alpha(0) = 1 rad on two time
    scales (t [s], x (N, 4)), the two phasors, roots [1/s], locus and critical values."""

    params: LongitudinalParams
    fc: FlightCondition
    plant: Any
    modes: tuple
    x0: np.ndarray
    t_short: np.ndarray
    t_long: np.ndarray
    x_short: np.ndarray
    x_long: np.ndarray
    phasors: tuple
    roots: np.ndarray
    names: tuple
    status: str
    unstable: tuple  # the unstable modes (flightdyn.unstable_modes)
    locus: Any
    critical: tuple
    regions: Any = None  # the short period's Level regions (flightdyn.level_regions)
    levels: dict = field(default_factory=dict)  # {mode: MIL-F-8785C level}


def _sm_range(fc) -> tuple[float, float]:
    """Static-margin slider range (:func:`flightdyn.ranges.parameter_range`)."""
    return parameter_range(fc, "static_margin")


def _sm_values(fc, *extra) -> tuple[float, ...]:
    """Slider values: 0.001 steps, the nominal, and the condition's critical static margins
    to 4 decimals (0.0158 and 0.0021 at condition 2), so a student can stop on them."""
    crit = [round(c.value, 4) for c in _longitudinal_condition(fc)[3] if c.resolved]
    lo, hi = _sm_range(fc)
    return exact_values(lo, hi, 3, [fc.static_margin, *(v for v in crit if lo <= v <= hi),
                                    *extra])


def _sm_options(fc):
    return exact_options(_sm_values(fc))


@functools.lru_cache(maxsize=CACHE_SIZE)
def _longitudinal_condition(fc):
    """Time windows, locus, critical values and the short period's Level regions of one
    condition (Fig. 5.7), cached."""
    lo, hi = _sm_range(fc)
    t_short, t_long = time_windows(modes(statespace.longitudinal(fc)), ("short period",),
                                   ("phugoid",))
    n = int(round((hi - lo) / 0.0025)) + 1
    locus = loci.sweep(fc, "static_margin", np.linspace(hi, lo, n))
    crit = tuple(loci.critical_values(fc, "static_margin", (hi, lo)))
    return t_short, t_long, locus, crit, regions.level_regions("short period", fc)


class LongitudinalExplorer(AircraftExplorer):
    """Static margin and flight condition: response, phasors, locus, mode table.

    Controls: ``static_margin`` (0.001 steps; for the 747 from -0.05 to 0.22 as in Fig.
    5.7, or to the nominal value if larger, another aircraft's range carried over by
    :mod:`flightdyn.ranges`; plus the nominal value and the condition's critical static
    margins to 4 decimals; C_m_alpha = -C_L_alpha SM) and
    ``condition``. The figure shows the response of the scaled plant (Eq. 5.59) to a
    unit alpha perturbation on two time scales (Fig. 5.6), the phasors of the short
    period and phugoid (Fig. 5.5), and the locus of the roots over the slider's range
    (Fig. 5.7, computed once per condition) with the current roots marked.
    """

    title = "longitudinal"
    redraw_when = ("params.fc", "params.levels")

    def __init__(self, aircraft="b747", condition=None, static_margin=None, *,
                 levels: bool = False, backend: str = "auto"):
        super().__init__((9.2, 6.4), backend=backend)
        fc = self._setup_aircraft(aircraft, condition)
        sm = fc.static_margin if static_margin is None else static_margin
        sm = in_range(sm, *_sm_range(fc), "static_margin", "fraction of the mean chord")
        values = _sm_values(fc, sm)
        self.add_control("static_margin", exact_slider("static margin", values, sm,
                                                       width="420px"))
        self.add_control("levels", levels_checkbox(levels))
        c = self.controls
        self.start([[c["static_margin"], c["condition"], c["levels"]]])

    def params(self) -> LongitudinalParams:
        c = self.controls
        return LongitudinalParams(self.fc, c["static_margin"].value, c["levels"].value)

    def linked(self, name, value):
        if name != "condition":
            return {}
        fc = self.aircraft.condition(value)
        return {"static_margin": (_sm_options(fc), fc.static_margin)}

    @staticmethod
    def compute(params: LongitudinalParams) -> LongitudinalState:
        fc, sm = params.fc, params.static_margin
        t_short, t_long, locus, crit, sp_regions = _longitudinal_condition(fc)
        fcv = fc.with_static_margin(sm)  # C_m_alpha = -C_L_alpha SM (Fig. 5.7)
        plant = statespace.longitudinal(fcv).scaled()  # Eq. (5.59)
        # the locus's tracked names (loci's naming rule): table, status and legend agree
        ms = loci.tracked_modes(locus, modes(plant), sm)
        x0 = response.unit_perturbation(plant, "alpha")  # Fig. 5.6
        m1 = pick(ms, "short period", "third oscillatory") or ms[0]
        m2 = pick(ms, "phugoid") or ms[-1]
        phs = (phasors.phasor(plant, m1), phasors.phasor(plant, m2))
        roots, names = mode_roots(ms)
        status = unstable_text(ms)
        table = format_mode_table(ms)
        crit_text = "; ".join(critical_text(c) for c in crit) or "none"
        lv = mode_levels(fcv, "longitudinal", ms)
        headline = f"{fc.label}, static margin = {sm:.4f}"
        summary = "\n".join([
            f"{fc.label}: static margin = {sm:.4f} (nominal {fc.static_margin:.4f})",
            f"response to alpha(0) = 1 rad over 0-{t_short[-1]:g} s and 0-{t_long[-1]:g} s: "
            + (status or "stable"),
            f"phasors: {phs[0].mode}, {phs[1].mode}",
            f"locus: static margin from {locus.values[0]:.4g} to {locus.values[-1]:.4g}, "
            "current roots marked",
            f"critical values: {crit_text}",
            table,
            f"MIL-F-8785C ({category_text(fc)}): {levels_text(lv)}",
        ])
        return LongitudinalState(
            params=params, fc=fcv, plant=plant, modes=ms, x0=x0, t_short=t_short,
            t_long=t_long, x_short=response.free_response(plant, x0, t_short, clip=True),
            x_long=response.free_response(plant, x0, t_long, clip=True),
            phasors=phs, roots=roots, names=names, status=status, unstable=unstable_modes(ms),
            locus=locus, critical=crit, regions=sp_regions,
            headline=headline, summary=summary, mode_table_text=table,
            mode_table_html=mode_table_html(ms), levels=lv,
            status_html=with_levels(
                status_html(f"static margin = {value_label(sm)}", status), lv))

    def build(self, fig, s):
        gs = fig.add_gridspec(2, 4, height_ratios=[1.0, 1.15],
                              width_ratios=[0.8, 0.8, 1.2, 1.0], **_MARGINS)
        self.response_plot = plotting.plot_two_time_scales(
            (s.t_short, s.x_short), (s.t_long, s.x_long), states=s.plant.states,
            units=s.plant.state_units,
            axes=(fig.add_subplot(gs[0, 0:2]), fig.add_subplot(gs[0, 2:4])),
            titles=("(a) α(0) = 1 rad: short period time scale",
                    "(b) α(0) = 1 rad: phugoid time scale"))
        self.phasor_plots = [plotting.plot_phasor(ph, ax=fig.add_subplot(gs[1, k]),
                                                  title=ph.mode)
                             for k, ph in enumerate(s.phasors)]
        self.locus_ax = fig.add_subplot(gs[1, 2])
        self.locus_plot = plotting.plot_root_locus(
            s.locus, ax=self.locus_ax, zoom_ax=fig.add_subplot(gs[1, 3]),
            current=s.roots, current_names=s.names, critical=s.critical)
        # MIL-F-8785C short-period regions (static: toggling them redraws all)
        self.regions = s.regions.plot(self.locus_ax)
        return [self.response_plot, *self.phasor_plots, self.locus_plot, self.regions]

    def draw(self, s, previous):
        self.regions.update(s.regions)
        self.regions.set_visible(s.params.levels)
        self.response_plot.update(((s.t_short, s.x_short), (s.t_long, s.x_long)),
                                  status=s.status, unstable=bool(s.unstable))
        for plot, ph in zip(self.phasor_plots, s.phasors):
            plot.update(ph, title=ph.mode)
        self.locus_plot.update(s.locus, critical=s.critical, current=s.roots, names=s.names)


def longitudinal(aircraft="b747", condition=None, static_margin=None, *,
                          levels: bool = False,
                          backend: str = "auto") -> LongitudinalExplorer:
    """Static-margin slider for the longitudinal modes (Figs. 5.5-5.7).

    Parameters
    ----------
    aircraft : str or Aircraft
        A name in the package's ``data/`` ('b747').
    condition : int or str, optional
        Flight condition label (2, 5, 7, 9, 10 for the 747).
        Default: 2 if the aircraft has it (the 747's), else its first condition.
    static_margin : float, optional
        Initial static margin [fraction of cbar], default the condition's own
        (-C_m_alpha / C_L_alpha); within the slider range
        (:func:`flightdyn.ranges.parameter_range`: -0.05 to 0.22, Fig. 5.7, or to the
        nominal if larger).
    levels : bool
        Start with the "Level regions" checkbox on (MIL-F-8785C short-period Level 1/2
        regions shaded on the locus).
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft or condition, or a static margin outside the slider range.
    """
    return LongitudinalExplorer(aircraft, condition, static_margin, levels=levels,
                                backend=backend)
