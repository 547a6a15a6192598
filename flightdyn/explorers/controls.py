"""The explorers' controls: exact sliders, the aircraft and condition dropdowns, the level
checkbox, the status line. ipywidgets is imported inside the functions that build widgets.

Exact controls. Sliders are ``SelectionSlider`` over exact values (``k / 1000`` for a
grid of 0.001, plus the condition's own value): the browser sends an integer index, so
the value a cell sets is the value the figure shows, and no float noise comes back.
"""

from __future__ import annotations

import html
import math

from ..aircraft import Aircraft, FlightCondition, available_aircraft, load_aircraft
from ..flying_qualities import level_name
from ..report import ALERT_COLOR

__all__ = [
    "exact_values", "value_label", "exact_options", "exact_slider", "condition_options",
    "condition_dropdown", "aircraft_choices", "aircraft_dropdown", "levels_checkbox",
    "LEVELS_CHECKBOX_WIDTH", "levels_text",
    "status_html", "with_levels", "category_text", "STABLE_COLOR", "ALERT_COLOR",
]

#: Colours of the status line's verdict (text colour; the words carry the meaning).
STABLE_COLOR = "#1b5e20"
#: Width of the "Level regions" checkbox [px]: fits beside a 420 px slider and a dropdown
#: in the 934 px explorer box (tests/layout_budget.py).
LEVELS_CHECKBOX_WIDTH = "160px"


def exact_values(lo: float, hi: float, decimals: int = 3, extra=()) -> tuple[float, ...]:
    """Every value from lo to hi on a grid of 10**-decimals, as ``k / 10**decimals``
    (the float a cell gets by typing the decimal), plus ``extra`` values, sorted."""
    scale = 10 ** decimals
    k0, k1 = math.ceil(min(lo, hi) * scale - 1e-9), math.floor(max(lo, hi) * scale + 1e-9)
    values = {k / scale for k in range(k0, k1 + 1)}
    values.update(float(v) for v in extra)
    return tuple(sorted(values))


def value_label(v: float, fmt: str = ".3f") -> str:
    """A control value as its slider shows it: ``format(v, fmt)``, or 5 significant digits
    for a value the format would round (a condition's own 0.22105). Status lines use it
    too, so they name exactly the value the readout shows."""
    label = format(v, fmt)
    return label if float(label) == v else f"{v:.5g}"


def exact_options(values, fmt: str = ".3f") -> list[tuple[str, float]]:
    """(label, value) pairs for a selection slider (labels by :func:`value_label`)."""
    return [(value_label(v, fmt), v) for v in values]


def exact_slider(description: str, values, value, fmt: str = ".3f", width: str | None = None,
                 continuous_update: bool = True):
    """A ``SelectionSlider`` over exact ``values`` with the physical value as readout."""
    import ipywidgets as W

    layout = W.Layout(width=width) if width else W.Layout()
    return W.SelectionSlider(options=exact_options(values, fmt), value=value,
                             description=description, continuous_update=continuous_update,
                             style={"description_width": "initial"}, layout=layout)


def condition_options(ac: Aircraft, category: bool = False) -> list[tuple[str, object]]:
    """The condition dropdown's options: ('9: h = 40,000 ft, M = 0.8', 9) per condition
    (with the flight-phase category, '(B)', when ``category``)."""
    out = []
    for c in ac:
        label = f"{c.number}: h = {c.altitude:,.0f} ft, M = {c.mach:.3g}"
        if category:
            label += f" ({c.category or '?'})"
        out.append((label, c.number))
    return out


def condition_dropdown(ac: Aircraft, fc: FlightCondition, category: bool = False):
    """The ``condition`` dropdown of every aircraft explorer (:func:`condition_options`)."""
    import ipywidgets as W

    return W.Dropdown(options=condition_options(ac, category), value=fc.number,
                      description="condition")


def aircraft_choices(ac: Aircraft, key: str | None = None) -> dict[str, Aircraft]:
    """The aircraft dropdown's choices, ``{key: Aircraft}``: every available aircraft
    (:func:`flightdyn.available_aircraft`, key its data-file name), plus ``ac`` under
    ``key`` (or its name) when it is none of them (an instructor's file by path, an
    Aircraft built in the notebook)."""
    out = {name: load_aircraft(name) for name in available_aircraft()}
    if not any(a == ac for a in out.values()):
        out[key if key and key not in out else ac.name] = ac
    return out


def aircraft_dropdown(choices: dict[str, Aircraft], ac: Aircraft):
    """The ``aircraft`` dropdown of every aircraft explorer: (aircraft name, key) per entry
    of :func:`aircraft_choices`, ``ac`` selected."""
    import ipywidgets as W

    key = next(k for k, a in choices.items() if a == ac)
    return W.Dropdown(options=[(a.name, k) for k, a in choices.items()], value=key,
                      description="aircraft")


def levels_checkbox(value: bool = False):
    """The ``levels`` control: shade the MIL-F-8785C Level 1/2 regions on the s-plane."""
    import ipywidgets as W

    return W.Checkbox(description="Level regions", value=bool(value), indent=False,
                      layout=W.Layout(width=LEVELS_CHECKBOX_WIDTH))


def levels_text(levels: dict) -> str:
    """Short text of mode levels: 'short period L1, phugoid L2' (the short
    :func:`~flightdyn.flying_qualities.level_name`)."""
    if not levels:
        return "levels: no flight-phase category in the data file"
    return ", ".join(f"{m} {level_name(int(v), 'short')}" for m, v in levels.items())




def status_html(values: str, status: str) -> str:
    """The status line: the current values in bold, then the verdict ('stable' or
    ``status``, e.g. 'unstable: spiral')."""
    color = ALERT_COLOR if status else STABLE_COLOR
    return (f"<b>{html.escape(values)}</b> — "
            f"<span style='color:{color}'>{html.escape(status or 'stable')}</span>")


def with_levels(status: str, levels: dict) -> str:
    """A status line (HTML) followed by :func:`levels_text`."""
    return f"{status} · {html.escape(levels_text(levels))}"


def category_text(fc) -> str:
    """'Class III, Category B' of a condition ('?' where the data file gives none)."""
    return f"Class {fc.aircraft_class or '?'}, Category {fc.category or '?'}"
