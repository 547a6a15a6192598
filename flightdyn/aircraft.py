"""Aircraft data: loading, validation and flight conditions.

An aircraft is one TOML file. The package ships its own in the repository's ``data/``
(installed as ``flightdyn.data``; schema: ``data/README.md``), read with
:mod:`importlib.resources`; an instructor's own files are found by name in the folder(s)
named by the environment variable ``FLIGHTDYN_DATA_DIR`` or passed as ``path=``, or by
their file path. Loading
validates every field and raises one :class:`~flightdyn.errors.DataError` naming the
file, the condition and the field; nothing is silently defaulted.
"""

from __future__ import annotations

import functools
import math
import os
import tomllib
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from dataclasses import replace as _dc_replace
from importlib import resources
from pathlib import Path
from types import MappingProxyType

from ._checks import number
from .atmosphere import G0, MAX_ALTITUDE, atmosphere
from .errors import DataError, InputError

__all__ = [
    "COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS",
    "LATERAL_COEFFICIENTS",
    "DATA_DIR",
    "DATA_DIR_ENV",
    "data_dirs",
    "Aircraft",
    "FlightCondition",
    "available_aircraft",
    "load_aircraft",
]


def _package_data():
    # the repository's top-level data/, installed as the package flightdyn.data
    # (pyproject.toml [tool.setuptools.package-dir]): the same files in an editable
    # install (data/ itself) and in the wheel (flightdyn/data/)
    try:
        return resources.files(f"{__package__}.data")
    except ModuleNotFoundError:
        raise ImportError(
            f"{__package__}.data (the aircraft and criteria files, the repository's data/) "
            "is not importable: an editable install made before the data moved to data/ "
            "needs `pip install -e .` again (make setup)") from None


#: The aircraft and criteria data shipped with the package: the repository's ``data/``,
#: installed as the package ``flightdyn.data``, as :func:`importlib.resources.files`
#: gives it (a folder on disk both in an editable install and in the wheel).
DATA_DIR = _package_data()
#: Environment variable naming an instructor's folder(s) of aircraft files
#: (several separated by ``os.pathsep``); read at every call, not at import.
DATA_DIR_ENV = "FLIGHTDYN_DATA_DIR"

#: Longitudinal coefficients (Table 5.3), per radian / per unit rate / per Mach.
LONGITUDINAL_COEFFICIENTS = (
    "CL", "CD", "CL_alpha", "CD_alpha", "Cm_alpha", "CL_alphadot", "Cm_alphadot",
    "CL_q", "Cm_q", "CL_M", "CD_M", "Cm_M", "CL_de", "Cm_de",
)
#: Lateral/directional coefficients (Table 5.4).
LATERAL_COEFFICIENTS = (
    "Cy_beta", "Cl_beta", "Cn_beta", "Cy_p", "Cl_p", "Cn_p", "Cy_r", "Cl_r", "Cn_r",
    "Cl_da", "Cn_da", "Cy_dr", "Cl_dr", "Cn_dr",
)
#: Every coefficient a flight condition must give, by the names used in the API.
COEFFICIENTS = LONGITUDINAL_COEFFICIENTS + LATERAL_COEFFICIENTS

_GEOMETRY = {"S": "wing area [ft^2]", "cbar": "mean chord [ft]", "b": "span [ft]"}
_CONDITION_FIELDS = {
    "description": "free text",
    "altitude": "[ft]",
    "mach": "[-]",
    "alpha": "[deg]",
    "W": "[lbf]",
    "Iy": "[slug ft^2]",
    "Ix": "[slug ft^2]",
    "Iz": "[slug ft^2]",
    "Ixz": "[slug ft^2]",
}
_POSITIVE = ("W", "Iy", "Ix", "Iz", "mach")


@functools.lru_cache(maxsize=256)
def _air(altitude: float):
    """:func:`flightdyn.atmosphere` at ``altitude`` [ft], cached (pure, frozen result): a
    condition's u0, Q, mu ... each ask for it, dozens of times per explorer update."""
    return atmosphere(altitude)


#: MIL-F-8785C aircraft classes and flight-phase categories (optional data-file fields).
_CLASSES = ("I", "II", "III", "IV")
_CATEGORIES = ("A", "B", "C")
# Table 5.3 prints C_L to three significant figures; the trim value W/(QS) must agree.
_CL_TOLERANCE = 0.01  # relative


def _number(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DataError(f"{where}: expected a number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise DataError(f"{where}: expected a finite number, got {value!r}")
    return x


@dataclass(frozen=True)
class FlightCondition:
    """One flight condition of one aircraft: geometry, mass, trim and coefficients.

    Steady straight flight in stability axes: level (Theta0 = 0, the tables) or a
    climb/descent at flight-path angle ``theta0`` (set with ``replace(theta0=...)``).
    Instances are immutable; use :meth:`replace` or :meth:`with_static_margin` for a
    modified copy. Every derived quantity (rho, u0, Q, mass, mu, static margin and
    the trim C_L) is computed from the fields, so after any ``replace`` it describes
    the new condition. The other coefficients are the tabulated values of this
    condition and are held fixed by ``replace(mach=...)`` etc.: a what-if, not a
    new row of Tables 5.3/5.4.

    Attributes
    ----------
    aircraft : str
        Aircraft name.
    number : str
        Condition label as in the tables ("2", "5", ...).
    description : str
        Free text.
    altitude : float
        Geometric altitude [ft].
    mach : float
        Flight Mach number [-].
    alpha : float
        Trim angle of attack to the fuselage reference line [deg], as tabulated (not
        used by the dynamics: stability axes; not updated by ``replace``).
    W : float
        Weight [lbf].
    Iy, Ix, Iz, Ixz : float
        Moments and product of inertia in stability axes [slug ft^2].
    S, cbar, b : float
        Wing area [ft^2], mean aerodynamic chord [ft], span [ft].
    coefficients : Mapping[str, float]
        Dimensionless coefficients by the names in :data:`COEFFICIENTS`. ``CL`` is
        always the trim value :attr:`CL_trim` = W cos(Theta0) / (Q S) of this
        condition, computed (the tables round it); it cannot be set by ``replace``.
    CL_table : float
        C_L as printed in the data file [-]; only used for the load-time check that
        the table agrees with the trim value within 1 %.
    source : str
        Path of the data file this condition came from.
    aircraft_class : str
        MIL-F-8785C aircraft class ("I" .. "IV"; "III": large, heavy) from the data
        file's ``[aircraft] class``, or "" if not given.
    category : str
        MIL-F-8785C flight-phase category ("A", "B" or "C") from the condition's
        ``category`` field, or "" if not given.
    category_reason : str
        Why that category (free text from the data file).
    """

    aircraft: str
    number: str
    description: str
    altitude: float
    mach: float
    alpha: float
    W: float
    Iy: float
    Ix: float
    Iz: float
    Ixz: float
    S: float
    cbar: float
    b: float
    coefficients: Mapping[str, float]
    CL_table: float
    source: str = ""
    theta0: float = field(default=0.0)  # Theta0 = flight-path angle [rad], climb > 0
    aircraft_class: str = ""
    category: str = ""
    category_reason: str = ""

    def __hash__(self) -> int:
        # consistent with the dataclass __eq__ (every field; the coefficients by content),
        # so a condition can key functools.lru_cache (the explorers' caches)
        return hash(tuple(tuple(sorted(v.items())) if f == "coefficients" else v
                          for f, v in ((f.name, getattr(self, f.name)) for f in fields(self))))

    def __post_init__(self):
        # the trim lift coefficient follows the condition it belongs to (issue 10 item 1)
        trim = _trim_CL(self)
        if trim is not None:
            coefficients = dict(self.coefficients)
            coefficients["CL"] = trim
            object.__setattr__(self, "coefficients", MappingProxyType(coefficients))

    # -- derived flight state -------------------------------------------------
    @property
    def CL_trim(self) -> float:
        """Trim lift coefficient W cos(Theta0) / (Q S) [-] (lift balances the weight
        component normal to the flight path; W/(QS) in level flight)."""
        return self.W * math.cos(self.theta0) / (self.Q * self.S)

    @property
    def gamma(self) -> float:
        """Flight-path angle [rad] (= Theta0 in stability axes)."""
        return self.theta0

    @property
    def rho(self) -> float:
        """Air density [slug/ft^3]."""
        return _air(self.altitude).density

    @property
    def speed_of_sound(self) -> float:
        """Speed of sound [ft/s]."""
        return _air(self.altitude).speed_of_sound

    @property
    def u0(self) -> float:
        """Trim flight speed u0 = M a [ft/s]."""
        return self.mach * self.speed_of_sound

    @property
    def Q(self) -> float:
        """Dynamic pressure Q = rho u0^2 / 2 [lbf/ft^2]."""
        return 0.5 * self.rho * self.u0 * self.u0  # a product: an overflow is inf, not a raise

    @property
    def mass(self) -> float:
        """Mass m = W / g0 [slug]."""
        return self.W / G0

    @property
    def mu(self) -> float:
        """Longitudinal relative mass parameter 2m/(rho S cbar) [-] (Eq. 5.45)."""
        return 2.0 * self.mass / (self.rho * self.S * self.cbar)

    @property
    def static_margin(self) -> float:
        """Static margin -C_m_alpha / C_L_alpha [fraction of cbar]."""
        return -self.coefficients["Cm_alpha"] / self.coefficients["CL_alpha"]  # > 0 (checked)

    def __getitem__(self, name: str) -> float:
        """Coefficient by name, e.g. ``fc["Cl_beta"]``."""
        try:
            return self.coefficients[name]
        except KeyError:
            raise InputError(_unknown(name, "coefficient")) from None

    @property
    def label(self) -> str:
        """Short label, e.g. 'Boeing 747, condition 2 (h = 0 ft, M = 0.25)'."""
        return (
            f"{self.aircraft}, condition {self.number} "
            f"(h = {self.altitude:,.0f} ft, M = {self.mach:.3g})"
        )

    # -- modified copies ------------------------------------------------------
    def replace(self, **changes: float) -> FlightCondition:
        """A copy with coefficients (by name) or fields (mach, altitude, W, ...) changed.

        Every derived quantity (u0, Q, mass, mu, static margin, trim C_L) then
        describes the new condition; the other coefficients keep their values.

        Parameters
        ----------
        **changes : float
            Coefficients by name (except ``CL``), or the fields ``altitude`` [ft],
            ``mach`` [-], ``W`` [lbf], ``Iy``, ``Ix``, ``Iz``, ``Ixz`` [slug ft^2],
            ``S`` [ft^2], ``cbar``, ``b`` [ft], ``theta0`` [rad] (flight-path angle
            of a steady climb, > 0, or descent, < 0; |theta0| < pi/2).

        Raises
        ------
        InputError
            For an unknown name, a non-physical value, or ``CL``: the trim C_L is
            W cos(Theta0)/(QS) of the condition; change W, mach, altitude or theta0.
        """
        coefficients = dict(self.coefficients)
        fields = {}
        for name, value in changes.items():
            where = f"{self.label}: {name}"
            if name == "CL":
                raise InputError(
                    f"{where}: the lift coefficient is the trim value W cos(theta0)/(Q S) "
                    f"= {self.CL_trim:.4f} of the condition, not a free coefficient; "
                    "change W, mach, altitude or theta0 instead")
            if name in COEFFICIENTS:
                coefficients[name] = number(value, where)
            elif name == "theta0":
                fields[name] = number(value, where)
                if not abs(fields[name]) < math.pi / 2:
                    raise InputError(f"{where}: the flight-path angle must be within "
                                     f"(-pi/2, pi/2) rad, got {value!r}")
            elif name in ("altitude", "mach", "W", "Iy", "Ix", "Iz", "Ixz", "S", "cbar", "b"):
                fields[name] = number(value, where)
            else:
                raise InputError(_unknown(name, "coefficient or field"))
        new = _dc_replace(self, coefficients=MappingProxyType(coefficients), **fields)
        try:
            _check_physical(new)
        except DataError as exc:
            raise InputError(str(exc)) from None
        _check_finite_plant(new, f"{self.label}: {', '.join(changes)}")
        return new

    def with_static_margin(self, static_margin: float) -> FlightCondition:
        """A copy with C_m_alpha = -C_L_alpha * static_margin (c.g. moved, Fig. 5.7).

        Parameters
        ----------
        static_margin : float
            Static margin [fraction of cbar]; negative is statically unstable.
        """
        sm = number(static_margin, f"{self.label}: static_margin")
        return self.replace(Cm_alpha=-self.coefficients["CL_alpha"] * sm)


def _unknown(name: str, what: str) -> str:
    import difflib

    close = difflib.get_close_matches(str(name), COEFFICIENTS + ("static_margin",), n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    return f"unknown {what} {name!r}{hint}"


def _trim_CL(fc: FlightCondition) -> float | None:
    """W cos(Theta0)/(Q S), or None where it cannot be formed (caught by _check_physical)."""
    try:
        if not (fc.mach > 0 and fc.S > 0 and 0.0 <= fc.altitude <= MAX_ALTITUDE):
            return None
        return fc.CL_trim
    except (TypeError, ValueError, ArithmeticError):
        return None


# Below this size, every plant entry (sums of products of at most three derivatives or
# inverse mass-matrix terms, Eqs. 5.47/5.52, 5.86/5.91) is finite: the plants need not be
# built to know it.
_SAFE = 1e100


def _check_finite_plant(fc: FlightCondition, where: str) -> None:
    """InputError naming ``where`` unless the flight state and both plants are finite.

    A what-if such as ``replace(mach=1e308)`` passes every field check (a finite, positive
    Mach number) but gives u0 = M a and Q = rho u0^2/2 that overflow, and so plant
    matrices of inf/nan: it is refused when it is made, not later inside numpy. The
    dimensional derivatives (Tables 5.1, 5.2) are checked; the plants themselves are
    built only when a derivative is so large (> 1e100) that a product could overflow.
    """
    state = {"u0": fc.u0, "Q": fc.Q, "mu": fc.mu, "trim C_L": fc.CL_trim}
    bad = [f"{k} = {v!r}" for k, v in state.items() if not math.isfinite(v)]
    if not bad:
        # derivatives and statespace import this module: import them at call time
        from .derivatives import dimensional_derivatives

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # an overflow is reported below
            d = dimensional_derivatives(fc)
            values = [v for v in vars(d).values() if isinstance(v, float)]
            values += [1.0 / (1.0 - d.Z_wdot) if d.Z_wdot != 1.0 else math.inf,
                       1.0 / (1.0 - d.i_x * d.i_z)]  # the mass matrices' inverses
        bad = [f"derivative {n} = {v!r}" for n, v in vars(d).items()
               if isinstance(v, float) and not math.isfinite(v)]
        if not bad and not all(math.isfinite(v) and abs(v) < _SAFE for v in values):
            from .statespace import lateral, longitudinal

            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    longitudinal(fc)
                    lateral(fc)
            except InputError as exc:
                bad = [f"its plant is not finite ({exc})"]
    if bad:
        raise InputError(f"{where}: this what-if gives a non-finite flight state or plant: "
                         + ", ".join(bad))


def _check_physical(fc: FlightCondition) -> None:
    where = f"{fc.source or fc.aircraft}: condition {fc.number}"
    for name in _POSITIVE + ("S", "cbar", "b"):
        if getattr(fc, name) <= 0.0:
            raise DataError(f"{where}: field {name!r} must be positive, got {getattr(fc, name)!r}")
    if not 0.0 <= fc.altitude <= MAX_ALTITUDE:
        raise DataError(
            f"{where}: field 'altitude' = {fc.altitude!r} ft is outside the standard "
            f"atmosphere model (0 to {MAX_ALTITUDE:,.0f} ft)"
        )
    if not fc.coefficients.get("CL_alpha", 1.0) > 0.0:
        raise DataError(f"{where}: coefficient 'CL_alpha' must be positive (the lift-curve "
                        f"slope; the static margin is -Cm_alpha/CL_alpha), got "
                        f"{fc.coefficients['CL_alpha']!r}")
    if fc.Ixz**2 >= fc.Ix * fc.Iz:
        raise DataError(f"{where}: field 'Ixz': Ixz^2 >= Ix Iz is not a physical inertia tensor")


@dataclass(frozen=True)
class Aircraft:
    """An aircraft: its name, geometry and flight conditions by label.

    Attributes
    ----------
    name : str
        Display name.
    source : str
        Path of the data file.
    conditions : Mapping[str, FlightCondition]
        Flight conditions by label, in file order.
    aircraft_class : str
        MIL-F-8785C aircraft class ("I" .. "IV"), or "" if the file gives none.
    """

    name: str
    source: str
    conditions: Mapping[str, FlightCondition]
    aircraft_class: str = ""

    def condition(self, number: int | str) -> FlightCondition:
        """The flight condition with this label (``2`` or ``"2"``)."""
        key = str(number)
        if key not in self.conditions:
            raise InputError(
                f"{self.name} has no condition {number!r}; available: "
                + ", ".join(self.conditions)
            )
        return self.conditions[key]

    def __iter__(self):
        return iter(self.conditions.values())

    def __len__(self) -> int:
        return len(self.conditions)


def data_dirs(path: str | Path | None = None) -> tuple:
    """Folders searched for aircraft files by name, first match first.

    Parameters
    ----------
    path : str or Path, optional
        An instructor's folder of aircraft files, searched first.

    Returns
    -------
    tuple
        ``path`` (if given), then each folder in the environment variable
        ``FLIGHTDYN_DATA_DIR`` (separated by ``os.pathsep``, read at this call), then
        the package's own :data:`DATA_DIR`. A name found in an earlier folder shadows
        the same name in a later one.
    """
    dirs: list = [Path(path)] if path is not None else []
    dirs += [Path(p) for p in os.environ.get(DATA_DIR_ENV, "").split(os.pathsep) if p]
    return (*dirs, DATA_DIR)


def _is_aircraft_file(entry) -> bool:
    # a data folder may also hold other tables (e.g. flying-qualities limits): an aircraft
    # file is a .toml file with an [aircraft] table (an unreadable one is listed, so that
    # loading it reports what is wrong)
    if not (entry.name.endswith(".toml") and entry.is_file()):
        return False
    try:
        return "aircraft" in tomllib.loads(entry.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError):
        return True


def _aircraft_files(path: str | Path | None) -> dict:
    # name -> file (a Path, or a Traversable inside the package), first folder wins
    found: dict = {}
    for folder in data_dirs(path):
        if not folder.is_dir():
            continue
        for entry in sorted(folder.iterdir(), key=lambda e: e.name):
            stem = entry.name[: -len(".toml")]
            if stem not in found and _is_aircraft_file(entry):
                found[stem] = entry
    return found


def available_aircraft(path: str | Path | None = None) -> tuple[str, ...]:
    """Names of the aircraft that :func:`load_aircraft` finds by name (without ``.toml``).

    Parameters
    ----------
    path : str or Path, optional
        An instructor's folder of aircraft files, listed with the folders of
        ``FLIGHTDYN_DATA_DIR`` and the package's own data (see :func:`data_dirs`).

    Returns
    -------
    tuple of str
        Sorted names: the package's own (``"b747"``) and the instructor's.
    """
    return tuple(sorted(_aircraft_files(path)))


def _resolve(name_or_path: str | Path, path: str | Path | None):
    if not isinstance(name_or_path, (str, os.PathLike)):
        raise InputError(f"name_or_path: expected an aircraft name or a file path, got "
                         f"{type(name_or_path).__name__}")
    given = Path(name_or_path)
    if given.suffix == ".toml" or given.parent != Path("."):
        if not given.is_file():
            raise DataError(f"{given}: no such aircraft data file")
        return given
    files = _aircraft_files(path)
    if str(name_or_path) not in files:
        where = ", ".join(str(d) for d in data_dirs(path))
        raise DataError(
            f"unknown aircraft {str(name_or_path)!r}; available in {where}: "
            + (", ".join(sorted(files)) or "none")
        )
    return files[str(name_or_path)]


def load_aircraft(name_or_path: str | Path, path: str | Path | None = None) -> Aircraft:
    """Load and validate an aircraft data file.

    Parameters
    ----------
    name_or_path : str or Path
        A name (``"b747"``), looked up in ``path``, then in the folders of the
        environment variable ``FLIGHTDYN_DATA_DIR``, then in the package's own data
        (:func:`data_dirs`); or the path of a TOML file.
    path : str or Path, optional
        An instructor's folder of aircraft files, searched first.

    Returns
    -------
    Aircraft

    Raises
    ------
    DataError
        Naming the file, the condition and the field, for a missing or unknown
        field, a non-number, or a non-physical value (W <= 0, a non-positive
        moment of inertia, Mach <= 0, an altitude outside the atmosphere model).

    Warns
    -----
    UserWarning
        If a tabulated C_L disagrees with the trim value W/(Q S) by more than 1 %.
    """
    file = _resolve(name_or_path, path)
    src = str(file)
    try:
        doc = tomllib.loads(file.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise DataError(f"{src}: not a UTF-8 text file ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"{src}: not valid TOML ({exc})") from None

    def table(parent: dict, key: str, where: str) -> dict:
        if key not in parent:
            raise DataError(f"{where}: missing table [{key}]")
        if not isinstance(parent[key], dict):
            raise DataError(f"{where}: [{key}] must be a table")
        return parent[key]

    _reject_unknown(doc, {"aircraft", "geometry", "conditions"}, src)
    meta = table(doc, "aircraft", src)
    _reject_unknown(meta, {"name", "source", "class"}, f"{src}: [aircraft]")
    name = meta.get("name")
    if not isinstance(name, str) or not name:
        raise DataError(f"{src}: [aircraft]: field 'name' must be a non-empty string")
    aircraft_class = meta.get("class", "")
    if aircraft_class not in ("", *_CLASSES):
        raise DataError(f"{src}: [aircraft]: field 'class' must be one of "
                        f"{', '.join(_CLASSES)} (MIL-F-8785C), got {aircraft_class!r}")
    geometry = table(doc, "geometry", src)
    _reject_unknown(geometry, set(_GEOMETRY), f"{src}: [geometry]")
    geo = {}
    for key in _GEOMETRY:
        if key not in geometry:
            raise DataError(f"{src}: [geometry]: missing field {key!r} ({_GEOMETRY[key]})")
        geo[key] = _number(geometry[key], f"{src}: [geometry]: field {key!r}")
        if geo[key] <= 0:
            raise DataError(f"{src}: [geometry]: field {key!r} must be positive, got {geo[key]!r}")

    conditions = table(doc, "conditions", src)
    if not conditions:
        raise DataError(f"{src}: [conditions] is empty")
    loaded = {}
    for label, raw in conditions.items():
        where = f"{src}: condition {label}"
        if not isinstance(raw, dict):
            raise DataError(f"{where}: must be a table")
        _reject_unknown(raw, set(_CONDITION_FIELDS) | {"coefficients", "category",
                                                       "category_reason"}, where)
        category = raw.get("category", "")
        if category not in ("", *_CATEGORIES):
            raise DataError(f"{where}: field 'category' must be one of "
                            f"{', '.join(_CATEGORIES)} (MIL-F-8785C), got {category!r}")
        reason = raw.get("category_reason", "")
        if not isinstance(reason, str):
            raise DataError(f"{where}: field 'category_reason' must be a string")
        values = {}
        for key, unit in _CONDITION_FIELDS.items():
            if key not in raw:
                raise DataError(f"{where}: missing field {key!r} {unit}")
            if key == "description":
                if not isinstance(raw[key], str):
                    raise DataError(f"{where}: field 'description' must be a string")
                values[key] = raw[key]
            else:
                values[key] = _number(raw[key], f"{where}: field {key!r}")
        coeffs_raw = table(raw, "coefficients", where)
        _reject_unknown(coeffs_raw, set(COEFFICIENTS), f"{where}: coefficients")
        coeffs = {}
        for key in COEFFICIENTS:
            if key not in coeffs_raw:
                raise DataError(f"{where}: missing coefficient {key!r}")
            coeffs[key] = _number(coeffs_raw[key], f"{where}: coefficient {key!r}")
        fc = FlightCondition(
            aircraft=name, number=str(label), coefficients=MappingProxyType(coeffs),
            CL_table=coeffs["CL"], source=src, aircraft_class=aircraft_class,
            category=category, category_reason=reason, **values, **geo,
        )
        _check_physical(fc)
        trim = fc.CL_trim  # level-flight trim lift coefficient W/(QS) (theta0 = 0)
        if abs(trim - fc.CL_table) > _CL_TOLERANCE * trim:
            warnings.warn(
                f"{where}: tabulated CL = {fc.CL_table} differs from the trim value "
                f"W/(QS) = {trim:.4f} by more than {_CL_TOLERANCE:.0%}; using the trim value",
                stacklevel=2,
            )
        loaded[str(label)] = fc
    return Aircraft(name=name, source=src, conditions=MappingProxyType(loaded),
                    aircraft_class=aircraft_class)


def _reject_unknown(table: dict, allowed: set, where: str) -> None:
    import difflib

    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(key, sorted(allowed), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise DataError(f"{where}: unknown field {key!r}{hint}")
