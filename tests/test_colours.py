"""Colour-blind safety of the figures (issue 19): colours shown together stay apart, and the
flying-qualities levels have a second cue beside their colour.

About one male student in twelve has a red-green deficiency. Every pair of colours that a
figure shows together must be at least MIN_DELTA_E apart in CAM02-UCS (Delta E, computed
with colorspacious) for normal vision and under simulated full protanopia and deuteranopia
(Machado et al.'s model, severity 100). Colours are taken from what the plot functions
draw (face colours, the design map's colour map and alpha, composited over the white axes),
not from a copy of the palette.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from colorspacious import cspace_convert, deltaE
from matplotlib.colors import to_rgb, to_rgba
from matplotlib.lines import Line2D

import flightdyn as fd
from flightdyn import plotting
from flightdyn.flying_qualities import BEYOND_LEVEL_3

MIN_DELTA_E = 15.0
VISIONS = {"normal vision": None, "protanopia": "protanomaly", "deuteranopia": "deuteranomaly"}
LEVELS = (1, 2, 3, BEYOND_LEVEL_3)


def _seen(rgb, cvd: str | None) -> np.ndarray:
    """sRGB (0-1) as seen with a full colour-vision deficiency ``cvd`` (None: normal)."""
    rgb = np.asarray(rgb, dtype=float)[:3]
    if cvd is None:
        return rgb
    space = {"name": "sRGB1+CVD", "cvd_type": cvd, "severity": 100}
    return np.clip(cspace_convert(rgb, space, "sRGB1"), 0.0, 1.0)


def delta_e(a, b, cvd: str | None) -> float:
    """CAM02-UCS distance of two sRGB colours as seen with ``cvd``."""
    return float(deltaE(_seen(a, cvd), _seen(b, cvd), input_space="sRGB1",
                        uniform_space="CAM02-UCS"))


def closest(colours: dict) -> tuple[float, str, str, str]:
    """(Delta E, vision, name, name) of the closest pair over the three visions."""
    return min((delta_e(to_rgb(a), to_rgb(b), cvd), vision, na, nb)
               for vision, cvd in VISIONS.items()
               for (na, a), (nb, b) in itertools.combinations(colours.items(), 2))


def assert_apart(colours: dict, what: str) -> None:
    d, vision, a, b = closest(colours)
    assert d >= MIN_DELTA_E, (f"{what}: {a} and {b} are {d:.1f} apart under {vision} "
                              f"(CAM02-UCS Delta E, need >= {MIN_DELTA_E})")


def _over(rgba, under=(1.0, 1.0, 1.0)) -> tuple:
    """An RGBA colour composited over ``under`` (opaque RGB)."""
    r, g, b, a = to_rgba(rgba)
    return tuple(a * c + (1.0 - a) * u for c, u in zip((r, g, b), under))


# -- the method, against the issue's measurements of the old palette ----------------------

def test_delta_e_reproduces_the_issue_on_the_old_palette():
    """Issue 19 measured the palette before this change: Level 1 green and Level 3 orange
    (also phugoid and third oscillatory) 1.6 apart under protanopia; under deuteranopia the
    closest pairs 5.2 (Level 1 green, beyond-Level-3 red) and 4.3 (roll-spiral pink,
    oscillatory cyan)."""
    green, orange, red, pink, cyan = "#2ca02c", "#ff7f0e", "#d62728", "#e377c2", "#17becf"
    assert delta_e(to_rgb(green), to_rgb(orange), "protanomaly") == pytest.approx(1.6, abs=0.05)
    assert delta_e(to_rgb(green), to_rgb(red), "deuteranomaly") == pytest.approx(5.2, abs=0.05)
    assert delta_e(to_rgb(pink), to_rgb(cyan), "deuteranomaly") == pytest.approx(4.3, abs=0.05)
    # and a pair that is plainly apart stays apart: black and white
    assert delta_e((0, 0, 0), (1, 1, 1), "deuteranomaly") > 90


# -- modes and states ------------------------------------------------------------------------

AIRCRAFT_MODES = ("short period", "phugoid", "third oscillatory", "dutch roll", "roll",
                  "spiral", "roll-spiral")


def test_aircraft_modes_shown_together_stay_apart():
    """Notebook 05 shows the roots of every mode of both axes in one figure; a name the
    palette does not know (a locus may join two: 'dutch roll-spiral') gets its own colour."""
    colours = {n: plotting.mode_color(n) for n in AIRCRAFT_MODES}
    colours["other"] = plotting.mode_color("dutch roll-spiral")
    assert_apart(colours, "mode colours")


def test_generic_modes_stay_apart():
    colours = {n: plotting.mode_color(n) for n in ("oscillatory", "real")}
    colours["other"] = plotting.mode_color("dutch roll-spiral")
    assert_apart(colours, "generic mode colours")


@pytest.mark.parametrize("plant", ["longitudinal", "longitudinal scaled", "lateral",
                                   "lateral scaled", "spring-mass-damper"])
def test_states_of_one_plant_stay_apart(plant):
    """A time response draws every state of a plant, on one axes if asked."""
    fc = fd.load_aircraft("b747").condition(2)
    sys = {"longitudinal": lambda: fd.longitudinal(fc),
           "longitudinal scaled": lambda: fd.longitudinal(fc).scaled(),
           "lateral": lambda: fd.lateral(fc),
           "lateral scaled": lambda: fd.lateral(fc).scaled(),
           "spring-mass-damper": lambda: fd.spring_mass_damper(0.2, 1.0)}[plant]()
    assert_apart({s: plotting.state_color(s) for s in sys.states}, f"{plant} state colours")


# -- flying-qualities levels -----------------------------------------------------------------

def test_level_colours_stay_apart():
    """Solid, as legends show them."""
    assert_apart({f"Level {k}": plotting.LEVEL_COLORS[k] for k in LEVELS}, "level colours")


def _region_colours(patches: dict, ax) -> dict:
    """{'Level k': colour as drawn} of region patches, and the axes' background around them."""
    background = to_rgb(ax.get_facecolor())
    out = {"outside": background}
    for level, ps in patches.items():
        ps = ps if isinstance(ps, list) else [ps]
        out[f"Level {level}"] = _over(ps[0].get_facecolor(), background)
    return out


@pytest.mark.parametrize("mode, category", [("short period", "C"), ("dutch roll", "B"),
                                            ("phugoid", "B"), ("roll", "B")])
def test_level_regions_stay_apart_and_are_hatched(mode, category):
    fc = fd.load_aircraft("b747").condition(2)
    regions = plotting.plot_level_regions(fd.level_regions(mode, fc, category))
    assert_apart(_region_colours(regions.patches, regions.ax), f"{mode} level regions")
    # the second cue: every patch of a level carries that level's hatch, one per level
    hatches = {}
    for level, ps in regions.patches.items():
        assert ps, f"Level {level} of {mode} has no patch"
        for p in ps:
            assert p.get_hatch(), f"a Level {level} patch of {mode} has no hatch"
        hatches[level] = {p.get_hatch() for p in ps}
        assert len(hatches[level]) == 1
    assert len({h for hs in hatches.values() for h in hs}) == len(hatches), hatches
    # the legend says which hatch is which level
    legend = {h.get_label(): h.get_hatch() for h in regions.legend_handles()}
    assert all(legend[f"{mode} Level {k}"] == next(iter(hatches[k])) for k in hatches)
    # a new condition redraws the regions with the same cue
    regions.update(fd.level_regions(mode, fd.load_aircraft("b747").condition(5), category))
    assert all(p.get_hatch() for p in regions.artists)


def test_cap_regions_stay_apart_and_are_hatched():
    fc = fd.load_aircraft("b747").condition(2)
    cap = plotting.plot_cap(fd.flying_qualities(fc))
    assert_apart(_region_colours(cap.regions, cap.ax), "CAP level regions")
    hatches = [p.get_hatch() for p in cap.regions.values()]
    assert all(hatches) and len(set(hatches)) == len(hatches), hatches


def test_design_map_cells_stay_apart_and_are_hatched():
    fc = fd.load_aircraft("b747").condition(2)
    lmap = fd.flying_qualities_map(fc, "Cl_beta", np.linspace(-0.561, 0.0, 24),
                                   "Cn_beta", np.linspace(-0.07, 0.69, 24))
    assert set(np.unique(lmap.levels)) >= {1, 2, 3}, "the map should show several levels"
    drawn = plotting.plot_design_map(lmap)
    image, ax = drawn.image, drawn.ax
    background = to_rgb(ax.get_facecolor())
    alpha = image.get_alpha()
    cells = {}
    for k in LEVELS:
        r, g, b, a = image.cmap(image.norm(k))
        cells[f"Level {k}"] = _over((r, g, b, a * (1.0 if alpha is None else alpha)), background)
    assert_apart(cells, "design map cells")
    # the second cue: a hatch per level over the cells (drawn), named in the legend
    assert drawn.hatches is not None and drawn.hatches in ax.get_children()
    leg = ax.get_legend()
    legend = {t.get_text(): h.get_hatch() for t, h in zip(leg.texts, leg.legend_handles)
              if hasattr(h, "get_hatch")}
    hatches = [legend["beyond Level 3" if k == BEYOND_LEVEL_3 else f"Level {k}"] or ""
               for k in LEVELS]
    assert len(set(hatches)) == len(LEVELS), hatches
    # a new map (another condition) keeps the hatching
    drawn.update(level_map=fd.flying_qualities_map(
        fd.load_aircraft("b747").condition(5), "Cl_beta", lmap.values1, "Cn_beta",
        lmap.values2))
    assert drawn.hatches is not None and drawn.hatches in ax.get_children()


# -- no mode told by colour alone: the locus branches differ in line style too ---------------

@pytest.mark.parametrize("axis, parameter, values", [
    ("longitudinal", "static_margin", np.linspace(0.30, -0.05, 71)),
    ("lateral", "Cl_beta", np.linspace(-0.041, -0.561, 53)),
    ("lateral", "Cn_beta", np.linspace(-0.07, 0.69, 77)),
])
def test_locus_branches_differ_in_line_style_per_mode(axis, parameter, values):
    fc = fd.load_aircraft("b747").condition(2)
    locus = fd.sweep(fc, parameter, values, axis=axis)
    drawn = plotting.plot_root_locus(locus)
    names = sorted({str(n) for n in np.asarray(locus.mode_names).ravel() if n})
    assert len(names) >= 2, names
    styles = {n: plotting.mode_linestyle(n) for n in names}
    assert len({str(s) for s in styles.values()}) == len(names), styles
    # the branches are drawn with them, and the legend shows colour and style together
    drawn_styles = {str(s) for s in drawn.branches.get_linestyles()}
    assert len(drawn_styles) >= 2, drawn_styles
    legend = {t.get_text(): h for t, h in zip(drawn.legend.texts, drawn.legend.legend_handles)}
    for n in names:
        if n in legend:
            assert legend[n].get_linestyle() == Line2D([], [], ls=styles[n]).get_linestyle()


@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_flight_path_histories_stay_apart_and_differ_in_style(axis):
    """The mode animation's time histories (u/u0, alpha, theta, gamma or beta, phi, psi,
    chi) take the states' own colours (as every figure), apart under both simulations,
    and each its own line style (no line told by colour alone)."""
    from flightdyn.plotting import flightpath as pf

    fc = fd.load_aircraft("b747").condition(2)
    plant = (fd.longitudinal(fc) if axis == "longitudinal" else fd.lateral(fc)).scaled()
    mode = "phugoid" if axis == "longitudinal" else "dutch roll"
    fp = fd.flight_path(plant, mode, np.linspace(0.0, 60.0, 61))
    lines = plotting.plot_mode_motion(fp).history_lines
    assert_apart({n: line.get_color() for n, line in lines.items()},
                 f"{axis} flight-path histories")
    assert all(line.get_color() == plotting.state_color(n) for n, line in lines.items())
    styles = [line.get_linestyle() for line in lines.values()]
    assert styles == [pf.TRACE_STYLES[n] for n in lines] and len(set(styles)) == 4
