"""Time responses of a linear plant x' = A x + B eta (Eqs. 5.30-5.31, Section 5.1).

Free response x(t) = e^{A t} x0 (exact, also for defective plant matrices), the
modal expansion of Eqs. (5.34)-(5.36) for teaching, forced responses through B for
piecewise-constant (zero-order hold) inputs, single-mode initial conditions
(Figs. 5.4, 5.8), unit perturbations (Figs. 5.6, 5.9), and the closed-form
spring-mass-damper responses of Eqs. (5.11)-(5.24) (Figs. 5.2, 5.3).

Everything here is compute only (arrays and small frozen dataclasses) and cheap
enough to be called on every move of a slider.

Units are the plant's: times [s]; states in ``system.state_units`` (for the
dimensional aircraft plants u, w or v [ft/s], p, q, r [rad/s], phi, theta [rad]);
control deflections [rad]. To get responses in the scaled states of the notes'
figures (u/u0, alpha = w/u0, beta = v/u0; Eqs. 5.59, 5.100) pass ``lon.scaled()``
or ``lat.scaled()``; an initial condition must then be given in those states too
(``x0_scaled = system.scaled().scale * x0_dimensional``).

How the matrix exponential is applied (``free_response``)
----------------------------------------------------------
* Uniform grid t_k = t_0 + k dt: Phi = expm(A dt) once (scipy's scaling and
  squaring), then doubling: x[2^j : 2^(j+1)] = x[0 : 2^j] Phi_j^T with
  Phi_j = e^{A 2^j dt} obtained by squaring. That is log2(N) vectorised products
  instead of N sequential ones; rounding jitter of the grid (t_k - t_0 - k dt,
  ~1e-13 s for ``np.linspace``) is corrected exactly by a short Taylor series.
* Any other grid: tau = t - t_0 is split as tau = q h + r with h = 0.5/||A||_1 and
  an integer q; e^{A q h} is the product of the binary powers e^{A 2^j h} for the
  set bits of q (vectorised over all times at once) and e^{A r} (||A r||_1 <= 0.5)
  is a Taylor series truncated below 1e-17.
Neither uses eigenvectors, so critically damped plants (zeta = 1) and Jordan
blocks are handled exactly, where the modal expansion (5.34) does not exist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import number, readonly
from .errors import InputError
from .modal import (
    NEUTRAL_TOL,
    mode_roots,
    mode_vector,
    modes,
    neutral_modes,
    unstable_modes,
    unstable_text,
)
from .statespace import StateSpace, as_state_space, state_conversion

__all__ = [
    "Response",
    "ModalExpansion",
    "free_response",
    "simulate",
    "forced_response",
    "step_input",
    "pulse_input",
    "doublet_input",
    "modal_expansion",
    "mode_initial_condition",
    "unit_perturbation",
    "spring_mass_damper_response",
    "spring_mass_damper_family",
    "NEUTRAL_TOL",
]

# NEUTRAL_TOL is re-exported from flightdyn.modal (which classifies every root, see
# flightdyn.modal.classify_roots): a root at 1e-15 is neutral, it does not "double" in 1e15 s.
#: cond(Q) above this and the modal expansion (5.34) would keep fewer than ~8 digits.
_COND_MAX = 1e8
#: a grid with |t_k - t_0 - k dt| below this fraction of dt, and ||A||_1 times it below
#: _UNIFORM_ATOL, counts as uniform for the input integral (a timing error of at most
#: 1e-9 dt, and a relative change of x below ~1e-10).
_UNIFORM_RTOL = 1e-9
_UNIFORM_ATOL = 1e-10
#: relative half-width of the band above zeta = 1 that uses the rearranged (stable)
#: form of Eqs. (5.11)-(5.14).
_NEAR_CRITICAL = 1e-3


# -- argument checking ------------------------------------------------------------

def _system(system) -> StateSpace:
    return as_state_space(system, "system")


def _grid(t, name: str = "t") -> np.ndarray:
    """A 1-D, finite, non-empty, strictly increasing time grid [s]."""
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a 1-D array of times [s]") from None
    if t.ndim != 1:
        raise InputError(f"{name}: expected a 1-D array of times [s], got shape {t.shape}")
    if t.size == 0:
        raise InputError(f"{name}: is empty; give at least one time [s]")
    if not np.all(np.isfinite(t)):
        raise InputError(f"{name}: contains a non-finite value")
    if t.size > 1:
        d = np.diff(t)
        if np.any(d <= 0):
            k = int(np.argmax(d <= 0))
            raise InputError(f"{name}: must be strictly increasing, but t[{k + 1}] = "
                             f"{t[k + 1]!r} follows t[{k}] = {t[k]!r}")
    return t


def _vector(x0, sys: StateSpace, name: str = "x0") -> np.ndarray:
    """A finite state vector of length n."""
    try:
        x = np.asarray(x0, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected {sys.n} numbers, one per state {sys.states}") \
            from None
    if x.shape != (sys.n,):
        raise InputError(f"{name}: expected {sys.n} values, one per state {sys.states}, "
                         f"got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise InputError(f"{name}: contains a non-finite value")
    return x


# -- the matrix exponential on a time grid ---------------------------------------------

def _norm1(A: np.ndarray) -> float:
    return float(np.max(np.sum(np.abs(A), axis=0)))


def _taylor(A: np.ndarray, r: np.ndarray, V: np.ndarray, bound: float) -> np.ndarray:
    """Rows of V times e^{A r_k} (row k by r_k): sum_i (A r)^i / i! v, ||A r||_1 <= bound.

    ``V`` has shape (K, ..., p); the last axis is the state. Terms are added until
    bound^i / i! < 1e-17 (bound <= 0.5 needs 16 terms).
    """
    if bound == 0.0:
        return V
    rs = r.reshape((-1,) + (1,) * (V.ndim - 1))
    AT = np.ascontiguousarray(A.T)
    out = V.copy()
    term = V
    i, err = 0, 1.0
    while err > 1e-17:
        i += 1
        term = (term @ AT) * (rs / i)
        out += term
        err *= bound / i
    return out


def _binary_powers(A: np.ndarray, h: float, q: np.ndarray, V: np.ndarray) -> np.ndarray:
    """Row k of V times e^{A q_k h}: a product of e^{A 2^j h} over the set bits of q_k."""
    out = V.copy()
    qmax = int(q.max()) if q.size else 0
    if qmax == 0:
        return out
    import scipy.linalg  # deferred: `import flightdyn` stays light

    PT = np.ascontiguousarray(scipy.linalg.expm(A * h).T)  # (e^{A h})^T
    nbits = qmax.bit_length()
    for j in range(nbits):
        idx = np.flatnonzero((q >> j) & 1)
        if idx.size:
            out[idx] = out[idx] @ PT
        if j + 1 < nbits:
            PT = PT @ PT  # e^{A 2^(j+1) h} = (e^{A 2^j h})^2
    return out


def _propagate(A: np.ndarray, tau: np.ndarray, V: np.ndarray) -> np.ndarray:
    """Row k of V (shape (K, ..., p)) times e^{A tau_k}, for any tau_k >= 0."""
    nrm = _norm1(A)
    if nrm == 0.0:
        return V.copy()
    h = 0.5 / nrm
    steps = tau / h
    if float(np.max(steps)) > 2.0**52:
        raise InputError("t: the time span is too long for this plant (||A|| t > 2e15)")
    q = np.floor(steps).astype(np.int64)
    r = tau - q * h  # in [0, h) up to rounding, so ||A r||_1 <= 0.5
    W = _binary_powers(A, h, q, V)
    return _taylor(A, r, W, nrm * float(np.max(np.abs(r))))


def _uniform(t: np.ndarray) -> tuple[float, np.ndarray]:
    """Mean spacing dt and the deviation tau_k - k dt of each point."""
    tau = t - t[0]
    dt = tau[-1] / (t.size - 1)
    return dt, tau - np.arange(t.size) * dt


def _free(A: np.ndarray, x0: np.ndarray, t: np.ndarray) -> np.ndarray:
    """x(t_k) = e^{A (t_k - t_0)} x0 (Eq. 5.31), shape (N, n); may contain inf."""
    N, n = t.size, x0.size
    if N == 1:
        return x0[None, :].copy()
    nrm = _norm1(A)
    dt, dev = _uniform(t)
    beta = nrm * float(np.max(np.abs(dev)))
    if beta > 0.5:  # not a uniform grid: binary powers + Taylor remainder
        return _propagate(A, t - t[0], np.broadcast_to(x0, (N, n)).copy())
    # uniform grid: doubling, X[f:f+m] = e^{A f dt} X[0:m]
    X = np.empty((N, n))
    X[0] = x0
    import scipy.linalg  # deferred: `import flightdyn` stays light

    PT = np.ascontiguousarray(scipy.linalg.expm(A * dt).T)  # (e^{A dt})^T
    filled = 1
    while filled < N:
        m = min(filled, N - filled)
        np.matmul(X[:m], PT, out=X[filled:filled + m])  # x(t_k + 2^j dt) = Phi_j x(t_k)
        filled += m
        if filled < N:
            PT = PT @ PT  # Phi_{j+1} = Phi_j^2
    if beta > 4e-16:  # grid jitter: x(t_k) = e^{A dev_k} x(k dt), exactly
        X = _taylor(A, dev, X, beta)
    return X


def _finite(X: np.ndarray, sys: StateSpace, t: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(X)):
        lam = np.linalg.eigvals(sys.A)
        grow = float(np.max(lam.real)) * (t[-1] - t[0])
        raise InputError(
            f"t: the response overflows floating point on this grid (an unstable mode "
            f"grows by e^{grow:.0f} over {t[-1] - t[0]:g} s); use a shorter time span"
        )
    return X


def free_response(system, x0, t, clip: bool = False) -> np.ndarray:
    """Free response x(t) = e^{A (t - t_0)} x0 of x' = A x (Eq. 5.31).

    Exact (to rounding: ~1e-13 relative to max |x| on a uniform grid, ~1e-12 on
    others) for every plant matrix, including defective ones (critical damping
    zeta = 1, Eqs. 5.17-5.20; coalescing roots on a locus), where the eigenvector
    expansion (5.34) breaks down.

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
        The plant, or its plant matrix A [1/s].
    x0 : array_like (n,)
        State at t[0], in the plant's states and units (``system.state_units``).
    t : array_like (N,)
        Strictly increasing times [s]. Uniform grids take a fast doubling path;
        any other grid is exact as well.
    clip : bool
        What a figure of an unstable plant needs: where the response would overflow,
        the samples from t[0] + 600 / max Re(lambda) on (e^600 ~ 1e260 times the start)
        are NaN, and the earlier ones exact, instead of an InputError.

    Returns
    -------
    ndarray, shape (N, n)
        x[k] = x(t[k]) in the plant's state units.

    Raises
    ------
    InputError
        Non-square A, x0 of the wrong length, a bad t, non-finite values, or (without
        ``clip``) a response that overflows floating point.
    """
    sys = _system(system)
    t = _grid(t)
    x0 = _vector(x0, sys)
    with np.errstate(over="ignore", invalid="ignore"):
        X = _free(sys.A, x0, t)  # Eq. (5.31): x = e^{A t} x0
    try:
        return _finite(X, sys, t)
    except InputError:
        if not clip:
            raise
    growth = float(np.max(np.linalg.eigvals(sys.A).real))
    keep = t <= t[0] + 600.0 / max(growth, 1e-12)
    out = np.full((t.size, sys.n), np.nan)
    out[keep] = free_response(sys, x0, t[keep])
    return out


# -- stability flag -----------------------------------------------------------------

def _stability(sys: StateSpace) -> tuple[bool, tuple[str, ...], str]:
    ms = modes(sys)  # roots classified by flightdyn.modal.classify_roots
    unstable, neutral = unstable_modes(ms), neutral_modes(ms)
    if unstable:
        return False, tuple(m.name for m in unstable), unstable_text(ms)  # t_2: Eq. (5.26)
    if neutral:
        return True, (), "neutrally stable: " + ", ".join(m.name for m in neutral)
    return True, (), "stable"


# -- forced response (zero-order hold) --------------------------------------------------

@dataclass(frozen=True, eq=False)
class Response:
    """A time response of a plant.

    Attributes
    ----------
    t : ndarray (N,)
        Times [s].
    x : ndarray (N, n)
        States, in ``state_units``.
    states : tuple of str
        State names, e.g. ('u', 'w', 'q', 'theta') or ('u/u0', 'alpha', 'q', 'theta').
    state_units : tuple of str
        Units of each state, e.g. ('ft/s', 'ft/s', 'rad/s', 'rad').
    u : ndarray (N, m) or None
        Inputs [rad for control deflections], held constant on [t_k, t_k+1)
        (zero-order hold); None for a free response.
    inputs : tuple of str
        Input names, e.g. ('delta_e', 'delta_T').
    stable : bool
        False if any mode is unstable (Re(lambda) > NEUTRAL_TOL rho, by
        :func:`flightdyn.modal.classify_roots`); a neutral mode does not make the
        plant unstable (``message`` names it).
    unstable_modes : tuple of str
        Names of the unstable modes (as in ``flightdyn.modes``).
    message : str
        'stable', 'neutrally stable: <mode>', or
        'unstable: <mode>, t_double = X s' (:func:`flightdyn.unstable_text`).
    u0 : float or None
        Trim speed [ft/s] of an aircraft plant, so that :meth:`state` can convert
        between w and alpha = w/u0, v and beta = v/u0, u and u/u0.
    """

    t: np.ndarray
    x: np.ndarray
    states: tuple[str, ...]
    state_units: tuple[str, ...]
    u: np.ndarray | None
    inputs: tuple[str, ...]
    stable: bool
    unstable_modes: tuple[str, ...]
    message: str
    u0: float | None = None

    def plot(self, ax=None, **kwargs):
        """Time histories of the states (:func:`flightdyn.plotting.plot_response`; one
        axes ``ax``, or ``separate=True, axes=...``); returns the
        :class:`~flightdyn.plotting.TimeResponsePlot` (``.update(response)``)."""
        from .plotting import plot_response

        return plot_response(self, ax=ax, **kwargs)

    def state(self, name: str) -> np.ndarray:
        """Time history of one state, by name, in that state's own units.

        The other form of a velocity state is converted (Eqs. 5.59, 5.100): on a
        dimensional response 'alpha' is w/u0 [rad], 'beta' v/u0 [rad], 'u/u0' u/u0
        [-]; on a scaled one 'w' is u0 alpha [ft/s], 'v' u0 beta, 'u' u0 (u/u0).
        See :func:`flightdyn.state_conversion`.
        """
        k, factor = state_conversion(self.states, name, self.u0)
        return readonly(factor * self.x[:, k], copy=False) if factor != 1.0 else self.x[:, k]


def _input_matrix(sys: StateSpace, t: np.ndarray, inputs) -> np.ndarray:
    """Inputs as an (N, m) array, from a dict {name: (N,)} or an (N, m) array."""
    N, m = t.size, sys.B.shape[1]
    if m == 0:
        raise InputError("inputs: this system has no inputs (B has no columns)")
    if isinstance(inputs, dict):
        U = np.zeros((N, m))
        for key, values in inputs.items():
            if key not in sys.inputs:
                raise InputError(f"inputs: unknown input {key!r}; this system has {sys.inputs}")
            try:
                v = np.asarray(values, dtype=float)
            except (TypeError, ValueError):
                raise InputError(f"inputs[{key!r}]: expected an array of {N} numbers") \
                    from None
            if v.shape != (N,):
                raise InputError(f"inputs[{key!r}]: expected shape ({N},) to match t, "
                                 f"got {v.shape}")
            if not np.all(np.isfinite(v)):
                raise InputError(f"inputs[{key!r}]: contains a non-finite value")
            U[:, sys.inputs.index(key)] = v
        return U
    try:
        U = np.asarray(inputs, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"inputs: expected a dict {{name: array}} or an ({N}, {m}) array, "
                         f"got {type(inputs).__name__}") from None
    if U.ndim == 1 and m == 1:
        U = U[:, None]
    if U.shape != (N, m):
        raise InputError(f"inputs: expected shape ({N}, {m}) (times x inputs {sys.inputs}), "
                         f"got {U.shape}")
    if not np.all(np.isfinite(U)):
        raise InputError("inputs: contains a non-finite value")
    return U.copy()


def _zoh(A: np.ndarray, B: np.ndarray, dt) -> tuple[np.ndarray, np.ndarray]:
    """Phi = e^{A dt}, Gamma = int_0^dt e^{A s} ds B from expm([[A, B], [0, 0]] dt).

    ``dt`` a float gives (n, n), (n, m); an array (K,) of steps gives stacks.
    """
    import scipy.linalg  # deferred: `import flightdyn` stays light

    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n] = A
    M[:n, n:] = B
    if np.ndim(dt) == 0:
        E = scipy.linalg.expm(M * dt)  # exact for inputs held over dt (ZOH)
        return E[:n, :n], E[:n, n:]
    K = dt.size
    rows = _propagate(M, dt, np.broadcast_to(np.eye(n + m), (K, n + m, n + m)).copy())
    E = np.swapaxes(rows, 1, 2)  # row i of e^{M d} e_i -> column i
    return E[:, :n, :n], E[:, :n, n:]


def _forced(sys: StateSpace, t: np.ndarray, U: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """x_k+1 = Phi_k x_k + Gamma_k u_k on the grid (exact for ZOH inputs)."""
    A, B = sys.A, sys.B
    N, n = t.size, sys.n
    X = _free(A, x0, t)  # the x0 part, exact on any grid
    if N == 1:
        return X
    dt, dev = _uniform(t)
    jitter = float(np.max(np.abs(dev)))
    y = np.zeros((N, n))
    if jitter <= _UNIFORM_RTOL * dt and jitter * _norm1(A) <= _UNIFORM_ATOL:
        Phi, Gam = _zoh(A, B, dt)
        y[1:] = U[:-1] @ Gam.T
        PT = np.ascontiguousarray(Phi.T)
        # inclusive scan y_k <- sum_{i<=k} Phi^(k-i) y_i by doubling (Hillis-Steele)
        s = 1
        while s < N:
            y[s:] += y[:-s] @ PT
            s *= 2
            if s < N:
                PT = PT @ PT
    else:
        Phi, Gam = _zoh(A, B, np.diff(t))  # one (Phi_k, Gamma_k) per interval
        y[1:] = np.einsum("kij,kj->ki", Gam, U[:-1])
        P = np.zeros((N, n, n))
        P[1:] = Phi
        # scan of the affine maps x -> P_k x + y_k, composed by doubling
        s = 1
        while s < N:
            y[s:] = y[s:] + np.einsum("kij,kj->ki", P[s:], y[:-s])
            P[s:] = P[s:] @ P[:-s]
            s *= 2
    return X + y


def simulate(system, t, x0=None, u=None) -> Response:
    """Response of x' = A x + B eta (Eq. 5.30) from x0 at t[0], with optional inputs.

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
        Plant; pass ``lon.scaled()`` / ``lat.scaled()`` for responses in
        u/u0, alpha, beta (Eqs. 5.59, 5.100).
    t : array_like (N,)
        Strictly increasing times [s].
    x0 : array_like (n,), optional
        Initial state in the plant's units; zeros if omitted.
    u : dict or array_like (N, m), optional
        Inputs: {name: (N,) array}, e.g. {'delta_e': step_input(t, -0.01)} [rad],
        unnamed inputs zero; or an (N, m) array in the order of ``system.inputs``.
        u[k] is held constant on [t_k, t_k+1) (zero-order hold), which is exact
        for piecewise-constant inputs that switch at grid points.

    Returns
    -------
    Response
        With ``stable``/``unstable_modes``/``message`` from the eigenvalues;
        the response is exact on the requested grid and finite whenever the true
        response is representable.
    """
    sys = _system(system)
    t = _grid(t)
    x0 = np.zeros(sys.n) if x0 is None else _vector(x0, sys)
    U = None if u is None else _input_matrix(sys, t, u)
    with np.errstate(over="ignore", invalid="ignore"):
        X = _free(sys.A, x0, t) if U is None else _forced(sys, t, U, x0)
    X = _finite(X, sys, t)
    stable, unstable, message = _stability(sys)
    U = None if U is None else readonly(U, copy=False)
    return Response(readonly(t), readonly(X, copy=False), sys.states, sys.state_units, U,
                    sys.inputs, stable, unstable, message, sys.u0)


def forced_response(system, t, inputs, x0=None) -> Response:
    """Forced response through B for zero-order-hold inputs (Eq. 5.30).

    Uses Phi = e^{A dt} and Gamma = int_0^dt e^{A s} ds B from the matrix exponential
    of the augmented matrix [[A, B], [0, 0]] dt, so the response at the grid points
    is exact for inputs held constant between them (steps, pulses, doublets
    switching at grid times). Not a numerical integrator.

    Parameters
    ----------
    system : StateSpace
        Plant with inputs, e.g. ``fd.longitudinal(fc)`` (delta_e [rad], delta_T).
    t : array_like (N,)
        Strictly increasing times [s] (uniform or not).
    inputs : dict or array_like (N, m)
        {input name: (N,) array} (missing inputs are zero) or an (N, m) array;
        see :func:`step_input`, :func:`pulse_input`, :func:`doublet_input`.
    x0 : array_like (n,), optional
        Initial state (zeros if omitted).

    Returns
    -------
    Response
    """
    if inputs is None:
        raise InputError("inputs: forced_response needs inputs; use free_response for none")
    return simulate(system, t, x0=x0, u=inputs)


# -- input builders ----------------------------------------------------------------------

def _edge_tol(t: np.ndarray) -> float:
    # a switching time that equals a grid time up to rounding counts as that time
    return 1e-9 * (float(np.min(np.diff(t))) if t.size > 1 else 1.0)


def step_input(t, amplitude: float = 1.0, t0: float = 0.0) -> np.ndarray:
    """Step of ``amplitude`` [rad for a deflection] from time t0 [s] on: u = A for t >= t0.

    Returns an (N,) array on the grid t (a sample at t0 itself is already on).
    """
    t = _grid(t)
    a, t0 = number(amplitude, "amplitude"), number(t0, "t0")
    return np.where(t >= t0 - _edge_tol(t), a, 0.0)


def pulse_input(t, width: float, amplitude: float = 1.0, t0: float = 0.0) -> np.ndarray:
    """Rectangular pulse: ``amplitude`` on t0 <= t < t0 + width [s], zero elsewhere."""
    t = _grid(t)
    w = number(width, "width")
    if w <= 0:
        raise InputError(f"width: must be positive [s], got {width!r}")
    a, t0 = number(amplitude, "amplitude"), number(t0, "t0")
    e = _edge_tol(t)
    return np.where((t >= t0 - e) & (t < t0 + w - e), a, 0.0)


def doublet_input(t, width: float, amplitude: float = 1.0, t0: float = 0.0) -> np.ndarray:
    """Doublet: +amplitude on [t0, t0 + width), -amplitude on [t0 + width, t0 + 2 width)."""
    t = _grid(t)
    w = number(width, "width")
    if w <= 0:
        raise InputError(f"width: must be positive [s], got {width!r}")
    a, t0 = number(amplitude, "amplitude"), number(t0, "t0")
    e = _edge_tol(t)
    first = (t >= t0 - e) & (t < t0 + w - e)
    second = (t >= t0 + w - e) & (t < t0 + 2 * w - e)
    return np.where(first, a, 0.0) - np.where(second, a, 0.0)


# -- modal expansion (Eqs. 5.34-5.36) -----------------------------------------------------

@dataclass(frozen=True, eq=False)
class ModalExpansion:
    """The free response as a sum of modes, x = sum_i a_i x_i e^{lambda_i t} (Eq. 5.34).

    Attributes
    ----------
    t : ndarray (N,)
        Times [s].
    Q : ndarray (n, n), complex
        Modal matrix, columns the eigenvectors x_i (Eq. 5.35), each scaled so that
        its largest component is exactly 1.
    a : ndarray (n,), complex
        Modal coefficients, the solution of Q a = x0 (Eq. 5.36).
    eigenvalues : ndarray (n,), complex
        lambda_i [1/s], in the order of the columns of Q.
    mode_names : tuple of str
        Name of the mode of each eigenvalue (as in ``flightdyn.modes``).
    contributions : ndarray (n, N, n_states), real
        Re(a_i x_i e^{lambda_i t}) per eigenvalue. The two members of a conjugate
        pair contribute equal halves of that mode's (real) motion.
    x : ndarray (N, n_states)
        The sum of the contributions, equal to ``free_response`` (Eq. 5.34).
    states : tuple of str
    """

    t: np.ndarray
    Q: np.ndarray
    a: np.ndarray
    eigenvalues: np.ndarray
    mode_names: tuple[str, ...]
    contributions: np.ndarray
    x: np.ndarray
    states: tuple[str, ...]

    def mode_contribution(self, name: str) -> np.ndarray:
        """The motion (N, n_states) of one named mode: the sum of its eigenvalues' terms."""
        keep = [i for i, nm in enumerate(self.mode_names) if nm == name]
        if not keep:
            raise InputError(f"mode: {name!r} is not one of {sorted(set(self.mode_names))}")
        return self.contributions[keep].sum(axis=0)


def _names_per_eigenvalue(sys: StateSpace, lam: np.ndarray) -> tuple[str, ...]:
    roots, root_names = mode_roots(modes(sys))
    return tuple(root_names[int(np.argmin(np.abs(roots - li)))] for li in lam)


def modal_expansion(system, x0, t) -> ModalExpansion:
    """Modal expansion of the free response (Eqs. 5.34-5.36), for teaching.

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
    x0 : array_like (n,)
        State at t[0] in the plant's units.
    t : array_like (N,)
        Strictly increasing times [s].

    Returns
    -------
    ModalExpansion

    Raises
    ------
    InputError
        If the plant matrix is defective or nearly so (a repeated root, e.g.
        critical damping zeta = 1): Q is then singular (cond(Q) > 1e8) and the
        expansion does not exist; :func:`free_response` is exact there.
    """
    sys = _system(system)
    t = _grid(t)
    x0 = _vector(x0, sys)
    lam, vec = np.linalg.eig(sys.A)  # Eq. (5.33)
    k = np.argmax(np.abs(vec), axis=0)
    Q = vec / vec[k, np.arange(sys.n)]  # Eq. (5.35), largest component of each = 1
    cond = np.linalg.cond(Q)
    if not np.isfinite(cond) or cond > _COND_MAX:
        raise InputError(
            f"system: the plant matrix is defective or nearly so (repeated eigenvalue, "
            f"cond(Q) = {cond:.2g}), so the modal expansion (Eq. 5.34) does not exist; "
            "use free_response, which is exact for any plant"
        )
    a = np.linalg.solve(Q, x0.astype(complex))  # Eq. (5.36): Q a = x0
    tau = t - t[0]
    with np.errstate(over="ignore", invalid="ignore"):
        e = np.exp(np.outer(lam, tau))  # e^{lambda_i t}, shape (n, N)
        C = np.real((a[:, None, None] * e[:, :, None]) * Q.T[:, None, :])  # Eq. (5.34)
    C = _finite(C, sys, t)
    x = C.sum(axis=0)
    frozen = (readonly(arr, copy=False) for arr in (Q, a, lam))
    return ModalExpansion(readonly(t), *frozen, _names_per_eigenvalue(sys, lam),
                          readonly(C, copy=False), readonly(x, copy=False), sys.states)


# -- initial conditions (Figs. 5.4, 5.6, 5.8, 5.9) --------------------------------------

def mode_initial_condition(system, mode) -> np.ndarray:
    """Initial state that excites only one mode (Figs. 5.4 and 5.8).

    Parallel to the mode's eigenvector (its real part for a complex pair), with
    unit amplitude in its largest component. For a real root the free response
    stays proportional to the eigenvector; for a complex pair it stays in the span
    of Re v and Im v.

    Parameters
    ----------
    system : StateSpace or array_like (n, n)
        The plant; ``lon.scaled()`` / ``lat.scaled()`` for the notes' figures (the
        largest component is then found among u/u0, alpha, q, theta or beta, p,
        phi, r).
    mode : Mode or str
        A Mode from ``fd.modes(system)`` (or of the same plant in other units) or a
        mode name such as 'short period', 'phugoid', 'dutch roll', 'roll',
        'spiral'. A name shared by two roots (a phugoid split into two real roots)
        selects the larger one; pass the Mode for the other.

    Returns
    -------
    ndarray (n,)
        x0 in the plant's states and units.
    """
    sys = _system(system)
    _, v = mode_vector(sys, mode)
    return v.real.copy()  # largest component is exactly 1, |Re v_i| <= |v_i| <= 1


def unit_perturbation(system, state: str) -> np.ndarray:
    """Initial state with 1 in one named state and 0 elsewhere (Figs. 5.6, 5.9).

    Parameters
    ----------
    system : StateSpace
    state : str
        e.g. 'alpha' (or 'w'), 'u', 'q', 'theta', 'beta' (or 'v'), 'p', 'phi', 'r'.
        One unit of the *named* state: 'alpha' is 1 rad of angle of attack on either
        plant (w = u0 [ft/s] on the dimensional ``lon``, alpha = 1 on
        ``lon.scaled()``, Eq. 5.59), 'w' is 1 ft/s on either; the same for 'beta' /
        'v' (Eq. 5.100) and 'u/u0' / 'u'.

    Returns
    -------
    ndarray (n,)
        x0 in the plant's states and units.
    """
    sys = _system(system)
    k, factor = state_conversion(sys.states, state, sys.u0)  # x_name = factor * x[k]
    x0 = np.zeros(sys.n)
    x0[k] = 1.0 / factor
    return x0


# -- spring-mass-damper closed forms (Eqs. 5.11-5.24) -------------------------------------

def _smd_times(t, name: str) -> np.ndarray:
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a 1-D array of times") from None
    if t.ndim != 1 or t.size == 0:
        raise InputError(f"{name}: expected a non-empty 1-D array of times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise InputError(f"{name}: contains a non-finite value")
    return t


def _smd(zeta: float, wn: float, t: np.ndarray, x0: float, xd0: float):
    if zeta == 1.0:  # critically damped
        lam = -wn  # Eq. (5.17)
        a1, a2 = x0, xd0 - lam * x0  # Eq. (5.19)/(5.20)
        e = np.exp(lam * t)
        x = (a1 + a2 * t) * e  # Eq. (5.18)
        xd = (a2 + lam * (a1 + a2 * t)) * e
    elif zeta > 1.0:  # overdamped
        s = math.sqrt((zeta - 1.0) * (zeta + 1.0))
        lam1 = -wn * (zeta + s)  # Eq. (5.12)
        lam2 = -wn / (zeta + s)  # Eq. (5.12): -wn (zeta - s), free of cancellation
        if zeta - 1.0 > _NEAR_CRITICAL:
            det = lam2 - lam1  # determinant of Eq. (5.14)
            a1 = (lam2 * x0 - xd0) / det  # Eq. (5.14) solved
            a2 = (xd0 - lam1 * x0) / det
            e1, e2 = np.exp(lam1 * t), np.exp(lam2 * t)
            x = a1 * e1 + a2 * e2  # Eq. (5.11)
            xd = a1 * lam1 * e1 + a2 * lam2 * e2
        else:
            # Eqs. (5.11)-(5.14) with a1, a2 substituted: with sigma = (lam2 - lam1)/2,
            # x = e^{lam2 t} [x0 (1 + e^{-2 sigma t})/2 + b (1 - e^{-2 sigma t})/(2 sigma)],
            # b = xdot0 + zeta wn x0; expm1 keeps it exact as sigma -> 0 (zeta -> 1+).
            sigma = wn * s
            e2 = np.exp(lam2 * t)
            ch = 0.5 * (1.0 + np.exp(-2.0 * sigma * t))  # e^{-sigma t} cosh(sigma t)
            sh = -np.expm1(-2.0 * sigma * t) / (2.0 * sigma)  # e^{-sigma t} sinh(sigma t)/sigma
            b = xd0 + zeta * wn * x0
            x = e2 * (x0 * ch + b * sh)  # Eq. (5.11)
            xd = e2 * (xd0 * ch - (wn**2 * x0 + zeta * wn * xd0) * sh)
    else:  # underdamped, 0 <= zeta < 1
        wd = wn * math.sqrt((1.0 - zeta) * (1.0 + zeta))  # Eq. (5.21): wn sqrt(1 - zeta^2)
        a1 = x0  # Eq. (5.23)/(5.24)
        a2 = (xd0 + zeta * wn * x0) / wd
        e = np.exp(-zeta * wn * t)
        c, s_ = np.cos(wd * t), np.sin(wd * t)
        x = e * (a1 * c + a2 * s_)  # Eq. (5.22)
        xd = e * ((wd * a2 - zeta * wn * a1) * c - (zeta * wn * a2 + wd * a1) * s_)
    return x, xd


def spring_mass_damper_response(zeta: float, wn: float, t, x0: float = 1.0,
                                xdot0: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form free response of x'' + 2 zeta wn x' + wn^2 x = 0 (Eq. 5.8).

    Overdamped zeta > 1: Eqs. (5.11)-(5.14); critically damped zeta = 1:
    Eqs. (5.17)-(5.20); underdamped 0 <= zeta < 1: Eqs. (5.21)-(5.24). Just above
    zeta = 1 (within 1e-3) the overdamped formulas are evaluated in an algebraically
    identical form that does not cancel as lambda_1 -> lambda_2, so the response is
    continuous through critical damping. With wn = 1, t is the dimensionless time
    t_hat = wn t of Eqs. (5.15)-(5.16).

    Parameters
    ----------
    zeta : float
        Damping ratio [-] (Eq. 5.6), >= 0.
    wn : float
        Undamped natural frequency [rad/s] (Eq. 5.7), > 0.
    t : array_like (N,)
        Times [s] (any order).
    x0, xdot0 : float
        Initial displacement [x] and velocity [x/s].

    Returns
    -------
    x, xdot : ndarray (N,)
        Displacement and velocity.
    """
    zeta, wn = number(zeta, "zeta"), number(wn, "wn")
    if zeta < 0:
        raise InputError(f"zeta: must be >= 0 (Eq. 5.6: zeta = sqrt(c^2/4mk)), got {zeta!r}")
    if wn <= 0:
        raise InputError(f"wn: must be positive [rad/s], got {wn!r}")
    x0, xd0 = number(x0, "x0"), number(xdot0, "xdot0")
    t = _smd_times(t, "t")
    return _smd(zeta, wn, t, x0, xd0)


def spring_mass_damper_family(zetas, t_hat, perturbation: str = "displacement") -> np.ndarray:
    """Displacement x(t_hat) for several damping ratios (Figs. 5.2 and 5.3).

    Dimensionless form (Eqs. 5.15-5.16, wn = 1).

    Parameters
    ----------
    zetas : array_like (Z,)
        Damping ratios [-], each >= 0 (Fig. 5.2: >= 1; Fig. 5.3: <= 1).
    t_hat : array_like (N,)
        Dimensionless times wn t [-].
    perturbation : {'displacement', 'velocity'}
        'displacement': x(0) = 1, x'(0) = 0 (panels a); 'velocity': x(0) = 0,
        x'(0) = 1 (panels b).

    Returns
    -------
    ndarray (Z, N)
        x for each zeta (rows) and time (columns).
    """
    if perturbation == "displacement":
        x0, xd0 = 1.0, 0.0
    elif perturbation == "velocity":
        x0, xd0 = 0.0, 1.0
    else:
        raise InputError(f"perturbation: expected 'displacement' or 'velocity', "
                         f"got {perturbation!r}")
    try:
        z = np.asarray(zetas, dtype=float)
    except (TypeError, ValueError):
        raise InputError("zetas: expected a 1-D array of damping ratios") from None
    if z.ndim != 1 or z.size == 0:
        raise InputError(f"zetas: expected a non-empty 1-D array, got shape {z.shape}")
    t = _smd_times(t_hat, "t_hat")
    out = np.empty((z.size, t.size))
    for i, zi in enumerate(z):
        out[i] = spring_mass_damper_response(zi, 1.0, t, x0, xd0)[0]
    return out
