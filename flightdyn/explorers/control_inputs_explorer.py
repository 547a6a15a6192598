"""The control-input explorer (notebook 07): choose the input (delta_e, delta_T, delta_a,
delta_r), its shape (step, pulse, doublet), amplitude and duration; the input and the
response of the scaled plant (Eqs. 5.59, 5.100) on two time scales, redrawn in place.

``compute`` is a static method on a frozen parameter dataclass (tested without widgets);
the figures come from :mod:`flightdyn.plotting`.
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
from ..modal import modes
from ..report import format_mode_table, mode_table_html
from .base import CACHE_SIZE, AircraftExplorer, ExplorerState, in_range, scaled_plant
from .controls import exact_slider

__all__ = ["INPUTS", "SHAPES", "InputParams", "InputState", "InputExplorer", "control_inputs"]

#: The inputs and the plant each drives.
INPUTS = {"delta_e": "longitudinal", "delta_T": "longitudinal", "delta_a": "lateral",
          "delta_r": "lateral"}
_INPUT_TEXT = {"delta_e": "δe (elevator)", "delta_T": "δT (throttle)",
               "delta_a": "δa (ailerons)", "delta_r": "δr (rudder)"}
SHAPES = ("step", "pulse", "doublet")
_T0 = 1.0  # the input starts at t = 1 s
#: (short, long) windows [s] and samples of the two time scales per axis
_WINDOWS = {"longitudinal": ((20.0, 401), (300.0, 601)), "lateral": ((20.0, 401), (200.0, 401))}
_AMPLITUDE = (-10.0, 10.0)  # [deg; the throttle's in %]
#: |amplitude| steps [deg or %] whose response the y-limits hold (see ``draw``)
SCALE_STEPS = (2.5, 5.0, 10.0)
_DURATION = (0.5, 10.0)  # [s]
_MARGINS = dict(left=0.1, right=0.985, bottom=0.075, top=0.955, wspace=0.3, hspace=0.45)


def _f(x: float, d: int = 5) -> str:
    """Signed fixed decimals without a negative zero."""
    return f"{round(float(x), d) + 0.0:+.{d}f}"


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
    #: the input and response at the amplitude rounded up to a step of ``SCALE_STEPS``
    #: (u, x on each time scale): what the y-limits hold (the plant is linear)
    scale_short: tuple = ()
    scale_long: tuple = ()


def _radians(input, amplitude):
    """An amplitude [deg, or % throttle] in the plant's input units [rad, or fraction]."""
    return math.radians(amplitude) if input != "delta_T" else amplitude / 100.0


@functools.lru_cache(maxsize=CACHE_SIZE)
def _scale_responses(fc, input, shape, duration, step):
    """(short, long) of (u, x): the input and the response at amplitude ``step`` [deg or
    %] (cached per condition, input, shape, duration and step)."""
    axis = INPUTS[input]
    plant = scaled_plant(fc, axis)
    out = []
    for T, n in _WINDOWS[axis]:
        t = np.linspace(0.0, T, n)
        res = _response(plant, input, shape, t, _radians(input, step), duration)
        out.append((res.u[:, [plant.inputs.index(input)]], res.x))
    return tuple(out)


def _response(plant, input, shape, t, amplitude, duration):
    """flightdyn.step_response, pulse_response or doublet_response from t = _T0 (the
    duration: a pulse's width, or each half of a doublet)."""
    if shape == "step":
        return control.step_response(plant, input, t, amplitude=amplitude, t0=_T0)
    respond = control.pulse_response if shape == "pulse" else control.doublet_response
    return respond(plant, input, t, amplitude=amplitude, width=duration, t0=_T0)


class InputExplorer(AircraftExplorer):
    """One input, one shape: what the elevator, throttle, ailerons or rudder do.

    Controls: ``condition``, ``input`` (delta_e, delta_T, delta_a, delta_r), ``shape``
    (step, pulse, doublet, starting at t = 1 s), ``amplitude`` [-10, 10] deg in steps of
    0.5, ``duration`` [0.5, 10] s in steps of 0.5 (pulse width, or each half of a
    doublet). The figure shows the input and the four scaled states (u/u0, alpha, q,
    theta or beta, p, phi, r) over 0-20 s and over the slow modes' time scale.
    """

    title = "control inputs"
    #: another condition, or an input of the other axis (its panels are shown instead)
    redraw_when = ("params.fc", "axis")

    def __init__(self, aircraft="b747", condition=None, input="delta_e", shape="doublet",
                 amplitude=1.0, duration=2.0, *, backend: str = "auto"):
        import ipywidgets as W

        super().__init__((9.2, 6.4), backend=backend)
        self._setup_aircraft(aircraft, condition)
        if input not in INPUTS:
            raise InputError(f"input: expected one of {', '.join(INPUTS)}, got {input!r}")
        if shape not in SHAPES:
            raise InputError(f"shape: expected one of {', '.join(SHAPES)}, got {shape!r}")
        amplitude = in_range(amplitude, *_AMPLITUDE, "amplitude", "deg; throttle %")
        duration = in_range(duration, *_DURATION, "duration", "s")
        self.add_control("input", W.ToggleButtons(
            options=[(_INPUT_TEXT[k], k) for k in INPUTS], value=input, description="input"))
        self.add_control("shape", W.ToggleButtons(options=list(SHAPES), value=shape,
                                                  description="shape"))
        self.add_control("amplitude", exact_slider(
            "amplitude [deg, %]", sorted({k / 2 for k in range(-20, 21)} | {amplitude}),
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
        return InputParams(self.fc, c["input"].value,
                           c["shape"].value, c["amplitude"].value, c["duration"].value)

    @staticmethod
    def compute(params: InputParams) -> InputState:
        p = params
        if p.input not in INPUTS:
            raise InputError(f"input: expected one of {', '.join(INPUTS)}, got {p.input!r}")
        if p.shape not in SHAPES:
            raise InputError(f"shape: expected one of {', '.join(SHAPES)}, got {p.shape!r}")
        axis = INPUTS[p.input]
        plant = scaled_plant(p.fc, axis)
        amp = _radians(p.input, p.amplitude)
        out = {}
        for key, (T, n) in zip(("short", "long"), _WINDOWS[axis]):
            t = np.linspace(0.0, T, n)
            res = _response(plant, p.input, p.shape, t, amp, p.duration)
            out[key] = (t, res.u[:, plant.inputs.index(p.input)], res.x)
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
            **dict(zip(("scale_short", "scale_long"), _scale_responses(
                p.fc, p.input, p.shape, p.duration,
                next(b for b in SCALE_STEPS if abs(p.amplitude) <= b + 1e-9)))),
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
            plant = scaled_plant(s.params.fc, axis)
            a_s = tuple(fig.add_subplot(gs[1 + k, 0], sharex=self._u_axes[0]) for k in range(4))
            a_l = tuple(fig.add_subplot(gs[1 + k, 1], sharex=self._u_axes[1]) for k in range(4))
            z = (s.t_short, np.zeros((s.t_short.size, 4)))
            zl = (s.t_long, np.zeros((s.t_long.size, 4)))
            plot = plotting.plot_two_time_scales(z, zl, states=plant.states,
                                                 units=plant.state_units, axes=(a_s, a_l),
                                                 separate=True, titles=("", ""))
            self._sets[axis] = (plot, a_s + a_l)
            plots.append(plot)
        return plots

    def draw(self, s, previous):
        for name, (_plot, axes) in self._sets.items():
            for ax in axes:
                ax.set_visible(name == s.axis)
        # y-limits that hold the response to the amplitude rounded up to 2.5, 5 or 10 (deg
        # or %; SCALE_STEPS) of either sign: the plant is linear, so they stay put while
        # the amplitude slider moves within a step, through zero included (a blit; a full
        # redraw costs ~0.4 s in the browser)
        (us, xs), (ul, xl) = s.scale_short, s.scale_long

        def both(x):
            return np.concatenate([x, -x])

        # the input's name where the status goes (the lines' legend is drawn once)
        self.input_plot.update(((s.t_short, s.u_short[:, None]), (s.t_long, s.u_long[:, None])),
                               status=_INPUT_TEXT[s.params.input], fit=(both(us), both(ul)))
        plot, _ = self._sets[s.axis]
        plot.update(((s.t_short, s.x_short), (s.t_long, s.x_long)), status="",
                    fit=(both(xs), both(xl)))


def control_inputs(aircraft="b747", condition=None, input="delta_e", shape="doublet",
                   amplitude=1.0, duration=2.0, *, backend: str = "auto") -> InputExplorer:
    """The input explorer (:class:`InputExplorer`).

    Parameters
    ----------
    aircraft : str or Aircraft
    condition : int or str, optional
        Default: 2 if the aircraft has it (the 747's), else its first condition.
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
