"""Eigen-analysis of a plant and identification of its modes.

Mode quantities follow Section 5.1: damping ratio and natural frequency
(Eqs. 5.55-5.56), damped period (5.25), time to half (or double) amplitude (5.26)
and cycles to half amplitude (5.27).

Naming rule (documented in :func:`modes`): modes are named from time-scale
separation (root magnitudes) and eigenvector content, never from list position.
Along a parameter sweep the names are carried by :mod:`flightdyn.loci` instead (named
by this rule at the condition's nominal value, then tracked outward).

One classifier (:func:`classify_roots`) decides for every module whether a root is
one of a complex pair and whether it is stable, neutral or unstable. Both tests are
relative to the spectral radius rho = max |lambda| of the plant, so they do not
depend on the units of the states: the dimensional plant and its scaled form
(Eqs. 5.59, 5.100), which have the same eigenvalues, get the same answer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import items_of, number, positive
from .errors import InputError
from .statespace import StateSpace, as_state_space

__all__ = [
    "Mode",
    "mode_from_eigenvalue",
    "modes",
    "characteristic_polynomial",
    "eigen",
    "damping_ratio_and_frequency",
    "second_order_roots",
    "period",
    "time_to_damp",
    "cycles_to_damp",
    "damping_case",
    "LN2",
    "NEUTRAL_TOL",
    "PAIR_RTOL",
    "classify_roots",
    "mode_roots",
    "unstable_modes",
    "unstable_text",
    "neutral_modes",
    "find_mode",
    "mode_vector",
]

LN2 = math.log(2.0)

#: |Re(lambda)| at or below NEUTRAL_TOL * rho (rho = max |lambda| of the plant) is
#: round-off: the root is neutral (Re = 0, neither a time to half nor to double amplitude).
NEUTRAL_TOL = 1e-9
#: |Im(lambda)| at or below PAIR_RTOL * rho is round-off: the root is real. The
#: eigenvalues of a (nearly) defective plant, at a coalescence on the real axis, carry
#: about sqrt(eps) rho ~ 1.5e-8 rho of noise.
PAIR_RTOL = 1e-7


def classify_roots(eigenvalues, scale=None) -> tuple[np.ndarray, np.ndarray]:
    """The one test of "complex", "stable", "neutral" and "unstable" used by flightdyn.

    Parameters
    ----------
    eigenvalues : array_like (..., n), complex
        Roots of one plant [1/s] (or a stack of plants along the leading axes).
    scale : float or array_like (...,), optional
        The plant's root scale rho [1/s]; default max |lambda| over the last axis
        (the spectral radius, the same for the dimensional and the scaled plant).

    Returns
    -------
    pair : ndarray (..., n), bool
        True for a root of a complex-conjugate pair: |Im lambda| > PAIR_RTOL rho.
    sign : ndarray (..., n), int
        -1 stable (Re lambda < -NEUTRAL_TOL rho), 0 neutral, +1 unstable
        (Re lambda > NEUTRAL_TOL rho).
    """
    try:
        lam = np.asarray(eigenvalues, dtype=complex)
    except (TypeError, ValueError):
        raise InputError("eigenvalues: expected an array of complex numbers") from None
    if lam.ndim == 0:
        lam = lam.reshape(1)
    if scale is None:
        rho = np.max(np.abs(lam), axis=-1, keepdims=True) if lam.size else np.zeros(1)
    else:
        rho = np.asarray(scale, dtype=float)[..., None]
    pair = np.abs(lam.imag) > PAIR_RTOL * rho
    sign = np.where(lam.real > NEUTRAL_TOL * rho, 1,
                    np.where(lam.real < -NEUTRAL_TOL * rho, -1, 0))
    return pair, sign


@dataclass(frozen=True, eq=False)
class Mode:
    """One mode: a complex-conjugate pair (stored with Im >= 0) or one real root.

    Attributes
    ----------
    name : str
        'short period', 'phugoid', 'third oscillatory', 'dutch roll', 'roll',
        'spiral', 'roll-spiral', or 'oscillatory' / 'real' for a generic plant.
    eigenvalue : complex
        The root lambda = xi + i eta [1/s], eta >= 0.
    wn : float or None
        Undamped natural frequency |lambda| [rad/s] (Eq. 5.56); None for a real root.
    zeta : float or None
        Damping ratio -xi/|lambda| [-] (Eq. 5.55); None for a real root.
    period : float or None
        Damped period 2 pi / eta [s] (Eq. 5.25); None for a real root.
    t_half : float or None
        Time to half amplitude ln 2 / (-xi) [s] (Eq. 5.26, n = 2); None unless stable.
    t_double : float or None
        Time to double amplitude ln 2 / xi [s]; None unless unstable.
    n_half : float or None
        Cycles to half amplitude t_half / T [-] (Eq. 5.27); oscillatory, stable only.
    vector : ndarray or None
        Eigenvector in the plant's states, scaled so that its largest component is
        exactly 1 (real, phase 0).
    """

    name: str
    eigenvalue: complex
    wn: float | None
    zeta: float | None
    period: float | None
    t_half: float | None
    t_double: float | None
    n_half: float | None
    vector: np.ndarray | None = None

    @property
    def oscillatory(self) -> bool:
        """True for a complex pair."""
        return self.eigenvalue.imag > 0

    @property
    def stable(self) -> bool:
        """True if Re(lambda) < 0 (:func:`modes` sets Re = 0 for a neutral root)."""
        return self.eigenvalue.real < 0

    @property
    def unstable(self) -> bool:
        """True if Re(lambda) > 0."""
        return self.eigenvalue.real > 0

    @property
    def neutral(self) -> bool:
        """True if Re(lambda) = 0 (within :data:`NEUTRAL_TOL` for :func:`modes`)."""
        return self.eigenvalue.real == 0

    @property
    def time_constant(self) -> float | None:
        """-1/lambda [s] for a stable real root, else None."""
        if self.oscillatory or self.eigenvalue.real >= 0:
            return None
        return -1.0 / self.eigenvalue.real

    @property
    def roots(self) -> tuple[complex, ...]:
        """The root(s) of this mode: a conjugate pair or one real root."""
        lam = self.eigenvalue
        return (lam, lam.conjugate()) if self.oscillatory else (lam,)

    def __repr__(self) -> str:
        lam = self.eigenvalue
        root = f"{lam.real:.5g}{lam.imag:+.5g}i" if self.oscillatory else f"{lam.real:.5g}"
        return f"Mode({self.name!r}, lambda={root})"


def mode_from_eigenvalue(eigenvalue: complex, vector=None, name: str = "",
                         neutral_tol: float = 0.0) -> Mode:
    """A Mode with every derived quantity of one root.

    Parameters
    ----------
    eigenvalue : complex
        A root [1/s]; a complex one is stored with Im >= 0.
    vector : array_like, optional
        Its eigenvector; normalised so the largest component is 1.
    name : str
    neutral_tol : float
        |Re(lambda)| at or below this [1/s] is taken as exactly 0 (neutral).
    """
    try:
        lam = complex(eigenvalue)
    except (TypeError, ValueError):
        raise InputError(f"eigenvalue: expected a complex number, got {eigenvalue!r}") from None
    if not (math.isfinite(lam.real) and math.isfinite(lam.imag)):
        raise InputError(f"eigenvalue: expected a finite number, got {eigenvalue!r}")
    neutral_tol = number(neutral_tol, "neutral_tol")
    if lam.imag < 0:
        lam = lam.conjugate()
        vector = None if vector is None else np.conj(vector)
    if abs(lam.real) <= neutral_tol:
        lam = complex(0.0, lam.imag)
    xi, eta = lam.real, lam.imag
    t_half = LN2 / -xi if xi < 0 else None  # Eq. (5.26), n = 2
    t_double = LN2 / xi if xi > 0 else None
    if eta > 0:
        wn = abs(lam)  # Eq. (5.56)
        zeta = -xi / wn  # Eq. (5.55)
        T = 2.0 * math.pi / eta  # Eq. (5.25)
        n_half = t_half / T if t_half is not None else None  # Eq. (5.27)
    else:
        wn = zeta = T = n_half = None
    if vector is not None:
        vector = _normalise(vector)
    return Mode(name, lam, wn, zeta, T, t_half, t_double, n_half, vector)


def _normalise(vector) -> np.ndarray:
    v = np.asarray(vector, dtype=complex)
    k = int(np.argmax(np.abs(v)))
    v = v / v[k]
    v[k] = 1.0
    if np.all(np.abs(v.imag) <= 1e-14 * np.max(np.abs(v))):
        v = v.real.astype(complex)
    v.setflags(write=False)
    return v


def characteristic_polynomial(system) -> np.ndarray:
    """Coefficients of |lambda I - A|, highest power first (Eqs. 5.53, 5.92).

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
    """
    A = as_state_space(system).A
    return np.real(np.poly(A))


def eigen(system) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues [1/s] and eigenvectors (columns) of the plant matrix (Eq. 5.33)."""
    A = as_state_space(system).A
    return np.linalg.eig(A)


def mode_roots(modes) -> tuple[np.ndarray, tuple[str, ...]]:
    """Every root of a sequence of modes, and the name of the mode of each.

    Parameters
    ----------
    modes : sequence of Mode

    Returns
    -------
    roots : ndarray (n,), complex
        A pair as (lambda, conj(lambda)), a real root once [1/s].
    names : tuple of str
        ``names[k]`` is the name of the mode ``roots[k]`` belongs to.
    """
    roots, names = [], []
    for m in items_of(modes, Mode, "modes", "Mode values"):
        for r in m.roots:
            roots.append(complex(r))
            names.append(m.name)
    return np.array(roots, dtype=complex), tuple(names)


def unstable_modes(modes) -> tuple[Mode, ...]:
    """The modes with Re(lambda) > 0 (by :func:`classify_roots` for :func:`modes`)."""
    return tuple(m for m in items_of(modes, Mode, "modes", "Mode values") if m.unstable)


def unstable_text(modes) -> str:
    """'unstable: phugoid, t_double = 12.3 s; spiral, t_double = 61.3 s' for the unstable
    modes of ``modes`` (:func:`unstable_modes`), '' if there are none: the one status
    text of the responses, figures and explorers (t_double = ln 2 / xi, Eq. 5.26)."""
    bad = unstable_modes(modes)
    if not bad:
        return ""
    return "unstable: " + "; ".join(f"{m.name}, t_double = {m.t_double:.3g} s" if m.t_double
                                    else m.name for m in bad)


def neutral_modes(modes) -> tuple[Mode, ...]:
    """The modes with Re(lambda) = 0 (within :data:`NEUTRAL_TOL` for :func:`modes`)."""
    return tuple(m for m in items_of(modes, Mode, "modes", "Mode values") if m.neutral)


def _split_roots(A: np.ndarray):
    """Pair the eigenvalues: returns [(lambda, vector, is_pair)], Im(lambda) >= 0."""
    lam, vec = np.linalg.eig(A)
    pair, _ = classify_roots(lam)
    out = []
    for i, li in enumerate(lam):
        if pair[i]:
            if li.imag > 0:
                out.append((complex(li), vec[:, i], True))
        else:
            out.append((complex(li.real, 0.0), vec[:, i].real if
                        np.allclose(vec[:, i].imag, 0) else vec[:, i], False))
    n_pairs = sum(1 for _, _, p in out if p)
    if 2 * n_pairs + sum(1 for _, _, p in out if not p) != len(lam):
        raise InputError("modes: eigenvalues of a real plant did not pair into conjugates")
    return out


def modes(system) -> tuple[Mode, ...]:
    """The modes of a plant, named from their physics.

    Parameters
    ----------
    system : StateSpace or array_like
        A plant from :func:`~flightdyn.longitudinal` / :func:`~flightdyn.lateral`
        (dimensional or scaled) or a plain matrix (generic names).

    Returns
    -------
    tuple of Mode
        Longitudinal: short period, phugoid (and third oscillatory); lateral: dutch
        roll, roll, spiral. Within a name, the larger root comes first.

    Notes
    -----
    Naming rule. Conjugate pairs are never split. *Longitudinal*: the four roots
    sorted by magnitude separate into two fast roots (short period) and two slow
    roots (phugoid); this holds whether a mode is oscillatory or has split into two
    real roots (condition 7: a phugoid of two real roots, one unstable, a tuck
    mode). If a complex pair straddles the two groups (static margin below about
    0.0, Fig. 5.7), that pair is the third oscillatory mode, the slowest remaining
    real root the phugoid and the fastest the short period. *Lateral*: a complex
    pair is the dutch roll (with two pairs, the one with more sideslip in its
    eigenvector; the other is a coupled roll-spiral oscillation). Of the real
    roots, the slowest is the spiral; the roll mode is the real root whose
    eigenvector is most roll-dominated, (|p| + |phi|)/(|beta| + |r|) in scaled
    states; any real roots left are a non-oscillatory dutch roll.
    """
    sys = as_state_space(system)
    roots = _split_roots(sys.A)
    if sys.axis == "longitudinal" and sys.n == 4:
        named = _name_longitudinal(roots)
    elif sys.axis == "lateral" and sys.n == 4:
        named = _name_lateral(roots, sys)
    else:
        named = [("oscillatory" if p else "real", lam, v) for lam, v, p in roots]
        named.sort(key=lambda t: -abs(t[1]))
    tol = NEUTRAL_TOL * max(abs(lam) for _, lam, _ in named)  # as classify_roots
    return tuple(mode_from_eigenvalue(lam, v, name, tol) for name, lam, v in named)


_LON_ORDER = ("short period", "phugoid", "third oscillatory")
_LAT_ORDER = ("dutch roll", "roll", "spiral", "roll-spiral")


def _expand(roots):
    """One entry per root (pairs twice), sorted by magnitude, keeping the pair index."""
    flat = []
    for k, (lam, _, pair) in enumerate(roots):
        flat.extend([(abs(lam), k)] * (2 if pair else 1))
    flat.sort()
    return flat


def _name_longitudinal(roots):
    flat = _expand(roots)
    slow = {k for _, k in flat[:2]}
    fast = {k for _, k in flat[2:]}
    names = {}
    straddle = slow & fast
    if not straddle:
        for k in slow:
            names[k] = "phugoid"
        for k in fast:
            names[k] = "short period"
    else:
        (k3,) = straddle
        names[k3] = "third oscillatory"
        reals = sorted((abs(roots[k][0]), k) for k in range(len(roots)) if k != k3)
        names[reals[0][1]] = "phugoid"
        names[reals[-1][1]] = "short period"
    out = [(names[k], lam, v) for k, (lam, v, _) in enumerate(roots)]
    out.sort(key=lambda t: (_LON_ORDER.index(t[0]), -abs(t[1])))
    return out


def _name_lateral(roots, sys: StateSpace):
    # eigenvector content is judged in the scaled states (beta, p, phi, r) of Eq. (5.100)
    to_scaled = np.array([1.0 / sys.u0, 1.0, 1.0, 1.0]) / np.asarray(sys.scale)
    pairs = [k for k, r in enumerate(roots) if r[2]]
    reals = [k for k, r in enumerate(roots) if not r[2]]
    names = {}

    def content(k):  # |beta|, |p|, |phi|, |r| of the scaled eigenvector
        v = np.abs(roots[k][1] * to_scaled)
        return v / max(v.max(), 1e-300)

    if len(pairs) == 2:
        beta_share = [content(k)[0] / content(k).sum() for k in pairs]
        dr = pairs[int(np.argmax(beta_share))]
        names[dr] = "dutch roll"
        names[pairs[1] if dr == pairs[0] else pairs[0]] = "roll-spiral"
    elif len(pairs) == 1:
        names[pairs[0]] = "dutch roll"
    if reals:
        by_size = sorted(reals, key=lambda k: abs(roots[k][0]))
        names[by_size[0]] = "spiral"
        rest = by_size[1:]
        if rest:
            def roll_share(k):
                c = content(k)
                return (c[1] + c[2]) / max(c[0] + c[3], 1e-300)
            roll = max(rest, key=roll_share)
            names[roll] = "roll"
            for k in rest:
                names.setdefault(k, "dutch roll")
    out = [(names[k], lam, v) for k, (lam, v, _) in enumerate(roots)]
    out.sort(key=lambda t: (_LAT_ORDER.index(t[0]), -abs(t[1])))
    return out


def find_mode(system, mode) -> Mode:
    """A Mode of this plant: ``mode`` itself if it is a Mode, else the first of that name.

    Raises
    ------
    InputError
        A name the plant has no mode of, or neither a Mode nor a string.
    """
    sys = as_state_space(system)
    if isinstance(mode, Mode):
        return mode
    if isinstance(mode, str):
        ms = modes(sys)
        for m in ms:
            if m.name == mode:
                return m
        raise InputError(f"mode: {mode!r} is not a mode of this system; "
                         f"it has {[m.name for m in ms]}")
    raise InputError(f"mode: expected a Mode or a mode name, got {type(mode).__name__}")


def mode_vector(system, mode) -> tuple[Mode, np.ndarray]:
    """The mode and its eigenvector (Eq. 5.33) in this system's states, Im(lambda) >= 0.

    The eigenvector is recomputed from ``system.A`` (so a Mode of the dimensional
    plant may be used with the scaled one) and scaled so its largest component is 1.

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
    mode : Mode or str
        A Mode (of this plant in either units) or a mode name.

    Returns
    -------
    mode : Mode
    vector : ndarray (n,), complex
        The eigenvector in the plant's states; real for a real root.
    """
    sys = as_state_space(system)
    m = find_mode(sys, mode)
    lam, vec = np.linalg.eig(sys.A)
    target = complex(m.eigenvalue)
    dist = np.abs(lam - target)
    i = int(np.argmin(dist))
    if dist[i] > 1e-6 * max(1.0, abs(target)):
        raise InputError(f"mode: {m!r} is not a mode of this system (nearest eigenvalue "
                         f"{complex(lam[i]):.5g})")
    v = vec[:, i]
    k = int(np.argmax(np.abs(v)))
    v = v / v[k]  # largest component 1 (phase 0)
    v[k] = 1.0
    if not m.oscillatory and not classify_roots(lam)[0][i]:  # a real root: a real vector
        v = v.real.astype(complex)
    return m, v



# -- second-order helpers (Section 5.1.1) ---------------------------------------

def damping_ratio_and_frequency(m: float, c: float, k: float) -> tuple[float, float]:
    """Damping ratio and natural frequency of m x'' + c x' + k x = 0.

    Returns
    -------
    zeta : float
        sqrt(c^2 / (4 m k)) [-] (Eq. 5.6).
    wn : float
        sqrt(k/m) [rad/s] (Eq. 5.7).
    """
    m, k, c = positive(m, "m"), positive(k, "k"), number(c, "c")
    if c < 0:
        raise InputError(f"c: must be a non-negative number, got {c!r}")
    zeta = math.sqrt(c**2 / (4.0 * m * k))  # Eq. (5.6)
    wn = math.sqrt(k / m)  # Eq. (5.7)
    return zeta, wn


def second_order_roots(zeta: float, wn: float) -> tuple[complex, complex]:
    """Roots of lambda^2 + 2 zeta wn lambda + wn^2 = 0 for all damping cases (Eq. 5.10).

    Returns ``(lambda_1, lambda_2)``: for zeta > 1 the two real roots of Eq. (5.12)
    (lambda_1 the faster); for zeta = 1 the double root -wn (5.17); for zeta < 1
    the pair of Eq. (5.21), Im(lambda_1) >= 0.
    """
    wn, zeta = positive(wn, "wn"), number(zeta, "zeta")
    if zeta > 1.0:
        s = math.sqrt(zeta**2 - 1.0)
        return complex(-wn * (zeta + s)), complex(-wn * (zeta - s))  # Eq. (5.12)
    if zeta == 1.0:
        return complex(-wn), complex(-wn)  # Eq. (5.17)
    s = math.sqrt(1.0 - zeta**2)
    return complex(-zeta * wn, wn * s), complex(-zeta * wn, -wn * s)  # Eq. (5.21)


def period(zeta: float, wn: float) -> float:
    """Damped period 2 pi / (wn sqrt(1 - zeta^2)) [s] (Eq. 5.25), |zeta| < 1, wn > 0 [rad/s]."""
    zeta, wn = number(zeta, "zeta"), positive(wn, "wn")
    if not 0 <= abs(zeta) < 1:
        raise InputError(f"zeta: the period needs |zeta| < 1, got {zeta!r}")
    return 2.0 * math.pi / (wn * math.sqrt(1.0 - zeta**2))  # Eq. (5.25)


def time_to_damp(zeta: float, wn: float, n: float = 2.0) -> float:
    """Time to damp to 1/n of the amplitude, ln n / (zeta wn) [s] (Eq. 5.26), wn > 0."""
    zeta, wn, n = number(zeta, "zeta"), positive(wn, "wn"), number(n, "n")
    if zeta <= 0:
        raise InputError(f"zeta: time to damp needs zeta > 0, got {zeta!r}")
    if n <= 1:
        raise InputError(f"n: must exceed 1, got {n!r}")
    return math.log(n) / (wn * zeta)  # Eq. (5.26)


def cycles_to_damp(zeta: float, n: float = 2.0) -> float:
    """Cycles to damp to 1/n, ln n / (2 pi) sqrt(1 - zeta^2) / zeta [-] (Eq. 5.27)."""
    zeta, n = number(zeta, "zeta"), number(n, "n")
    if not 0 < zeta < 1:
        raise InputError(f"zeta: cycles to damp needs 0 < zeta < 1, got {zeta!r}")
    if n <= 1:
        raise InputError(f"n: must exceed 1, got {n!r}")
    return math.log(n) / (2.0 * math.pi) * math.sqrt(1.0 - zeta**2) / zeta  # Eq. (5.27)


def damping_case(zeta: float) -> str:
    """'overdamped', 'critically damped', 'underdamped', 'undamped' or 'unstable'."""
    zeta = number(zeta, "zeta")
    if zeta < 0:
        return "unstable"
    if zeta == 0:
        return "undamped"
    if zeta < 1:
        return "underdamped"
    if zeta == 1:
        return "critically damped"
    return "overdamped"
