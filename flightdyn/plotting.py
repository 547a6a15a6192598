"""Figures of the chapter: the public facade of flightdyn's plot modules.

``fd.plotting.<name>`` is every plot function and plot object of the package, one module
per figure kind: :mod:`flightdyn.plot_base` (colours per mode and state, labels,
:class:`BlitManager`, the plot-object base), :mod:`flightdyn.plot_time` (time responses
on one or two time scales, spring-mass-damper families: Figs. 5.2-5.4, 5.6, 5.8, 5.9),
:mod:`flightdyn.plot_splane` (s-plane grid, roots, phasors, root loci: Figs. 5.5, 5.7,
5.10-5.12), and the modules re-exported at the end (levels, frequency, flight paths).

Plot functions take arrays or flightdyn's result dataclasses (they compute no physics),
draw on ``ax`` (or ``axes``) when one is given and otherwise on a new
:class:`matplotlib.figure.Figure` (never pyplot's current figure), and return a small
object holding what they drew, whose ``update(...)`` changes the same artists in place
(what the explorers of :mod:`flightdyn.widgets` call on a slider move) and whose
``animated`` list names the artists that change, for :class:`BlitManager`.

Importing this module changes no global state (no rcParams, no style, no pyplot).
"""

from __future__ import annotations

from .plot_base import (  # noqa: F401
    MODE_COLORS,
    PARAMETER_LABELS,
    PARAMETER_TEXT,
    STATE_COLORS,
    STATE_LABELS,
    BlitManager,
    mode_color,
    new_figure,
    parameter_label,
    state_color,
    state_label,
    status_label,
)
from .plot_splane import (  # noqa: F401
    LocusPlot,
    PhasorPlot,
    RootsPlot,
    SPlaneGrid,
    locus_view,
    plot_phasor,
    plot_root_locus,
    plot_roots,
)
from .plot_time import (  # noqa: F401
    FamilyPlot,
    TimeResponsePlot,
    TwoTimeScalePlot,
    plot_damping_family,
    plot_response,
    plot_two_time_scales,
)

__all__ = [
    "MODE_COLORS",
    "STATE_COLORS",
    "STATE_LABELS",
    "PARAMETER_LABELS",
    "PARAMETER_TEXT",
    "mode_color",
    "state_color",
    "state_label",
    "parameter_label",
    "status_label",
    "new_figure",
    "BlitManager",
    "SPlaneGrid",
    "TimeResponsePlot",
    "TwoTimeScalePlot",
    "FamilyPlot",
    "RootsPlot",
    "PhasorPlot",
    "LocusPlot",
    "plot_response",
    "plot_two_time_scales",
    "plot_damping_family",
    "plot_roots",
    "plot_phasor",
    "plot_root_locus",
    "locus_view",
]

# Other plot modules (one line each, added by their authors):
from .plot_flightpath import (  # noqa: E402,F401  (flight paths, issue 16)
    GroundTrackPlot,
    ModeMotionPlot,
    RearViewPlot,
    VerticalPathPlot,
    animate_mode,
    mode_animation_html,
    plot_ground_track,
    plot_mode_motion,
    plot_rear_view,
    plot_vertical_path,
)
from .plot_frequency import BodePlot, PoleZeroPlot, plot_bode, plot_pole_zero  # noqa: E402,F401
from .plot_levels import (  # noqa: E402,F401  (flying qualities, issue 14)
    CapPlot,
    DesignMapPlot,
    LevelRegions,
    plot_cap,
    plot_design_map,
    plot_level_regions,
)
