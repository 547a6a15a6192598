"""The lateral explorer (notebook 03): C_l_beta and C_n_beta; response, Dutch-roll phasor,
the two loci (Figs. 5.9-5.12), mode table."""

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

__all__ = ["LateralParams", "LateralState", "LateralExplorer", "lateral"]

#: Fixed subplot margins (fractions of the figure): a layout engine cost more than the
#: whole draw, on every full redraw.
_MARGINS = dict(left=0.07, right=0.98, bottom=0.075, top=0.955, wspace=0.3, hspace=0.34)


@dataclass(frozen=True)
class LateralParams:
    """The nominal condition, C_l_beta and C_n_beta [1/rad]."""

    fc: FlightCondition
    Cl_beta: float
    Cn_beta: float
    levels: bool = False  # the "Level regions" checkbox


@dataclass(frozen=True, kw_only=True)
class LateralState(ExplorerState):
    """Plant (scaled, Eq. 5.100), modes, responses to p(0) = 1 rad/s, the Dutch-roll
    phasor, roots [1/s], the loci in each coefficient at the other's value
    (``loci[name] = (Locus, critical values)``), the names of the current roots on each
    locus (``current_names[name]``, that locus's tracked names) and each locus view's
    limits for this condition (``views[name]``, from the loci that bound it).

    The mode table, the status line and the C_l_beta panel use the tracked names of the
    C_l_beta locus; the C_n_beta panel marks the roots with its own locus's names."""

    params: LateralParams
    fc: FlightCondition
    plant: Any
    modes: tuple
    x0: np.ndarray
    t_short: np.ndarray
    t_long: np.ndarray
    x_short: np.ndarray
    x_long: np.ndarray
    phasor: Any
    roots: np.ndarray
    names: tuple
    status: str
    unstable: tuple = ()  # the unstable modes (flightdyn.unstable_modes)
    loci: dict = field(default_factory=dict)
    current_names: dict = field(default_factory=dict)
    views: dict = field(default_factory=dict)  # {name: main-view limits} of the condition
    regions: Any = None  # the Dutch roll's Level regions (flightdyn.level_regions)
    levels: dict = field(default_factory=dict)  # {mode: MIL-F-8785C level}


#: Points per lateral locus, also the samples its critical values are refined from (to
#: 1e-10 whatever the sampling): a locus of the other coefficient is recomputed on every
#: move, so it must stay within a few ms.
_N_LAT_LOCUS = 91


def _lat_ranges(fc):
    """(C_l_beta range, C_n_beta range) [1/rad] (:func:`flightdyn.ranges.parameter_range`)."""
    return parameter_range(fc, "Cl_beta"), parameter_range(fc, "Cn_beta")


def _lat_options(fc):
    (a0, a1), (b0, b1) = _lat_ranges(fc)
    return (exact_options(exact_values(a0, a1, 3, [fc["Cl_beta"]])),
            exact_options(exact_values(b0, b1, 3, [fc["Cn_beta"]])))


@functools.lru_cache(maxsize=CACHE_SIZE)
def _lat_locus(fc, parameter, other_value, critical: bool = True):
    """Locus of one coefficient (sweeping Figs. 5.11/5.12's direction) at a value of the
    other, and its critical values (cached per condition, parameter and other value)."""
    other = "Cn_beta" if parameter == "Cl_beta" else "Cl_beta"
    ra, rb = _lat_ranges(fc)
    lo, hi = ra if parameter == "Cl_beta" else rb
    start, stop = (hi, lo) if parameter == "Cl_beta" else (lo, hi)
    base = fc.replace(**{other: other_value})
    values = np.linspace(start, stop, _N_LAT_LOCUS)
    if not critical:
        return loci.sweep(base, parameter, values, axis="lateral"), ()
    # one tracking for both (the critical values refined from the locus's own samples)
    locus, crit = loci.sweep_with_critical_values(base, parameter, values, axis="lateral")
    return locus, tuple(crit)


@functools.lru_cache(maxsize=CACHE_SIZE)
def _lat_condition(fc):
    """Per condition: both locus views' limits (from each coefficient's locus at both
    ends and the middle of the other's range: the figure fixes its view limits from them,
    so a slider move redraws the branches without rescaling and blitting stays valid),
    the two time windows [s] and the Dutch roll's Level regions."""
    ra, rb = _lat_ranges(fc)
    bounds = {name: tuple(_lat_locus(fc, name, v, False)[0]
                          for v in (o0, 0.5 * (o0 + o1), o1))
              for name, (o0, o1) in (("Cl_beta", rb), ("Cn_beta", ra))}
    t_short, t_long = time_windows(modes(statespace.lateral(fc)), ("dutch roll", "roll"),
                                   ("spiral", "roll-spiral"))
    views = {name: _union_view(ls) for name, ls in bounds.items()}
    return views, t_short, t_long, regions.level_regions("dutch roll", fc)


def _names_at(roots, ms) -> tuple:
    """The name, in ``ms``, of each root of ``roots`` (the same roots, renamed)."""
    r, n = mode_roots(ms)
    return tuple(n[int(np.argmin(np.abs(r - z)))] for z in roots)


def _union_view(view_loci):
    """Main-view limits [1/s] holding every locus of ``view_loci`` (the locus plot's
    rule, :func:`flightdyn.loci.locus_view`, applied to each)."""
    boxes = [loci.locus_view(lc.eigenvalues) for lc in view_loci]
    return ((min(b[0][0] for b in boxes), max(b[0][1] for b in boxes)),
            (min(b[1][0] for b in boxes), max(b[1][1] for b in boxes)))


class LateralExplorer(AircraftExplorer):
    """Dihedral effect and weathercock stability: response, Dutch-roll phasor, loci.

    Controls: ``Cl_beta`` (for the 747 -0.561 to -0.041, Fig. 5.11), ``Cn_beta`` (-0.07
    to 0.69, Fig. 5.12), in steps of 0.001, both extended to include the condition's own
    value (another aircraft: the ranges carried over by :mod:`flightdyn.ranges`), and
    ``condition``. The figure shows the response of the scaled plant (Eq. 5.100) to
    a unit roll rate on two time scales (Fig. 5.9), the Dutch-roll phasor (Fig. 5.10)
    and the loci in C_l_beta (at the current C_n_beta) and in C_n_beta (at the current
    C_l_beta) with the current roots marked; a locus is recomputed (memoised) when the
    *other* coefficient moves, so the current point always lies on both.
    """

    title = "lateral"
    #: (a changed legend redraws its locus panel alone: BlitManager compares legends)
    redraw_when = ("params.fc", "params.levels")

    def __init__(self, aircraft="b747", condition=None, Cl_beta=None, Cn_beta=None, *,
                 levels: bool = False, backend: str = "auto"):
        super().__init__((9.2, 6.4), backend=backend)
        fc = self._setup_aircraft(aircraft, condition)
        ra, rb = _lat_ranges(fc)
        a = in_range(fc["Cl_beta"] if Cl_beta is None else Cl_beta, *ra, "Cl_beta", "per rad")
        b = in_range(fc["Cn_beta"] if Cn_beta is None else Cn_beta, *rb, "Cn_beta", "per rad")
        self.add_control("Cl_beta", exact_slider(
            "C_lβ", exact_values(*ra, 3, [fc["Cl_beta"], a]), a))
        self.add_control("Cn_beta", exact_slider(
            "C_nβ", exact_values(*rb, 3, [fc["Cn_beta"], b]), b))
        self.add_control("levels", levels_checkbox(levels))
        c = self.controls
        self.start([[c["Cl_beta"], c["Cn_beta"]], [c["condition"], c["levels"]]])

    def params(self) -> LateralParams:
        c = self.controls
        return LateralParams(self.fc, c["Cl_beta"].value, c["Cn_beta"].value,
                             c["levels"].value)

    def linked(self, name, value):
        if name != "condition":
            return {}
        fc = self.aircraft.condition(value)
        oa, ob = _lat_options(fc)
        return {"Cl_beta": (oa, fc["Cl_beta"]), "Cn_beta": (ob, fc["Cn_beta"])}

    @staticmethod
    def compute(params: LateralParams) -> LateralState:
        fc, a, b = params.fc, params.Cl_beta, params.Cn_beta
        views, ts, tl, dr_regions = _lat_condition(fc)
        fcv = fc.replace(Cl_beta=a, Cn_beta=b)
        plant = statespace.lateral(fcv).scaled()  # Eq. (5.100)
        loci_now = {"Cl_beta": _lat_locus(fc, "Cl_beta", b),
                    "Cn_beta": _lat_locus(fc, "Cn_beta", a)}
        raw = modes(plant)
        # the loci's tracked names (loci's naming rule), each at its own slider value
        tracked = {name: loci.tracked_modes(loci_now[name][0], raw, v)
                   for name, v in (("Cl_beta", a), ("Cn_beta", b))}
        ms = tracked["Cl_beta"]
        x0 = response.unit_perturbation(plant, "p")  # Fig. 5.9
        dr = pick(ms, "dutch roll", "roll-spiral") or next(
            (m for m in ms if m.oscillatory), ms[0])
        ph = phasors.phasor(plant, dr)
        roots, names = mode_roots(ms)
        current_names = {name: _names_at(roots, t) for name, t in tracked.items()}
        status = unstable_text(ms)
        table = format_mode_table(ms)

        def crit_text(name):
            return "; ".join(critical_text(c) for c in loci_now[name][1]) or "none"

        la, lb = loci_now["Cl_beta"][0], loci_now["Cn_beta"][0]
        lv = mode_levels(fcv, "lateral", ms)
        summary = "\n".join([
            f"{fc.label}: Cl_beta = {a:.4f}, Cn_beta = {b:.4f} "
            f"(nominal {fc['Cl_beta']:.4f}, {fc['Cn_beta']:.4f})",
            f"response to p(0) = 1 rad/s over 0-{ts[-1]:g} s and 0-{tl[-1]:g} s: "
            + (status or "stable"),
            f"phasor: {ph.mode}",
            f"locus 1: Cl_beta from {la.values[0]:.4g} to {la.values[-1]:.4g} at "
            f"Cn_beta = {b:.4f}; critical values: {crit_text('Cl_beta')}",
            f"locus 2: Cn_beta from {lb.values[0]:.4g} to {lb.values[-1]:.4g} at "
            f"Cl_beta = {a:.4f}; critical values: {crit_text('Cn_beta')}",
            table,
            f"MIL-F-8785C ({category_text(fc)}): {levels_text(lv)}",
        ])
        return LateralState(
            params=params, fc=fcv, plant=plant, modes=ms, x0=x0, t_short=ts, t_long=tl,
            x_short=response.free_response(plant, x0, ts, clip=True),
            x_long=response.free_response(plant, x0, tl, clip=True),
            phasor=ph, roots=roots, names=names, status=status, unstable=unstable_modes(ms),
            loci=loci_now, current_names=current_names, views=views,
            regions=dr_regions,
            headline=f"{fc.label}, Cl_beta = {a:.4f}, Cn_beta = {b:.4f}", summary=summary,
            mode_table_text=table, mode_table_html=mode_table_html(ms), levels=lv,
            status_html=with_levels(status_html(
                f"C_lβ = {value_label(a)}, C_nβ = {value_label(b)}", status), lv))

    def build(self, fig, s):
        gs = fig.add_gridspec(2, 3, height_ratios=[1.0, 1.2], width_ratios=[0.8, 1.1, 1.1],
                              **_MARGINS)
        self.response_plot = plotting.plot_two_time_scales(
            (s.t_short, s.x_short), (s.t_long, s.x_long), states=s.plant.states,
            units=s.plant.state_units,
            axes=(fig.add_subplot(gs[0, 0:2]), fig.add_subplot(gs[0, 2])),
            titles=("(a) p(0) = 1 rad/s: roll and Dutch roll time scale",
                    "(b) p(0) = 1 rad/s: spiral time scale"))
        self.phasor_plot = plotting.plot_phasor(s.phasor, ax=fig.add_subplot(gs[1, 0]),
                                                title=s.phasor.mode)
        self.locus_plots = {}
        for k, name in enumerate(("Cl_beta", "Cn_beta")):
            locus, crit = s.loci[name]
            # the branches move on every slider move (a locus at the other coefficient's
            # value): dynamic, blitted too; the view holds every such locus (the condition's)
            self.locus_plots[name] = plotting.plot_root_locus(
                locus, ax=fig.add_subplot(gs[1, 1 + k]), critical=crit, current=s.roots,
                current_names=s.names, view=s.views[name], dynamic=True)
        # MIL-F-8785C Dutch-roll regions on both loci (static: toggling redraws all)
        self.regions = {name: s.regions.plot(lp.ax) for name, lp in self.locus_plots.items()}
        return [self.response_plot, self.phasor_plot, *self.locus_plots.values(),
                *self.regions.values()]

    def draw(self, s, previous):
        for r in self.regions.values():
            r.update(s.regions)
            r.set_visible(s.params.levels)
        for name, lp in self.locus_plots.items():
            locus, crit = s.loci[name]
            other = "Cn_beta" if name == "Cl_beta" else "Cl_beta"
            # the locus holds the other coefficient fixed: say at what
            text = f"at {plotting.parameter_label(other, plain=True)} = " \
                   f"{getattr(s.params, other):.3f}"
            lp.update(locus, critical=crit, current=s.roots, names=s.current_names[name],
                      text=text, view=s.views[name], rescale="grow")
        self.response_plot.update(((s.t_short, s.x_short), (s.t_long, s.x_long)),
                                  status=s.status, unstable=bool(s.unstable))
        self.phasor_plot.update(s.phasor, title=s.phasor.mode)


def lateral(aircraft="b747", condition=None, Cl_beta=None, Cn_beta=None, *,
                     levels: bool = False, backend: str = "auto") -> LateralExplorer:
    """C_l_beta and C_n_beta sliders for the lateral/directional modes (Figs. 5.9-5.12).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str, optional
        Default: 2 if the aircraft has it (the 747's), else its first condition.
    Cl_beta, Cn_beta : float, optional
        Initial values [per rad], default the condition's own; within the slider
        ranges (:func:`flightdyn.ranges.parameter_range`: [-0.561, -0.041] and
        [-0.07, 0.69], Figs. 5.11, 5.12, extended to the condition's own values).
    levels : bool
        Start with the "Level regions" checkbox on (MIL-F-8785C Dutch-roll Level 1/2
        regions shaded on both loci).
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft or condition, or a value outside its slider range.
    """
    return LateralExplorer(aircraft, condition, Cl_beta, Cn_beta, levels=levels,
                           backend=backend)
