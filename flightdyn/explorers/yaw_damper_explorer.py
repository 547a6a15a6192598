"""The yaw-damper explorer (notebook 07): the gain K of a yaw damper delta_r = -K [tau s /
(tau s + 1)] r and its washout tau; the locus of the closed-loop roots over the gain with
the current roots marked, the response to a rudder doublet with and without the damper,
and the mode table with the MIL-F-8785C Levels.
"""

from __future__ import annotations

import functools
import html
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import control, plotting
from ..aircraft import FlightCondition
from ..errors import InputError
from ..modal import mode_roots
from ..report import format_mode_table, mode_table_html
from .base import CACHE_SIZE, AircraftExplorer, ExplorerState, in_range, scaled_plant
from .controls import exact_slider, exact_values, levels_text

__all__ = ["GAIN_RANGE", "WASHOUTS", "YawDamperParams", "YawDamperState", "YawDamperExplorer",
           "yaw_damper"]

_DAMPER_MARGINS = dict(left=0.08, right=0.985, bottom=0.1, top=0.94, wspace=0.45, hspace=0.35)
#: Gain range of the slider [rad of rudder per rad/s of yaw rate] (K < 0 damps: N_dr < 0).
GAIN_RANGE = (-3.0, 0.0)
#: Washout time constants offered [s]; 0 means no washout.
WASHOUTS = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 10.0)
_DOUBLET = dict(amplitude=math.radians(2.0), width=2.0, t0=1.0)  # rudder doublet, 2 deg
_T_DOUBLET = np.linspace(0.0, 60.0, 601)
_AT = int(np.argmin(np.abs(_T_DOUBLET - 30.0)))  # the summary's |r| at t = 30 s


@dataclass(frozen=True)
class YawDamperParams:
    """Condition, gain K [s] (delta_r = -K r through the washout) and washout tau [s]
    (0: none)."""

    fc: FlightCondition
    gain: float = -0.7
    washout: float = 3.0


@dataclass(frozen=True, kw_only=True)
class YawDamperState(ExplorerState):
    """Closed-loop modes and Levels, the gain locus and its critical gains, and the
    response (beta, r) to a 2 deg rudder doublet with and without the damper."""

    params: YawDamperParams
    modes: tuple
    levels: dict
    roots: np.ndarray
    names: tuple
    locus: Any
    critical: tuple
    t: np.ndarray
    open_loop: np.ndarray
    closed_loop: np.ndarray


def _tau(washout: float):
    return None if washout == 0 else float(washout)


@functools.lru_cache(maxsize=CACHE_SIZE)
def _damper_locus(fc, washout):
    """The gain locus, its critical gains and the open-loop doublet response (cached)."""
    plant = scaled_plant(fc, "lateral")
    gains = np.linspace(0.0, GAIN_RANGE[0], 301)
    locus = control.gain_locus(plant, gains, washout=_tau(washout))
    crit = tuple(control.gain_critical_values(plant, (0.0, GAIN_RANGE[0]),
                                              washout=_tau(washout)))
    open_loop = control.doublet_response(plant, "delta_r", _T_DOUBLET, **_DOUBLET).x
    return locus, crit, open_loop[:, [0, 3]]


def _levels_text(levels: dict) -> str:
    """'dutch roll L1, roll L1, spiral L1' (:func:`~flightdyn.explorers.controls.levels_text`)
    from :func:`flightdyn.closed_loop_levels` (the level of each mode)."""
    return levels_text({m: q["mode"] for m, q in levels.items()})


class YawDamperExplorer(AircraftExplorer):
    """Yaw damper delta_r = -K [tau s/(tau s + 1)] r: gain and washout.

    Controls: ``gain`` K from -3 to 0 s in steps of 0.01 (K < 0 damps the Dutch roll:
    the rudder's yawing moment N_delta_r is negative), ``washout`` tau (0 = none, 1-10
    s) and ``condition``. The figure: the locus of the closed-loop roots for K from 0 to
    -3 (computed once per condition and washout) with the current roots; the sideslip
    and yaw rate after a 2 deg rudder doublet with (solid) and without (grey) the
    damper. The mode table lists the Levels (MIL-F-8785C, the condition's category).
    """

    title = "yaw damper"
    preferred_condition = 9
    redraw_when = ("params.fc", "locus")  # another condition or washout: a new locus

    def __init__(self, aircraft="b747", condition=None, gain=-0.7, washout=3.0, *,
                 backend: str = "auto"):
        import ipywidgets as W

        super().__init__((9.2, 5.0), backend=backend)
        self._setup_aircraft(aircraft, condition)
        gain = in_range(gain, *GAIN_RANGE, "gain", "s")
        if washout not in WASHOUTS:
            raise InputError(f"washout: expected one of {WASHOUTS} s (0 = none), got "
                             f"{washout!r}")
        self.add_control("gain", exact_slider("gain K [s]", exact_values(*GAIN_RANGE, 2, [gain]),
                                              gain, ".2f", width="460px"))
        self.add_control("washout", W.Dropdown(
            options=[("none", 0.0)] + [(f"{w:g} s", w) for w in WASHOUTS[1:]],
            value=float(washout), description="washout τ"))
        c = self.controls
        self.start([[c["gain"]], [c["washout"], c["condition"]]])

    def params(self) -> YawDamperParams:
        c = self.controls
        return YawDamperParams(self.fc,
                               c["gain"].value, c["washout"].value)

    @staticmethod
    def compute(params: YawDamperParams) -> YawDamperState:
        p = params
        K, tau = float(p.gain), _tau(p.washout)
        plant = scaled_plant(p.fc, "lateral")
        locus, crit, open_loop = _damper_locus(p.fc, p.washout)
        ms = control.closed_loop_modes(plant, K, washout=tau)
        category = p.fc.category or "B"
        # the airplane's own class (the plant does not carry it; Class III if the file
        # gives none)
        levels = control.closed_loop_levels(plant, K, category, washout=tau,
                                            aircraft_class=p.fc.aircraft_class or "III",
                                            modes=ms)
        closed = control.feedback(plant, "r", "delta_r", K, tau)
        res = control.doublet_response(closed, "delta_r", _T_DOUBLET, **_DOUBLET)
        roots, names = mode_roots(ms)
        table = format_mode_table(ms)
        wtext = "no washout" if tau is None else f"washout tau = {tau:g} s"
        crit_text = "; ".join(f"{c.mode} {c.kind} at K = {c.value:.4f}" for c in crit) or "none"
        peak = lambda x: float(np.max(np.abs(x)))  # noqa: E731
        summary = "\n".join([
            f"{p.fc.label}: yaw damper K = {K:.2f} s, {wtext} (category {category})",
            f"levels: {_levels_text(levels)}",
            f"locus: K from 0 to {GAIN_RANGE[0]:g}; critical gains: {crit_text}",
            f"2 deg rudder doublet: peak |beta| {peak(res.x[:, 0]):.5f} rad with the damper, "
            f"{peak(open_loop[:, 0]):.5f} rad without; |r| at t = {_T_DOUBLET[_AT]:g} s "
            f"{abs(res.x[_AT, 3]):.6f} vs {abs(open_loop[_AT, 1]):.6f} rad/s",
            table,
        ])
        status = (f"<b>K = {K:.2f} s, {html.escape(wtext)}</b> — "
                  + html.escape(_levels_text(levels)))
        return YawDamperState(
            params=p, modes=ms, levels=levels, roots=roots, names=names, locus=locus,
            critical=crit, t=_T_DOUBLET, open_loop=open_loop, closed_loop=res.x[:, [0, 3]],
            headline=f"{p.fc.label}, K = {K:.2f} s, {wtext}", summary=summary,
            mode_table_text=table + "\nLevels: " + _levels_text(levels),
            mode_table_html=mode_table_html(ms) + f"<p>{html.escape(_levels_text(levels))}</p>",
            status_html=status)

    def build(self, fig, s):
        gs = fig.add_gridspec(2, 3, width_ratios=[1.25, 0.75, 1.1],
                              **_DAMPER_MARGINS)
        self.locus_plot = plotting.plot_root_locus(
            s.locus, ax=fig.add_subplot(gs[:, 0]), zoom_ax=fig.add_subplot(gs[:, 1]),
            current=s.roots, current_names=s.names, value=s.params.gain, critical=s.critical)
        axes = (fig.add_subplot(gs[0, 2]), fig.add_subplot(gs[1, 2]))
        self.open_plot = plotting.plot_response(s.t, s.open_loop, states=("beta", "r"),
                                                units=("rad", "rad/s"), axes=axes,
                                                separate=True, title="2° rudder doublet")
        for line in self.open_plot.lines.values():
            line.set_color("#9a9a9a")
            line.set_linestyle("--")
        self.closed_plot = plotting.plot_response(s.t, s.closed_loop, states=("beta", "r"),
                                                  units=("rad", "rad/s"), axes=axes,
                                                  separate=True)
        return [self.locus_plot, self.open_plot, self.closed_plot]

    def draw(self, s, previous):
        self.locus_plot.update(s.locus, critical=s.critical, current=s.roots, names=s.names,
                               value=s.params.gain)
        # both plots share the axes: each one's limits hold both responses (else the one
        # updated last would clip the other's curves)
        both = np.vstack([s.open_loop, s.closed_loop])
        if previous is None or s.open_loop is not previous.open_loop:
            self.open_plot.update((s.t, s.open_loop), status="", fit=both)
        self.closed_plot.update((s.t, s.closed_loop), status="", fit=both)


def yaw_damper(aircraft="b747", condition=None, gain=-0.7, washout=3.0, *,
                        backend: str = "auto") -> YawDamperExplorer:
    """The yaw-damper explorer (:class:`YawDamperExplorer`).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str, optional
        Default: 9 if the aircraft has it (the 747's), else its first condition.
    gain : float
        K in [-3, 0] s.
    washout : float
        tau in (0, 1, 2, 3, 4, 6, 10) s; 0 = no washout.
    backend : {'auto', 'ipympl', 'image'}
    """
    return YawDamperExplorer(aircraft, condition, gain, washout, backend=backend)
