"""Figures of the chapter: every plot function and plot object of flightdyn.

One module per figure kind, all re-exported here (``fd.plotting.<name>``):
:mod:`~flightdyn.plotting.base` (colours per mode and state, labels, the plot-object
base, :class:`BlitManager`, the explorers' figure), :mod:`~flightdyn.plotting.time` (time
responses on one or two time scales, spring-mass-damper families: Figs. 5.2-5.4, 5.6,
5.8, 5.9), :mod:`~flightdyn.plotting.splane` (s-plane grid, roots, phasors, root loci:
Figs. 5.5, 5.7, 5.10-5.12), :mod:`~flightdyn.plotting.levels` (MIL-F-8785C Level
regions, CAP, design map), :mod:`~flightdyn.plotting.frequency` (Bode plots, pole-zero
maps) and :mod:`~flightdyn.plotting.flightpath` (where the airplane goes: side view,
ground track, view from behind, animation).

Plot functions take flightdyn's results (or arrays) and compute no physics
(tests/test_layers.py checks it); they draw on ``ax`` (or ``axes``) when one is given and
otherwise on a new :class:`matplotlib.figure.Figure` (never pyplot's current figure). Each
returns a plot object with the one plot protocol (:class:`~flightdyn.plotting.base.Drawn`):
``update(result)`` puts another result of the same kind in the same artists (what the
explorers of :mod:`flightdyn.explorers` call on a slider move), ``artists`` lists what it
drew and ``animated`` what changes on a move, for :class:`BlitManager`. The results have
``.plot(ax=None)``: ``fd.sweep(...).plot()``, ``fd.level_regions(mode, fc).plot(ax)``.

matplotlib is imported only in this package. Importing it changes no global state (no
rcParams, no style, no pyplot).
"""

from __future__ import annotations

from .base import (
    GRID_COLOR,
    MODE_COLORS,
    MODE_LINESTYLES,
    PARAMETER_LABELS,
    PARAMETER_TEXT,
    STATE_COLORS,
    STATE_LABELS,
    UNSTABLE_COLOR,
    BlitManager,
    Drawn,
    active_backend,
    as_complex,
    as_xy,
    canvas_png,
    close_figure,
    explorer_figure,
    figure_png,
    mode_color,
    mode_linestyle,
    new_figure,
    nice_ceil,
    nice_step,
    parameter_label,
    readable_ylim,
    state_color,
    state_label,
    status_label,
    sticky_ylim,
    with_clipped,
)
from .flightpath import (
    REAR_VIEW,
    SIDE_VIEW,
    TOP_VIEW,
    GroundTrackPlot,
    ModeMotionPlot,
    RearViewPlot,
    VerticalPathPlot,
    animate_mode,
    mode_animation_html,
    nice_exaggeration,
    plot_ground_track,
    plot_mode_motion,
    plot_rear_view,
    plot_vertical_path,
)
from .frequency import (
    BodePlot,
    PoleZeroPlot,
    plot_bode,
    plot_pole_zero,
)
from .levels import (
    LEVEL_COLORS,
    LEVEL_HATCHES,
    CapPlot,
    DesignMapPlot,
    DesignPointPlot,
    LevelRegions,
    plot_cap,
    plot_design_map,
    plot_design_point,
    plot_level_regions,
)
from .splane import (
    LocusPlot,
    PhasorPlot,
    RootsPlot,
    SPlaneGrid,
    plot_phasor,
    plot_root_locus,
    plot_roots,
)
from .time import (
    FamilyPlot,
    TimeResponsePlot,
    TwoTimeScalePlot,
    plot_damping_family,
    plot_response,
    plot_two_time_scales,
)

__all__ = [
    # base
    "MODE_COLORS", "STATE_COLORS", "STATE_LABELS", "PARAMETER_LABELS", "PARAMETER_TEXT",
    "UNSTABLE_COLOR", "GRID_COLOR", "MODE_LINESTYLES", "mode_color", "mode_linestyle",
    "state_color", "state_label",
    "parameter_label", "status_label", "with_clipped", "nice_ceil", "nice_step", "readable_ylim",
    "sticky_ylim", "new_figure", "figure_png", "Drawn", "BlitManager", "as_complex", "as_xy",
    "active_backend", "explorer_figure", "canvas_png", "close_figure",
    # time
    "TimeResponsePlot", "TwoTimeScalePlot", "FamilyPlot", "plot_response",
    "plot_two_time_scales", "plot_damping_family",
    # splane
    "SPlaneGrid", "RootsPlot", "PhasorPlot", "LocusPlot", "plot_roots", "plot_phasor",
    "plot_root_locus",
    # levels
    "LEVEL_COLORS", "LEVEL_HATCHES", "LevelRegions", "CapPlot", "DesignMapPlot", "DesignPointPlot",
    "plot_design_point", "plot_level_regions",
    "plot_cap", "plot_design_map",
    # frequency
    "BodePlot", "PoleZeroPlot", "plot_bode", "plot_pole_zero",
    # flightpath
    "SIDE_VIEW", "TOP_VIEW", "REAR_VIEW", "VerticalPathPlot", "GroundTrackPlot",
    "RearViewPlot", "ModeMotionPlot", "plot_vertical_path", "plot_ground_track",
    "plot_rear_view", "plot_mode_motion", "nice_exaggeration", "animate_mode",
    "mode_animation_html",
]
