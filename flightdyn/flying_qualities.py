"""Flying qualities: MIL-F-8785C Levels 1-3 of every mode of a flight condition.

The notes close Section 5.3.5 with "compromise is required" between dihedral effect
and weathercock stability. The yardstick for "good enough" is the flying-qualities
specification MIL-F-8785C: for each mode, limits on its damping, frequency, time
constant or time to double amplitude, per aircraft class (I: small, light; II: medium;
III: large, heavy; IV: high manoeuvrability) and flight-phase category (A:
non-terminal, precise; B: non-terminal, gradual; C: terminal). Level 1 is clearly
adequate, Level 2 adequate with more pilot workload, Level 3 controllable; worse than
that is reported as "beyond Level 3".

The limits are data (the criteria file ``data/mil_f_8785c.toml``, with the paragraph or
table of the specification, its caveats and, for the rules, its words); this module only
evaluates them. Compute only: no matplotlib (plots are in :mod:`flightdyn.plotting.levels`).

Quantities rated (mode: quantity [unit])
-----------------------------------------
* short period: ``zeta`` [-], ``CAP`` = omega_sp^2 / (n/alpha) [1/(g s^2)] with
  n/alpha = Q S C_L_alpha / W [g/rad], ``wn`` = omega_sp [rad/s];
* phugoid: ``zeta`` [-], ``t_double`` [s] (time to double amplitude, infinite if stable);
* dutch roll: ``zeta`` [-], ``zeta_wn`` = zeta omega_n [rad/s], ``wn`` [rad/s];
* roll: ``tau`` = -1/lambda_R [s] (infinite if not stable);
* spiral: ``t_double`` [s] (infinite if stable or neutral);
* roll-spiral (a coupled roll-spiral oscillation): ``zeta_wn`` = zeta_RS omega_RS [rad/s].

Rules where a mode does not have the character its criterion assumes
----------------------------------------------------------------------
(documented here and in :func:`flying_qualities`; the specification is silent.)

* A second-order mode (short period, phugoid, Dutch roll) is rated from its two roots
  lambda_1, lambda_2 as the equivalent second-order system
  lambda^2 - (lambda_1 + lambda_2) lambda + lambda_1 lambda_2 = 0 (Eq. 5.10):
  omega_n = sqrt(lambda_1 lambda_2), zeta omega_n = -(lambda_1 + lambda_2)/2. For a
  complex pair this is the usual omega_n, zeta (Eqs. 5.55-5.56); for two stable real
  roots it gives zeta >= 1 (continuous through critical damping). So a **phugoid or
  Dutch roll split into two stable real roots** meets the damping criteria, and is
  rated on its other criteria (omega_n for the Dutch roll).
* Two real roots of opposite sign (lambda_1 lambda_2 <= 0) have no omega_n, and zeta is
  taken as -inf: the **short period** or **Dutch roll** is then beyond Level 3; the
  **phugoid** (a tuck mode, condition 7) is rated on its time to double amplitude
  (Level 3 if at least 55 s, else beyond Level 3).
* A mode left with a single real root (the short period and phugoid when a third
  oscillatory mode takes their partners, Fig. 5.7) is rated as a double root at lambda.
  The **third oscillatory** pair itself is a long-period oscillation: it is rated by the
  phugoid's criteria (MIL-F-8785C 3.2.1.2: damping, or the time to double when it
  diverges), as a mode of its own (``levels['third oscillatory']``), so an airplane with
  a divergent third oscillation is beyond Level 3 like one with a divergent phugoid.
* A coupled **roll-spiral** oscillation (no separate roll and spiral roots) is rated by
  MIL-F-8785C 3.3.1.4, as data in the criteria file (``roll_spiral_zeta_wn``): not
  permitted in Category A (beyond Level 3); in Categories B and C the product
  zeta_RS omega_RS = -Re(lambda_RS) [rad/s] must *exceed* 0.5 / 0.3 / 0.15 for
  Levels 1 / 2 / 3, every class. Its level stands for both the roll and the spiral
  entries (quantity ``'roll-spiral zeta_wn'``).
* An unstable or neutral roll root has tau_R = inf: beyond Level 3. A stable or neutral
  spiral has an infinite time to double: Level 1.
"""

from __future__ import annotations

import functools
import html
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from ._checks import check_axis, readonly
from .aircraft import DATA_DIR, LATERAL_COEFFICIENTS, FlightCondition
from .errors import DataError, InputError
from .loci import PARAMETERS, XTOL, condition_at, refine_root, sweep_samples, sweep_values
from .modal import PAIR_RTOL, classify_roots, modes
from .statespace import lateral, longitudinal

__all__ = [
    "MODES",
    "LONGITUDINAL_MODES",
    "LATERAL_MODES",
    "CATEGORIES",
    "BEYOND_LEVEL_3",
    "CRITERIA_FILE",
    "RATED_MODES",
    "CLASSES",
    "ROLL_SPIRAL_QUANTITY",
    "Limits",
    "ClassException",
    "CriterionSpec",
    "Specification",
    "Criterion",
    "FlyingQualities",
    "LevelMap",
    "LevelBoundary",
    "load_criteria",
    "flying_qualities",
    "flying_qualities_map",
    "level_boundaries",
    "level_name",
    "rate_mode",
    "check_mode_category",
    "format_criteria_table",
    "format_level_table",
    "format_level_summary",
    "n_alpha",
    "control_anticipation_parameter",
    "check_criteria",
]

#: The modes rated, in table order.
MODES = ("short period", "phugoid", "dutch roll", "roll", "spiral")
LONGITUDINAL_MODES = MODES[:2]
LATERAL_MODES = MODES[2:]
#: The long-period oscillation that forms when a short-period root couples with a phugoid
#: root (Fig. 5.7): rated by the phugoid's criteria (MIL-F-8785C 3.2.1.2), under its name.
THIRD_OSCILLATORY = "third oscillatory"
_TABLE_ORDER = (*LONGITUDINAL_MODES, THIRD_OSCILLATORY, *LATERAL_MODES)
#: Flight-phase categories of MIL-F-8785C.
CATEGORIES = ("A", "B", "C")
#: The level number used for "beyond Level 3" (worse than every Level 3 limit).
BEYOND_LEVEL_3 = 4
#: The criteria file read by default.
CRITERIA_FILE = DATA_DIR / "mil_f_8785c.toml"

_LN2 = math.log(2.0)
_QUANTITIES = {
    "short period": ("zeta", "CAP", "wn"),
    "phugoid": ("zeta", "t_double"),
    "dutch roll": ("zeta", "zeta_wn", "wn"),
    "roll": ("tau",),
    "spiral": ("t_double",),
    "roll-spiral": ("zeta_wn",),
}
#: Modes the criteria file may rate: :data:`MODES` and the coupled roll-spiral oscillation
#: (whose level stands for the roll and the spiral entries, see the module notes).
RATED_MODES = (*MODES, "roll-spiral")
#: The aircraft classes of MIL-F-8785C (1.3).
CLASSES = ("I", "II", "III", "IV")
#: The quantity under which a coupled roll-spiral oscillation appears in the roll and spiral
#: rows of a :class:`FlyingQualities` (zeta_RS omega_RS [rad/s], MIL-F-8785C 3.3.1.4).
ROLL_SPIRAL_QUANTITY = "roll-spiral zeta_wn"
_RESERVED = ("zeta_need_not_exceed", "zeta_need_not_exceed_wording", "exception")
_MAX_DEPTH = 8
_SUBDIVIDE = 8


_LEVEL_STYLES = {"long": ("Level {}", "beyond Level 3"), "short": ("L{}", "beyond L3"),
                 "cell": ("{}", "beyond 3")}


def level_name(level: int, style: str = "long") -> str:
    """The one text of a level, in three lengths: ``'long'`` 'Level 1' ... 'beyond Level
    3' (prose, legends), ``'short'`` 'L1' ... 'beyond L3' (the explorers' level lines),
    ``'cell'`` '1' ... 'beyond 3' (a table's level column)."""
    if isinstance(level, bool) or not isinstance(level, (int, np.integer)):
        raise InputError(f"level: expected an integer 1-4, got {level!r}")
    if style not in _LEVEL_STYLES:
        raise InputError(f"style: expected one of {', '.join(map(repr, _LEVEL_STYLES))}, "
                         f"got {style!r}")
    number, beyond = _LEVEL_STYLES[style]
    return beyond if level >= BEYOND_LEVEL_3 else number.format(int(level))


# -- the criteria file ----------------------------------------------------------------

@dataclass(frozen=True)
class Limits:
    """The limits of one criterion for one class and category.

    Attributes
    ----------
    levels : tuple of (float, float)
        (min, max) for Levels 1, 2, 3 [unit of the criterion]; the value must lie in
        [min, max] (inclusive; strictly inside for a ``strict`` criterion). -inf / inf:
        no limit on that side.
    confirmed : bool
        False where the value could not be confirmed from the specification itself.
    note : str
    permitted : bool
        False: the mode is not permitted at any Level here (beyond Level 3 if it
        occurs; ``levels`` is then ((inf, inf),) * 3).
    """

    levels: tuple[tuple[float, float], ...]
    confirmed: bool = True
    note: str = ""
    permitted: bool = True


@dataclass(frozen=True)
class ClassException:
    """A footnote that excuses classes from a criterion (e.g. Table VI's Class III
    omega_n footnote), as written in the criteria file.

    Attributes
    ----------
    classes : tuple of str
    wording : str
        The specification's words.
    applied : bool
        True: the criterion is not applied to these classes. The MIL-F-8785C file
        leaves it False (the exception needs the procuring activity's approval).
    """

    classes: tuple[str, ...]
    wording: str
    applied: bool = False


@dataclass(frozen=True)
class CriterionSpec:
    """One criterion as read from the criteria file.

    Attributes
    ----------
    key : str
        Its name in the file, e.g. ``'dutch_roll_zeta_wn'``.
    mode, quantity, unit, source, note : str
        See the file's header.
    limits : Mapping[(str, str), Limits]
        By (aircraft class, category).
    phi_beta_threshold : float or None
        omega_n^2 |phi/beta| [(rad/s)^2] above which the minimum rises (Dutch roll).
    phi_beta_slope : tuple of float
        Rise of the minimum per (rad/s)^2 above the threshold, Levels 1-3.
    zeta_need_not_exceed : Mapping[str, float]
        By class: the zeta omega_n minimum is met by this zeta.
    wording : str
        The specification's own words (the coupled roll-spiral clause, a footnote).
    strict : bool
        The value must exceed a minimum (and stay below a maximum), not merely reach it.
    exception : ClassException or None
        Classes a footnote excuses from this criterion.
    """

    key: str
    mode: str
    quantity: str
    unit: str
    source: str
    note: str
    limits: Mapping[tuple[str, str], Limits]
    phi_beta_threshold: float | None = None
    phi_beta_slope: tuple[float, ...] = ()
    zeta_need_not_exceed: Mapping[str, float] = field(default_factory=dict)
    wording: str = ""
    strict: bool = False
    exception: ClassException | None = None
    zeta_need_not_exceed_wording: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Specification:
    """The criteria file: criteria, and the descriptions of classes, categories, levels."""

    name: str
    source: str
    criteria: tuple[CriterionSpec, ...]
    classes: Mapping[str, str]
    categories: Mapping[str, str]
    levels: Mapping[int, str]

    def applicable(self, mode: str, aircraft_class: str, category: str):
        """(CriterionSpec, Limits) pairs for one mode, class and category, file order
        (a criterion whose applied exception names the class is left out)."""
        out = []
        for c in self.criteria:
            lim = c.limits.get((aircraft_class, category))
            excused = (c.exception is not None and c.exception.applied
                       and aircraft_class in c.exception.classes)
            if c.mode == mode and lim is not None and not excused:
                out.append((c, lim))
        return out

    def has(self, aircraft_class: str, category: str | None = None) -> bool:
        """Whether any criterion has limits for the class (and category)."""
        return any(k[0] == aircraft_class and (category is None or k[1] == category)
                   for c in self.criteria for k in c.limits)


def _bounds(value, where: str) -> tuple[tuple[float, float], ...]:
    ok = (isinstance(value, list) and len(value) == 3
          and all(isinstance(b, list) and len(b) == 2 for b in value))
    if ok:
        try:
            out = tuple((float(lo), float(hi)) for lo, hi in value)
        except (TypeError, ValueError):
            ok = False
    if not ok or any(math.isnan(x) for b in out for x in b):
        raise DataError(f"{where}: 'levels' must be three [min, max] pairs of numbers")
    if any(lo > hi for lo, hi in out):
        raise DataError(f"{where}: 'levels': a min exceeds its max")
    return out


def load_criteria(path: str | Path | None = None) -> Specification:
    """Read a criteria file (default :data:`CRITERIA_FILE`, MIL-F-8785C).

    Raises
    ------
    DataError
        Naming the file and the criterion for a malformed entry.
    InputError
        For a ``path`` that is not a path, or a file that cannot be read.
    """
    if path is None:
        return _default_criteria()
    if not isinstance(path, (str, Path)):
        raise InputError(f"path: expected a file path (str or Path), got {type(path).__name__}")
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"path: cannot read criteria file {str(path)!r} ({exc.strerror})") \
            from None
    return _parse(text, str(path))


@functools.cache
def _default_criteria() -> Specification:
    return _parse(CRITERIA_FILE.read_text(encoding="utf-8"), str(CRITERIA_FILE))


def _texts(raw, where: str, name: str) -> dict[str, str]:
    table = raw.get(name, {})
    if not isinstance(table, dict) or not all(isinstance(v, str) for v in table.values()):
        raise DataError(f"{where}.{name}: expected class = \"text\" entries")
    return dict(table)


def _exception(raw, where: str, classes) -> ClassException | None:
    ex = raw.get("exception")
    if ex is None:
        return None
    w = f"{where}.exception"
    cls = ex.get("classes") if isinstance(ex, dict) else None
    if not (isinstance(cls, list) and cls and all(isinstance(c, str) for c in cls)):
        raise DataError(f"{w}: 'classes' must be a list of class names")
    if classes and any(c not in classes for c in cls):
        raise DataError(f"{w}: unknown class in {cls} (the file's classes: "
                        f"{', '.join(classes)})")
    if not isinstance(ex.get("wording"), str) or not isinstance(ex.get("applied", False), bool):
        raise DataError(f"{w}: needs 'wording' (text) and 'applied' (true/false)")
    return ClassException(tuple(cls), ex["wording"], ex.get("applied", False))


def _parse(text: str, src: str) -> Specification:
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"{src}: not valid TOML ({exc})") from None
    crit = doc.get("criteria")
    if not isinstance(crit, dict) or not crit:
        raise DataError(f"{src}: missing table [criteria]")
    classes = tuple(doc.get("classes", {}))
    out = []
    for key, raw in crit.items():
        where = f"{src}: [criteria.{key}]"
        for name in ("mode", "quantity", "unit", "source"):
            if not isinstance(raw.get(name), str):
                raise DataError(f"{where}: missing text field {name!r}")
        if raw["mode"] not in RATED_MODES:
            raise DataError(f"{where}: mode {raw['mode']!r} is not one of "
                            f"{', '.join(RATED_MODES)}")
        if raw["quantity"] not in _QUANTITIES[raw["mode"]]:
            raise DataError(f"{where}: quantity {raw['quantity']!r} is not rated for the "
                            f"{raw['mode']} (expected one of {_QUANTITIES[raw['mode']]})")
        if not isinstance(raw.get("strict", False), bool):
            raise DataError(f"{where}: 'strict' must be true or false")
        limits = {}
        for cls_key, cats in raw.items():
            if not isinstance(cats, dict) or cls_key in _RESERVED:
                continue
            shown = cls_key if cls_key.isalnum() else f'"{cls_key}"'
            for cls in (c.strip() for c in cls_key.split(",")):
                if not cls or (classes and cls not in classes):
                    raise DataError(f"{src}: [criteria.{key}.{shown}]: unknown class {cls!r} "
                                    f"(the file's [classes]: {', '.join(classes)})")
                for cat, entry in cats.items():
                    w = f"{src}: [criteria.{key}.{shown}.{cat}]"
                    if cat not in CATEGORIES or not isinstance(entry, dict):
                        raise DataError(f"{src}: [criteria.{key}.{shown}]: unknown category "
                                        f"{cat!r}")
                    if (cls, cat) in limits:
                        raise DataError(f"{w}: Class {cls}, Category {cat} is given twice")
                    permitted = entry.get("permitted", True)
                    if not isinstance(permitted, bool):
                        raise DataError(f"{w}: 'permitted' must be true or false")
                    if permitted:
                        levels = _bounds(entry.get("levels"), w)
                    elif "levels" in entry:
                        raise DataError(f"{w}: 'levels' given with permitted = false")
                    else:
                        levels = ((math.inf, math.inf),) * 3
                    limits[(cls, cat)] = Limits(levels, bool(entry.get("confirmed", True)),
                                                str(entry.get("note", "")), permitted)
        slope = tuple(float(s) for s in raw.get("phi_beta_slope", ()))
        if raw.get("phi_beta_threshold") is not None and len(slope) != 3:
            raise DataError(f"{where}: 'phi_beta_slope' needs three values (Levels 1-3)")
        out.append(CriterionSpec(
            key=key, mode=raw["mode"], quantity=raw["quantity"], unit=raw["unit"],
            source=raw["source"], note=str(raw.get("note", "")),
            limits=MappingProxyType(limits),
            phi_beta_threshold=(None if raw.get("phi_beta_threshold") is None
                                else float(raw["phi_beta_threshold"])),
            phi_beta_slope=slope,
            zeta_need_not_exceed=MappingProxyType(
                {k: float(v) for k, v in raw.get("zeta_need_not_exceed", {}).items()}),
            wording=str(raw.get("wording", "")),
            strict=raw.get("strict", False),
            exception=_exception(raw, where, classes),
            zeta_need_not_exceed_wording=MappingProxyType(
                _texts(raw, where, "zeta_need_not_exceed_wording")),
        ))
    return Specification(
        name=str(doc.get("specification", "")), source=src, criteria=tuple(out),
        classes=MappingProxyType({k: v.get("description", "") for k, v in
                                  doc.get("classes", {}).items()}),
        categories=MappingProxyType({k: v.get("description", "") for k, v in
                                     doc.get("categories", {}).items()}),
        levels=MappingProxyType({int(k): v for k, v in doc.get("levels", {}).items()}),
    )


# -- results ----------------------------------------------------------------------------

@dataclass(frozen=True)
class Criterion:
    """One criterion evaluated at one flight condition.

    Attributes
    ----------
    mode : str
        'short period', 'phugoid', 'dutch roll', 'roll' or 'spiral'.
    quantity : str
        'zeta' [-], 'CAP' [1/(g s^2)], 'wn' [rad/s], 't_double' [s], 'zeta_wn' [rad/s],
        'tau' [s], or 'roll-spiral zeta_wn' [rad/s] (:data:`ROLL_SPIRAL_QUANTITY`,
        zeta_RS omega_RS of a coupled roll-spiral oscillation, in the roll and the spiral
        rows; see the module notes).
    value : float
        The mode's value [unit]; inf where it does not exist on the good side
        (time to double of a stable mode), nan where it does not exist at all.
    limit : str
        The limits of Levels 1 / 2 / 3 as text, e.g. 'L1 [0.350, 1.300]; L2 ...'.
    level : int
        1, 2, 3, or 4 (:data:`BEYOND_LEVEL_3`).
    source : str
        Paragraph / table / figure of the specification.
    unit : str
    bounds : tuple of (float, float)
        (min, max) of Levels 1-3 as applied (the Dutch-roll zeta omega_n minimum
        includes the |phi/beta| rise and the Class III zeta = 0.7 cap); ((inf, inf),) * 3
        where the mode is not permitted.
    confirmed : bool
        False if a limit could not be confirmed from the specification itself.
    strict : bool
        The value must exceed the minimum, not merely reach it.
    """

    mode: str
    quantity: str
    value: float
    limit: str
    level: int
    source: str
    unit: str = ""
    bounds: tuple[tuple[float, float], ...] = ()
    confirmed: bool = True
    strict: bool = False


@dataclass(frozen=True, eq=False)
class FlyingQualities:
    """The Levels of every mode of one flight condition.

    Attributes
    ----------
    label : str
        Flight-condition label.
    aircraft_class, category : str
    criteria : tuple of Criterion
        In table order (modes as :data:`MODES`).
    modes : tuple of Mode
        Longitudinal then lateral modes (the lateral ones of the scaled plant, states
        beta, p, phi, r).
    n_alpha : float
        Normal load factor per angle of attack Q S C_L_alpha / W [g/rad].
    phi_beta : float
        |phi/beta| of the Dutch-roll eigenvector [-] (nan without a Dutch roll).
    notes : tuple of str
        The rules applied where a mode's character does not fit its criterion.
    condition : str
        The condition's number ("2", "5", ...).
    cap : float
        Control anticipation parameter omega_sp^2 / (n/alpha) [1/(g s^2)]
        (:func:`control_anticipation_parameter`; nan without a short period).
    omega_sp : float
        Short-period natural frequency sqrt(lambda_1 lambda_2) [rad/s] (Eq. 5.56; nan
        without a short period or for two real roots of opposite sign).
    aircraft : str
        The aircraft's name (``fc.aircraft``).
    """

    label: str
    aircraft_class: str
    category: str
    criteria: tuple[Criterion, ...]
    modes: tuple
    n_alpha: float
    phi_beta: float
    notes: tuple[str, ...] = ()
    condition: str = ""
    cap: float = math.nan
    omega_sp: float = math.nan
    aircraft: str = ""

    def plot(self, ax=None, **kwargs):
        """The CAP chart with this rating's point
        (:func:`flightdyn.plotting.plot_cap`, its own class and category); returns the
        :class:`~flightdyn.plotting.CapPlot` (``.update(fq)``)."""
        from .plotting import plot_cap

        kwargs.setdefault("aircraft_class", self.aircraft_class)
        return plot_cap(self, ax=ax, **kwargs)

    @property
    def levels(self) -> dict[str, int]:
        """Level of each mode (the worst of its criteria), in :data:`MODES` order (a third
        oscillatory mode after the phugoid)."""
        out = {}
        for c in self.criteria:
            out[c.mode] = max(out.get(c.mode, 1), c.level)
        return {m: out[m] for m in _TABLE_ORDER if m in out}

    def levels_named(self, modes) -> dict[str, int]:
        """The levels keyed by the names another naming gives the same roots.

        A sweep names a plant's roots as it tracks them from the nominal value
        (:func:`flightdyn.loci.tracked_modes`), which can differ from the names of
        :func:`flightdyn.modes` that this rating uses (at condition 9 with SM = -0.04 the
        sweep's phugoid is this rating's third oscillatory pair). Each root of ``modes``
        takes the level of the rated mode whose root it is (the nearest; a coupled
        roll-spiral that of its roll and spiral entries), and each name the worst of its
        roots: what a display that shows ``modes`` lists beside them.

        Parameters
        ----------
        modes : sequence of Mode
            The same plant's modes under the other names (one axis or both).

        Returns
        -------
        dict
            {name: level} in the order of ``modes`` (4: beyond Level 3); {} if no mode is
            rated.
        """
        lv = self.levels
        rated = [(complex(m.eigenvalue), lv.get("roll" if m.name == "roll-spiral" else m.name))
                 for m in self.modes]
        rated = [(z, level) for z, level in rated if level is not None]
        out: dict[str, int] = {}
        if not rated:
            return out
        for m in modes:
            z = complex(m.eigenvalue)
            # the nearest rated root (a pair is held by one root: compare both signs of Im)
            level = min(rated, key=lambda r: min(abs(r[0] - z), abs(r[0] - z.conjugate())))[1]
            out[m.name] = max(out.get(m.name, 1), level)
        return out

    @property
    def level(self) -> int:
        """The worst level of all modes (4: beyond Level 3)."""
        return max(self.levels.values())

    def limiting(self, mode: str) -> Criterion:
        """The criterion that sets the mode's level (the first of the worst)."""
        _check_text(mode, "mode", _TABLE_ORDER)
        crit = [c for c in self.criteria if c.mode == mode]
        if not crit:
            raise InputError(f"mode: {mode!r} is not rated here; rated: "
                             f"{', '.join(self.levels)}")
        return max(crit, key=lambda c: c.level)

    def criterion(self, mode: str, quantity: str) -> Criterion:
        """The criterion on ``quantity`` of ``mode``."""
        _check_text(mode, "mode", _TABLE_ORDER)
        _check_text(quantity, "quantity")
        for c in self.criteria:
            if c.mode == mode and c.quantity == quantity:
                return c
        raise InputError(f"quantity: no criterion {quantity!r} for the {mode} at this "
                         f"class/category")

    def table(self) -> str:
        """Fixed-decimal text: one row per criterion, the limits of each level, the
        level, and '<' on the criterion that limits a mode below Level 1."""
        return format_level_table(self)

    def __str__(self) -> str:
        return self.table()

    def __repr__(self) -> str:
        lv = ", ".join(f"{m}: {v}" for m, v in self.levels.items())
        return f"FlyingQualities({self.label!r}, Class {self.aircraft_class}, " \
               f"Category {self.category}, {{{lv}}})"

    def _repr_html_(self) -> str:
        colours = {1: "#d8f0d8", 2: "#fff2c0", 3: "#ffd8c0", 4: "#f4b8b8"}
        head = "".join(f"<th>{html.escape(h)}</th>" for h in _TABLE_HEADER)
        rows = []
        for row, c, _lim in _table_rows(self):
            style = f' style="background:{colours[min(c.level, 4)]}"'
            cells = "".join(f"<td>{html.escape(x)}</td>" for x in row)
            rows.append(f"<tr{style}>{cells}</tr>")
        cap = html.escape(_title(self))
        summary = html.escape(_summary(self))
        notes = "".join(f"<br><i>{html.escape(n)}</i>" for n in self.notes)
        return (f"<b>{cap}</b><table class=\"flightdyn-levels\"><tr>{head}</tr>"
                f"{''.join(rows)}</table>{summary}{notes}")


@dataclass(frozen=True, eq=False)
class LevelMap:
    """The level of every mode of one axis over a grid of two parameters.

    Attributes
    ----------
    parameters : (str, str)
        The two coefficients (x, y).
    values1 : ndarray (N1,)
        Values of the first parameter (x) [per rad / per unit rate].
    values2 : ndarray (N2,)
        Values of the second parameter (y).
    levels : ndarray (N2, N1), int
        Worst level of the axis's modes at (values1[j], values2[i]) (4: beyond Level 3).
    mode_levels : Mapping[str, ndarray (N2, N1)]
        Level of each mode of the axis.
    axis : str
        'lateral' or 'longitudinal'.
    aircraft_class, category, label : str
    nominal : (float, float)
        The condition's own values of the two parameters.
    fallback : int
        Grid points rated one by one with :func:`flying_qualities` (mode character
        not clear-cut from the eigenvalues alone).
    """

    parameters: tuple[str, str]
    values1: np.ndarray
    values2: np.ndarray
    levels: np.ndarray
    mode_levels: Mapping[str, np.ndarray]
    axis: str
    aircraft_class: str
    category: str
    label: str
    nominal: tuple[float, float]
    fallback: int = 0

    def plot(self, ax=None, **kwargs):
        """The design map (:func:`flightdyn.plotting.plot_design_map`); returns the
        :class:`~flightdyn.plotting.DesignMapPlot` (``.update(level_map)``)."""
        from .plotting import plot_design_map

        return plot_design_map(self, ax=ax, **kwargs)

    def fraction(self, level: int = 1) -> float:
        """Fraction of the grid at ``level`` or better."""
        return float(np.mean(self.levels <= level))


@dataclass(frozen=True)
class LevelBoundary:
    """A parameter value where one mode's level changes.

    Attributes
    ----------
    value : float
        The parameter value [units of the parameter], refined to 1e-10.
    mode : str
    from_level, to_level : int
        Levels before and after, in sweep order (4: beyond Level 3).
    quantity : str
        The criterion whose level changes there ('' if not identified).
    parameter : str
    """

    value: float
    mode: str
    from_level: int
    to_level: int
    quantity: str = ""
    parameter: str = ""

    def __str__(self) -> str:
        return (f"{self.mode}: {level_name(self.from_level)} -> {level_name(self.to_level)} "
                f"at {self.parameter} = {self.value:.4f}"
                + (f" ({self.quantity})" if self.quantity else ""))


# -- evaluation ---------------------------------------------------------------------------

def _check_text(value, name: str, allowed=None) -> str:
    """InputError naming the argument unless ``value`` is a str (one of ``allowed``)."""
    if not isinstance(value, str):
        raise InputError(f"{name}: expected a string"
                         + (f" ({', '.join(map(repr, allowed))})" if allowed else "")
                         + f", got {type(value).__name__}")
    if allowed is not None and value not in allowed:
        raise InputError(f"{name}: expected one of {', '.join(map(repr, allowed))}, "
                         f"got {value!r}")
    return value


def check_criteria(criteria) -> Specification:
    """``criteria`` as a Specification: the package's criteria file for None, an
    InputError naming the argument for anything else."""
    if criteria is None:
        return _default_criteria()
    if not isinstance(criteria, Specification):
        raise InputError("criteria: expected a Specification (fd.load_criteria(path)), got "
                         f"{type(criteria).__name__}")
    return criteria


def n_alpha(fc: FlightCondition) -> float:
    """Normal load factor per angle of attack n/alpha = Q S C_L_alpha / W [g/rad]."""
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    return fc.Q * fc.S * fc.coefficients["CL_alpha"] / fc.W  # MIL-F-8785C 3.2.2.1.1


def control_anticipation_parameter(lambda_1, lambda_2, n_alpha):
    """Control anticipation parameter CAP = omega_sp^2 / (n/alpha) [1/(g s^2)].

    MIL-F-8785C 3.2.2.1.1, Figs. 1-3: the Level boundaries are lines of constant CAP.
    The one place the kit computes it: :func:`flying_qualities` (``FlyingQualities.cap``),
    the vectorised maps and the CAP figure take it from here.

    Parameters
    ----------
    lambda_1, lambda_2 : complex or array_like
        The two short-period roots [1/s] (a conjugate pair, two real roots, or one real
        root given twice); omega_sp^2 = lambda_1 lambda_2 (Eq. 5.56).
    n_alpha : float or array_like
        n/alpha = Q S C_L_alpha / W [g/rad] (:func:`n_alpha`).

    Returns
    -------
    float or ndarray
        Re(lambda_1 lambda_2) / (n/alpha) [1/(g s^2)]; negative for two real roots of
        opposite sign (no omega_sp).
    """
    try:
        l1 = np.asarray(lambda_1, dtype=complex)
        l2 = np.asarray(lambda_2, dtype=complex)
        na = np.asarray(n_alpha, dtype=float)
    except (TypeError, ValueError):
        raise InputError("lambda_1, lambda_2, n_alpha: expected numbers or arrays of numbers, "
                         f"got {type(lambda_1).__name__}, {type(lambda_2).__name__}, "
                         f"{type(n_alpha).__name__}") from None
    with np.errstate(divide="ignore", invalid="ignore"):
        cap = np.real(l1 * l2) / na  # omega_sp^2 (Eq. 5.56) / (n/alpha)
    return float(cap) if cap.ndim == 0 else cap


def _second_order(l1, l2):
    """omega_n [rad/s], zeta [-], zeta omega_n [rad/s], t_double [s] of two roots (arrays).

    The equivalent second-order system lambda^2 + 2 zeta wn lambda + wn^2 (Eq. 5.10)
    with wn^2 = lambda_1 lambda_2 (Eq. 5.56) and 2 zeta wn = -(lambda_1 + lambda_2)
    (Eq. 5.55); see the module notes.
    """
    l1 = np.asarray(l1, dtype=complex)
    l2 = np.asarray(l2, dtype=complex)
    prod = np.real(l1 * l2)
    zeta_wn = -0.5 * np.real(l1 + l2)  # Eq. (5.55): zeta wn = -xi
    with np.errstate(invalid="ignore", divide="ignore"):
        wn = np.where(prod > 0, np.sqrt(np.abs(prod)), np.nan)  # Eq. (5.56)
        zeta = np.where(prod > 0, zeta_wn / wn, -np.inf)
        grow = np.maximum(l1.real, l2.real)
        t_double = np.where(grow > 0, _LN2 / np.where(grow > 0, grow, 1.0), np.inf)
    return wn, zeta, zeta_wn, t_double


def _level(value, bounds, strict: bool = False):
    """Level (1-4) of values (...) against bounds (..., 3, 2): the best level L whose
    [min, max] holds the value together with those of every worse level L+1..3 (so a
    value outside the Level 3 limits is beyond Level 3 even where Level 1 sets no
    limit, e.g. the phugoid's time to double). No limit on either side holds anything,
    nan included. ``strict``: (min, max) open, the value must exceed the minimum."""
    v = np.asarray(value, dtype=float)[..., None]
    b = np.asarray(bounds, dtype=float)
    lo, hi = b[..., 0], b[..., 1]
    inside = ((v > lo) & (v < hi)) if strict else ((v >= lo) & (v <= hi))
    ok = (np.isneginf(lo) & np.isposinf(hi)) | inside
    ok = np.flip(np.logical_and.accumulate(np.flip(ok, axis=-1), axis=-1), axis=-1)
    return np.where(ok.any(axis=-1), np.argmax(ok, axis=-1) + 1, BEYOND_LEVEL_3)


def _applied_bounds(spec: CriterionSpec, limits: Limits, aircraft_class: str, wn, phi_beta):
    """Bounds (..., 3, 2) with the Dutch-roll adjustments of 3.3.1.1 applied."""
    wn = np.asarray(wn, dtype=float)
    b = np.broadcast_to(np.array(limits.levels, dtype=float), wn.shape + (3, 2)).copy()
    if not limits.permitted:
        return b
    if spec.phi_beta_threshold is not None:
        x = wn**2 * np.asarray(phi_beta, dtype=float)  # omega_n^2 |phi/beta| [(rad/s)^2]
        excess = np.where(x > spec.phi_beta_threshold, x - spec.phi_beta_threshold, 0.0)
        excess = np.nan_to_num(excess, nan=0.0)
        # MIL-F-8785C 3.3.1.1: the minimum rises with omega_n^2 |phi/beta|
        b[..., 0] += np.array(spec.phi_beta_slope) * excess[..., None]
    cap = spec.zeta_need_not_exceed.get(aircraft_class)
    if cap is not None:  # zeta_d = cap meets the zeta omega_n minimum (Class III: 0.7)
        with np.errstate(invalid="ignore"):
            capped = np.minimum(b[..., 0], cap * wn[..., None])
        b[..., 0] = np.where(np.isnan(capped), b[..., 0], capped)
    return b


def _rate(spec: Specification, aircraft_class: str, category: str, mode: str, q: dict):
    """[(CriterionSpec, Limits, value, bounds, level)] for one mode; q holds arrays. A
    mode not permitted in this class and category is beyond Level 3 whatever its value."""
    out = []
    for c, lim in spec.applicable(mode, aircraft_class, category):
        value = np.asarray(q[c.quantity], dtype=float)
        bounds = _applied_bounds(c, lim, aircraft_class, q.get("wn", np.nan),
                                 q.get("phi_beta", np.nan))
        bounds = np.broadcast_to(bounds, value.shape + (3, 2))
        level = _level(value, bounds, c.strict) if lim.permitted else \
            np.full(value.shape, BEYOND_LEVEL_3)
        out.append((c, lim, value, bounds, level))
    return out


def check_mode_category(mode: str, category: str) -> None:
    """InputError naming the argument unless ``mode`` is one of :data:`RATED_MODES` and
    ``category`` one of :data:`CATEGORIES` (the checks of :func:`rate_mode`, shared with
    the flying-qualities figures)."""
    _check_text(mode, "mode", RATED_MODES)
    _check_text(category, "category", CATEGORIES)


def rate_mode(mode: str, category: str, aircraft_class: str = "III",
              criteria: Specification | None = None, **quantities: float) -> dict[str, int]:
    """The level of each given quantity of one mode against the criteria file.

    The building block of :func:`flying_qualities`, for rating values directly.

    Parameters
    ----------
    mode : str
        One of :data:`RATED_MODES` ('roll-spiral': a coupled roll-spiral oscillation,
        ``zeta_wn`` = zeta_RS omega_RS [rad/s], MIL-F-8785C 3.3.1.4).
    category : {'A', 'B', 'C'}
    aircraft_class : str
        'I', 'II', 'III' or 'IV' (any class the criteria file has).
    criteria : Specification, optional
    **quantities : float
        Values by quantity name (module notes): e.g. ``zeta=0.1, zeta_wn=0.08, wn=0.75,
        phi_beta=1.2`` for the Dutch roll (``wn`` and ``phi_beta`` also set the Dutch-roll
        zeta omega_n minimum). A criterion whose quantity is not given is not rated.

    Returns
    -------
    dict
        {quantity: level (1-4)}, and ``'mode'``: the worst of them.
    """
    spec = check_criteria(criteria)
    check_mode_category(mode, category)
    _check_text(aircraft_class, "aircraft_class")
    if not spec.has(aircraft_class):
        raise InputError(f"aircraft_class: no criteria for Class {aircraft_class!r} in "
                         f"{spec.source} (classes with criteria: {', '.join(_classes(spec))})")
    unknown = set(quantities) - set(_QUANTITIES[mode]) - {"phi_beta"}
    if unknown:
        raise InputError(f"quantities: {sorted(unknown)} are not rated for the {mode}; "
                         f"expected {_QUANTITIES[mode]}")
    q = {}
    for k, v in quantities.items():
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise InputError(f"{k}: expected a number, got {type(v).__name__}")
        if math.isnan(v):  # +-inf is a value (a stable mode's t_double); nan rates nothing
            raise InputError(f"{k}: expected a number or +-inf, got nan")
        q[k] = float(v)
    applicable = spec.applicable(mode, aircraft_class, category)
    full = {"wn": math.nan, "phi_beta": math.nan,
            **{c.quantity: math.nan for c, _ in applicable}, **q}
    out = {c.quantity: int(level)
           for c, _, _, _, level in _rate(spec, aircraft_class, category, mode, full)
           if c.quantity in q}
    out["mode"] = max(out.values(), default=1)
    return out


def _classes(spec: Specification) -> list[str]:
    return sorted({k[0] for c in spec.criteria for k in c.limits})


def _check_class_category(fc, aircraft_class, category, spec):
    if aircraft_class is not None:
        _check_text(aircraft_class, "aircraft_class")
    if category is not None:
        _check_text(category, "category", CATEGORIES)
    cls = fc.aircraft_class if aircraft_class is None else aircraft_class
    cat = fc.category if category is None else category
    if not cls:
        raise InputError(f"aircraft_class: {fc.label} has no aircraft class in its data "
                         "file; pass aircraft_class='III' (I, II, III or IV)")
    if not cat:
        raise InputError(f"category: {fc.label} has no flight-phase category in its data "
                         "file; pass category='A', 'B' or 'C'")
    if cat not in CATEGORIES:
        raise InputError(f"category: expected 'A', 'B' or 'C', got {cat!r}")
    if not spec.has(cls, cat):
        raise InputError(f"aircraft_class: no criteria for Class {cls!r} in {spec.source} "
                         f"(classes with criteria: {', '.join(_classes(spec))})")
    return cls, cat


def _group(ms, name):
    return [m for m in ms if m.name == name]


def _pair_of(group):
    """Two roots (a pair, two reals, or a real as a double root) of a named group."""
    if len(group) == 1:
        m = group[0]
        return (m.eigenvalue, m.eigenvalue.conjugate()) if m.oscillatory else \
            (m.eigenvalue, m.eigenvalue)
    return group[0].eigenvalue, group[1].eigenvalue


def _quantities(fc: FlightCondition, lon_modes, lat_modes):
    """Per-mode quantity dicts (floats), |phi/beta|, and the notes of rules applied."""
    q: dict[str, dict] = {}
    notes = []
    na = n_alpha(fc)
    third = _group(lon_modes, THIRD_OSCILLATORY)
    if third:
        notes.append("third oscillatory mode: the short period and phugoid are single "
                     "real roots, each rated as a double root; the third oscillatory pair "
                     "by the phugoid's criteria (module notes)")
        wn, zeta, zwn, t2 = _second_order(*_pair_of(third))
        q[THIRD_OSCILLATORY] = {"wn": float(wn), "zeta": float(zeta), "zeta_wn": float(zwn),
                                "t_double": float(t2)}
    for name in LONGITUDINAL_MODES:
        group = _group(lon_modes, name)
        if not group:
            continue
        l1, l2 = _pair_of(group)
        wn, zeta, zwn, t2 = _second_order(l1, l2)
        q[name] = {"wn": float(wn), "zeta": float(zeta), "zeta_wn": float(zwn),
                   "t_double": float(t2), "CAP": control_anticipation_parameter(l1, l2, na)}
        if not group[0].oscillatory and len(group) == 2:
            kind = "stable" if all(m.stable for m in group) else "not stable"
            notes.append(f"{name}: two real roots ({kind}), rated as the equivalent "
                         "second-order mode (module notes)")
    phi_beta = math.nan
    dr = _group(lat_modes, "dutch roll")
    if dr:
        wn, zeta, zwn, t2 = _second_order(*_pair_of(dr))
        v = dr[0].vector
        phi_beta = math.inf if abs(v[0]) == 0 else abs(v[2]) / abs(v[0])  # |phi/beta|
        q["dutch roll"] = {"wn": float(wn), "zeta": float(zeta), "zeta_wn": float(zwn),
                           "t_double": float(t2), "phi_beta": phi_beta}
        if not dr[0].oscillatory:
            notes.append("dutch roll: real roots, rated as the equivalent second-order "
                         "mode (module notes)")
    for m in lat_modes:
        lam = m.eigenvalue.real
        if m.name == "roll":
            q["roll"] = {"tau": -1.0 / lam if lam < 0 else math.inf}
        elif m.name == "spiral":
            q["spiral"] = {"t_double": _LN2 / lam if lam > 0 else math.inf}
    rs = _group(lat_modes, "roll-spiral")
    if rs and "roll" not in q and "spiral" not in q:
        wn, zeta, zwn, _ = _second_order(*_pair_of(rs))
        # zeta_RS omega_RS = -Re(lambda_RS) (Eq. 5.55), MIL-F-8785C 3.3.1.4
        q["roll-spiral"] = {"zeta_wn": float(zwn), "wn": float(wn), "zeta": float(zeta)}
    return q, phi_beta, notes


def _fmt(x: float, d: int) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    s = f"{x:.{d}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def _decimals(quantity: str) -> int:
    return 1 if quantity in ("t_double",) else 3


def _interval(lo: float, hi: float, d: int, strict: bool = False) -> str:
    if math.isinf(lo) and math.isinf(hi):
        return "not permitted" if lo > 0 else "-"
    ge, le = (">", "<") if strict else (">=", "<=")
    if math.isinf(hi):
        return f"{ge} {_fmt(lo, d)}"
    if math.isinf(lo):
        return f"{le} {_fmt(hi, d)}"
    return f"({_fmt(lo, d)}, {_fmt(hi, d)})" if strict else f"[{_fmt(lo, d)}, {_fmt(hi, d)}]"


def _limit_text(bounds, d: int, strict: bool = False) -> str:
    return "; ".join(f"L{k + 1} {_interval(lo, hi, d, strict)}"
                     for k, (lo, hi) in enumerate(bounds))


def flying_qualities(fc: FlightCondition, category: str | None = None,
                     aircraft_class: str | None = None,
                     criteria: Specification | None = None, *,
                     axis: str | None = None) -> FlyingQualities:
    """MIL-F-8785C Levels of the short period, phugoid, Dutch roll, roll and spiral.

    Parameters
    ----------
    fc : FlightCondition
    category : {'A', 'B', 'C'}, optional
        Flight-phase category; default the condition's own (``fc.category`` from the
        data file: the 747's condition 2 is C, 5-10 are B).
    aircraft_class : {'I', 'II', 'III', 'IV'}, optional
        Default ``fc.aircraft_class`` (the data file's ``[aircraft] class``; 'III' for
        the 747).
    criteria : Specification, optional
        Default :func:`load_criteria` () (``data/mil_f_8785c.toml``).
    axis : {'longitudinal', 'lateral'}, optional
        Rate the modes of one axis only (its plant alone is solved: what a slider of
        one axis needs); default both. Then ``.modes`` holds that axis' modes, and
        ``.cap``/``.omega_sp`` (longitudinal) or ``.phi_beta`` (lateral) are nan for
        the other.

    Returns
    -------
    FlyingQualities
        ``.levels`` {mode: level}, ``.level`` (worst), ``.criteria`` (one
        :class:`Criterion` per quantity), ``.cap``, ``.omega_sp``, ``.table()``.

    Notes
    -----
    Modes by :func:`flightdyn.modes` of the exact plants (Eqs. 5.44, 5.85); the
    Dutch-roll |phi/beta| from the eigenvector of the scaled plant (Eq. 5.100).
    CAP = omega_sp^2 / (n/alpha), n/alpha = Q S C_L_alpha / W [g/rad]
    (:func:`control_anticipation_parameter`). A mode's level is the worst of its
    criteria; for modes whose character does not fit the criterion (split into real
    roots, coupled roll-spiral: MIL-F-8785C 3.3.1.4 from the criteria file) see the
    module notes.

    Raises
    ------
    InputError
        For a bad category or class (naming the argument), or a condition without a
        class/category and none given.
    """
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    spec = check_criteria(criteria)
    cls, cat = _check_class_category(fc, aircraft_class, category, spec)
    if axis is not None:
        check_axis(axis)
    lon_modes = modes(longitudinal(fc)) if axis != "lateral" else ()
    lat_modes = modes(lateral(fc).scaled()) if axis != "longitudinal" else ()
    q, phi_beta, notes = _quantities(fc, lon_modes, lat_modes)
    out = []
    for mode in _TABLE_ORDER:
        if mode not in q:
            continue
        rated_as = "phugoid" if mode == THIRD_OSCILLATORY else mode  # MIL-F-8785C 3.2.1.2
        for c, lim, value, bounds, level in _rate(spec, cls, cat, rated_as, q[mode]):
            d = _decimals(c.quantity)
            b = tuple((float(lo), float(hi)) for lo, hi in bounds)
            out.append(Criterion(mode, c.quantity, float(value),
                                 _limit_text(b, d, c.strict), int(level), c.source, c.unit,
                                 b, lim.confirmed, c.strict))
    if "roll-spiral" in q:
        rated = _rate(spec, cls, cat, "roll-spiral", q["roll-spiral"])
        zwn = q["roll-spiral"]["zeta_wn"]
        if rated:
            c, lim, value, bounds, level = rated[0]
            b = tuple((float(lo), float(hi)) for lo, hi in bounds)
            how = ("not permitted in this category" if not lim.permitted else
                   "zeta_RS omega_RS must exceed " + " / ".join(_fmt(lo, 2) for lo, _ in b)
                   + " rad/s for Levels 1 / 2 / 3")
            notes.append(f"coupled roll-spiral oscillation (zeta_RS omega_RS = {zwn:.3f} "
                         f"rad/s): rated by {c.source}, {how}; the level stands for both "
                         "the roll and the spiral")
            for mode in ("roll", "spiral"):
                out.append(Criterion(mode, ROLL_SPIRAL_QUANTITY, float(value),
                                     _limit_text(b, 3, c.strict), int(level), c.source,
                                     c.unit, b, lim.confirmed, c.strict))
        else:
            notes.append(f"coupled roll-spiral oscillation (zeta_RS omega_RS = {zwn:.3f} "
                         f"rad/s): the criteria file has no roll-spiral criterion for Class "
                         f"{cls}, Category {cat}; roll and spiral not rated")
    sp = q.get("short period", {})
    return FlyingQualities(fc.label, cls, cat, tuple(out), lon_modes + lat_modes,
                           n_alpha(fc), phi_beta, tuple(notes), fc.number,
                           sp.get("CAP", math.nan), sp.get("wn", math.nan), fc.aircraft)


# -- text tables ----------------------------------------------------------------------------

_TABLE_HEADER = ("mode", "quantity", "value", "unit", "Level 1", "Level 2", "Level 3",
                 "level", "")


def _table_rows(fq: FlyingQualities):
    levels = fq.levels
    limiting = {m: fq.limiting(m) for m in levels}
    rows = []
    for c in fq.criteria:
        d = _decimals(c.quantity)
        mark = "<" if (limiting[c.mode] is c and levels[c.mode] > 1) else ""
        lv = level_name(c.level, "cell")
        cells = [_interval(lo, hi, d, c.strict) for lo, hi in c.bounds] if c.bounds \
            else ["-"] * 3
        if not c.confirmed:
            cells = [x + " ?" if x != "-" else x for x in cells]
        rows.append(((c.mode, c.quantity, _fmt(c.value, d if c.quantity != "tau" else 3),
                      c.unit, *cells, lv, mark), c, limiting[c.mode]))
    return rows


def _title(fq: FlyingQualities) -> str:
    return (f"{fq.label}: Class {fq.aircraft_class}, Category {fq.category} "
            f"(n/alpha = {fq.n_alpha:.2f} g/rad)")


def _summary(fq: FlyingQualities) -> str:
    parts = []
    for m, lv in fq.levels.items():
        lim = fq.limiting(m)
        parts.append(f"{m} {lv if lv < 4 else 'beyond 3'}"
                     + (f" ({lim.quantity})" if lv > 1 else ""))
    return f"levels: {', '.join(parts)}; worst: {level_name(fq.level)}"


def _grid(header, rows) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.rjust(widths[i]) if i == 2 else c.ljust(widths[i])
                         for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def format_level_table(fq: FlyingQualities) -> str:
    """The text of :meth:`FlyingQualities.table` (fixed decimals, for nbval)."""
    if not isinstance(fq, FlyingQualities):
        raise InputError(f"fq: expected a FlyingQualities (fd.flying_qualities(fc)), got "
                         f"{type(fq).__name__}")
    rows = [r for r, _, _ in _table_rows(fq)]
    body = _grid(_TABLE_HEADER, rows)
    foot = [_summary(fq)]
    if any(not c.confirmed for c in fq.criteria):
        foot.append("?: limit not confirmed from the specification itself (see the criteria "
                    "file)")
    foot += list(fq.notes)
    return "\n".join([_title(fq), body, *foot])


def format_level_summary(ratings) -> str:
    """One line per flight condition: category and the level of every mode.

    Parameters
    ----------
    ratings : iterable of FlyingQualities
        e.g. ``[fd.flying_qualities(fc) for fc in fd.load_aircraft("b747")]``. Ratings of
        more than one aircraft get a first column naming the aircraft.
    """
    if isinstance(ratings, FlyingQualities):
        ratings = [ratings]
    try:
        ratings = list(ratings)
    except TypeError:
        raise InputError("ratings: expected an iterable of FlyingQualities values "
                         f"(fd.flying_qualities(fc)), got {type(ratings).__name__}") from None
    if not ratings or not all(isinstance(r, FlyingQualities) for r in ratings):
        raise InputError("ratings: expected FlyingQualities values (fd.flying_qualities(fc))")
    several = len({r.aircraft for r in ratings}) > 1
    header = (("aircraft",) if several else ()) + ("condition", "class", "cat.", *MODES,
                                                    "worst")
    rows = []
    for r in ratings:
        number = ((r.aircraft,) if several else ()) + (r.condition or r.label,)
        cells = []
        for m in MODES:
            lv = r.levels.get(m)
            if lv is None:
                cells.append("-")
                continue
            text = "beyond 3" if lv >= BEYOND_LEVEL_3 else str(lv)
            cells.append(text + (f" ({r.limiting(m).quantity})" if lv > 1 else ""))
        worst = "beyond 3" if r.level >= BEYOND_LEVEL_3 else str(r.level)
        rows.append((*number, r.aircraft_class, r.category, *cells, worst))
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.ljust(widths[i]) for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def format_criteria_table(aircraft_class: str = "III", criteria: Specification | None = None,
                          ) -> str:
    """The criteria of one class, per category, as fixed-decimal text with sources.

    Limits a strict criterion must exceed print as ``> x``; a mode not permitted in a
    category prints 'not permitted'; '?' marks a limit not confirmed from the
    specification. Below the table: the footnotes that bear on the class (Table VI's
    zeta_d = 0.7 cap and omega_n exception for Class III), in the specification's words.
    """
    spec = check_criteria(criteria)
    _check_text(aircraft_class, "aircraft_class")
    header = ("mode", "quantity", "unit", "cat.", "Level 1", "Level 2", "Level 3", "source")
    rows, foot = [], []
    for c in spec.criteria:
        for cat in CATEGORIES:
            lim = c.limits.get((aircraft_class, cat))
            if lim is None:
                continue
            d = _decimals(c.quantity)
            unlimited = [math.isinf(lo) and math.isinf(hi) for lo, hi in lim.levels]
            cells = [_interval(lo, hi, d, c.strict) + ("" if lim.confirmed or u else " ?")
                     for (lo, hi), u in zip(lim.levels, unlimited)]
            rows.append((c.mode, c.quantity, c.unit, cat, *cells, c.source))
        words = c.zeta_need_not_exceed_wording.get(aircraft_class)
        if words:
            foot.append(f"{c.mode} {c.quantity}: {words}")
        if c.exception is not None and aircraft_class in c.exception.classes:
            foot.append(f"{c.mode} {c.quantity}: {c.exception.wording} "
                        + ("(applied)" if c.exception.applied else "(not applied here)"))
    if not rows:
        raise InputError(f"aircraft_class: no criteria for Class {aircraft_class!r} "
                         f"(classes with criteria: {', '.join(_classes(spec))})")
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.ljust(widths[i]) for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])]
                     + [line(r) for r in rows] + foot)


# -- vectorised: many conditions at once -------------------------------------------------

def _axis_of(parameter: str) -> str:
    return "lateral" if parameter in LATERAL_COEFFICIENTS else "longitudinal"


def _check_parameter(parameter, where: str) -> None:
    if not isinstance(parameter, str) or parameter not in PARAMETERS:
        raise InputError(f"{where}: unknown parameter {parameter!r}; expected a name in "
                         "flightdyn.COEFFICIENTS or 'static_margin'")


def _at(fc: FlightCondition, changes: dict) -> FlightCondition:
    """fc with several parameters changed (:func:`flightdyn.loci.condition_at` each; the
    static margin last, since C_m_alpha = -C_L_alpha SM follows C_L_alpha)."""
    for name in sorted(changes, key=lambda p: p == "static_margin"):
        fc = condition_at(fc, name, changes[name])
    return fc


def _plant(fc: FlightCondition, axis: str) -> np.ndarray:
    return (lateral(fc).scaled() if axis == "lateral" else longitudinal(fc)).A


def _plants(fc, axis, names, grids):
    """Plant matrices (M, 4, 4) at the points (grids: list of (M,) arrays per name).

    Every entry of the plant is affine in each coefficient (Eqs. 5.41-5.44, 5.82-5.85;
    not C_L_alphadot), so A = A0 + sum_k (p_k - p_k0) dA_k, verified at a further
    point; otherwise one plant per point.
    """
    base = {n: float(g[0]) for n, g in zip(names, grids)}
    try:
        A0 = _plant(_at(fc, base), axis)
        dA, ok = [], True
        for n, g in zip(names, grids):
            span = float(np.ptp(g)) or 1.0
            step = dict(base, **{n: base[n] + span})
            dA.append((_plant(_at(fc, step), axis) - A0) / span)
        probe = {n: base[n] + 0.381966 * (float(np.ptp(g)) or 1.0) for n, g in zip(names, grids)}
        pred = A0 + sum(0.381966 * (float(np.ptp(g)) or 1.0) * d for g, d in zip(grids, dA))
        Ap = _plant(_at(fc, probe), axis)
        ok = bool(np.all(np.abs(Ap - pred) <= 1e-9 * (np.abs(Ap) + np.abs(A0) + 1e-300)))
    except InputError:
        ok = False
    if ok:
        A = np.broadcast_to(A0, (grids[0].size, 4, 4)).copy()
        for n, g, d in zip(names, grids, dA):
            A += (g - base[n])[:, None, None] * d
        return A
    out = []
    for k in range(grids[0].size):
        try:
            out.append(_plant(_at(fc, {n: float(g[k]) for n, g in zip(names, grids)}), axis))
        except InputError as exc:
            raise InputError(f"values: {exc}") from None
    return np.array(out)


def _level_of(levels: dict, mode: str) -> int:
    """A mode's level in ``levels`` (FlyingQualities.levels); a mode missing from it is
    beyond Level 3 (it lost its character), except the third oscillatory mode, which
    exists only where it forms: elsewhere it limits nothing (Level 1)."""
    return levels.get(mode, 1 if mode == THIRD_OSCILLATORY else BEYOND_LEVEL_3)


def _levels_stack(fc, axis, names, grids, cls, cat, spec):
    """{mode: (M,) levels} at every point, vectorised, with fd.flying_qualities for the
    points whose mode character is not clear-cut from the eigenvalues."""
    A = _plants(fc, axis, names, grids)
    m = A.shape[0]
    lam, vec = np.linalg.eig(A)
    rho = np.max(np.abs(lam), axis=1)
    pair, _ = classify_roots(lam, rho)
    tol = PAIR_RTOL * rho[:, None]  # the real/complex test of flightdyn.classify_roots
    near = (np.abs(lam.imag) > 0.1 * tol) & (np.abs(lam.imag) < 10.0 * tol)
    irregular = near.any(axis=1) | (pair.sum(axis=1) != 2) if axis == "lateral" else \
        near.any(axis=1) | (pair.sum(axis=1) != 4)
    out = {mode: np.zeros(m, dtype=int) for mode in
           (LATERAL_MODES if axis == "lateral" else (*LONGITUDINAL_MODES, THIRD_OSCILLATORY))}
    if axis == "lateral":
        # regular: one pair (Dutch roll), the smaller real root the spiral, the other the roll
        key = np.where(pair, np.inf, np.abs(lam.real))
        order = np.argsort(key, axis=1)
        s_idx, r_idx = order[:, 0], order[:, 1]
        rows = np.arange(m)
        ls, lr = lam[rows, s_idx].real, lam[rows, r_idx].real
        irregular |= np.abs(np.abs(lr) - np.abs(ls)) <= 1e-6 * np.maximum(np.abs(lr), 1e-300)
        d_idx = np.argmax(np.where(pair, lam.imag, -np.inf), axis=1)
        ld = lam[rows, d_idx]
        v = vec[rows, :, d_idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            phi_beta = np.abs(v[:, 2]) / np.abs(v[:, 0])  # |phi/beta|, scaled states
        wn, zeta, zwn, t2 = _second_order(ld, np.conj(ld))
        with np.errstate(divide="ignore"):
            q = {"dutch roll": {"wn": wn, "zeta": zeta, "zeta_wn": zwn, "t_double": t2,
                                "phi_beta": phi_beta},
                 "roll": {"tau": np.where(lr < 0, -1.0 / np.where(lr < 0, lr, -1.0), np.inf)},
                 "spiral": {"t_double": np.where(ls > 0, _LN2 / np.where(ls > 0, ls, 1.0),
                                                 np.inf)}}
    else:
        mag = np.where(lam.imag > 0, np.abs(lam), np.inf)
        order = np.argsort(mag, axis=1)
        rows = np.arange(m)
        lp, lsp = lam[rows, order[:, 0]], lam[rows, order[:, 1]]
        irregular |= np.abs(np.abs(lsp) - np.abs(lp)) <= 1e-6 * np.abs(lsp)
        if "CL_alpha" in names:
            cla = grids[names.index("CL_alpha")]
        else:
            cla = fc.coefficients["CL_alpha"]
        na = fc.Q * fc.S * np.asarray(cla, dtype=float) / fc.W  # n/alpha [g/rad]
        wn, zeta, zwn, t2 = _second_order(lsp, np.conj(lsp))
        pw, pz, pzw, pt2 = _second_order(lp, np.conj(lp))
        q = {"short period": {"wn": wn, "zeta": zeta, "zeta_wn": zwn, "t_double": t2,
                              "CAP": control_anticipation_parameter(lsp, np.conj(lsp), na)},
             "phugoid": {"wn": pw, "zeta": pz, "zeta_wn": pzw, "t_double": pt2}}
    for mode in out:
        lv = np.ones(m, dtype=int)  # a regular point has no third oscillatory mode
        for *_, level in (_rate(spec, cls, cat, mode, q[mode]) if mode in q else ()):
            lv = np.maximum(lv, level)
        out[mode] = lv
    for k in np.flatnonzero(irregular):
        point = _at(fc, {n: float(g[k]) for n, g in zip(names, grids)})
        lv = flying_qualities(point, cat, cls, spec).levels
        for mode in out:
            out[mode][k] = _level_of(lv, mode)
    return out, int(np.count_nonzero(irregular))


def flying_qualities_map(fc: FlightCondition, parameter1: str, values1, parameter2: str,
                         values2, category: str | None = None,
                         aircraft_class: str | None = None,
                         criteria: Specification | None = None) -> LevelMap:
    """Worst level of one axis's modes over a grid of two coefficients (vectorised).

    The lateral design map of Section 5.3.5: ``flying_qualities_map(fc, "Cl_beta",
    np.linspace(-0.4, 0, 150), "Cn_beta", np.linspace(0, 0.4, 150))``.

    Parameters
    ----------
    fc : FlightCondition
    parameter1, parameter2 : str
        Two coefficients of the same axis (or 'static_margin' with a longitudinal one).
    values1, values2 : array_like (N1,), (N2,)
    category, aircraft_class, criteria
        As for :func:`flying_qualities`.

    Returns
    -------
    LevelMap
        ``levels[i, j]`` at (values1[j], values2[i]).

    Notes
    -----
    The plants of the whole grid are formed at once (every entry is affine in each
    coefficient: A = A0 + dp1 dA1 + dp2 dA2, verified at a third point) and their
    eigenvalues and eigenvectors computed in one stacked call. Modes are named as by
    :func:`flightdyn.modes` wherever that is decided by the eigenvalues alone (lateral:
    one complex pair; longitudinal: two pairs); any other point, or one within a
    factor of 10 of the real/complex tolerance, is rated by :func:`flying_qualities`.
    """
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    _check_parameter(parameter1, "parameter1")
    _check_parameter(parameter2, "parameter2")
    if parameter1 == parameter2:
        raise InputError(f"parameter2: the same as parameter1 ({parameter1!r})")
    axis = _axis_of(parameter1)
    if _axis_of(parameter2) != axis:
        raise InputError(f"parameter2: {parameter2!r} is not a {axis} parameter like "
                         f"{parameter1!r}; both must enter the same plant")
    v1, v2 = sweep_values(values1, "values1"), sweep_values(values2, "values2")
    spec = check_criteria(criteria)
    cls, cat = _check_class_category(fc, aircraft_class, category, spec)
    g1, g2 = np.meshgrid(v1, v2)
    lv, fallback = _levels_stack(fc, axis, [parameter1, parameter2],
                                 [g1.reshape(-1), g2.reshape(-1)], cls, cat, spec)
    shaped = {mode: readonly(x.reshape(g1.shape)) for mode, x in lv.items()}
    worst = readonly(np.maximum.reduce(list(shaped.values())))

    def nominal(p):
        return fc.static_margin if p == "static_margin" else fc.coefficients[p]

    return LevelMap((parameter1, parameter2), readonly(v1), readonly(v2), worst,
                    MappingProxyType(shaped), axis, cls, cat, fc.label,
                    (nominal(parameter1), nominal(parameter2)), fallback)


def level_boundaries(fc: FlightCondition, parameter: str, bounds, category: str | None = None,
                     n: int = 201, aircraft_class: str | None = None,
                     criteria: Specification | None = None) -> list[LevelBoundary]:
    """Where along a sweep of one parameter a mode crosses from one level to another.

    Like :func:`flightdyn.critical_values`: the range is sampled at ``n`` points
    (vectorised, as :func:`flying_qualities_map`), and every interval where a mode's
    level changes is refined with ``scipy.optimize.brentq`` to 1e-10
    (:func:`flightdyn.loci.refine_root`, the tolerances of critical values) — on the
    margin value - limit of the criterion that changes (continuous), or, where that margin
    has no sign change (the mode changed character), on the level itself (a step,
    which brentq brackets by bisection). An interval where a level changes by more
    than one is subdivided first.

    Parameters
    ----------
    fc : FlightCondition
    parameter : str
        A coefficient (axis from its name) or 'static_margin'.
    bounds : (float, float)
        (start, stop); start > stop sweeps downward.
    category, aircraft_class, criteria
        As for :func:`flying_qualities`.
    n : int
        Samples (>= 3).

    Returns
    -------
    list of LevelBoundary
        In sweep order.
    """
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    _check_parameter(parameter, "parameter")
    values = sweep_samples(bounds, n)
    start, stop = float(values[0]), float(values[-1])
    spec = check_criteria(criteria)
    cls, cat = _check_class_category(fc, aircraft_class, category, spec)
    axis = _axis_of(parameter)
    lv, _ = _levels_stack(fc, axis, [parameter], [values], cls, cat, spec)

    def rate(p):
        return flying_qualities(_at(fc, {parameter: float(p)}), cat, cls, spec)

    found: list[LevelBoundary] = []

    def refine(mode, pa, pb, la, lb, depth):
        if la == lb:
            return
        if abs(la - lb) > 1 and depth < _MAX_DEPTH and abs(pb - pa) > XTOL:
            sub = np.linspace(pa, pb, _SUBDIVIDE + 1)
            levels = [la] + [_level_of(rate(p).levels, mode) for p in sub[1:-1]] + [lb]
            for i in range(_SUBDIVIDE):
                refine(mode, sub[i], sub[i + 1], levels[i], levels[i + 1], depth + 1)
            return
        fa, fb = rate(pa), rate(pb)
        quantity, root = _margin_root(rate, mode, pa, pb, fa, fb)
        if root is None:
            mid = 0.5 * (la + lb)

            def step(p):
                return _level_of(rate(p).levels, mode) - mid

            root = refine_root(step, pa, pb, la - mid, lb - mid)
        found.append(LevelBoundary(float(root), mode, int(la), int(lb), quantity, parameter))

    for mode, levels in lv.items():
        for i in np.flatnonzero(levels[1:] != levels[:-1]):
            refine(mode, values[i], values[i + 1], int(levels[i]), int(levels[i + 1]), 0)
    sign = 1.0 if stop > start else -1.0
    found.sort(key=lambda b: sign * b.value)
    return found


def _margin_root(rate, mode, pa, pb, fa, fb):
    """(quantity, root) on the continuous margin of the criterion that changes, or
    ('', None) when there is none with a sign change."""
    for ca in fa.criteria:
        if ca.mode != mode:
            continue
        cb = next((c for c in fb.criteria if c.mode == mode and c.quantity == ca.quantity), None)
        if cb is None or cb.level == ca.level or not ca.bounds:
            continue
        better = min(ca.level, cb.level) - 1  # the level interval left or entered
        worse_c = ca if ca.level > cb.level else cb
        lo, hi = worse_c.bounds[better]
        edge = 0 if worse_c.value < lo else 1

        def margin(p, q=ca.quantity, k=better, e=edge):
            c = rate(p).criterion(mode, q)
            return c.value - c.bounds[k][e]

        try:
            ma, mb = margin(pa), margin(pb)
        except InputError:
            continue
        if math.isfinite(ma) and math.isfinite(mb) and ma * mb < 0:
            try:
                return ca.quantity, refine_root(margin, pa, pb, ma, mb)
            except (InputError, ValueError):  # the criterion vanished inside the bracket
                return ca.quantity, None
        return ca.quantity, None
    return "", None
