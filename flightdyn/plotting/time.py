"""Time responses: one or two time scales, spring-mass-damper families (Figs. 5.2-5.4,
5.6, 5.8, 5.9). Plot functions take ``ax``/``axes`` (or make a new Figure), return a plot
object with the plot protocol (:class:`~flightdyn.plotting.base.Drawn`): ``update(result)``
changes the same artists in place. Re-exported by
:mod:`flightdyn.plotting`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from matplotlib.figure import Figure

from .base import (
    UNSTABLE_COLOR,
    Drawn,
    new_figure,
    readable_ylim,
    state_color,
    state_label,
    status_label,
    sticky_ylim,
    with_clipped,
)

__all__ = ["TimeResponsePlot", "TwoTimeScalePlot", "FamilyPlot", "plot_response",
           "plot_two_time_scales", "plot_damping_family"]


def _as_t_x(t, x=None):
    """(t, x) from a Response-like object (``.t``, ``.x``), a (t, x) pair or arrays."""
    if x is None and isinstance(t, tuple) and len(t) == 2:
        t, x = t
    if x is None and hasattr(t, "t") and hasattr(t, "x"):
        return np.asarray(t.t, dtype=float), np.asarray(t.x, dtype=float)
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.shape[0] != t.shape[0] and x.shape[1] == t.shape[0]:
        x = x.T
    if x.shape[0] != t.shape[0]:
        raise ValueError(f"x: expected {t.shape[0]} rows to match t, got shape {x.shape}")
    return t, x


def _response_meta(resp, states, units):
    if states is None:
        states = getattr(resp, "states", None)
    if units is None:
        units = getattr(resp, "state_units", None)
    return states, units


def _response_status(resp, clipped: bool) -> str:
    """Status text of a Response: its ``message`` when unstable ('unstable: ...')."""
    message = getattr(resp, "message", "")
    if getattr(resp, "stable", True) is False and message:
        return with_clipped(message, clipped)
    unstable = getattr(resp, "unstable_modes", None)
    if not unstable and getattr(resp, "stable", True) is False:
        unstable = ("a mode",)
    return status_label(unstable or (), clipped)



# -- time responses ------------------------------------------------------------------

@dataclass(eq=False, repr=False)
class TimeResponsePlot(Drawn):
    """Time histories of the states, one overlaid panel or one panel per state.

    Attributes
    ----------
    figure : Figure
    axes : tuple of Axes
    lines : dict
        State name -> Line2D (x: t [s], y: the state in its units).
    states, units : tuple of str
    status : Text
        'unstable: <mode>, t_double = ... s' when a mode is unstable, else ''.
    growth : float
        When unstable, the y-range is limited to ``growth`` times the largest initial
        value (keeps the early motion readable); the lines run off the axes.
    clipped : bool
        True if the last update limited the y-range.
    """

    figure: Figure
    axes: tuple
    lines: dict
    states: tuple
    units: tuple
    status: object
    owns_figure: bool = False
    growth: float = 5.0
    clipped: bool = False
    _panel_of: dict = field(default_factory=dict)
    #: Keep the current y-limits while the new data fit and fill at least 40 % of them
    #: (fewer rescales, so fewer full redraws, while a slider is dragged).
    sticky: bool = True

    @property
    def animated(self) -> list:
        return [*self.lines.values(), self.status]

    @property
    def artists(self) -> list:
        return self.animated

    def update(self, result, *, status: str | None = None, unstable: bool | None = None,
               fit=None) -> None:
        """Put new data in the same lines, rescale readably, set the status text.

        Parameters
        ----------
        result : Response or (t, x)
            A Response (``.t`` [s], ``.x``, ``.unstable_modes``/``.stable``), or times
            [s] and states, shape (len(t), n), in the plot's order.
        status : str, optional
            Status text; by default built from the Response's unstable modes.
        unstable : bool, optional
            Limit the y-range growth (default: a non-empty status or an unstable Response).
        fit : array_like, shape (M, n), optional
            Values whose range the y-limits hold instead of the data's own (which must lie
            within it), e.g. the response to a rounded-up input amplitude of either sign:
            the limits then stay put while a slider scales the data.
        """
        resp = None if isinstance(result, tuple) else result
        t_arr, x_arr = _as_t_x(result)
        if x_arr.shape[1] != len(self.states):
            raise ValueError(f"x: expected {len(self.states)} columns, got {x_arr.shape[1]}")
        if unstable is None:
            if resp is not None:
                unstable = getattr(resp, "stable", True) is False or bool(
                    getattr(resp, "unstable_modes", ()))
            else:
                unstable = bool(status) and "unstable" in status
        for j, s in enumerate(self.states):
            self.lines[s].set_data(t_arr, x_arr[:, j])
        if t_arr.size > 1:
            xlim = (float(t_arr[0]), float(t_arr[-1]))
            for ax in self.axes:
                if ax.get_xlim() != xlim:  # unchanged limits: no callbacks, no re-layout
                    ax.set_xlim(*xlim)
        self.clipped = False
        x0 = np.abs(x_arr[0]) if x_arr.shape[0] else np.zeros(len(self.states))
        overall = float(np.nanmax(x0)) if x0.size and np.nanmax(x0) > 0 else 0.0
        if overall == 0.0 and x_arr.size:
            head = x_arr[: max(2, x_arr.shape[0] // 10)]
            overall = float(np.nanmax(np.abs(head))) or 1.0
        span = x_arr if fit is None else np.asarray(fit, dtype=float).reshape(-1, x_arr.shape[1])
        for ax in self.axes:
            cols = [j for j, s in enumerate(self.states) if self._panel_of[s] is ax]
            ref = float(np.nanmax(x0[cols])) if cols else 0.0
            ref = ref if ref > 0 else overall
            cap = self.growth * ref if unstable else None
            ylim, clipped = readable_ylim(span[:, cols], cap)
            self.clipped |= clipped
            if self.sticky:
                ylim = sticky_ylim(ax.get_ylim(), ylim, span[:, cols], cap)
            if ax.get_ylim() != tuple(ylim):
                ax.set_ylim(*ylim)
        if status is None:
            status = _response_status(resp, self.clipped) if resp is not None else ""
        else:
            status = with_clipped(status, self.clipped)
        self.status.set_text(status)
        self.status.set_color(UNSTABLE_COLOR if "unstable" in status else "#333333")


def plot_response(t, x=None, *, states=None, units=None, ax=None, axes=None,
                  separate: bool = False, title: str | None = None, status: str | None = None,
                  growth: float = 5.0, legend: bool = True) -> TimeResponsePlot:
    """Time histories of the states (Figs. 5.4, 5.8, 5.9).

    Parameters
    ----------
    t : array_like [s] or Response
        Times, or a :class:`flightdyn.response.Response` (then ``x``, ``states``
        and ``units`` come from it).
    x : array_like, shape (len(t), n)
        State histories, e.g. (u/u0 [-], alpha [rad], q [rad/s], theta [rad]).
    states, units : sequence of str
        State names and units (legend / axis labels).
    ax : Axes, optional
        One axes for all states overlaid (``separate=False``).
    axes : sequence of Axes, optional
        One axes per state (``separate=True``).
    separate : bool
        One panel per state instead of one overlaid panel.
    title, status : str, optional
    growth : float
        Y-range limit for an unstable response, times the largest initial value.

    Returns
    -------
    TimeResponsePlot
        ``.update(response)`` (or ``.update((t, x))``) changes the same lines.
    """
    t_arr, x_arr = _as_t_x(t, x)
    states, units = _response_meta(t if x is None else None, states, units)
    n = x_arr.shape[1]
    states = tuple(states) if states is not None else tuple(f"x{i + 1}" for i in range(n))
    units = tuple(units) if units is not None else ("",) * n
    if len(states) != n:
        raise ValueError(f"states: expected {n} names, got {len(states)}")
    owns = False
    if separate:
        if axes is None:
            fig = new_figure(figsize=(7.0, 1.6 * n + 0.6))
            axes = tuple(fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0])
            owns = True
        axes = tuple(axes)
        if len(axes) != n:
            raise ValueError(f"axes: expected {n} axes (one per state), got {len(axes)}")
        panel_of = dict(zip(states, axes))
    else:
        if ax is None:
            fig = new_figure(figsize=(7.0, 4.0))
            ax = fig.add_subplot()
            owns = True
        axes = (ax,)
        panel_of = dict.fromkeys(states, ax)
    fig = axes[0].figure
    lines = {}
    for s, u in zip(states, units):
        a = panel_of[s]
        (lines[s],) = a.plot([], [], color=state_color(s), lw=1.4, label=state_label(s, u))
    for a in axes:
        a.axhline(0.0, color="#909090", lw=0.6, zorder=0.5)
        a.grid(True, lw=0.4, alpha=0.5)
        if separate:
            s = next(s for s in states if panel_of[s] is a)
            a.set_ylabel(state_label(s, units[states.index(s)]))
    axes[-1].set_xlabel("t [s]")
    if legend and not separate:
        # right half only: the traces start at t = 0 on the left (issue 12: legends over
        # the traces at t = 0)
        axes[0].legend(loc="upper right", fontsize=8, ncols=min(n, 2), framealpha=0.85)
    if title:
        axes[0].set_title(title, fontsize=10)
    status_text = axes[0].text(0.01, 0.02, "", transform=axes[0].transAxes, fontsize=8,
                               ha="left", va="bottom", color=UNSTABLE_COLOR, zorder=5,
                               bbox=dict(fc="white", ec="none", alpha=0.8, pad=1.5))
    drawn = TimeResponsePlot(fig, axes, lines, states, units, status_text, owns, growth,
                             _panel_of=panel_of)
    drawn.update(t if x is None else (t_arr, x_arr), status=status)
    return drawn


@dataclass(eq=False, repr=False)
class TwoTimeScalePlot(Drawn):
    """The same response on two time scales (Figs. 5.6 a/b; roll vs spiral, Figs. 5.8/5.9).

    Attributes
    ----------
    figure : Figure
    short, long : TimeResponsePlot
        The fast (seconds) and slow (minutes) views.
    """

    figure: Figure
    short: TimeResponsePlot
    long: TimeResponsePlot
    owns_figure: bool = False

    @property
    def axes(self) -> tuple:
        return (*self.short.axes, *self.long.axes)

    @property
    def lines(self) -> dict:
        """'short' / 'long' -> dict state -> Line2D."""
        return {"short": self.short.lines, "long": self.long.lines}

    @property
    def animated(self) -> list:
        return [*self.short.animated, *self.long.animated]

    @property
    def artists(self) -> list:
        return [*self.short.artists, *self.long.artists]

    def update(self, result, *, status: str | None = None,
               unstable: bool | None = None, fit=(None, None)) -> None:
        """New data in both views: ``result`` is the pair (short, long), each a Response
        or a (t, x) pair, and ``fit`` a pair of :meth:`TimeResponsePlot.update`'s."""
        if not (isinstance(result, tuple) and len(result) == 2):
            raise ValueError("result: expected the pair (short, long) of Responses or "
                             "(t, x) pairs")
        for view, data, f in zip((self.short, self.long), result, fit):
            view.update(data, status=status, unstable=unstable, fit=f)


def plot_two_time_scales(short, long, *, states=None, units=None, axes=None,
                         titles=("(a) short time scale", "(b) long time scale"),
                         separate: bool = False, status: str | None = None,
                         growth: float = 5.0) -> TwoTimeScalePlot:
    """A response on a short and a long time scale side by side (Fig. 5.6).

    Parameters
    ----------
    short, long : Response or (t, x)
        The response sampled over a short window (e.g. 0-20 s, short period or roll)
        and a long one (e.g. 0-600 s, phugoid or spiral).
    states, units : sequence of str, optional
        Taken from the Responses when omitted.
    axes : (Axes, Axes) or two sequences of per-state Axes, optional
        Where to draw; by default a new figure with two columns.
    separate : bool
        One panel per state in each column.

    Returns
    -------
    TwoTimeScalePlot
        ``.update((short, long))`` changes the same lines.
    """
    def split(d):
        return (d, None) if not isinstance(d, tuple) else d

    ts, xs = split(short)
    n = _as_t_x(ts, xs)[1].shape[1]
    owns = False
    if axes is None:
        owns = True
        if separate:
            fig = new_figure(figsize=(10.0, 1.5 * n + 0.8))
            grid = fig.subplots(n, 2, squeeze=False)
            axes = (tuple(grid[:, 0]), tuple(grid[:, 1]))
        else:
            fig = new_figure(figsize=(10.0, 3.8))
            axes = tuple(fig.subplots(1, 2))
    a_short, a_long = axes
    kw = dict(states=states, units=units, separate=separate, status=status, growth=growth)
    if separate:
        p_short = plot_response(ts, xs, axes=a_short, title=titles[0], **kw)
        tl, xl = split(long)
        p_long = plot_response(tl, xl, axes=a_long, title=titles[1], **kw)
    else:
        p_short = plot_response(ts, xs, ax=a_short, title=titles[0], **kw)
        tl, xl = split(long)
        p_long = plot_response(tl, xl, ax=a_long, title=titles[1], legend=False, **kw)
    return TwoTimeScalePlot(p_short.figure, p_short, p_long, owns)


# -- spring-mass-damper family ----------------------------------------------------------

@dataclass(eq=False, repr=False)
class FamilyPlot(Drawn):
    """One curve per damping ratio against dimensionless time (Figs. 5.2, 5.3).

    Attributes
    ----------
    figure : Figure
    ax : Axes
    lines : list of Line2D
        One per zeta, in the order given.
    zetas : tuple of float
    """

    figure: Figure
    ax: object
    lines: list
    zetas: tuple
    owns_figure: bool = False

    @property
    def animated(self) -> list:
        return list(self.lines)

    def update(self, result, *, zetas=None) -> None:
        """New curves (same number) in the same lines; relabels if ``zetas`` given.

        ``result`` is the pair (t_hat, responses) of
        :func:`flightdyn.spring_mass_damper_family`: dimensionless times and one row of
        x(t_hat) per damping ratio."""
        t_hat, responses = result
        t_hat = np.asarray(t_hat, dtype=float)
        responses = np.atleast_2d(np.asarray(responses, dtype=float))
        if responses.shape[0] != len(self.lines):
            raise ValueError(f"responses: expected {len(self.lines)} rows, "
                             f"got {responses.shape[0]}")
        for line, y in zip(self.lines, responses):
            line.set_data(t_hat, y)
        if zetas is not None:
            self.zetas = tuple(float(z) for z in zetas)
            for line, z in zip(self.lines, self.zetas):
                line.set_label(rf"$\zeta$ = {z:g}")
        self.ax.set_xlim(float(t_hat[0]), float(t_hat[-1]))
        self.ax.set_ylim(*readable_ylim(responses, None)[0])


def plot_damping_family(t_hat, responses, zetas, *, ax=None,
                        perturbation: str = "displacement", title: str | None = None,
                        legend: bool = True) -> FamilyPlot:
    """Spring-mass-damper responses x(t_hat) for several zeta (Figs. 5.2, 5.3).

    Parameters
    ----------
    t_hat : array_like
        Dimensionless time t_hat = wn t (Eq. 5.15).
    responses : array_like, shape (len(zetas), len(t_hat))
        x(t_hat) for each zeta, e.g. from ``spring_mass_damper_family``.
    zetas : sequence of float
        Damping ratios (labels).
    perturbation : {'displacement', 'velocity'}
        Only names the initial condition in the title: x(0) = 1 or dx/dt(0) = 1.

    Returns
    -------
    FamilyPlot
        ``.update((t_hat, responses))`` changes the same lines.
    """
    if perturbation not in ("displacement", "velocity"):
        raise ValueError(f"perturbation: expected 'displacement' or 'velocity', "
                         f"got {perturbation!r}")
    responses = np.atleast_2d(np.asarray(responses, dtype=float))
    zetas = tuple(float(z) for z in zetas)
    if responses.shape[0] != len(zetas):
        raise ValueError(f"responses: expected {len(zetas)} rows (one per zeta), "
                         f"got {responses.shape[0]}")
    owns = ax is None
    if ax is None:
        fig = new_figure(figsize=(6.0, 4.0))
        ax = fig.add_subplot()
    cmap_vals = np.linspace(0.0, 0.85, max(len(zetas), 2))
    import matplotlib as mpl  # colormap registry only (no state change)

    cmap = mpl.colormaps["viridis"]
    lines = [ax.plot([], [], color=cmap(c), lw=1.4, label=rf"$\zeta$ = {z:g}")[0]
             for z, c in zip(zetas, cmap_vals)]
    ax.axhline(0.0, color="#909090", lw=0.6, zorder=0.5)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlabel(r"$\hat{t} = \omega_n t$")
    ax.set_ylabel(r"$x$")
    if title is None:
        title = (r"displacement perturbation: $x(0) = 1$, $\dot{x}(0) = 0$"
                 if perturbation == "displacement"
                 else r"velocity perturbation: $\dot{x}(0) = 1$, $x(0) = 0$")
    ax.set_title(title, fontsize=10)
    drawn = FamilyPlot(ax.figure, ax, lines, zetas, owns)
    drawn.update((t_hat, responses))
    if legend:
        ax.legend(loc="upper right", fontsize=8)
    return drawn
