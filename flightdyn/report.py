"""Plain-text (and HTML) tables of matrices, polynomials, modes and approximations.

Fixed decimals so that notebooks print numbers nbval can compare. No matplotlib.
"""

from __future__ import annotations

import html
import json
import math

import numpy as np

from ._checks import array, items_of
from .errors import InputError
from .flying_qualities import level_name

__all__ = [
    "format_matrix",
    "format_polynomial",
    "format_roots",
    "mode_rows",
    "format_mode_table",
    "mode_table_html",
    "modes_json",
    "format_comparisons",
    "format_derivatives",
    "ModeTable",
    "format_condition_table",
    "format_condition_modes",
]

_NA = "-"
#: The one colour of what is unstable or wrong (an unstable mode's table row, the figures'
#: unstable status, the explorers' error and alert text); the words carry the meaning.
ALERT_COLOR = "#b00020"


def _modes(modes) -> tuple:
    from .modal import Mode

    return items_of(modes, Mode, "modes", "Mode values (fd.modes(...))")


def _decimals(decimals) -> int:
    if isinstance(decimals, bool) or not isinstance(decimals, (int, np.integer)) or not (
            0 <= decimals <= 12):
        raise InputError(f"decimals: expected an integer from 0 to 12, got {decimals!r}")
    return int(decimals)


def _clean(x: float) -> float:
    return 0.0 if x == 0 else x  # no "-0.0000"


def _fmt(x, spec: str) -> str:
    if x is None:
        return _NA
    s = format(_clean(float(x)), spec)
    return s.replace("-0.", "0.", 1) if float(s) == 0 and s.lstrip().startswith("-") else s


def format_matrix(A, decimals: int = 4, labels=None) -> str:
    """A matrix as fixed-decimal text, optionally with row labels."""
    A = np.atleast_2d(array(A, "A"))
    decimals = _decimals(decimals)
    if A.ndim != 2:
        raise InputError(f"A: expected a matrix, got shape {A.shape}")
    if labels is not None and len(labels) != A.shape[0]:
        raise InputError(f"labels: expected {A.shape[0]} labels, one per row, got {len(labels)}")
    cells = [[_fmt(v, f".{decimals}f") for v in row] for row in A]
    width = max(len(c) for row in cells for c in row)
    lw = max((len(str(s)) for s in labels), default=0) if labels else 0
    lines = []
    for i, row in enumerate(cells):
        head = f"{labels[i]:>{lw}} " if labels else ""
        lines.append(head + "[" + "  ".join(c.rjust(width) for c in row) + "]")
    return "\n".join(lines)


def format_polynomial(coeffs, decimals: int = 4, var: str = "lambda") -> str:
    """'lambda^4 + 1.1063 lambda^3 + ...' from coefficients, highest power first."""
    coeffs = array(coeffs, "coeffs", ndim=1)
    decimals = _decimals(decimals)
    if coeffs.size == 0:
        raise InputError("coeffs: is empty; give the coefficients, highest power first")
    n = len(coeffs) - 1
    terms = []
    for k, c in enumerate(coeffs):
        p = n - k
        mono = "" if p == 0 else (var if p == 1 else f"{var}^{p}")
        mag = _fmt(abs(c), f".{decimals}f")
        sign = "-" if c < 0 and float(mag) != 0 else "+"
        body = mono if (k == 0 and c == 1 and mono) else (f"{mag} {mono}".strip())
        terms.append((sign, body))
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    for sign, body in terms[1:]:
        out += f" {sign} {body}"
    return out + " = 0"


def format_roots(roots, decimals: int = 5) -> str:
    """Roots as 'xi +/- i eta' lines (pairs once) or 'xi'."""
    roots = array(roots, "roots", ndim=1, dtype=complex)
    decimals = _decimals(decimals)
    lines = []
    for r in roots:
        r = complex(r)
        if r.imag > 0:
            lines.append(f"{_fmt(r.real, f'.{decimals}f')} +/- {_fmt(r.imag, f'.{decimals}f')}i")
        elif r.imag == 0:
            lines.append(_fmt(r.real, f".{decimals}f"))
    return "\n".join(lines)


_COLUMNS = ("mode", "eigenvalue [1/s]", "wn [rad/s]", "zeta", "T [s]",
            "t_half [s]", "t_double [s]", "N_half")


def mode_rows(modes, decimals: int = 4) -> list[tuple[str, ...]]:
    """One row of text cells per mode, columns as in :func:`format_mode_table`."""
    rows = []
    decimals = _decimals(decimals)
    for m in _modes(modes):
        lam = m.eigenvalue
        d = decimals
        if m.oscillatory:
            ev = f"{_fmt(lam.real, f'.{d + 1}f')} +/- {_fmt(lam.imag, f'.{d}f')}i"
        else:
            ev = _fmt(lam.real, f".{d + 1}f")
        rows.append((
            m.name, ev, _fmt(m.wn, f".{d}f"), _fmt(m.zeta, f".{d}f"), _fmt(m.period, ".3f"),
            _fmt(m.t_half, ".3f"), _fmt(m.t_double, ".3f"), _fmt(m.n_half, ".3f"),
        ))
    return rows


def _level_cells(modes, levels) -> list[str]:
    # MIL-F-8785C level per row from {mode name: level} (fd.flying_qualities(fc).levels)
    if not isinstance(levels, dict):
        raise InputError(f"levels: expected a dict {{mode name: level}}, got {levels!r}")
    return [_NA if m.name not in levels else level_name(int(levels[m.name]), "cell")
            for m in modes]


def format_mode_table(modes, decimals: int = 4, levels=None) -> str:
    """A fixed-width text table: mode, eigenvalue, wn, zeta, T, t_half, t_double, N_half.

    Values that do not apply to a mode (period of a real root, time to double of a
    stable root) print as '-'. With ``levels`` ({mode name: level}, e.g.
    ``fd.flying_qualities(fc).levels``) a last column gives each mode's MIL-F-8785C
    level ('beyond 3' for 4, '-' for a mode not rated).
    """
    rows = mode_rows(modes, decimals)
    header = _COLUMNS
    if levels is not None:
        header = (*_COLUMNS, "Level")
        rows = [(*r, c) for r, c in zip(rows, _level_cells(_modes(modes), levels))]
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(header)]
    def line(cells):
        return "  ".join(c.ljust(widths[0]) if i == 0 else c.rjust(widths[i])
                         for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def mode_table_html(modes, decimals: int = 4, levels=None) -> str:
    """The mode table as an HTML ``<table>``; unstable modes are marked. ``levels``:
    as for :func:`format_mode_table` (a Level column)."""
    modes = _modes(modes)
    rows = mode_rows(modes, decimals)
    header = _COLUMNS
    if levels is not None:
        header = (*_COLUMNS, "Level")
        rows = [(*r, c) for r, c in zip(rows, _level_cells(modes, levels))]
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = []
    for m, row in zip(modes, rows):
        style = f' style="color:{ALERT_COLOR}"' if m.eigenvalue.real > 0 else ""
        cells = "".join(f"<td>{html.escape(c)}</td>" for c in row)
        body.append(f"<tr{style}>{cells}</tr>")
    return f"<table class=\"flightdyn-modes\"><tr>{head}</tr>{''.join(body)}</table>"


def modes_json(modes) -> str:
    """Modes as JSON (eigenvalue as [re, im], vector omitted, None as null)."""
    def num(x):
        return None if x is None or not math.isfinite(x) else float(x)
    out = [{
        "name": m.name,
        "eigenvalue": [float(m.eigenvalue.real), float(m.eigenvalue.imag)],
        "wn": num(m.wn), "zeta": num(m.zeta), "period": num(m.period),
        "t_half": num(m.t_half), "t_double": num(m.t_double), "n_half": num(m.n_half),
        "stable": bool(m.eigenvalue.real < 0),
    } for m in _modes(modes)]
    return json.dumps(out, indent=2)


def format_comparisons(comparisons, decimals: int = 4) -> str:
    """Approximation vs full model: wn, zeta or root, and the percent errors.

    Rows left out by :func:`~flightdyn.approximation_table` (its ``notes``) are
    listed under the table, one "note:" line each.
    """
    from .approximations import Comparison

    header = ("mode", "eq.", "approx", "full", "wn err %", "zeta err %", "root err %")
    decimals = _decimals(decimals)
    rows = []
    for c in items_of(comparisons, Comparison, "comparisons",
                      "Comparison values (fd.compare / fd.approximation_table)"):
        def desc(m):
            if m.oscillatory:
                return f"wn={m.wn:.{decimals}f} zeta={m.zeta:.{decimals}f}"
            return f"lambda={_fmt(m.eigenvalue.real, f'.{decimals}f')}"
        rows.append((c.name, c.equation, desc(c.approx), desc(c.full),
                     _fmt(c.wn_error, ".1f"), _fmt(c.zeta_error, ".1f"),
                     _fmt(c.eigenvalue_error, ".1f")))
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(header)]
    fmt = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()  # noqa: E731
    notes = [f"note: {n}" for n in getattr(comparisons, "notes", ())]  # approximation_table
    return "\n".join([fmt(header), fmt(["-" * w for w in widths])] + [fmt(r) for r in rows]
                     + notes)


def format_derivatives(derivs, names, decimals: int = 4) -> str:
    """Selected dimensional derivatives with their units, one per line."""
    from .derivatives import DERIVATIVE_UNITS, Derivatives

    if not isinstance(derivs, Derivatives):
        raise InputError(f"derivs: expected Derivatives (fd.dimensional_derivatives), got "
                         f"{type(derivs).__name__}")
    names = items_of(names, str, "names", "derivative names", nonempty=True)
    for n in names:
        if n not in DERIVATIVE_UNITS:
            raise InputError(f"names: unknown derivative {n!r}; expected names in "
                             "fd.DERIVATIVE_UNITS")
    decimals = _decimals(decimals)
    d = derivs.as_dict()
    w = max(len(n) for n in names)
    return "\n".join(
        f"{n:<{w}} = {_fmt(d[n], f'.{decimals}f'):>10}  [{DERIVATIVE_UNITS[n]}]" for n in names
    )


class ModeTable:
    """A mode table that shows as HTML in a notebook and as fixed-decimal text.

    ``ModeTable(fd.modes(plant))`` as the last line of a cell renders a table; its
    ``text/plain`` form (what nbval compares) is :func:`format_mode_table`.
    """

    def __init__(self, modes, title: str = "", decimals: int = 4, levels=None):
        self.modes = _modes(modes)
        self.levels = levels  # {mode name: MIL-F-8785C level}: a Level column
        if not isinstance(title, str):
            raise InputError(f"title: expected a string, got {title!r}")
        decimals = _decimals(decimals)
        self.title = title
        self.decimals = decimals

    def __str__(self) -> str:
        body = format_mode_table(self.modes, self.decimals, self.levels)
        return f"{self.title}\n{body}" if self.title else body

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        cap = f"<b>{html.escape(self.title)}</b>" if self.title else ""
        return cap + mode_table_html(self.modes, self.decimals, self.levels)


def _grid(header, rows, left: int = 1) -> str:
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    def line(cells):
        return "  ".join(str(c).ljust(widths[i]) if i < left else str(c).rjust(widths[i])
                         for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def format_condition_table(conditions, names=None, decimals: int = 4) -> str:
    """Flight conditions side by side (one column each), as in Tables 5.3 and 5.4.

    Parameters
    ----------
    conditions : iterable of FlightCondition
    names : sequence of str, optional
        Coefficient names (rows); default: all of them. The flight state rows
        (h [ft], M, u0 [ft/s], rho [slug/ft^3], Q [lbf/ft^2], C_L trim, C_L table)
        always come first.
    """
    from .aircraft import COEFFICIENTS, FlightCondition

    conditions = list(items_of(conditions, FlightCondition, "conditions",
                               "FlightCondition values", nonempty=True))
    names = list(COEFFICIENTS if names is None else items_of(names, str, "names",
                                                             "coefficient names"))
    for n in names:
        if n not in COEFFICIENTS:
            raise InputError(f"names: unknown coefficient {n!r}; expected names in "
                             "fd.COEFFICIENTS")
    decimals = _decimals(decimals)
    rows = [
        ("h [ft]", *(f"{fc.altitude:,.0f}" for fc in conditions)),
        ("M", *(f"{fc.mach:.3f}" for fc in conditions)),
        ("u0 [ft/s]", *(f"{fc.u0:.1f}" for fc in conditions)),
        ("rho [slug/ft^3]", *(f"{fc.rho:.6f}" for fc in conditions)),
        ("Q [lbf/ft^2]", *(f"{fc.Q:.1f}" for fc in conditions)),
        ("W [lbf]", *(f"{fc.W:,.0f}" for fc in conditions)),
        ("Iy [1e6 slug ft^2]", *(f"{fc.Iy / 1e6:.2f}" for fc in conditions)),
        ("Ix [1e6 slug ft^2]", *(f"{fc.Ix / 1e6:.2f}" for fc in conditions)),
        ("Iz [1e6 slug ft^2]", *(f"{fc.Iz / 1e6:.2f}" for fc in conditions)),
        ("Ixz [1e6 slug ft^2]", *(f"{fc.Ixz / 1e6:.2f}" for fc in conditions)),
        ("CL (trim W/QS)", *(f"{fc['CL']:.4f}" for fc in conditions)),
        ("CL (table)", *(f"{fc.CL_table:.3f}" for fc in conditions)),
    ]
    rows += [(n, *(_fmt(fc[n], f".{decimals}f") for fc in conditions)) for n in names if n != "CL"]
    return _grid(("condition", *(fc.number for fc in conditions)), rows)


def format_condition_modes(conditions, plant_modes) -> str:
    """One line per mode per condition: the mode tables of several conditions together.

    Parameters
    ----------
    conditions : iterable of FlightCondition
    plant_modes : callable
        FlightCondition -> tuple of Mode, e.g. ``lambda fc: fd.modes(fd.lateral(fc))``.
    """
    from .aircraft import FlightCondition

    header = ("cond.", "mode", "eigenvalue [1/s]", "wn [rad/s]", "zeta", "T [s]",
              "t_half [s]", "t_double [s]")
    conditions = items_of(conditions, FlightCondition, "conditions", "FlightCondition values",
                          nonempty=True)
    if not callable(plant_modes):
        raise InputError(f"plant_modes: expected a function FlightCondition -> modes, got "
                         f"{type(plant_modes).__name__}")
    rows = []
    for fc in conditions:
        for r in mode_rows(plant_modes(fc)):
            rows.append((fc.number, *r[:7]))
    return _grid(header, rows, left=2)
