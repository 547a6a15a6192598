"""Low-order approximations to the longitudinal and lateral modes.

Short period (Eqs. 5.64-5.67), phugoid (5.71-5.73) and its Mach-free Lanchester
form (5.76), rolling mode (5.102), spiral mode (5.109) and the Dutch roll through
Bairstow's approximation of a cubic (5.113-5.121). Each returns an
:class:`Approximation` holding :class:`~flightdyn.modes.Mode` values, and
:func:`compare` sets it beside the full fourth-order result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import number
from .aircraft import FlightCondition
from .derivatives import as_derivatives
from .errors import InputError
from .modal import Mode, mode_from_eigenvalue, modes
from .statespace import lateral, longitudinal

__all__ = [
    "Approximation",
    "Comparison",
    "short_period_approximation",
    "phugoid_approximation",
    "lanchester_phugoid",
    "roll_approximation",
    "spiral_approximation",
    "dutch_roll_approximation",
    "bairstow",
    "BairstowFactors",
    "bairstow_factors",
    "spiral_boundary",
    "compare",
    "approximation_table",
    "ComparisonTable",
]


@dataclass(frozen=True, eq=False)
class Approximation:
    """A low-order approximation of one mode.

    Attributes
    ----------
    name : str
        Mode name as used by :func:`~flightdyn.modes`, e.g. 'short period'.
    equation : str
        The notes' equations it implements, e.g. '5.64-5.67'.
    modes : tuple of Mode
        The approximate root(s) as Mode values (a pair, or one or two real roots).
    wn : float or None
        Approximate natural frequency [rad/s] of an oscillatory approximation, as
        ``modes[0].wn``; None when the approximate roots are real (a first-order
        mode, or a quadratic with zeta >= 1), as for :class:`~flightdyn.modal.Mode`.
    zeta : float or None
        Approximate damping ratio [-], as ``modes[0].zeta``; None when the roots are
        real.
    matrix : ndarray or None
        The reduced plant matrix, where the approximation has one [1/s].
    polynomial : ndarray or None
        Its characteristic polynomial, highest power first.
    """

    name: str
    equation: str
    modes: tuple[Mode, ...]
    wn: float | None
    zeta: float | None
    matrix: np.ndarray | None = None
    polynomial: np.ndarray | None = None

    @property
    def eigenvalue(self) -> complex:
        """The (first) approximate root [1/s]."""
        return self.modes[0].eigenvalue

    @property
    def oscillatory(self) -> bool:
        """True if the approximate roots are a complex pair."""
        return self.modes[0].oscillatory


def _from_quadratic(name, equation, b1, b0, matrix=None) -> Approximation:
    """lambda^2 + b1 lambda + b0 = 0: natural frequency sqrt(b0), 2 zeta wn = b1, for a
    complex pair (b1^2 < 4 b0); two real roots otherwise (wn, zeta None, as for Mode)."""
    b1, b0 = float(b1), float(b0)
    if b1 * b1 < 4.0 * b0:  # a complex pair
        wn = math.sqrt(b0)  # Eq. (5.56) of the quadratic
        zeta = b1 / (2.0 * wn)
        eta = math.sqrt(b0 - 0.25 * b1 * b1)
        ms = (mode_from_eigenvalue(complex(-0.5 * b1, eta), name=name),)
    else:
        wn = zeta = None
        s = math.sqrt(0.25 * b1 * b1 - b0)
        roots = (-0.5 * b1 - s, -0.5 * b1 + s)
        ms = tuple(mode_from_eigenvalue(complex(r), name=name)
                   for r in sorted(roots, key=abs, reverse=True))
    poly = np.array([1.0, b1, b0])
    return Approximation(name, equation, ms, wn, zeta, matrix, poly)


def _first_order(name, equation, lam) -> Approximation:
    return Approximation(name, equation, (mode_from_eigenvalue(lam, name=name),), None, None,
                         np.array([[lam]]), np.array([1.0, -lam]))


def short_period_approximation(fc, neglect_small: bool = True) -> Approximation:
    """Short-period approximation at constant speed.

    Parameters
    ----------
    fc : FlightCondition or Derivatives
    neglect_small : bool
        True: Z_wdot and Z_q neglected, Eq. (5.64), with wn and zeta of Eq. (5.67).
        False: the fuller reduced matrix of Eq. (5.61).
    """
    d = as_derivatives(fc)
    if neglect_small:
        A = np.array([  # Eq. (5.64)
            [d.Z_w, d.u0],
            [d.M_w + d.M_wdot * d.Z_w, d.M_q + d.M_wdot * d.u0],
        ])
        b1 = -(d.Z_w + d.M_q + d.u0 * d.M_wdot)  # Eq. (5.65)
        b0 = d.Z_w * d.M_q - d.M_alpha  # Eq. (5.65) = -M_alpha + Z_alpha M_q/u0 (5.67)
        return _from_quadratic("short period", "5.64-5.67", b1, b0, A)
    k = 1.0 - d.Z_wdot
    A = np.array([  # Eq. (5.61)
        [d.Z_w / k, (d.u0 + d.Z_q) / k],
        [d.M_w + d.M_wdot * d.Z_w / k, d.M_q + d.M_wdot * (d.u0 + d.Z_q) / k],
    ])
    return _from_quadratic("short period", "5.61", -np.trace(A), np.linalg.det(A), A)


def phugoid_approximation(fc) -> Approximation:
    """Phugoid at constant angle of attack, level flight (Eqs. 5.71-5.73).

    wn = sqrt(-g0 Z_u / u0), zeta = -X_u / (2 wn).
    """
    d = as_derivatives(fc)
    A = np.array([[d.X_u, -d.g0], [-d.Z_u / d.u0, 0.0]])  # Eq. (5.71)
    b1 = -d.X_u  # Eq. (5.72)
    b0 = -d.g0 * d.Z_u / d.u0  # Eq. (5.72); wn^2 of Eq. (5.73)
    return _from_quadratic("phugoid", "5.71-5.73", b1, b0, A)


def lanchester_phugoid(fc) -> Approximation:
    """Mach-free phugoid: wn = sqrt(2) g0/u0, zeta = C_D / (sqrt(2) C_L) (Eq. 5.76).

    Parameters
    ----------
    fc : FlightCondition
        Unlike the other approximations, not Derivatives: Eq. (5.76) is written in
        the coefficients C_D and C_L (trim), which Derivatives do not carry.

    Raises
    ------
    InputError
        For anything but a FlightCondition.
    """
    from .atmosphere import G0

    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: lanchester_phugoid needs a FlightCondition (Eq. 5.76 uses "
                         f"C_D and C_L), got {type(fc).__name__}")
    wn = math.sqrt(2.0) * G0 / fc.u0  # Eq. (5.76)
    zeta = fc.coefficients["CD"] / (math.sqrt(2.0) * fc.coefficients["CL"])  # Eq. (5.76)
    approx = _from_quadratic("phugoid", "5.76", 2.0 * zeta * wn, wn**2)
    return approx


def roll_approximation(fc) -> Approximation:
    """Rolling mode, lambda = (L_p + i_x N_p) / (1 - i_x i_z) (Eq. 5.102)."""
    d = as_derivatives(fc)
    lam = (d.L_p + d.i_x * d.N_p) / (1.0 - d.i_x * d.i_z)  # Eq. (5.102)
    return _first_order("roll", "5.102", lam)


def spiral_approximation(fc) -> Approximation:
    """Spiral mode, lambda = N_r - L_r N_v / L_v (Eq. 5.109)."""
    d = as_derivatives(fc)
    if d.L_v == 0.0:
        raise InputError("spiral_approximation: L_v (Cl_beta) is zero; Eq. (5.109) needs it")
    lam = d.N_r - d.L_r * d.N_v / d.L_v  # Eq. (5.109)
    return _first_order("spiral", "5.109", lam)


def bairstow(a2: float, a1: float, a0: float) -> tuple[float, float, float]:
    """Bairstow's quadratic for a cubic with a lightly damped pair (Eqs. 5.115-5.118).

    lambda^3 + a2 lambda^2 + a1 lambda + a0 = 0 is replaced by
    a2 lambda^2 + (a1 - a0/a2) lambda + a0 = 0.

    Returns
    -------
    (c2, c1, c0) : tuple of float
        Coefficients of that quadratic, highest power first (Eq. 5.118).
    """
    a2, a1, a0 = number(a2, "a2"), number(a1, "a1"), number(a0, "a0")
    if a2 == 0:
        raise InputError("a2: is 0, so Bairstow's approximation lambda^2 = -a0/a2 fails")
    return a2, a1 - a0 / a2, a0  # Eq. (5.118)


def dutch_roll_approximation(fc) -> Approximation:
    """Dutch roll with a straight c.g. path, r = -v'/u0, and Bairstow's method.

    The cubic (5.114) of the reduced plant (5.113) is reduced to a quadratic by
    Bairstow's approximation (5.119): wn^2 of Eq. (5.120), 2 zeta wn of Eq. (5.121).
    """
    d = as_derivatives(fc)
    u0 = d.u0
    A = np.array([  # Eq. (5.113)
        [0.0, 0.0, -u0],
        [d.L_v, d.L_p, d.L_r],
        [d.N_v, d.N_p, d.N_r],
    ])
    a2 = -(d.L_p + d.N_r)  # Eq. (5.114)
    a1 = d.L_p * d.N_r + u0 * d.N_v - d.L_r * d.N_p  # Eq. (5.114)
    a0 = u0 * (d.L_v * d.N_p - d.L_p * d.N_v)  # Eq. (5.114)
    c2, c1, c0 = bairstow(a2, a1, a0)  # Eq. (5.119)
    approx = _from_quadratic("dutch roll", "5.113-5.121", c1 / c2, c0 / c2, A)  # (5.120)-(5.121)
    return approx


@dataclass(frozen=True)
class BairstowFactors:
    """A cubic with one real root and one pair, as (lambda + r)(lambda^2 + b lambda + c).

    With b = 2 zeta wn and c = wn^2 of the cubic's own pair, its coefficients are
    a2 = r + b, a1 = c + r b, a0 = r c (Eq. 5.114), so Bairstow's quadratic (Eq. 5.118)
    has wn_B = sqrt(a0/a2) = wn sqrt(r/(r + b)) (Eq. 5.120) and
    2 zeta_B wn_B = (a1 - a0/a2)/a2 = b (1 + b/r + c/r^2)/(1 + b/r)^2 (Eq. 5.121): its
    frequency error is set by b/r, its damping error mainly by c/r^2 = (wn/r)^2.

    Attributes
    ----------
    r : float
        The real root is -r [1/s] (the Dutch-roll cubic's: the rolling mode).
    wn : float
        The pair's natural frequency [rad/s].
    zeta : float
        The pair's damping ratio [-].
    """

    r: float
    wn: float
    zeta: float

    @property
    def b(self) -> float:
        """2 zeta wn of the pair [1/s]."""
        return 2.0 * self.zeta * self.wn

    @property
    def c(self) -> float:
        """wn^2 of the pair [1/s^2]."""
        return self.wn**2

    @property
    def b_over_r(self) -> float:
        """b/r [-]: the pair's decay rate against the real root."""
        return self.b / self.r

    @property
    def c_over_r2(self) -> float:
        """c/r^2 = (wn/r)^2 [-]."""
        return self.c / self.r**2

    @property
    def frequency_factor(self) -> float:
        """sqrt(r/(r + b)) [-]: Bairstow's wn over the pair's (Eq. 5.120)."""
        return math.sqrt(self.r / (self.r + self.b))  # Eq. (5.120)

    @property
    def damping_term(self) -> float:
        """b (1 + b/r + c/r^2)/(1 + b/r)^2 [1/s]: Bairstow's 2 zeta wn (Eq. 5.121)."""
        q = self.b_over_r
        return self.b * (1.0 + q + self.c_over_r2) / (1.0 + q) ** 2  # Eq. (5.121)

    @property
    def bairstow_wn(self) -> float:
        """Bairstow's natural frequency [rad/s] (Eq. 5.120)."""
        return self.wn * self.frequency_factor

    @property
    def bairstow_zeta(self) -> float:
        """Bairstow's damping ratio [-] (Eq. 5.121)."""
        return self.damping_term / (2.0 * self.bairstow_wn)


def bairstow_factors(cubic) -> BairstowFactors:
    """Why Bairstow's step (Eqs. 5.115-5.121) errs on a cubic: its real root and pair.

    Parameters
    ----------
    cubic : (3, 3) array_like [1/s] or Approximation
        A plant matrix with one real root and one complex pair, e.g. the straight-path
        Dutch-roll matrix (5.113), ``dutch_roll_approximation(fc).matrix`` (or that
        Approximation itself).

    Returns
    -------
    BairstowFactors
        ``r``, the pair's ``wn``/``zeta``, and what Bairstow's quadratic makes of them.

    Raises
    ------
    InputError
        Not a finite 3x3 matrix, or its roots are not one real root and one pair, or the
        real root is 0 or -b (Bairstow's quadratic then has no frequency).
    """
    A = cubic.matrix if isinstance(cubic, Approximation) else cubic
    try:
        A = np.asarray(A, dtype=float)
    except (TypeError, ValueError):
        raise InputError("cubic: expected a 3x3 matrix of numbers") from None
    if A.shape != (3, 3) or not np.all(np.isfinite(A)):
        raise InputError(f"cubic: expected a finite 3x3 matrix, got shape {A.shape}")
    ms = modes(A)
    real = [m for m in ms if not m.oscillatory]
    pairs = [m for m in ms if m.oscillatory]
    if len(real) != 1 or len(pairs) != 1:
        raise InputError("cubic: its roots are not one real root and one complex pair: "
                         + ", ".join(f"{m.eigenvalue:.4g}" for m in ms))
    f = BairstowFactors(r=-float(real[0].eigenvalue.real), wn=pairs[0].wn, zeta=pairs[0].zeta)
    if f.r == 0.0 or f.r + f.b <= 0.0 or f.r * f.c / (f.r + f.b) <= 0.0:
        raise InputError(f"cubic: real root {-f.r:.4g} 1/s: Bairstow's quadratic "
                         "a0/a2 = r c/(r + b) is not positive, so it has no frequency")
    return f


_SPIRAL_PARAMETERS = ("Cl_beta", "Cn_beta", "Cl_r", "Cn_r")


def spiral_boundary(fc, parameter: str) -> float:
    """The value of one coefficient at which the spiral root is zero, in closed form.

    The spiral root of Eq. (5.109), (L_v N_r - L_r N_v)/L_v, is zero where its
    numerator is; every dimensional factor cancels there, leaving
    C_l_beta C_n_r = C_l_r C_n_beta. (It is also where the constant term of the
    lateral characteristic polynomial changes sign: ``tests/test_approximations.py``
    compares the boundary with the exact plant's, :func:`flightdyn.critical_values`.)

    Parameters
    ----------
    fc : FlightCondition
    parameter : {'Cl_beta', 'Cn_beta', 'Cl_r', 'Cn_r'}
        The coefficient solved for; the others keep the condition's values.

    Returns
    -------
    float
        The coefficient's boundary value [per rad, or per unit rate for Cl_r, Cn_r].

    Raises
    ------
    InputError
        Another parameter, or no boundary: the coefficient it is divided by is zero.
    """
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    if parameter not in _SPIRAL_PARAMETERS:
        raise InputError(f"parameter: expected one of {', '.join(_SPIRAL_PARAMETERS)}, "
                         f"got {parameter!r}")
    lb, nb, lr, nr = (fc[k] for k in _SPIRAL_PARAMETERS)
    # C_l_beta C_n_r = C_l_r C_n_beta (the numerator of Eq. 5.109), solved for one of them
    num, den, name = {"Cl_beta": (lr * nb, nr, "Cn_r"), "Cn_beta": (lb * nr, lr, "Cl_r"),
                      "Cl_r": (lb * nr, nb, "Cn_beta"), "Cn_r": (lr * nb, lb, "Cl_beta")}[parameter]
    if den == 0.0:
        raise InputError(f"parameter: {name} is 0 at {fc.label}, so no value of {parameter} "
                         "makes the spiral neutral")
    return num / den


@dataclass(frozen=True, eq=False)
class Comparison:
    """An approximation beside the full fourth-order mode.

    Attributes
    ----------
    name : str
    equation : str
    approx : Mode
    full : Mode
    wn_error, zeta_error : float or None
        (approx - full) / full [percent], for oscillatory modes.
    eigenvalue_error : float
        |lambda_approx - lambda_full| / |lambda_full| [percent].
    """

    name: str
    equation: str
    approx: Mode
    full: Mode
    wn_error: float | None
    zeta_error: float | None
    eigenvalue_error: float

    @property
    def ratio(self) -> complex:
        """lambda_approx / lambda_full [-]."""
        return self.approx.eigenvalue / self.full.eigenvalue


def _pct(a, b):
    return None if a is None or b is None or b == 0 else 100.0 * (a - b) / b


def _character(ms) -> str:
    return "an oscillatory pair" if ms[0].oscillatory else (
        "a real root" if len(ms) == 1 else f"{len(ms)} real roots")


def compare(approx: Approximation, full_modes) -> Comparison:
    """Compare an approximation with the full-order mode of the same name.

    Only like with like: an oscillatory approximation with the full pair, a real
    approximate root with the (largest) full real root of that name.

    Parameters
    ----------
    approx : Approximation
    full_modes : sequence of Mode
        From :func:`~flightdyn.modes`.

    Raises
    ------
    InputError
        If the full result has no mode of that name, if the approximation and the
        full mode differ in character (a pair against real roots: the phugoid
        approximation at condition 7, where the full phugoid has split), or if the
        name covers full roots of both characters.
    """
    if not isinstance(approx, Approximation):
        raise InputError(f"approx: expected an Approximation, got {type(approx).__name__}")
    try:
        full_modes = tuple(full_modes)
    except TypeError:
        raise InputError("full_modes: expected a sequence of Mode (fd.modes(...))") from None
    if not all(isinstance(m, Mode) for m in full_modes):
        raise InputError("full_modes: expected a sequence of Mode (fd.modes(...))")
    full = [m for m in full_modes if m.name == approx.name]
    if not full:
        raise InputError(f"compare: the full model has no {approx.name!r} mode "
                         f"(it has {', '.join(m.name for m in full_modes)})")
    kinds = {m.oscillatory for m in full}
    if len(kinds) > 1:
        raise InputError(f"compare: the full {approx.name} is both an oscillatory pair and "
                         "real roots here, so there is no one mode to compare with")
    if kinds != {approx.oscillatory}:
        raise InputError(
            f"compare: the {approx.name} approximation (Eq. {approx.equation}) is "
            f"{_character(approx.modes)} but the full {approx.name} is {_character(full)} "
            "at this condition; unlike roots cannot be compared")
    a = approx.modes[0]
    f = full[0]
    return Comparison(
        approx.name, approx.equation, a, f,
        _pct(approx.wn, f.wn), _pct(approx.zeta, f.zeta),
        100.0 * abs(a.eigenvalue - f.eigenvalue) / abs(f.eigenvalue),
    )


class ComparisonTable(tuple):
    """The rows of :func:`approximation_table` (a tuple of Comparison) and ``notes``:
    one line per approximation left out, saying why."""

    notes: tuple[str, ...] = ()

    def __new__(cls, rows=(), notes=()):
        self = super().__new__(cls, rows)
        self.notes = tuple(notes)
        return self


def approximation_table(fc) -> ComparisonTable:
    """Every approximation of this module against the full plants of ``fc``.

    An approximation whose full mode is missing or of another character (e.g. the
    oscillatory phugoid approximations at condition 7, where the full phugoid is two
    real roots) is left out, with a line in ``.notes`` that
    :func:`~flightdyn.report.format_comparisons` prints under the table.

    Returns
    -------
    ComparisonTable
        A tuple of Comparison with a ``notes`` attribute (tuple of str).
    """
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    lon = modes(longitudinal(fc))
    lat = modes(lateral(fc))
    rows, notes = [], []
    for approx, full in (
        (short_period_approximation(fc), lon),
        (phugoid_approximation(fc), lon),
        (lanchester_phugoid(fc), lon),
        (roll_approximation(fc), lat),
        (spiral_approximation(fc), lat),
        (dutch_roll_approximation(fc), lat),
    ):
        try:
            rows.append(compare(approx, full))
        except InputError as exc:
            notes.append("left out: " + str(exc).removeprefix("compare: "))
    return ComparisonTable(rows, notes)
