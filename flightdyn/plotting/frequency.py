"""Frequency-domain figures: Bode plots and pole-zero maps (issue 15).

Plot functions take flightdyn's result dataclasses (:class:`flightdyn.FrequencyResponse`,
:class:`flightdyn.TransferFunction`) and compute no physics. They draw on the axes given
(``axes=(mag_ax, phase_ax)`` for a Bode plot, ``ax`` for a pole-zero map) or on a new
:class:`matplotlib.figure.Figure` outside pyplot, and return an object holding what they
drew, with the plot protocol of :class:`~flightdyn.plotting.base.Drawn`
(``update(result)``: same artists, new data; ``artists``; ``animated``).

Importing this module changes no global state (no rcParams, no style, no pyplot).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from matplotlib.figure import Figure

from ..errors import InputError
from .base import Drawn, new_figure
from .splane import SPlaneGrid

__all__ = ["BodePlot", "PoleZeroPlot", "plot_bode", "plot_pole_zero"]

_COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")
_MARK_COLOR = "#808080"


def _responses(responses) -> list:
    from ..control import FrequencyResponse

    items = [responses] if isinstance(responses, FrequencyResponse) else list(responses)
    if not items or not all(isinstance(r, FrequencyResponse) for r in items):
        raise InputError("responses: expected a FrequencyResponse or a sequence of them "
                         "(fd.frequency_response(tf, w))")
    return items


def _padded(lo: float, hi: float, step: float) -> tuple[float, float]:
    """Limits on multiples of ``step`` around [lo, hi] (at least one step wide)."""
    a, b = step * np.floor(lo / step), step * np.ceil(hi / step)
    return (float(a), float(b if b > a else a + step))


@dataclass(eq=False, repr=False)
class BodePlot(Drawn):
    """Magnitude [dB] and phase [deg] against frequency [rad/s], log frequency axis.

    Attributes
    ----------
    figure : Figure
    mag_ax, phase_ax : Axes
    mag_lines, phase_lines : list of Line2D
        One per response: x = w [rad/s], y = magnitude [dB] / phase [deg].
    marks : list of Line2D
        Vertical lines at marked frequencies (e.g. the natural frequencies of the modes).
    """

    figure: Figure
    mag_ax: object
    phase_ax: object
    mag_lines: list
    phase_lines: list
    marks: list = field(default_factory=list)
    owns_figure: bool = False

    @property
    def animated(self) -> list:
        return [*self.mag_lines, *self.phase_lines]

    @property
    def artists(self) -> list:
        return [*self.mag_lines, *self.phase_lines, *self.marks]

    def update(self, responses) -> None:
        """New data on the same lines (as many responses as drawn); the limits move only
        when the data leave them."""
        items = _responses(responses)
        if len(items) != len(self.mag_lines):
            raise InputError(f"responses: this plot has {len(self.mag_lines)} lines, got "
                             f"{len(items)} responses")
        for fr, m, p in zip(items, self.mag_lines, self.phase_lines):
            m.set_data(fr.w, fr.magnitude_db)
            p.set_data(fr.w, fr.phase_deg)
        self._fit(items, only_if_outside=True)

    def _fit(self, items, only_if_outside: bool = False) -> None:
        w = np.concatenate([fr.w for fr in items])
        mag = np.concatenate([fr.magnitude_db[np.isfinite(fr.magnitude_db)] for fr in items])
        ph = np.concatenate([fr.phase_deg for fr in items])
        want_m = _padded(float(mag.min()), float(mag.max()), 10.0) if mag.size else (-1, 1)
        want_p = _padded(float(ph.min()), float(ph.max()), 45.0)
        for ax, want in ((self.mag_ax, want_m), (self.phase_ax, want_p)):
            lo, hi = ax.get_ylim()
            if only_if_outside and lo <= want[0] and hi >= want[1]:
                continue
            ax.set_ylim(*want)
            ax.set_xlim(float(w.min()), float(w.max()))
        self.phase_ax.set_yticks(np.arange(want_p[0], want_p[1] + 1, 90.0 if
                                           want_p[1] - want_p[0] > 360 else 45.0))


def plot_bode(responses, *, axes=None, labels: Sequence[str] | None = None,
              marks: Sequence[tuple[str, float]] = (), styles: Sequence[dict] | None = None,
              title: str | None = None) -> BodePlot:
    """Bode plot of one or more frequency responses (``fd.frequency_response``).

    Parameters
    ----------
    responses : FrequencyResponse or sequence of them
    axes : (Axes, Axes), optional
        (magnitude axes, phase axes); a new figure with both if omitted.
    labels : sequence of str, optional
        Legend entries, one per response (default 'output/input').
    marks : sequence of (label, w)
        Vertical dashed lines at frequencies w [rad/s], e.g.
        ``[("short period", 0.88), ("phugoid", 0.134)]``.
    styles : sequence of dict, optional
        Line keyword arguments per response (e.g. ``{"ls": "--"}``).
    title : str, optional

    Returns
    -------
    BodePlot
        ``.update(responses)`` changes the same lines.
    """
    items = _responses(responses)
    if labels is not None and len(labels) != len(items):
        raise InputError(f"labels: expected {len(items)} labels, one per response, got "
                         f"{len(labels)}")
    if styles is not None and len(styles) != len(items):
        raise InputError(f"styles: expected {len(items)} dicts, one per response")
    owns = axes is None
    if axes is None:
        mag_ax, phase_ax = new_figure((7.0, 5.0)).subplots(2, 1, sharex=True)
    else:
        try:
            mag_ax, phase_ax = axes
        except (TypeError, ValueError):
            raise InputError("axes: expected a pair (magnitude axes, phase axes)") from None
    mags, phases = [], []
    for i, fr in enumerate(items):
        kw = dict(color=_COLORS[i % len(_COLORS)], lw=1.6)
        kw.update(styles[i] if styles is not None else {})
        label = labels[i] if labels is not None else f"{fr.output}/{fr.input}"
        mags.append(mag_ax.semilogx(fr.w, fr.magnitude_db, label=label, **kw)[0])
        phases.append(phase_ax.semilogx(fr.w, fr.phase_deg, **kw)[0])
    drawn_marks = []
    for name, wm in marks:
        for ax in (mag_ax, phase_ax):
            drawn_marks.append(ax.axvline(float(wm), color=_MARK_COLOR, lw=0.8, ls="--",
                                          zorder=0.5))
        mag_ax.annotate(name, (float(wm), 1.0), xycoords=("data", "axes fraction"),
                        xytext=(3, -3), textcoords="offset points", ha="left", va="top",
                        fontsize=8, color="#505050", rotation=90)
    mag_ax.set_ylabel("magnitude [dB]")
    phase_ax.set_ylabel("phase [deg]")
    phase_ax.set_xlabel(r"$\omega$ [rad/s]")
    for ax in (mag_ax, phase_ax):
        ax.grid(True, which="both", color="#dddddd", lw=0.5)
    mag_ax.legend(loc="lower left", fontsize=8)
    if title:
        mag_ax.set_title(title, fontsize=10)
    drawn = BodePlot(mag_ax.figure, mag_ax, phase_ax, mags, phases, drawn_marks, owns)
    drawn._fit(items)
    return drawn


# -- pole-zero map ----------------------------------------------------------------------------

@dataclass(eq=False, repr=False)
class PoleZeroPlot(Drawn):
    """Poles (x) and zeros (o) of a transfer function in the s-plane.

    Attributes
    ----------
    figure : Figure
    ax : Axes
    poles, zeros : PathCollection
        Offsets (Re, Im) [1/s].
    grid : SPlaneGrid or None
    """

    figure: Figure
    ax: object
    poles: object
    zeros: object
    grid: object = None
    owns_figure: bool = False

    @property
    def animated(self) -> list:
        return [self.poles, self.zeros]

    def update(self, tf) -> None:
        """Move the same markers to the poles and zeros of ``tf``."""
        p, z = _pz(tf)
        self.poles.set_offsets(p)
        self.zeros.set_offsets(z)


def _pz(tf):
    from ..control import TransferFunction

    if not isinstance(tf, TransferFunction):
        raise InputError(f"tf: expected a TransferFunction (fd.transfer_function), got "
                         f"{type(tf).__name__}")
    p = np.column_stack([tf.poles.real, tf.poles.imag]) if tf.poles.size else np.zeros((0, 2))
    z = np.column_stack([tf.zeros.real, tf.zeros.imag]) if tf.zeros.size else np.zeros((0, 2))
    return p, z


def plot_pole_zero(tf, *, ax=None, grid: bool = True, xlim=None, ylim=None,
                   title: str | None = None) -> PoleZeroPlot:
    """Pole-zero map of a transfer function (``fd.transfer_function``).

    Parameters
    ----------
    tf : TransferFunction
    ax : Axes, optional
    grid : bool
        Draw the constant-zeta / constant-wn grid (:class:`flightdyn.plotting.SPlaneGrid`).
    xlim, ylim : (float, float), optional
        View [1/s]; default fits every pole and zero.
    title : str, optional
        Default: the transfer function's name, 'output/input'.

    Returns
    -------
    PoleZeroPlot
        ``.update(tf)`` moves the same markers.
    """
    p, z = _pz(tf)
    owns = ax is None
    if ax is None:
        ax = new_figure((4.5, 4.0)).add_subplot()
    poles = ax.scatter(p[:, 0], p[:, 1], marker="x", s=60, c="#d62728", linewidths=1.6,
                       zorder=4, label="poles")
    zeros = ax.scatter(z[:, 0], z[:, 1], marker="o", s=50, facecolors="none",
                       edgecolors="#1f77b4", linewidths=1.4, zorder=4, label="zeros")
    pts = np.vstack([p, z, [[0.0, 0.0]]])
    if xlim is None:
        span = max(float(np.ptp(pts[:, 0])), float(np.ptp(pts[:, 1])), 1e-3)
        xlim = (float(pts[:, 0].min()) - 0.1 * span, float(pts[:, 0].max()) + 0.1 * span)
    if ylim is None:
        r = max(float(np.max(np.abs(pts[:, 1]))), 0.05 * (xlim[1] - xlim[0]))
        ylim = (-1.15 * r, 1.15 * r)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(r"Re($s$) [1/s]")
    ax.set_ylabel(r"Im($s$) [rad/s]")
    ax.set_title(title if title is not None else f"{tf.output}/{tf.input}", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    s_grid = SPlaneGrid(ax) if grid else None
    return PoleZeroPlot(ax.figure, ax, poles, zeros, s_grid, owns)
