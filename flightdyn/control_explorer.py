"""Explorers of the control inputs (issue 15), on :class:`flightdyn.widgets.Explorer`.

* :class:`InputExplorer` -- choose the input (delta_e, delta_T, delta_a, delta_r), its
  shape (step, pulse, doublet), amplitude and duration: the input and the response of
  the scaled plant (Eqs. 5.59, 5.100) on two time scales, redrawn in place.
* :class:`YawDamperExplorer` -- the gain K of a yaw damper delta_r = -K [tau s/(tau s +
  1)] r and its washout tau: the locus of the closed-loop roots over the gain with the
  current roots marked, the response to a rudder doublet with and without the damper,
  and the mode table with the MIL-F-8785C Levels.

``compute`` of each is a static method on a frozen parameter dataclass (tested
without widgets); the figures come from :mod:`flightdyn.plotting`.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import control, plotting
from .aircraft import Aircraft, FlightCondition
from .errors import InputError
from .modal import mode_roots, modes
from .report import format_mode_table, mode_table_html
from .response import forced_response
from .statespace import lateral, longitudinal
from .widgets import (
    Explorer,
    ExplorerState,
    condition_key,
    exact_slider,
    exact_values,
    memo,
    resolve_aircraft,
    resolve_condition,
)

__all__ = [
    "INPUTS", "SHAPES", "InputParams", "InputState", "InputExplorer", "input_explorer",
    "YawDamperParams", "YawDamperState", "YawDamperExplorer", "yaw_damper_explorer",
]

#: The inputs and the plant each drives.
INPUTS = {"delta_e": "longitudinal", "delta_T": "longitudinal", "delta_a": "lateral",
          "delta_r": "lateral"}
_INPUT_TEXT = {"delta_e": "δe (elevator)", "delta_T": "δT (throttle)",
               "delta_a": "δa (ailerons)", "delta_r": "δr (rudder)"}
SHAPES = ("step", "pulse", "doublet")
_T0 = 1.0  # the input starts at t = 1 s
#: (short, long) windows [s] and samples of the two time scales per axis
_WINDOWS = {"longitudinal": ((20.0, 401), (300.0, 601)), "lateral": ((20.0, 401), (200.0, 401))}
_AMPLITUDE = (-10.0, 10.0)  # [deg]
_DURATION = (0.5, 10.0)  # [s]
_MARGINS = dict(left=0.1, right=0.985, bottom=0.075, top=0.955, wspace=0.3, hspace=0.45)
_DAMPER_MARGINS = dict(left=0.08, right=0.985, bottom=0.1, top=0.94, wspace=0.45, hspace=0.35)


def _f(x: float, d: int = 5) -> str:
    """Signed fixed decimals without a negative zero."""
    return f"{round(float(x), d) + 0.0:+.{d}f}"


def _condition_dropdown(ac: Aircraft, fc: FlightCondition):
    """The condition dropdown of the other explorers: '9: h = 40,000 ft, M = 0.8'."""
    import ipywidgets as W

    options = [(f"{c.number}: h = {c.altitude:,.0f} ft, M = {c.mach:.3g}", c.number) for c in ac]
    return W.Dropdown(options=options, value=fc.number, description="condition")


def _number_in(value, lo, hi, name, unit) -> float:
    from ._checks import number

    v = number(value, name)
    if not lo <= v <= hi:
        raise InputError(f"{name}: {v!r} is outside the slider range [{lo:g}, {hi:g}] {unit}")
    return v


def _plants(fc: FlightCondition):
    """The scaled plants of a condition (Eqs. 5.59, 5.100), cached per condition."""
    return memo(("control plants", condition_key(fc)),
                lambda: {"longitudinal": longitudinal(fc).scaled(),
                         "lateral": lateral(fc).scaled()})


# -- the input explorer ---------------------------------------------------------------------

@dataclass(frozen=True)
class InputParams:
    """Condition; input name; shape; amplitude [deg of deflection (throttle: percent of the
    throttle unit)]; duration [s] of a pulse or of each half of a doublet."""

    fc: FlightCondition
    input: str = "delta_e"
    shape: str = "doublet"
    amplitude: float = 1.0
    duration: float = 2.0


@dataclass(frozen=True, kw_only=True)
class InputState(ExplorerState):
    """Plant (scaled), the input u(t) [rad] and the response x(t) (N, 4) on two time
    scales (t [s]); peak of each state over the long window."""

    params: InputParams
    axis: str
    plant: Any
    t_short: np.ndarray
    t_long: np.ndarray
    u_short: np.ndarray
    u_long: np.ndarray
    x_short: np.ndarray
    x_long: np.ndarray
    peaks: tuple
    zero_input: bool


def _signal(shape, t, amplitude, duration):
    from .response import doublet_input, pulse_input, step_input

    if shape == "step":
        return step_input(t, amplitude, _T0)
    if shape == "pulse":
        return pulse_input(t, duration, amplitude, _T0)
    return doublet_input(t, duration, amplitude, _T0)


class InputExplorer(Explorer):
    """One input, one shape: what the elevator, throttle, ailerons or rudder do.

    Controls: ``condition``, ``input`` (delta_e, delta_T, delta_a, delta_r), ``shape``
    (step, pulse, doublet, starting at t = 1 s), ``amplitude`` [-10, 10] deg in steps of
    0.5, ``duration`` [0.5, 10] s in steps of 0.5 (pulse width, or each half of a
    doublet). The figure shows the input and the four scaled states (u/u0, alpha, q,
    theta or beta, p, phi, r) over 0-20 s and over the slow modes' time scale.
    """

    title = "control inputs"

    def __init__(self, aircraft="b747", condition=2, input="delta_e", shape="doublet",
                 amplitude=1.0, duration=2.0, *, backend: str = "auto"):
        import ipywidgets as W

        self.aircraft = resolve_aircraft(aircraft)
        fc = resolve_condition(self.aircraft, condition)
        if input not in INPUTS:
            raise InputError(f"input: expected one of {', '.join(INPUTS)}, got {input!r}")
        if shape not in SHAPES:
            raise InputError(f"shape: expected one of {', '.join(SHAPES)}, got {shape!r}")
        amplitude = _number_in(amplitude, *_AMPLITUDE, "amplitude", "deg")
        duration = _number_in(duration, *_DURATION, "duration", "s")
        super().__init__((9.2, 6.4), backend=backend)
        self.add_control("condition", _condition_dropdown(self.aircraft, fc))
        self.add_control("input", W.ToggleButtons(
            options=[(_INPUT_TEXT[k], k) for k in INPUTS], value=input, description="input"))
        self.add_control("shape", W.ToggleButtons(options=list(SHAPES), value=shape,
                                                  description="shape"))
        self.add_control("amplitude", exact_slider(
            "amplitude [deg]", sorted({k / 2 for k in range(-20, 21)} | {amplitude}),
            amplitude, ".1f", width="360px"))
        self.add_control("duration", exact_slider(
            "duration [s]", sorted({k / 2 for k in range(1, 21)} | {duration}), duration,
            ".1f", width="360px"))
        c = self.controls
        c["shape"].observe(self._duration_used, names="value")
        self._duration_used()
        self.start([[c["input"]], [c["shape"], c["condition"]],
                    [c["amplitude"], c["duration"]]])

    def _duration_used(self, change=None) -> None:
        # a step has no duration: its slider is greyed out rather than moving nothing
        self.controls["duration"].disabled = self.controls["shape"].value == "step"

    def params(self) -> InputParams:
        c = self.controls
        return InputParams(resolve_condition(self.aircraft, c["condition"].value), c["input"].value,
                           c["shape"].value, c["amplitude"].value, c["duration"].value)

    @staticmethod
    def compute(params: InputParams) -> InputState:
        p = params
        if p.input not in INPUTS:
            raise InputError(f"input: expected one of {', '.join(INPUTS)}, got {p.input!r}")
        if p.shape not in SHAPES:
            raise InputError(f"shape: expected one of {', '.join(SHAPES)}, got {p.shape!r}")
        axis = INPUTS[p.input]
        plant = _plants(p.fc)[axis]
        amp = math.radians(p.amplitude) if p.input != "delta_T" else p.amplitude / 100.0
        out = {}
        for key, (T, n) in zip(("short", "long"), _WINDOWS[axis]):
            t = np.linspace(0.0, T, n)
            u = _signal(p.shape, t, amp, p.duration)
            res = forced_response(plant, t, {p.input: u})
            out[key] = (t, u, res.x)
        j = plant.inputs.index(p.input)
        zero = not np.any(plant.B[:, j])
        x_long = out["long"][2]
        peaks = tuple(float(x_long[np.argmax(np.abs(x_long[:, k])), k]) for k in range(4))
        what = (f"{p.shape} of {_INPUT_TEXT[p.input]}, {p.amplitude:+.1f} "
                f"{'% throttle' if p.input == 'delta_T' else 'deg'}"
                + ("" if p.shape == "step" else f", {p.duration:.1f} s") + f" from t = {_T0:g} s")
        lines = [f"{p.fc.label}: {what}",
                 f"{axis} plant (scaled states {', '.join(plant.states)})"]
        if zero:
            lines.append(f"this input's column of B is zero (no {p.input} derivatives in "
                         "the data): no response")
        lines.append(f"peak over 0-{_WINDOWS[axis][1][0]:g} s: " + ", ".join(
            f"{s} {_f(v)} {u}" for s, v, u in zip(plant.states, peaks, plant.state_units)))
        if p.shape == "step" and not zero:
            ss = [control.transfer_function(plant, p.input, s).dc_gain * amp
                  for s in plant.states]
            lines.append("steady state (dc gain x amplitude): " + ", ".join(
                f"{s} {_f(v)}" for s, v in zip(plant.states, ss)))
        ms = modes(plant)
        table = format_mode_table(ms)
        return InputState(
            params=p, axis=axis, plant=plant, t_short=out["short"][0], t_long=out["long"][0],
            u_short=out["short"][1], u_long=out["long"][1], x_short=out["short"][2],
            x_long=x_long, peaks=peaks, zero_input=zero,
            headline=f"{p.fc.label}, {what}", summary="\n".join(lines), mode_table_text=table,
            mode_table_html=mode_table_html(ms),
            status_html=f"<b>{html.escape(what)}</b>"
                        + (" — zero column of B: no response" if zero else ""))

    def build(self, fig, s):
        gs = fig.add_gridspec(5, 2, height_ratios=[0.8, 1, 1, 1, 1], **_MARGINS)
        self._u_axes = (fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1]))
        self.input_plot = plotting.plot_two_time_scales(
            (s.t_short, s.u_short[:, None]), (s.t_long, s.u_long[:, None]),
            states=("input",), units=("rad",), axes=self._u_axes,
            titles=("(a) 0-20 s", "(b) slow modes"))
        for ax in self._u_axes:
            ax.set_xlabel("")
        self._sets = {}
        plots = [self.input_plot]
        for axis in ("longitudinal", "lateral"):
            plant = _plants(s.params.fc)[axis]
            a_s = tuple(fig.add_subplot(gs[1 + k, 0], sharex=self._u_axes[0]) for k in range(4))
            a_l = tuple(fig.add_subplot(gs[1 + k, 1], sharex=self._u_axes[1]) for k in range(4))
            z = (s.t_short, np.zeros((s.t_short.size, 4)))
            zl = (s.t_long, np.zeros((s.t_long.size, 4)))
            plot = plotting.plot_two_time_scales(z, zl, states=plant.states,
                                                 units=plant.state_units, axes=(a_s, a_l),
                                                 separate=True, titles=("", ""))
            self._sets[axis] = (plot, a_s + a_l)
            plots.append(plot)
        self._shown_axis = None
        self._show_axis(s.axis)
        return plots

    def _show_axis(self, axis):
        if axis == self._shown_axis:
            return
        for name, (plot, axes) in self._sets.items():
            for ax in axes:
                ax.set_visible(name == axis)
            plot.stale_static = True
        self._shown_axis = axis

    def draw(self, s):
        self._show_axis(s.axis)
        u_label = s.params.input
        self.input_plot.short.lines["input"].set_label(u_label)
        self.input_plot.update((s.t_short, s.u_short[:, None]), (s.t_long, s.u_long[:, None]),
                               status="")
        plot, _ = self._sets[s.axis]
        plot.update((s.t_short, s.x_short), (s.t_long, s.x_long), status="")


def input_explorer(aircraft="b747", condition=2, input="delta_e", shape="doublet",
                   amplitude=1.0, duration=2.0, *, backend: str = "auto") -> InputExplorer:
    """The input explorer (:class:`InputExplorer`).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str
    input : {'delta_e', 'delta_T', 'delta_a', 'delta_r'}
    shape : {'step', 'pulse', 'doublet'}
    amplitude : float
        [-10, 10] deg (delta_T: percent of the throttle unit).
    duration : float
        [0.5, 10] s.
    backend : {'auto', 'ipympl', 'image'}
    """
    return InputExplorer(aircraft, condition, input, shape, amplitude, duration,
                         backend=backend)


# -- the yaw-damper explorer ----------------------------------------------------------------

#: Gain range of the slider [rad of rudder per rad/s of yaw rate] (K < 0 damps: N_dr < 0).
GAIN_RANGE = (-3.0, 0.0)
#: Washout time constants offered [s]; 0 means no washout.
WASHOUTS = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 10.0)
_DOUBLET = dict(amplitude=math.radians(2.0), width=2.0, t0=1.0)  # rudder doublet, 2 deg
_T_DOUBLET = np.linspace(0.0, 60.0, 601)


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


def _damper_locus(fc, washout):
    def make():
        plant = _plants(fc)["lateral"]
        gains = np.linspace(0.0, GAIN_RANGE[0], 301)
        locus = control.gain_locus(plant, gains, washout=_tau(washout))
        crit = tuple(control.gain_critical_values(plant, (0.0, GAIN_RANGE[0]),
                                                  washout=_tau(washout)))
        open_loop = control.doublet_response(plant, "delta_r", _T_DOUBLET, **_DOUBLET).x
        return locus, crit, open_loop[:, [0, 3]]
    return memo(("yaw damper", condition_key(fc), float(washout)), make)


def _levels_text(levels: dict) -> str:
    return ", ".join(f"{m} Level {q['mode']}" for m, q in levels.items())


class YawDamperExplorer(Explorer):
    """Yaw damper delta_r = -K [tau s/(tau s + 1)] r: gain and washout.

    Controls: ``gain`` K from -3 to 0 s in steps of 0.01 (K < 0 damps the Dutch roll:
    the rudder's yawing moment N_delta_r is negative), ``washout`` tau (0 = none, 1-10
    s) and ``condition``. The figure: the locus of the closed-loop roots for K from 0 to
    -3 (computed once per condition and washout) with the current roots; the sideslip
    and yaw rate after a 2 deg rudder doublet with (solid) and without (grey) the
    damper. The mode table lists the Levels (MIL-F-8785C, the condition's category).
    """

    title = "yaw damper"

    def __init__(self, aircraft="b747", condition=9, gain=-0.7, washout=3.0, *,
                 backend: str = "auto"):
        import ipywidgets as W

        self.aircraft = resolve_aircraft(aircraft)
        fc = resolve_condition(self.aircraft, condition)
        gain = _number_in(gain, *GAIN_RANGE, "gain", "s")
        if washout not in WASHOUTS:
            raise InputError(f"washout: expected one of {WASHOUTS} s (0 = none), got "
                             f"{washout!r}")
        super().__init__((9.2, 5.0), backend=backend)
        self.add_control("gain", exact_slider("gain K [s]", exact_values(*GAIN_RANGE, 2, [gain]),
                                              gain, ".2f", width="460px"))
        self.add_control("washout", W.Dropdown(
            options=[("none", 0.0)] + [(f"{w:g} s", w) for w in WASHOUTS[1:]],
            value=float(washout), description="washout τ"))
        self.add_control("condition", _condition_dropdown(self.aircraft, fc))
        c = self.controls
        self.start([[c["gain"]], [c["washout"], c["condition"]]])

    def params(self) -> YawDamperParams:
        c = self.controls
        return YawDamperParams(resolve_condition(self.aircraft, c["condition"].value),
                               c["gain"].value, c["washout"].value)

    @staticmethod
    def compute(params: YawDamperParams) -> YawDamperState:
        p = params
        K, tau = float(p.gain), _tau(p.washout)
        plant = _plants(p.fc)["lateral"]
        locus, crit, open_loop = _damper_locus(p.fc, p.washout)
        ms = control.closed_loop_modes(plant, K, washout=tau)
        category = p.fc.category or "B"
        levels = control.closed_loop_levels(plant, K, category, washout=tau)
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
            f"{peak(open_loop[:, 0]):.5f} rad without; |r| at t = 30 s "
            f"{abs(res.x[300, 3]):.6f} vs {abs(open_loop[300, 1]):.6f} rad/s",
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
        self._shown = s.locus
        return [self.locus_plot, self.open_plot, self.closed_plot]

    def draw(self, s):
        if s.locus is not self._shown:
            self.locus_plot.set_locus(s.locus, s.critical, rescale=True)
            self._shown = s.locus
            self.open_plot.update(s.t, s.open_loop, status="")
        self.closed_plot.update(s.t, s.closed_loop, status="")
        self.locus_plot.update(s.roots, s.names, s.params.gain)


def yaw_damper_explorer(aircraft="b747", condition=9, gain=-0.7, washout=3.0, *,
                        backend: str = "auto") -> YawDamperExplorer:
    """The yaw-damper explorer (:class:`YawDamperExplorer`).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str
    gain : float
        K in [-3, 0] s.
    washout : float
        tau in (0, 1, 2, 3, 4, 6, 10) s; 0 = no washout.
    backend : {'auto', 'ipympl', 'image'}
    """
    return YawDamperExplorer(aircraft, condition, gain, washout, backend=backend)

