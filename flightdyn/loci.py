"""Parameter loci: eigenvalues of the plant as one coefficient varies (Figs. 5.7, 5.11, 5.12).

:func:`sweep` computes the roots of the longitudinal (Eq. 5.44) or lateral/directional
(Eq. 5.85) plant matrix over a range of one aerodynamic coefficient, or of the static
margin (Fig. 5.7), with every root kept in its own column as it moves, and names the
mode each root belongs to.
:func:`critical_values` finds where a mode becomes critically damped (an oscillatory
pair meets the real axis, or forms from two real roots) and where a root crosses the
imaginary axis (a stability boundary), refined with a bracketing root finder.

Building blocks for other modules (one public helper each, used by
:mod:`flightdyn.control` and :mod:`flightdyn.flying_qualities`):
:func:`track_roots` (continuous columns of an eigenvalue stack of any size),
:func:`tracked_names` (the naming rule below, for any matrix family),
:func:`track_anchored` (both: named at an anchor, tracked outward; the engine of
:func:`sweep` and of the gain loci),
:func:`condition_at` (a condition with one parameter changed, the static margin
through C_m_alpha), :func:`event_function` (the continuous function of the roots that
changes sign at an event), :func:`refine_root` (the bracketing refinement with the
tolerances of :func:`critical_values`, ``XTOL``), :func:`critical_events` (the event
finder of :func:`critical_values` for any tracked family), :func:`nominal_value` (the
anchor of a sweep: the condition's own value of a parameter), and the argument checks
of a sweep, :func:`sweep_values` and :func:`sweep_samples`.

Naming rule along a sweep (names anchored where they hold)
----------------------------------------------------------
Mode names are decided once, not point by point, and where the physics-based names
hold: at the flight condition itself.

1. The **anchor** is the condition's nominal value of the swept parameter (its own
   static margin, or ``fc[parameter]``), whether or not it is one of the sweep's
   values. The plant there is the condition's own plant, computed exactly, and its
   roots get the names of :func:`flightdyn.modes` (time-scale separation,
   eigenvector content). So the names at the nominal value are always those of
   ``fd.modes(fd.longitudinal(fc))`` (or ``lateral``), the names of the mode table.
2. From the anchor the roots are tracked outward in both directions (to the nearest
   sample, through extra samples at the sweep's own step where the anchor lies
   outside the range, then sample by sample to both ends). Each root keeps its name
   along its tracked branch (its column), whatever the order of the root magnitudes
   becomes.
3. A name changes only at an event on the real axis, met moving away from the anchor:

   * two real roots that meet and form a complex pair: if both came from the *same*
     mode the pair keeps that name (a split phugoid closing again); if they came from
     *different* modes the pair is a new mode: the **third oscillatory** mode when both
     are longitudinal modes (Fig. 5.7), the coupled **roll-spiral** oscillation from
     the roll and spiral roots, and otherwise the two names joined in alphabetical
     order (a yaw damper's roll root and washout root form the 'roll-washout' pair;
     the name says which two roots coupled);
   * a complex pair that meets the real axis and splits keeps its name on both real
     roots (a non-oscillatory phugoid, condition 7; at condition 2 the Dutch roll,
     already unstable below C_n_beta ~ -0.032, splits into two real, diverging roots
     below C_n_beta ~ -0.268: the directional divergence, reported as 'dutch roll').

Read in sweep order, an event on the anchor's far side of the start is the reverse: a
'third oscillatory' pair that *becomes real* going from -0.05 up to the nominal static
margin is the pair that forms going down. Two consequences worth knowing:

* away from the nominal the tracked names can differ from what :func:`flightdyn.modes`
  would call that plant on its own, because :func:`~flightdyn.modes` only sees root
  magnitudes. At conditions 5 and 9 at SM = -0.05 it calls the phugoid pair, which never
  met the real axis on the way from the nominal, 'third oscillatory' (a short-period
  root has become slower than it); at condition 10 it calls the third oscillatory pair
  (formed from a phugoid and a short-period root, as in Fig. 5.7) 'phugoid'. The sweep's
  names are the history; :func:`tracked_modes` gives a swept plant (an explorer's slider
  value) those names, so a mode table, a status line and a locus legend agree;
* a name never jumps from one column to another, and a stability boundary is reported
  for the mode whose branch crosses the imaginary axis (a short-period root moving
  through the origin is a static divergence of the short period).

The rule is the same for every family of plant matrices: the coefficient sweeps here
and the gain loci of :mod:`flightdyn.control` (a 5-state loop with a washout, whose
washout root is named 'washout'; anchored at the open loop, gain 0, the first value of
a gain sweep) both use :func:`track_roots` and :func:`tracked_names` (whose ``anchor``
is the row the given names belong to). Whether a root is one of a complex pair is
decided by :func:`flightdyn.modal.classify_roots`, the classifier of every module.

Speed. Every entry of I_n and A_n (Eqs. 5.41, 5.82) is affine in any single
coefficient, and so is the plant A = I_n^-1 A_n for every coefficient except
C_L_alphadot (which enters I_n through Z_wdot). The plant is therefore built at two
parameter values and extended as A(p) = A0 + (p - p0) dA; affinity is verified at a
third value, with fallbacks to an affine I_n, A_n and a stacked solve, then to a
per-point loop. Eigenvalues come from one stacked ``np.linalg.eigvals`` call.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from ._checks import array, check_axis, check_exact, items_of, number, readonly
from ._checks import short_repr as _short
from .aircraft import COEFFICIENTS, LATERAL_COEFFICIENTS, FlightCondition
from .errors import InputError
from .modal import Mode, classify_roots, mode_roots, modes
from .statespace import (
    StateSpace,
    lateral,
    lateral_implicit,
    longitudinal,
    longitudinal_implicit,
)

__all__ = ["Locus", "CriticalValue", "sweep", "critical_values", "tracked_modes", "PARAMETERS",
           "track_roots", "tracked_names", "condition_at", "event_function", "refine_root",
           "critical_events", "sweep_values", "sweep_samples", "nominal_value",
           "track_anchored", "branch_names", "locus_view", "sweep_with_critical_values", "XTOL"]

#: Names accepted as ``parameter``: every coefficient except the trim C_L (which is
#: W cos(Theta0)/(QS) of the condition, not a free coefficient) and the static margin.
PARAMETERS = tuple(c for c in COEFFICIENTS if c != "CL") + ("static_margin",)
_N = 4  # states of both aircraft plants
_ENUMERATE_MAX = 6  # up to this many roots the best matching is found among all n!
_AFFINE_RTOL = 1e-9  # entrywise, relative to the entry's size at the three points
#: Absolute tolerance of refined critical values [parameter units] (:func:`refine_root`).
XTOL = 1e-10
_RTOL = 4 * np.finfo(float).eps  # relative tolerance of the refinement (brentq's default)
_LONGITUDINAL_MODES = frozenset({"short period", "phugoid", "third oscillatory"})
_MAX_DEPTH = 8  # subdivisions of a bracket holding more than one event
_SUBDIVIDE = 8
_BRIDGE_MAX = 400  # samples between an anchor outside the sweep and the sweep's nearest end
_BRIDGE_SINGLE = 64  # the same for a sweep of one value (no step of its own)


# -- results --------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Locus:
    """Tracked roots of the plant over a sweep of one parameter.

    Attributes
    ----------
    parameter : str
        The swept coefficient (a name in :data:`flightdyn.COEFFICIENTS`) or
        ``'static_margin'``.
    values : ndarray, shape (N,)
        Parameter values, in the order given [per rad, per unit rate, per Mach, or
        fraction of cbar for the static margin].
    eigenvalues : ndarray, shape (N, n), complex
        Roots of the plant [1/s]. Column k follows one root continuously through the
        sweep (through coalescence on the real axis and splitting off it); the columns
        are in the order of :func:`flightdyn.modes` at the anchor (``anchor_names``),
        a pair as (Im > 0, Im < 0).
    mode_names : ndarray, shape (N, n), str
        Tracked name of the mode the root in each column belongs to at each value
        (the naming rule of this module: named by :func:`flightdyn.modes` at the
        anchor, the condition's nominal value, and changed, moving away from it, only
        where two real roots of different modes form a pair): 'short period',
        'phugoid', 'third oscillatory', 'dutch roll', 'roll', 'spiral', 'roll-spiral',
        or two names joined (in a gain locus 'roll-washout').
    branch_names : ndarray, shape (n,), str
        ``mode_names[0]``: the mode each column is in at the first value.
    oscillatory : ndarray, shape (N, n), bool
        True where the root is one of a complex pair (by
        :func:`flightdyn.modal.classify_roots`).
    axis : str
        'longitudinal' or 'lateral'.
    exact : bool
        True for the exact plants (5.44)/(5.85), False for (5.47)/(5.86).
    label : str
        Flight-condition label.
    method : str
        How the plants were built: 'affine' (A0 + (p - p0) dA), 'implicit' (affine
        I_n and A_n, stacked solve) or 'loop' (one plant per value).
    anchor : float or None
        The parameter value where the roots were named by :func:`flightdyn.modes`
        [parameter units]: the condition's nominal value unless :func:`sweep` was given
        another. None where the names were given for ``values[0]`` (a gain locus of
        :mod:`flightdyn.control`, named at its first gain).
    anchor_eigenvalues : ndarray, shape (n,), complex, or None
        The roots at the anchor [1/s], in the column order (the order of
        :func:`flightdyn.modes` there).
    anchor_names : ndarray, shape (n,), str, or None
        Their names: the names :func:`flightdyn.modes` gives the plant at the anchor.
    """

    parameter: str
    values: np.ndarray
    eigenvalues: np.ndarray
    mode_names: np.ndarray
    branch_names: np.ndarray
    oscillatory: np.ndarray
    axis: str
    exact: bool
    label: str = ""
    method: str = "affine"
    anchor: float | None = None
    anchor_eigenvalues: np.ndarray | None = None
    anchor_names: np.ndarray | None = None

    def plot(self, ax=None, **kwargs):
        """The root locus (:func:`flightdyn.plotting.plot_root_locus`); returns the
        :class:`~flightdyn.plotting.LocusPlot` (``.update(locus, current=...)``)."""
        from .plotting import plot_root_locus

        return plot_root_locus(self, ax=ax, **kwargs)

    @property
    def stable(self) -> np.ndarray:
        """(N,) bool: no root is unstable at that value (by
        :func:`flightdyn.modal.classify_roots`; a neutral root does not count)."""
        return np.all(classify_roots(self.eigenvalues)[1] <= 0, axis=1)

    @property
    def neutral(self) -> np.ndarray:
        """(N, n) bool: the root is neutral (Re = 0 within NEUTRAL_TOL rho)."""
        return classify_roots(self.eigenvalues)[1] == 0

    def __len__(self) -> int:
        return len(self.values)

    def __repr__(self) -> str:
        v = self.values
        at = "" if self.anchor is None else f", named at {self.anchor:.6g}"
        return (f"Locus({self.parameter!r} {v[0]:.6g} -> {v[-1]:.6g}, {len(v)} values, "
                f"{self.axis}, branches={tuple(str(b) for b in self.branch_names)}"
                f"{at}, method={self.method!r})")


@dataclass(frozen=True)
class CriticalValue:
    """A parameter value where a mode changes character.

    Attributes
    ----------
    value : float
        The parameter value [units of the parameter], refined to ``XTOL`` = 1e-10 and
        given as a multiple of it (so a value of 0 up to round-off is 0.0).
    kind : str
        'critical damping' (an oscillatory pair meets the real axis, or two real
        roots meet and form a pair) or 'stability boundary' (a root crosses the
        imaginary axis).
    mode : str
        The mode involved, named on the oscillatory side for critical damping and on
        the stable side for a stability boundary ('short period', 'phugoid',
        'third oscillatory', 'spiral', 'dutch roll', ...).
    direction : str
        In sweep order: 'pair becomes real' / 'pair forms', or 'becomes unstable' /
        'becomes stable'.
    eigenvalue : complex
        The root there [1/s], Im >= 0: the double real root, or i omega (0 for a real
        root).
    resolved : bool
        False if the root finder could not isolate the event (two events closer than
        the finest subdivision, or a function that does not change sign there):
        ``value`` is then NaN and ``bracket`` holds the interval.
    bracket : (float, float)
        The interval of the parameter (in sweep order) the event lies in.
    """

    value: float
    kind: str
    mode: str
    direction: str
    eigenvalue: complex = 0j
    resolved: bool = True
    bracket: tuple[float, float] = (math.nan, math.nan)

    def __str__(self) -> str:
        if not self.resolved:
            a, b = self.bracket
            return (f"{self.mode}: {self.kind} unresolved between {a:.6g} and {b:.6g} "
                    f"({self.direction})")
        return f"{self.mode}: {self.kind} at {self.value:.6g} ({self.direction})"


# -- input checks ---------------------------------------------------------------

def _check_parameter(parameter, axis) -> None:
    if not isinstance(parameter, str):  # an array would reach `in` and `==` below
        raise InputError(f"parameter: expected a coefficient name (a str in "
                         f"flightdyn.loci.PARAMETERS), got {type(parameter).__name__} "
                         f"{_short(parameter)}")
    if parameter not in PARAMETERS:
        close = difflib.get_close_matches(str(parameter), PARAMETERS, n=1)
        if not close:
            lower = {p.lower(): p for p in PARAMETERS}
            close = [lower[str(parameter).lower()]] if str(parameter).lower() in lower else []
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        why = (" (the trim C_L = W cos(theta0)/(QS) follows the condition: sweep W, "
               "or change mach/altitude with fc.replace)") if parameter == "CL" else ""
        raise InputError(f"parameter: unknown coefficient {parameter!r}{hint}{why}; expected "
                         "a name in flightdyn.loci.PARAMETERS")
    lateral_param = parameter in LATERAL_COEFFICIENTS
    if lateral_param != (axis == "lateral"):
        other = "lateral" if lateral_param else "longitudinal"
        raise InputError(f"parameter: {parameter!r} does not enter the {axis} plant; "
                         f"use axis={other!r}")


def _check_name(parameter) -> None:
    """A name of PARAMETERS, of either axis (InputError naming ``parameter``)."""
    if isinstance(parameter, str) and parameter in PARAMETERS:
        return
    _check_parameter(parameter, "lateral" if isinstance(parameter, str)
                     and parameter in LATERAL_COEFFICIENTS else "longitudinal")


def _check_fc(fc) -> None:
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")


def sweep_values(values, name: str = "values") -> np.ndarray:
    """The values of a sweep as a 1-D float array (a single number: one value).

    Parameters
    ----------
    values : array_like
        Parameter values in sweep order (coefficients, static margins, gains).
    name : str
        Argument name for the error message.

    Returns
    -------
    ndarray, shape (N,)

    Raises
    ------
    InputError
        Naming ``name``: not numbers, not 1-D, empty, or a non-finite value (with its
        index).
    """
    try:
        v = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a sequence of numbers, got {values!r}") from None
    if v.ndim == 0:
        v = v.reshape(1)
    if v.ndim != 1:
        raise InputError(f"{name}: expected a 1-D sequence, got shape {v.shape}")
    if v.size == 0:
        raise InputError(f"{name}: the sweep is empty; give at least one value")
    bad = np.flatnonzero(~np.isfinite(v))
    if bad.size:
        raise InputError(f"{name}: non-finite value {float(v[bad[0]])!r} at index {bad[0]}")
    return v


def sweep_samples(bounds, n) -> np.ndarray:
    """``n`` equally spaced values from ``bounds[0]`` to ``bounds[1]`` (both included),
    the sampling of :func:`critical_values` and of the other event finders.

    Parameters
    ----------
    bounds : (float, float)
        (start, stop), finite and different; start > stop samples downward.
    n : int
        Number of samples, at least 3.

    Returns
    -------
    ndarray, shape (n,)
        ``np.linspace(start, stop, n)``.

    Raises
    ------
    InputError
        Naming ``bounds`` or ``n``.
    """
    start, stop = _check_bounds(bounds)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3:
        raise InputError(f"n: expected an integer number of samples >= 3, got {n!r}")
    return np.linspace(start, stop, int(n))


# -- plants over a parameter ------------------------------------------------------

def condition_at(fc: FlightCondition, parameter: str, value: float) -> FlightCondition:
    """The flight condition with one parameter of :data:`PARAMETERS` set to ``value``.

    A coefficient is replaced (``fc.replace``); the static margin sets
    C_m_alpha = -C_L_alpha SM (``fc.with_static_margin``, Fig. 5.7). Every other
    coefficient is held fixed.

    Parameters
    ----------
    fc : FlightCondition
    parameter : str
        A name in :data:`PARAMETERS`.
    value : float
        The new value [per rad, per unit rate, per Mach; fraction of cbar for the
        static margin].

    Returns
    -------
    FlightCondition

    Raises
    ------
    InputError
        Naming ``parameter`` (not a name of :data:`PARAMETERS`) or ``value`` (not a
        finite number).
    """
    _check_name(parameter)
    value = number(value, "value")
    if parameter == "static_margin":
        return fc.with_static_margin(value)  # C_m_alpha = -C_L_alpha SM (Fig. 5.7)
    return fc.replace(**{parameter: value})


def nominal_value(fc: FlightCondition, parameter: str) -> float:
    """The condition's own value of a parameter: the anchor of a sweep's mode names.

    Parameters
    ----------
    fc : FlightCondition
    parameter : str
        A name in :data:`PARAMETERS`.

    Returns
    -------
    float
        ``fc.static_margin`` [fraction of cbar] for ``'static_margin'``, else
        ``fc[parameter]`` [per rad, per unit rate, per Mach].
    """
    _check_fc(fc)
    _check_name(parameter)
    return float(fc.static_margin if parameter == "static_margin" else fc[parameter])


class _Family:
    """Plant matrices A(p) of one flight condition as one parameter varies."""

    def __init__(self, fc, parameter, axis, exact, lo, hi, method="auto", base=None):
        """Plants over [lo, hi], extended from the plant at ``base`` (default ``lo``; a
        sweep's anchor, so that the anchor's plant is built once and exactly)."""
        self.fc, self.parameter, self.axis, self.exact = fc, parameter, axis, exact
        self._build = longitudinal if axis == "longitudinal" else lateral
        b = float(lo if base is None else base)
        self.base_value = b
        # the condition's own plant at its nominal value; elsewhere this also checks
        # that the plant exists (and is finite) at b
        self.base = self.nominal_plant() if b == nominal_value(fc, parameter) else self.plant(b)
        self.method = "loop"
        if hi == lo or method == "loop":
            return
        far = hi if abs(hi - b) >= abs(lo - b) else lo  # the end farther from b
        p2 = lo + 0.381966 * (hi - lo)  # third point, off the midpoint
        if method in ("auto", "affine"):
            A0, A1, A2 = self.base.A, self.plant(far).A, self.plant(p2).A
            dA = (A1 - A0) / (far - b)
            if _affine(A0, A1, A2, A0 + (p2 - b) * dA) or method == "affine":
                self.method, self.p0, self.A0, self.dA = "affine", b, A0, dA
                return
        I0, N0 = self.implicit(b)
        I1, N1 = self.implicit(far)
        I2, N2 = self.implicit(p2)
        dI, dN = (I1 - I0) / (far - b), (N1 - N0) / (far - b)
        if (_affine(I0, I1, I2, I0 + (p2 - b) * dI) and _affine(N0, N1, N2, N0 + (p2 - b) * dN)
                or method == "implicit"):
            self.method, self.p0 = "implicit", b
            self.I0, self.dI, self.N0, self.dN = I0, dI, N0, dN

    def anchor_plant(self, value: float) -> StateSpace:
        """The plant at the anchor ``value``: the base plant if it was built there."""
        if value == self.base_value:
            return self.base
        if value == nominal_value(self.fc, self.parameter):
            return self.nominal_plant()
        return self.plant(value)

    def plant(self, value: float) -> StateSpace:
        try:
            sys = self._build(condition_at(self.fc, self.parameter, float(value)), self.exact)
        except InputError as exc:
            raise InputError(f"values: at {self.parameter} = {float(value)!r}: {exc}") from None
        self.check_finite(self.scaled(sys.A)[None], np.array([value]))
        return sys

    def nominal_plant(self) -> StateSpace:
        """The condition's own plant (the anchor of the names), computed exactly."""
        return self._build(self.fc, self.exact)

    def check_finite(self, scaled: np.ndarray, values: np.ndarray) -> None:
        """InputError naming the first value whose (scaled) plant is not finite."""
        with np.errstate(all="ignore"):
            bad = np.flatnonzero(~np.all(np.isfinite(scaled), axis=(1, 2)))
        if bad.size:
            at = float(np.asarray(values, dtype=float).reshape(-1)[bad[0]])
            raise InputError(f"values: at {self.parameter} = {at!r} the plant matrix is not "
                             "finite (its entries overflow); give a value of a physical size")

    def implicit(self, value: float):
        """I_n, A_n (Eqs. 5.41, 5.82); I_n = 1 for the approximate plants."""
        fc = condition_at(self.fc, self.parameter, float(value))
        if not self.exact:
            return np.eye(_N), self._build(fc, exact=False).A
        In, An, _ = (longitudinal_implicit if self.axis == "longitudinal"
                     else lateral_implicit)(fc)
        return In, An

    def matrices(self, values: np.ndarray) -> np.ndarray:
        """(N, n, n) plant matrices A(values) [1/s]."""
        values = np.asarray(values, dtype=float)
        if self.method == "affine":
            return self.A0 + (values - self.p0)[:, None, None] * self.dA
        if self.method == "implicit":
            dp = (values - self.p0)[:, None, None]
            In, An = self.I0 + dp * self.dI, self.N0 + dp * self.dN
            det = np.linalg.det(In)
            bad = np.flatnonzero(~(np.abs(det) > 1e-9))
            if bad.size:
                at = float(values[bad[0]])
                raise InputError(f"values: at {self.parameter} = {at!r}: I_n is "
                                 "singular, so the plant x' = A x cannot be formed")
            return np.linalg.solve(In, An)  # Eq. (5.44) / (5.85): A = I_n^-1 A_n
        unique, inverse = np.unique(values, return_inverse=True)
        stack = np.array([self.plant(v).A for v in unique])
        return stack[inverse.reshape(-1)]

    def scaled(self, A: np.ndarray) -> np.ndarray:
        """D A D^-1 with the dimensionless states of Eq. (5.59) / (5.100): the same
        eigenvalues, and dgeev converges in fewer sweeps on the better-scaled matrix."""
        d = np.ones(_N)
        d[: 2 if self.axis == "longitudinal" else 1] = 1.0 / self.fc.u0
        with np.errstate(all="ignore"):  # overflow: reported by check_finite
            return d[:, None] * A / d[None, :]  # Eq. (5.59) / (5.100)

    def roots(self, values: np.ndarray) -> np.ndarray:
        """(N, n) eigenvalues [1/s] of the plants at ``values`` (each row in any order)."""
        values = np.asarray(values, dtype=float).reshape(-1)
        S = self.scaled(self.matrices(values))
        self.check_finite(S, values)
        try:
            return _eigvals(S)
        except np.linalg.LinAlgError:  # finite but beyond LAPACK: name the first such value
            for v, Si in zip(values, S):
                try:
                    _eigvals(Si)
                except np.linalg.LinAlgError:
                    raise InputError(f"values: at {self.parameter} = {float(v)!r} the "
                                     "eigenvalues of the plant cannot be computed (entries "
                                     f"up to {np.abs(Si).max():.3g}); give a value of a "
                                     "physical size") from None
            raise

    def state_space(self, A: np.ndarray) -> StateSpace:
        return dataclasses.replace(self.base, A=A)


def _affine(X0, X1, X2, X2_pred) -> bool:
    scale = np.abs(X0) + np.abs(X1) + np.abs(X2)
    return bool(np.all(np.abs(X2 - X2_pred) <= _AFFINE_RTOL * scale))


def _eigvals(A: np.ndarray) -> np.ndarray:
    return np.linalg.eigvals(A).astype(complex, copy=False)


# -- branch tracking --------------------------------------------------------------

@functools.cache
def _permutations(n: int) -> np.ndarray:
    return np.array(list(itertools.permutations(range(n)))).reshape(-1, n)  # (n!, n)


def _assign(cost: np.ndarray) -> np.ndarray:
    """Permutations (..., n) minimising sum_j cost[..., j, perm[j]] (cost (..., n, n)).

    Up to ``_ENUMERATE_MAX`` roots all n! permutations are evaluated at once; beyond,
    ``scipy.optimize.linear_sum_assignment`` solves each matching (the same optimum).
    """
    n = cost.shape[-1]
    if n <= _ENUMERATE_MAX:
        perms = _permutations(n)
        total = cost[..., np.arange(n), perms].sum(axis=-1)  # (..., n!)
        return perms[np.argmin(total, axis=-1)]
    from scipy.optimize import linear_sum_assignment  # deferred: `import flightdyn` stays light

    flat = cost.reshape(-1, n, n)
    out = np.array([linear_sum_assignment(c)[1] for c in flat])
    return out.reshape(cost.shape[:-1])


def _track(raw: np.ndarray, ref: np.ndarray | None = None) -> np.ndarray:
    """Column order (N, n) with raw[i, order[i]] one continuous root per column.

    Consecutive points are matched by the permutation of least total squared
    distance (all evaluated at once over the sweep); the relative permutations are
    then composed. With ``ref`` (n,) the first point's columns follow ``ref``.
    """
    n_pts, n = raw.shape
    start = np.arange(n)
    if ref is not None:  # raw[0, start[j]] ~ ref[j]
        start = _assign(np.abs(raw[0][None, :] - ref[:, None]) ** 2)
    order = np.empty((n_pts, n), dtype=int)
    order[:] = start
    if n_pts > 1:
        d = np.abs(raw[1:, None, :] - raw[:-1, :, None]) ** 2  # d[i, j, k]: j at i -> k at i+1
        # where every root's nearest successor has its own index the identity is optimal
        # (each term of any other permutation's sum is at least the diagonal one)
        rel = np.tile(np.arange(n), (n_pts - 1, 1))
        todo = np.flatnonzero(np.any(np.argmin(d, axis=2) != np.arange(n), axis=1))
        if todo.size:
            rel[todo] = _assign(d[todo])
        cur = start
        changes = np.flatnonzero(np.any(rel != np.arange(n), axis=1)) + 1
        for k, i in enumerate(changes):
            cur = rel[i - 1][cur]  # column c: raw index cur[c] at i-1 -> rel[cur[c]] at i
            end = changes[k + 1] if k + 1 < len(changes) else n_pts
            order[i:end] = cur
    return order


def _stack(eigenvalues, name: str) -> np.ndarray:
    lam = array(eigenvalues, name, ndim=2, dtype=complex)
    if lam.size == 0:
        raise InputError(f"{name}: expected a non-empty (N, n) array of eigenvalues "
                         "(one row per parameter value)")
    return lam


def track_roots(eigenvalues, first=None) -> np.ndarray:
    """The rows of an eigenvalue stack with their columns permuted to continuous branches.

    Consecutive rows are matched by the permutation of least total squared distance
    (the rule of :func:`sweep`), so each column follows one root through the family
    (through coalescence on the real axis and splitting off it), whatever order the
    eigenvalue solver returned. Where a pair splits, each real root is equally far
    from lambda and conj(lambda): the tie goes to the first of the tied permutations
    in lexicographic order, in sweeps and gain loci alike; both columns carry the
    pair's name, so only which column holds which real root depends on it.

    Parameters
    ----------
    eigenvalues : array_like, shape (N, n), complex
        Roots of a family of plants A(p_0), ..., A(p_{N-1}) [1/s], each row in any order
        (``np.linalg.eigvals`` of a stack); any n.
    first : array_like, shape (n,), optional
        Roots in the wanted column order at the first row (e.g. named roots); the
        columns of row 0 are matched to them. Default: row 0 as given.

    Returns
    -------
    ndarray, shape (N, n), complex
        The same roots, each row permuted; column k is one continuous branch.
    """
    raw = _stack(eigenvalues, "eigenvalues")
    ref = None
    if first is not None:
        ref = array(first, "first", dtype=complex).reshape(-1)
        if ref.size != raw.shape[1]:
            raise InputError(f"first: {ref.size} roots, but the rows have {raw.shape[1]}")
    return np.take_along_axis(raw, _track(raw, ref), axis=1)


# -- mode names -------------------------------------------------------------------

def _partners(lam: np.ndarray, pair: np.ndarray) -> np.ndarray:
    """(N, n) column of the conjugate partner of each paired root, -1 for a real root."""
    n = lam.shape[1]
    d = np.abs(lam[:, :, None] - np.conj(lam[:, None, :]))  # d[i, j, k] = |l_j - conj l_k|
    ok = pair[:, :, None] & pair[:, None, :] & ~np.eye(n, dtype=bool)[None]
    d = np.where(ok, d, np.inf)
    part = np.argmin(d, axis=2)
    return np.where(pair, part, -1)


def _combined(a: str, b: str) -> str:
    """Name of a pair formed from two real roots of different modes a and b."""
    if {a, b} <= _LONGITUDINAL_MODES:
        return "third oscillatory"  # Fig. 5.7
    if {a, b} == {"roll", "spiral"}:
        return "roll-spiral"
    return "-".join(sorted((a, b)))  # e.g. 'roll-washout': the two roots that coupled


def _carry(lam: np.ndarray, pair: np.ndarray, first) -> np.ndarray:
    """Names (N, n): ``first`` (the names of row 0) carried along each column in row
    order, changed only where two real roots of different modes form a pair."""
    n_pts, n = lam.shape
    cur = [str(x) for x in first]
    names = np.empty((n_pts, n), dtype=f"<U{max(40, 2 * max(map(len, cur)) + 1)}")
    part = _partners(lam, pair)
    rows = np.flatnonzero(np.any(part[1:] != part[:-1], axis=1)) + 1
    start = 0
    for i in rows:
        names[start:i] = cur
        for j in range(n):
            k = int(part[i, j])
            if k > j and part[i - 1, j] != k and cur[j] != cur[k]:  # a new pair of two modes
                cur[j] = cur[k] = _combined(cur[j], cur[k])
        start = i
    names[start:] = cur
    return names


def _tracked_names(lam: np.ndarray, pair: np.ndarray, first, anchor: int = 0) -> np.ndarray:
    """Names (N, n) by the naming rule of the module docstring: ``first`` names row
    ``anchor`` and is carried outward from it, to the last row and back to the first."""
    anchor = int(anchor) % lam.shape[0]
    after = _carry(lam[anchor:], pair[anchor:], first)
    if anchor == 0:
        return after
    before = _carry(lam[anchor::-1], pair[anchor::-1], first)[::-1]
    return np.concatenate([before[:-1], after]).astype(after.dtype)


def tracked_names(eigenvalues, first, anchor: int = 0) -> np.ndarray:
    """Mode names along tracked branches, by the naming rule of this module.

    ``first`` names the columns at row ``anchor`` (the anchor: where the names hold,
    e.g. the condition's nominal value, or gain 0 of a gain locus); moving away from it
    in either direction each column keeps its name, except where two real roots of
    *different* modes form a complex pair: both then take the combined name ('third
    oscillatory' for two longitudinal modes, Fig. 5.7; 'roll-spiral' for the roll and
    spiral roots; otherwise the two names joined in alphabetical order, e.g.
    'roll-washout'). A pair that splits keeps its name on both real roots. Whether a
    root is one of a pair is decided by :func:`flightdyn.modal.classify_roots`.

    Parameters
    ----------
    eigenvalues : array_like, shape (N, n), complex
        Tracked roots [1/s] (:func:`track_roots`): column k one branch.
    first : sequence of str, length n
        Name of each column at row ``anchor`` (e.g. from :func:`flightdyn.mode_roots`).
    anchor : int
        The row ``first`` names (default 0, the first; negative counts from the end).

    Returns
    -------
    ndarray, shape (N, n), str
    """
    lam = _stack(eigenvalues, "eigenvalues")
    if isinstance(first, str) or not hasattr(first, "__len__") or len(first) != lam.shape[1]:
        raise InputError(f"first: expected {lam.shape[1]} names, one per column, got "
                         f"{_short(first)}")
    return _tracked_names(lam, classify_roots(lam)[0], first, _check_row(anchor, lam))


def _check_row(anchor, lam) -> int:
    n = lam.shape[0]
    if isinstance(anchor, bool) or not isinstance(anchor, (int, np.integer)) or not (
            -n <= anchor < n):
        raise InputError(f"anchor: expected a row index from {-n} to {n - 1}, got "
                         f"{_short(anchor)}")
    return int(anchor) % n


def _bridge(a: float, values: np.ndarray, i0: int) -> np.ndarray:
    """Values strictly between the anchor ``a`` and its nearest sample ``values[i0]``,
    about the sweep's own step apart (at most ``_BRIDGE_MAX``): none when the anchor
    lies within the sweep."""
    dist = abs(float(values[i0]) - a)
    if dist == 0.0:
        return np.empty(0)
    steps = np.abs(np.diff(values))
    steps = steps[steps > 0]
    n = int(math.ceil(dist / float(np.median(steps)))) if steps.size else _BRIDGE_SINGLE
    n = min(max(n, 1), _BRIDGE_MAX)
    return np.linspace(a, float(values[i0]), n + 1)[1:-1]


@dataclass(frozen=True)
class _Tracked:
    """Tracked roots over a sweep, their names, and where they were named."""

    eigenvalues: np.ndarray  # (N, n) [1/s], columns continuous
    oscillatory: np.ndarray  # (N, n) bool
    names: np.ndarray        # (N, n) str
    pivot: int               # the sample nearest the anchor: names carried outward from it
    anchor: float            # where fd.modes named the roots [parameter units]
    anchor_eigenvalues: np.ndarray  # (n,) [1/s] in column order
    anchor_names: np.ndarray        # (n,) str


def _track_anchored(roots, values, raw, anchor, anchor_roots, anchor_names):
    """(eigenvalues (N, n), names (N, n), pivot) by the rule of the module docstring."""
    i0 = int(np.argmin(np.abs(values - anchor)))
    bridge = _bridge(anchor, values, i0)
    rows = [anchor_roots[None, :]]
    if bridge.size:
        rows.append(np.asarray(roots(bridge), dtype=complex))
    rows.append(raw[i0:i0 + 1])
    path = np.vstack(rows)
    lam_path = np.take_along_axis(path, _track(path, anchor_roots), axis=1)
    names_path = _carry(lam_path, classify_roots(lam_path)[0], anchor_names)
    ref = lam_path[-1]
    after = np.take_along_axis(raw[i0:], _track(raw[i0:], ref), axis=1)
    before = np.take_along_axis(raw[i0::-1], _track(raw[i0::-1], ref), axis=1)
    lam = np.concatenate([before[::-1][:-1], after])
    names = _tracked_names(lam, classify_roots(lam)[0], names_path[-1], i0)
    return lam, names, i0


def track_anchored(roots, values, anchor, anchor_roots, anchor_names):
    """Roots of a family of plants, named where the names hold and tracked outward.

    The engine of :func:`sweep` for any family of plant matrices (the gain loci of
    :mod:`flightdyn.control` use it, anchored at gain 0): ``anchor_roots`` at the
    parameter value ``anchor`` carry ``anchor_names``; they are tracked to the sample
    of ``values`` nearest the anchor (through samples about the sweep's own step apart,
    at most 400, when the anchor lies outside the sweep), then from it to both ends
    (:func:`track_roots`), and the names carried outward by the naming rule of this
    module (:func:`tracked_names`).

    Parameters
    ----------
    roots : callable
        roots(v) -> (M, n) complex: the eigenvalues [1/s] of the plants at the parameter
        values v (an (M,) array), each row in any order.
    values : array_like, shape (N,)
        The parameter values, in sweep order.
    anchor : float
        Where the names hold [parameter units]: a condition's nominal value, gain 0.
    anchor_roots : array_like, shape (n,), complex
        The roots there [1/s], in the wanted column order.
    anchor_names : sequence of str, length n
        Their names (e.g. :func:`flightdyn.mode_roots` of :func:`flightdyn.modes`).

    Returns
    -------
    eigenvalues : ndarray, shape (N, n), complex
        Tracked roots [1/s], the columns in the order of ``anchor_roots``.
    names : ndarray, shape (N, n), str
        Their tracked names.
    pivot : int
        The sample nearest the anchor, from which the names were carried outward (the
        ``anchor`` row of :func:`critical_events`).
    """
    if not callable(roots):
        raise InputError(f"roots: expected a function roots(values) -> (M, n) eigenvalues, "
                         f"got {type(roots).__name__}")
    v = sweep_values(values)
    a = number(anchor, "anchor")
    ref = array(anchor_roots, "anchor_roots", ndim=1, dtype=complex)
    if (isinstance(anchor_names, str) or not hasattr(anchor_names, "__len__")
            or len(anchor_names) != ref.size):
        raise InputError(f"anchor_names: expected {ref.size} names, one per root, got "
                         f"{_short(anchor_names)}")
    raw = _stack(roots(v), "roots(values)")
    if raw.shape != (v.size, ref.size):
        raise InputError(f"roots: expected shape ({v.size}, {ref.size}) for {v.size} values, "
                         f"got {raw.shape}")
    return _track_anchored(roots, v, raw, a, ref, np.array(anchor_names, dtype=str))


def _locus_arrays(family: _Family, values: np.ndarray, anchor: float) -> _Tracked:
    """Roots over ``values`` tracked outward from the anchor, pair flags and names.

    At ``anchor`` the roots are named by fd.modes of the plant there (the condition's
    own plant when the anchor is the nominal value) and put in the order of fd.modes;
    then :func:`track_anchored`. If a plant between the anchor and the sweep cannot be
    formed, the nearest sample is the anchor.
    """
    raw = family.roots(values)  # errors name the sweep's own values first
    try:
        a_roots, names = mode_roots(modes(family.anchor_plant(anchor)))
        a_names = np.array(names, dtype=str)
        lam, names, i0 = _track_anchored(family.roots, values, raw, anchor, a_roots, a_names)
    except InputError:  # e.g. a singular I_n between the nominal and the sweep
        i = int(np.argmin(np.abs(values - anchor)))
        anchor = float(values[i])
        at = family.state_space(family.matrices(values[i:i + 1])[0])
        a_roots, names = mode_roots(modes(at))
        a_names = np.array(names, dtype=str)
        lam, names, i0 = _track_anchored(family.roots, values, raw, anchor, a_roots, a_names)
    return _Tracked(lam, classify_roots(lam)[0], names, i0, float(anchor), a_roots, a_names)


def _anchor_of(fc, parameter, anchor) -> float:
    return nominal_value(fc, parameter) if anchor is None else number(anchor, "anchor")


# -- public API -------------------------------------------------------------------

def sweep(fc: FlightCondition, parameter: str, values, axis: str = "longitudinal",
          exact: bool = True, anchor: float | None = None) -> Locus:
    """Roots of the plant as one parameter varies, tracked branch by branch.

    Parameters
    ----------
    fc : FlightCondition
        The nominal condition; every other coefficient is held fixed.
    parameter : str
        A coefficient name in :data:`flightdyn.COEFFICIENTS` (e.g. ``'Cm_alpha'``,
        ``'Cl_beta'``, ``'Cn_beta'``) or ``'static_margin'`` (C_m_alpha =
        -C_L_alpha SM, Fig. 5.7).
    values : array_like, shape (N,)
        Parameter values, in sweep order [per rad / per unit rate / fraction of cbar].
    axis : {'longitudinal', 'lateral'}
        Plant (5.44) or (5.85) (or (5.47)/(5.86) with ``exact=False``).
    exact : bool
    anchor : float, optional
        Where the roots are named by :func:`flightdyn.modes` [parameter units].
        Default: the condition's nominal value (:func:`nominal_value`), inside the sweep
        or not; the names at the nominal value are then those of the condition's mode
        table.

    Returns
    -------
    Locus
        Eigenvalues (N, 4) [1/s] with continuous columns and the tracked mode name
        of each root at each value (named at the anchor by :func:`flightdyn.modes`,
        then carried outward along each column; see the naming rule of this module).

    Raises
    ------
    InputError
        Naming the argument: an unknown parameter (with the closest name) or not a
        str, a parameter of the other axis, a bad axis or ``exact``, an empty sweep, a
        non-finite value, a non-finite anchor, or a value at which the plant cannot be
        formed or is not finite (``1e308``).

    Examples
    --------
    Fig. 5.7: ``sweep(fc, "static_margin", np.linspace(0.22, -0.05, 271))``;
    Fig. 5.11: ``sweep(fc, "Cl_beta", np.arange(-0.041, -0.5611, -0.04), "lateral")``.
    """
    family, v, a = _sweep_family(fc, parameter, values, axis, exact, anchor)
    return _make_locus(family, v, a)


def _sweep_family(fc, parameter, values, axis, exact, anchor):
    """(family, sweep values, anchor) of a sweep, its arguments checked."""
    _check_fc(fc)
    check_axis(axis)
    _check_parameter(parameter, axis)
    exact = check_exact(exact)
    v = sweep_values(values)
    a = _anchor_of(fc, parameter, anchor)
    family = _Family(fc, parameter, axis, exact, min(float(v.min()), a), max(float(v.max()), a),
                     base=a)
    return family, v, a


def sweep_with_critical_values(fc: FlightCondition, parameter: str, values,
                               axis: str = "longitudinal", exact: bool = True,
                               anchor: float | None = None) -> tuple[Locus, list[CriticalValue]]:
    """:func:`sweep` and :func:`critical_values` of the same sweep from one tracking.

    The critical values are refined (to 1e-10, as :func:`critical_values` does) from the
    intervals of the sweep's own samples ``values`` where a root changes character, so
    the pair costs about one sweep: what an explorer that recomputes a locus on every
    slider move needs. Arguments as for :func:`sweep`; with ``values`` sampled as
    densely as :func:`critical_values`' ``n`` the events found are the same.

    Returns
    -------
    (Locus, list of CriticalValue)
        The critical values in sweep order.
    """
    family, v, a = _sweep_family(fc, parameter, values, axis, exact, anchor)
    t = _locus_arrays(family, v, a)
    return (_locus_of(family, v, t),
            _critical_events(family.roots, v, t.eigenvalues, t.names, t.pivot))


def _make_locus(family: _Family, v: np.ndarray, anchor: float | None = None) -> Locus:
    a = nominal_value(family.fc, family.parameter) if anchor is None else anchor
    return _locus_of(family, v, _locus_arrays(family, v, a))


def _locus_of(family: _Family, v: np.ndarray, t: _Tracked) -> Locus:
    return Locus(
        parameter=family.parameter, values=readonly(v), eigenvalues=readonly(t.eigenvalues),
        mode_names=readonly(t.names), branch_names=readonly(t.names[0]),
        oscillatory=readonly(t.oscillatory), axis=family.axis, exact=family.exact,
        label=family.fc.label, method=family.method, anchor=t.anchor,
        anchor_eigenvalues=readonly(t.anchor_eigenvalues),
        anchor_names=readonly(t.anchor_names),
    )


def critical_values(fc: FlightCondition, parameter: str, bounds, axis: str = "longitudinal",
                    n: int = 401, exact: bool = True,
                    anchor: float | None = None) -> list[CriticalValue]:
    """Values of one parameter where a mode is critically damped or neutrally stable.

    The range is sampled at ``n`` points and the roots tracked (:func:`sweep`);
    every interval where a root changes character is refined with ``brentq`` to
    1e-10 (:func:`refine_root`) on a continuous function of the parameter that
    changes sign there (:func:`event_function`):

    * critical damping (a pair meets the real axis): the discriminant of the
      characteristic polynomial (Eq. 5.53 / 5.92), prod_{i<j} (lambda_i - lambda_j)^2,
      whose sign is (-1)^(number of pairs);
    * a real root crossing zero: a0 = det A = prod lambda_i;
    * a pair crossing the imaginary axis: the Hurwitz determinant
      Delta_3 = a3 a2 a1 - a1^2 - a3^2 a0 of lambda^4 + a3 lambda^3 + a2 lambda^2 +
      a1 lambda + a0 (zero when two roots sum to zero).

    An interval holding more than one event, or where the function does not change
    sign, is subdivided and tracked again; an event that still cannot be isolated
    after 8 subdivisions is returned with ``resolved=False`` and its ``bracket``
    (``value`` NaN), never as a value at the midpoint. The ``mode`` of each event
    is the tracked name of the branch (naming rule of this module: named at the
    anchor, the nominal value by default), so a root that keeps its mode's name
    through a change of the magnitude order is still reported under that name.

    Parameters
    ----------
    fc : FlightCondition
    parameter : str
        As for :func:`sweep`.
    bounds : (float, float)
        (start, stop) of the sweep; start > stop sweeps downward (Fig. 5.7: 0.22 to
        -0.05).
    axis : {'longitudinal', 'lateral'}
    n : int
        Number of sample points (at least 3); events closer together than the
        sampling are still separated by subdivision, but a pair that becomes real
        and oscillatory again between two samples is missed.
    exact : bool
    anchor : float, optional
        As for :func:`sweep` (default the condition's nominal value).

    Returns
    -------
    list of CriticalValue
        In sweep order, from start to stop.
    """
    _check_fc(fc)
    check_axis(axis)
    _check_parameter(parameter, axis)
    exact = check_exact(exact)
    values = sweep_samples(bounds, n)
    a = _anchor_of(fc, parameter, anchor)
    start, stop = float(values[0]), float(values[-1])
    family = _Family(fc, parameter, axis, exact, min(start, stop, a), max(start, stop, a),
                     base=a)
    t = _locus_arrays(family, values, a)
    return _critical_events(family.roots, values, t.eigenvalues, t.names, t.pivot)


def critical_events(roots, values, eigenvalues, names, anchor: int = 0) -> list[CriticalValue]:
    """Critical damping and stability boundaries along a tracked family of plants.

    The engine of :func:`critical_values`, for any family of plant matrices (the gain
    loci of :mod:`flightdyn.control` use it): every interval of ``values`` where a root
    changes character is refined with :func:`refine_root` on the function of
    :func:`event_function` for the event; an interval holding more than one event is
    subdivided into 8 and tracked again (:func:`track_roots`, :func:`tracked_names`,
    names carried away from row ``anchor``), up to 8 times; what still cannot be
    isolated is returned with ``resolved=False`` and its bracket.

    Parameters
    ----------
    roots : callable
        roots(v) -> (M, n) complex: the eigenvalues [1/s] of the plants at the
        parameter values v (an (M,) array), each row in any order.
    values : array_like, shape (N,)
        The sampled parameter values, in sweep order.
    eigenvalues : array_like, shape (N, n), complex
        The tracked roots at ``values`` (columns continuous, :func:`track_roots`).
    names : array_like, shape (N, n), str
        Their tracked names (:func:`tracked_names`).
    anchor : int
        The row the names were anchored at (``tracked_names(..., anchor=)``; default 0).

    Returns
    -------
    list of CriticalValue
        In sweep order; ``mode`` is the tracked name of the branch (on the oscillatory
        side for critical damping, on the stable side for a stability boundary).
    """
    if not callable(roots):
        raise InputError(f"roots: expected a function roots(values) -> (M, n) eigenvalues, "
                         f"got {type(roots).__name__}")
    v = sweep_values(values)
    lam = _stack(eigenvalues, "eigenvalues")
    nm = np.asarray(names, dtype=str)
    if lam.shape[0] != v.size or nm.shape != lam.shape:
        raise InputError(f"eigenvalues, names: expected shape ({v.size}, n) for "
                         f"{v.size} values, got {lam.shape} and {nm.shape}")
    return _critical_events(roots, v, lam, nm, _check_row(anchor, lam))


def _critical_events(roots, values, lam, names, anchor=0) -> list[CriticalValue]:
    found: list[CriticalValue] = []
    osc, right = classify_roots(lam)[0], lam.real > 0  # what _events compares, all rows
    changed = np.any((osc[1:] != osc[:-1]) | (right[1:] != right[:-1]), axis=1)
    for i in np.flatnonzero(changed):
        if _events(lam[i], lam[i + 1]):
            found.extend(_refine(roots, values[i], values[i + 1], lam[i], lam[i + 1],
                                 names[i], names[i + 1], 0, i >= anchor))
    sign = 1.0 if values[-1] > values[0] else -1.0
    found.sort(key=lambda c: sign * (c.value if c.resolved else 0.5 * sum(c.bracket)))
    return found


_ORDER = ("short period", "phugoid", "third oscillatory", "dutch roll", "roll", "spiral",
          "roll-spiral", "oscillatory")


def locus_view(eigenvalues):
    """Main-view limits ((x0, x1), (y0, y1)) [1/s] of a locus plot for these roots: all of
    them and the imaginary axis, symmetric in Im, with margins (8 % of the width, 10 % of
    the height); what :func:`flightdyn.plotting.plot_root_locus` fits its view to."""
    ev = np.asarray(eigenvalues, dtype=complex)
    z = ev[np.isfinite(ev)]
    if z.size == 0:
        return (-1.0, 0.2), (-1.0, 1.0)
    x0, x1 = min(float(z.real.min()), 0.0), max(float(z.real.max()), 0.0)
    ymax = max(float(np.abs(z.imag).max()), 0.1 * (x1 - x0), 1e-3)
    w = max(x1 - x0, 1e-3)
    return (x0 - 0.08 * w, x1 + 0.08 * w), (-1.1 * ymax, 1.1 * ymax)


def branch_names(locus) -> tuple[str, ...]:
    """The mode names along a sweep, each once, in the modes' order (short period,
    phugoid, third oscillatory, Dutch roll, roll, spiral, roll-spiral, then any other):
    what a locus legend lists. ``locus`` is a Locus or an array of its mode names."""
    names = np.asarray(getattr(locus, "mode_names", locus)).astype(str).ravel()
    unique, first = np.unique(names, return_index=True)
    seen = [str(n) for n in unique[np.argsort(first)] if n]  # in the order first met
    known = [n for n in _ORDER if n in seen]
    return tuple(known + [n for n in seen if n not in known])


def tracked_modes(locus: Locus, plant_modes, value: float) -> tuple[Mode, ...]:
    """The modes of the swept plant at ``value``, named as the sweep names them.

    A mode table of a plant taken from a sweep (an explorer's slider) should use the
    tracked names of :func:`sweep`, not the names :func:`flightdyn.modes` gives the
    plant on its own (naming rule of this module), so that the table, a status line
    and the locus legend agree. The roots are matched to the locus columns at the
    sweep value nearest ``value`` (or at the locus' anchor, where it is nearer: at the
    nominal value the names are those of :func:`flightdyn.modes`); a pair whose two
    roots sit in columns of different modes (it formed between the samples) gets the
    name of a newly formed pair.

    Parameters
    ----------
    locus : Locus
        From :func:`sweep` of the same condition and parameter.
    plant_modes : sequence of Mode
        ``fd.modes(plant)`` of the plant at ``value``.
    value : float
        The parameter value of that plant [parameter units].

    Returns
    -------
    tuple of Mode
        The same roots with the tracked names, in the order of :func:`flightdyn.modes`
        (by name, the larger root first).
    """
    if not isinstance(locus, Locus):
        raise InputError(f"locus: expected a Locus (fd.sweep), got {type(locus).__name__}")
    ms = items_of(plant_modes, Mode, "plant_modes", "Mode values (fd.modes(...))")
    v = number(value, "value")
    roots, _ = mode_roots(ms)
    if roots.size != locus.eigenvalues.shape[1]:
        raise InputError(f"plant_modes: {roots.size} roots, but the locus has "
                         f"{locus.eigenvalues.shape[1]}")
    i = int(np.argmin(np.abs(locus.values - v)))
    lam, names = locus.eigenvalues[i], locus.mode_names[i]
    if (locus.anchor is not None and locus.anchor_eigenvalues is not None
            and abs(locus.anchor - v) <= abs(locus.values[i] - v)):
        lam, names = locus.anchor_eigenvalues, locus.anchor_names
    perm = _assign(np.abs(lam[None, :] - roots[:, None]) ** 2)  # root k -> column
    out, k = [], 0
    for m in ms:
        cols = perm[k:k + len(m.roots)]
        k += len(m.roots)
        got = {str(names[c]) for c in cols}
        name = got.pop() if len(got) == 1 else _combined(*sorted(got))
        out.append(dataclasses.replace(m, name=name))
    out.sort(key=lambda m: (_ORDER.index(m.name) if m.name in _ORDER else len(_ORDER),
                            -abs(m.eigenvalue)))
    return tuple(out)


def _check_bounds(bounds) -> tuple[float, float]:
    try:
        start, stop = (float(x) for x in bounds)
    except (TypeError, ValueError):
        raise InputError(f"bounds: expected (start, stop), two numbers, got {bounds!r}") from None
    if not (math.isfinite(start) and math.isfinite(stop)):
        raise InputError(f"bounds: expected finite numbers, got {bounds!r}")
    if start == stop:
        raise InputError(f"bounds: start == stop == {start!r}; give two different values")
    return start, stop


# -- critical values: detection and refinement ----------------------------------------

def _events(la: np.ndarray, lb: np.ndarray) -> list[tuple[str, tuple[int, ...]]]:
    """Events between two tracked rows: ('coalescence' | 'real' | 'pair', columns).

    Pairs and real roots are told apart by :func:`flightdyn.modal.classify_roots`,
    as everywhere else.
    """
    out = []
    ca, cb = classify_roots(la)[0], classify_roots(lb)[0]
    changed = np.flatnonzero(ca != cb)
    for k in range(0, len(changed), 2):
        out.append(("coalescence", tuple(int(c) for c in changed[k:k + 2])))
    crossed = np.flatnonzero((la.real > 0) != (lb.real > 0))
    pairs = [int(c) for c in crossed if ca[c] and cb[c]]
    for c in crossed:
        if not (ca[c] and cb[c]):
            out.append(("real", (int(c),)))
    for k in range(0, len(pairs), 2):
        out.append(("pair", tuple(pairs[k:k + 2])))
    return out


def _discriminant(lam: np.ndarray) -> float:
    i, j = np.triu_indices(len(lam), 1)
    return float(np.real(np.prod((lam[i] - lam[j]) ** 2)))


def _constant_coefficient(lam: np.ndarray) -> float:
    return float(np.real(np.prod(lam)))  # a0 = det A (times (-1)^n)


def _hurwitz(lam: np.ndarray) -> float:
    # Orlando's formula: Delta_{n-1} = (-1)^(n(n-1)/2) prod_{i<j} (lambda_i + lambda_j);
    # for n = 4 the sign is +, and it equals Routh-Hurwitz a3 a2 a1 - a1^2 - a3^2 a0
    # (tests/test_loci.py checks both), without forming the coefficients
    i, j = np.triu_indices(len(lam), 1)
    return float(np.real(np.prod(lam[i] + lam[j])))


def _roots_at(roots, p: float) -> np.ndarray:
    return np.asarray(roots(np.array([float(p)])), dtype=complex)[0]


_FUNCTIONS = {"coalescence": _discriminant, "real": _constant_coefficient, "pair": _hurwitz}


def event_function(kind: str):
    """The continuous function of the roots that changes sign at an event of ``kind``.

    * ``'coalescence'`` (critical damping: a pair meets the real axis): the
      discriminant prod_{i<j} (lambda_i - lambda_j)^2 of the characteristic polynomial
      (Eq. 5.53 / 5.92), whose sign is (-1)^(number of pairs);
    * ``'real'`` (a real root crosses zero): prod lambda_i = (-1)^n a0 = det A;
    * ``'pair'`` (a pair crosses the imaginary axis): the Hurwitz determinant
      Delta_{n-1}, for n = 4 a3 a2 a1 - a1^2 - a3^2 a0 (Routh-Hurwitz), otherwise
      Orlando's prod_{i<j} (lambda_i + lambda_j) (zero when two roots sum to zero).

    Parameters
    ----------
    kind : {'coalescence', 'real', 'pair'}

    Returns
    -------
    callable
        f(eigenvalues (n,) complex [1/s]) -> float.
    """
    if not isinstance(kind, str) or kind not in _FUNCTIONS:
        raise InputError(f"kind: expected one of {', '.join(map(repr, _FUNCTIONS))}, "
                         f"got {_short(kind)}")
    return _FUNCTIONS[kind]


def refine_root(f, a: float, b: float, fa: float | None = None,
                fb: float | None = None) -> float | None:
    """The root of a continuous f in the bracket [a, b], to the tolerance of
    :func:`critical_values` (``scipy.optimize.brentq``, absolute ``XTOL`` = 1e-10,
    relative 4 eps).

    Parameters
    ----------
    f : callable
        f(x) -> float, continuous on [a, b] (or a step: brentq then bisects to the
        jump).
    a, b : float
        The bracket [parameter units].
    fa, fb : float, optional
        f(a) and f(b) if already known (saves two evaluations).

    Returns
    -------
    float or None
        ``a`` if f(a) == 0, ``b`` if f(b) == 0, the root if f changes sign, None if it
        does not (or f(a), f(b) is not a number).
    """
    if not callable(f):
        raise InputError(f"f: expected a function f(x) -> float, got {type(f).__name__}")
    a, b = number(a, "a"), number(b, "b")
    fa = _scalar(f(a) if fa is None else fa, "fa")
    if fa == 0.0:
        return a
    fb = _scalar(f(b) if fb is None else fb, "fb")
    if fb == 0.0:
        return b
    if not fa * fb < 0.0:
        return None
    from scipy.optimize import brentq  # deferred: `import flightdyn` stays light

    return brentq(f, a, b, xtol=XTOL, rtol=_RTOL)


def _scalar(x, name: str) -> float:
    try:
        return float(x)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected one number (the value of f), got "
                         f"{_short(x)}") from None


def _refine(roots, pa, pb, la, lb, na, nb, depth, forward=True) -> list[CriticalValue]:
    """Events between pa and pb (``forward``: the names were carried from pa to pb,
    i.e. the bracket lies after the anchor in sweep order; else from pb to pa)."""
    events = _events(la, lb)
    if not events:
        return []
    if len(events) == 1:
        kind, cols = events[0]
        func = _FUNCTIONS[kind]

        def f(p):
            return func(_roots_at(roots, p))

        # the bracket's ends are the rows la, lb already known: two evaluations fewer
        root = refine_root(f, pa, pb, func(la), func(lb))
        if root is not None:
            return [_critical(roots, kind, cols, root, pa, pb, la, lb, na, nb)]
    if depth >= _MAX_DEPTH or abs(pb - pa) <= XTOL:  # unresolved: say so, with the bracket
        return [_critical(roots, k, c, None, pa, pb, la, lb, na, nb) for k, c in events]
    sub = np.linspace(pa, pb, _SUBDIVIDE + 1)
    raw = np.asarray(roots(sub), dtype=complex)
    lam = np.take_along_axis(raw, _track(raw, la), axis=1)  # columns follow la
    names = (_tracked_names(lam, classify_roots(lam)[0], na) if forward
             else _tracked_names(lam, classify_roots(lam)[0], nb, -1))
    out = []
    for i in range(_SUBDIVIDE):
        out.extend(_refine(roots, sub[i], sub[i + 1], lam[i], lam[i + 1], names[i],
                           names[i + 1], depth + 1, forward))
    return out


def _critical(roots, kind, cols, root, pa, pb, la, lb, na, nb) -> CriticalValue:
    """The event ``kind`` of columns ``cols`` at ``root`` (None: unresolved in [pa, pb])."""
    c = cols[0]
    bracket = (float(pa), float(pb))
    if root is None:
        at = complex(math.nan, math.nan)
    else:
        t = 0.0 if pb == pa else (root - pa) / (pb - pa)
        guess = la[c] + t * (lb[c] - la[c])
        lam = _roots_at(roots, root)
        at = complex(lam[np.argmin(np.abs(lam - guess))])
        at = at.conjugate() if at.imag < 0 else at
    # on the grid of the refinement's tolerance (+ 0.0: a boundary at 0, such as neutral
    # static stability at SM = 0, reads 0.0, not +-1e-17 of round-off)
    value = math.nan if root is None else float(round(root / XTOL) * XTOL) + 0.0
    if kind == "coalescence":
        complex_a = bool(classify_roots(la)[0][c])
        mode = (na if complex_a else nb)[c]
        direction = "pair becomes real" if complex_a else "pair forms"
        return CriticalValue(value, "critical damping", str(mode), direction,
                             complex(at.real, 0.0), root is not None, bracket)
    stable_a = la[c].real < 0
    mode = (na if stable_a else nb)[c]
    direction = "becomes unstable" if stable_a else "becomes stable"
    return CriticalValue(value, "stability boundary", str(mode), direction,
                         complex(0.0, abs(at.imag)), root is not None, bracket)
