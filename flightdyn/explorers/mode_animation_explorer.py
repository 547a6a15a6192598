"""Mode-shape animation explorer: watch the airplane fly one mode (issue 16).

Choose the flight condition and the mode; a Play button (``ipywidgets.Play``, linked in
the browser to the time slider) moves an aircraft symbol along the flight path -- side
view oriented by theta for the longitudinal modes, ground track oriented by psi and a
view from behind rolled by phi for the lateral ones -- next to the time histories with
a moving cursor. An exaggeration slider scales the height (or cross-track) axis.

Built on :class:`flightdyn.explorers.base.Explorer`: ``compute`` is physics only (the
flight path of :func:`flightdyn.flight_path`, cached per condition and mode), the figure is
a :class:`flightdyn.plotting.ModeMotionPlot` whose time steps are blitted.
"""

from __future__ import annotations

import functools
import html
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import plotting
from ..aircraft import FlightCondition
from ..errors import InputError
from ..flightpath import FlightPath, flight_path, mode_span
from ..modal import modes, unstable_modes
from ..report import format_mode_table, mode_table_html
from .base import CACHE_SIZE, AircraftExplorer, ExplorerState, scaled_plant
from .controls import exact_options, exact_slider

__all__ = ["ModeShapeParams", "ModeShapeState", "ModeShapeExplorer", "mode_animation",
           "AMPLITUDE", "N_FRAMES", "EXAGGERATIONS", "PLAY_INTERVAL"]

#: Play's step [ms]. Each step is a blit (a few artists, one small image); 200 ms leaves
#: the front end time to show one frame before the next arrives (at 100 ms a frame that
#: came before the previous one had loaded replaced it unseen, which left trails of old
#: symbols with difference frames): 121 frames take 24 s.
PLAY_INTERVAL = 200

#: Size of the mode's initial condition: 0.1 of its largest scaled component (rad, or
#: u/u0), i.e. ``fd.flight_path(plant.scaled(), mode, t, amplitude=AMPLITUDE)``.
AMPLITUDE = 0.1
#: Samples of the path (time-slider steps).
N_FRAMES = 121
#: Exaggeration slider values (besides each path's own default).
EXAGGERATIONS = (1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0,
                 5000.0, 10000.0)
_AXES = ("longitudinal", "lateral")
_MARGINS = {"longitudinal": dict(left=0.1, right=0.98, bottom=0.09, top=0.97, hspace=0.4),
            "lateral": dict(left=0.1, right=0.98, bottom=0.07, top=0.975, hspace=0.45)}
_FIGSIZE = {"longitudinal": (9.2, 5.4), "lateral": (9.2, 7.0)}  # [in], a notebook column


@dataclass(frozen=True)
class ModeShapeParams:
    """Condition, axis, mode name, exaggeration [-] and current time [s]."""

    fc: FlightCondition
    axis: str
    mode: str
    exaggeration: float
    t: float


@dataclass(frozen=True, kw_only=True)
class ModeShapeState(ExplorerState):
    """The mode's flight path (``path``, :class:`~flightdyn.FlightPath`, N_FRAMES
    samples over ``fd.mode_span``), the sample ``k`` shown at time ``t`` [s], the plant
    (scaled) and its modes."""

    params: ModeShapeParams
    plant: Any
    modes: tuple
    path: FlightPath
    k: int
    t: float
    exaggeration: float


@functools.lru_cache(maxsize=CACHE_SIZE)
def mode_path(fc: FlightCondition, axis: str, mode: str) -> FlightPath:
    """The explorer's flight path of one mode (cached): amplitude AMPLITUDE, N_FRAMES
    samples over ``mode_span`` (two periods or three time constants, <= 600 s)."""
    plant = scaled_plant(fc, axis)
    t = np.linspace(0.0, mode_span(plant, mode), N_FRAMES)
    return flight_path(plant, mode, t, AMPLITUDE)


def _mode_names(fc, axis) -> list[str]:
    names = []
    for m in modes(scaled_plant(fc, axis)):
        if m.name not in names:
            names.append(m.name)
    return names


def _default_exaggeration(fp: FlightPath) -> float:
    return plotting.nice_exaggeration(fp.along, fp.h if fp.axis == "longitudinal" else fp.y)


def _e_options(extra):
    return exact_options(sorted(set(EXAGGERATIONS) | {float(extra)}), ".0f")


def _t_options(fp: FlightPath):
    return exact_options([float(v) for v in fp.t], ".1f")


class ModeShapeExplorer(AircraftExplorer):
    """Condition, mode, Play/time and exaggeration: the airplane flying one mode.

    Controls: ``condition`` (Dropdown), ``mode`` (Dropdown of the axis' modes),
    ``exaggeration`` (1 to 10000 and the path's default), ``time`` (the path's sample
    times [s]); the Play widget (``play``, not a control: it moves ``time`` in the
    browser through ``ipywidgets.jslink`` on the slider's index).
    """

    title = "mode shape"
    #: another path (mode or condition) redraws the whole figure; an exaggeration changes
    #: the path view's limits and axis label, so BlitManager redraws that axes alone
    #: (ipympl, one exaggeration sweep each: 63 against 73 ms a full draw, longitudinal;
    #: 74 against 97 ms, lateral)
    redraw_when = ("path",)

    def __init__(self, aircraft="b747", condition=None, axis: str = "longitudinal", mode=None,
                 *, exaggeration=None, backend: str = "auto"):
        import ipywidgets as W

        if axis not in _AXES:
            raise InputError(f"axis: expected 'longitudinal' or 'lateral', got {axis!r}")
        self.axis = axis
        super().__init__(_FIGSIZE[axis], backend=backend)
        fc = self._setup_aircraft(aircraft, condition)
        names = _mode_names(fc, axis)
        mode = names[0] if mode is None else mode
        if mode not in names:
            raise InputError(f"mode: {mode!r} is not a {axis} mode of {fc.label}; "
                             f"choose one of {names}")
        fp = mode_path(fc, axis, mode)
        e = _default_exaggeration(fp) if exaggeration is None else exaggeration
        if isinstance(e, bool) or not isinstance(e, (int, float)) or not np.isfinite(e) \
                or e <= 0:
            raise InputError(f"exaggeration: expected a positive number, got {exaggeration!r}")
        # widths: the three of the first row fit the 934 px explorer box (920 px figure)
        self.add_control("mode", W.Dropdown(options=names, value=mode, description="mode",
                                            layout=W.Layout(width="230px")))
        self.add_control("exaggeration", W.SelectionSlider(
            options=_e_options(e), value=float(e), description="exaggeration \u00d7",
            style={"description_width": "initial"}, layout=W.Layout(width="360px")))
        self.add_control("time", exact_slider("t [s]", [float(v) for v in fp.t],
                                              float(fp.t[0]), ".1f", width="520px"))
        self.play = W.Play(value=0, min=0, max=N_FRAMES - 1, step=1, interval=PLAY_INTERVAL,
                           description="play")
        self.play.add_class("flightdyn-play")
        # in the browser: Play moves the slider's index; the slider's value comes back
        self.play_link = W.jslink((self.play, "value"), (self.controls["time"], "index"))
        c = self.controls
        self.start([[c["condition"], c["mode"], c["exaggeration"]], [self.play, c["time"]]])

    def params(self) -> ModeShapeParams:
        c = self.controls
        return ModeShapeParams(self.fc, self.axis, c["mode"].value, c["exaggeration"].value,
                               c["time"].value)

    def linked(self, name, value):
        if name not in ("condition", "mode"):
            return {}
        fc = self.aircraft.condition(value) if name == "condition" else self.fc
        resets = {}
        mode = self.controls["mode"].value if name == "condition" else value
        if name == "condition":
            names = _mode_names(fc, self.axis)
            mode = mode if mode in names else names[0]
            resets["mode"] = (names, mode)
        fp = mode_path(fc, self.axis, mode)
        e = _default_exaggeration(fp)
        resets["exaggeration"] = (_e_options(e), e)
        resets["time"] = (_t_options(fp), float(fp.t[0]))
        return resets

    @staticmethod
    def compute(params: ModeShapeParams) -> ModeShapeState:
        fc, axis, mode = params.fc, params.axis, params.mode
        plant = scaled_plant(fc, axis)
        ms = modes(plant)
        fp = mode_path(fc, axis, mode)
        k = int(np.argmin(np.abs(fp.t - params.t)))
        m = next(x for x in ms if x.name == mode)
        lam = complex(m.eigenvalue)
        growing = unstable_modes([m])
        e = float(params.exaggeration)
        if axis == "longitudinal":
            where = (f"h = {fp.h[k]:+.2f} ft, x = {fp.x[k]:+.2f} ft, u = {fp.u[k]:+.3f} ft/s, "
                     f"theta = {fp.theta[k]:+.4f} rad, alpha = {fp.alpha[k]:+.4f} rad, "
                     f"gamma = {fp.gamma[k]:+.4f} rad")
            view = f"side view, height scale x{e:g}"
        else:
            where = (f"y = {fp.y[k]:+.2f} ft, psi = {fp.psi[k]:+.4f} rad, "
                     f"phi = {fp.phi[k]:+.4f} rad, beta = {fp.beta[k]:+.4f} rad")
            view = f"ground track (cross-track scale x{e:g}) and view from behind"
        table = format_mode_table(ms)
        kind = "unstable" if growing else "stable"
        headline = f"{fc.label}, {mode}, t = {fp.t[k]:.1f} s"
        summary = "\n".join([
            f"{fc.label}: {mode} mode, lambda = {lam.real:.5f} {lam.imag:+.5f}i 1/s ({kind})",
            f"initial condition: {AMPLITUDE:g} x the mode's eigenvector (largest scaled "
            f"component); path over 0-{fp.t[-1]:.1f} s",
            f"t = {fp.t[k]:.1f} s: {where}",
            f"figure: {view}; time histories with the cursor at t = {fp.t[k]:.1f} s",
        ])
        status = (f"<b>{html.escape(mode)}, t = {fp.t[k]:.1f} s, exaggeration "
                  f"\u00d7{e:g}</b> \u2014 {html.escape(kind)}")
        return ModeShapeState(params=params, plant=plant, modes=ms, path=fp, k=k,
                              t=float(fp.t[k]), exaggeration=e, headline=headline,
                              summary=summary, status_html=status, mode_table_text=table,
                              mode_table_html=mode_table_html(ms))

    def build(self, fig, s):
        self.plot = plotting.plot_mode_motion(s.path, fig=fig, exaggeration=s.exaggeration,
                                     margins=_MARGINS[self.axis])
        return [self.plot]

    def draw(self, s, previous):
        # the same path at the same exaggeration: a time step moves only the animated
        # symbols and cursor; another mode, condition or scale redraws the path
        self.plot.update(s.path, exaggeration=s.exaggeration, k=s.k)


def mode_animation(aircraft="b747", condition=None, axis: str = "longitudinal",
                        mode=None, *, exaggeration=None,
                        backend: str = "auto") -> ModeShapeExplorer:
    """Play a mode: the aircraft moving along its flight path, with time histories.

    Parameters
    ----------
    aircraft : str or Aircraft
        'b747' or an Aircraft.
    condition : int or str, optional
        Flight condition (2, 5, 7, 9, 10 for the 747).
        Default: 2 if the aircraft has it (the 747's), else its first condition.
    axis : {'longitudinal', 'lateral'}
    mode : str, optional
        'short period', 'phugoid' / 'dutch roll', 'roll', 'spiral'; default the first.
    exaggeration : float, optional
        Height (side view) or cross-track (ground track) scale factor; default a round
        value that makes the path fill the view.
    backend : {'auto', 'ipympl', 'image'}

    Raises
    ------
    InputError
        Unknown aircraft, condition, axis or mode, or a bad exaggeration.
    """
    return ModeShapeExplorer(aircraft, condition, axis, mode, exaggeration=exaggeration,
                             backend=backend)
