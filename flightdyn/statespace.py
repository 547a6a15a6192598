"""Plant matrices: longitudinal (Eqs. 5.37-5.47, 5.59) and lateral/directional
(Eqs. 5.78-5.86, 5.100) state-space models, and the spring-mass-damper (5.29).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ._checks import check_exact, number, positive, readonly
from .derivatives import as_derivatives
from .errors import InputError

__all__ = [
    "StateSpace",
    "longitudinal",
    "lateral",
    "longitudinal_implicit",
    "lateral_implicit",
    "spring_mass_damper",
    "as_state_space",
    "STATE_ALIASES",
    "state_conversion",
]

#: Scaled state name -> dimensional state name of the same motion (Eqs. 5.59, 5.100):
#: alpha = w/u0, beta = v/u0, u/u0 = u/u0. The one alias table of flightdyn.
STATE_ALIASES = {"alpha": "w", "beta": "v", "u/u0": "u"}

_LON_STATES = ("u", "w", "q", "theta")
_LON_UNITS = ("ft/s", "ft/s", "rad/s", "rad")
_LON_SCALED = ("u/u0", "alpha", "q", "theta")
_LON_SCALED_UNITS = ("-", "rad", "rad/s", "rad")
_LAT_STATES = ("v", "p", "phi", "r")
_LAT_UNITS = ("ft/s", "rad/s", "rad", "rad/s")
_LAT_SCALED = ("beta", "p", "phi", "r")
_LAT_SCALED_UNITS = ("rad", "rad/s", "rad", "rad/s")


def _square_matrix(value, name: str, expected: str) -> np.ndarray:
    """``value`` as a non-empty, square, finite float matrix, or InputError naming ``name``
    (``expected``: what the argument may be, for the message)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise InputError(f"{name}: expected {expected}, got {type(value).__name__}")
    try:
        A = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected {expected}, got {type(value).__name__}") from None
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise InputError(f"{name}: expected a non-empty square matrix, got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        raise InputError(f"{name}: contains a non-finite entry")
    return A


@dataclass(frozen=True, eq=False)
class StateSpace:
    """A linear plant x' = A x + B eta (Eq. 5.30).

    Attributes
    ----------
    A : ndarray, shape (n, n)
        Plant matrix [1/s, and the units of the state ratios].
    B : ndarray, shape (n, m)
        Control matrix (per unit input).
    states : tuple of str
        State names, e.g. ('u', 'w', 'q', 'theta') or ('u/u0', 'alpha', 'q', 'theta').
    state_units : tuple of str
        Units of each state, e.g. ('ft/s', 'ft/s', 'rad/s', 'rad').
    inputs : tuple of str
        Input names, e.g. ('delta_e', 'delta_T').
    input_units : tuple of str
        Units of each input.
    axis : str
        'longitudinal', 'lateral' or 'generic' (mode naming depends on it).
    u0 : float or None
        Trim speed [ft/s] for the aircraft axes.
    exact : bool
        True for the exact forms (5.44)/(5.85), False for (5.47)/(5.86).
    scale : ndarray, shape (n,)
        Diagonal D with x_this = D x_dimensional; ones for dimensional states,
        (1/u0, 1/u0, 1, 1) for (5.59) and (1/u0, 1, 1, 1) for (5.100).
    """

    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]
    state_units: tuple[str, ...]
    inputs: tuple[str, ...] = ()
    input_units: tuple[str, ...] = ()
    axis: str = "generic"
    u0: float | None = None
    exact: bool = True
    scale: np.ndarray | None = None

    def __post_init__(self):
        A = readonly(_square_matrix(self.A, "A", "a square matrix of numbers"))
        n = A.shape[0]
        try:
            B = readonly(np.zeros((n, 0)) if self.B is None else self.B, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"B: expected a matrix of numbers, got "
                             f"{type(self.B).__name__}") from None
        if B.ndim == 1:
            B = readonly(B.reshape(n, -1), dtype=float)
        if B.shape[0] != n:
            raise InputError(f"B: expected {n} rows to match A, got shape {B.shape}")
        if len(self.states) != n:
            raise InputError(f"states: expected {n} names, got {len(self.states)}")
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "B", B)
        scale = np.ones(n) if self.scale is None else self.scale
        object.__setattr__(self, "scale", readonly(scale, dtype=float))

    @property
    def n(self) -> int:
        """Number of states."""
        return self.A.shape[0]

    @property
    def is_scaled(self) -> bool:
        """True for the scaled forms (5.59)/(5.100)."""
        return not np.all(self.scale == 1.0)

    def scaled(self) -> StateSpace:
        """The same plant in dimensionless velocity states.

        Longitudinal: u/u0 and alpha = w/u0 (Eq. 5.59); lateral: beta = v/u0
        (Eq. 5.100). A_s = D A D^-1 and B_s = D B with D = diag(1/u0, 1/u0, 1, 1)
        or diag(1/u0, 1, 1, 1).
        """
        if self.is_scaled:
            return self
        if self.axis == "longitudinal":
            d = np.array([1 / self.u0, 1 / self.u0, 1.0, 1.0])
            names, units = _LON_SCALED, _LON_SCALED_UNITS
        elif self.axis == "lateral":
            d = np.array([1 / self.u0, 1.0, 1.0, 1.0])
            names, units = _LAT_SCALED, _LAT_SCALED_UNITS
        else:
            raise InputError(f"scaled(): only aircraft plants can be scaled, not {self.axis!r}")
        A = d[:, None] * self.A / d[None, :]  # Eq. (5.59) / (5.100): D A D^-1
        B = d[:, None] * self.B
        return StateSpace(A, B, names, units, self.inputs, self.input_units,
                          self.axis, self.u0, self.exact, d)

    def state_index(self, name: str) -> int:
        """Index of a state of this plant by its own name.

        A name of the other form of the same motion ('alpha' on the dimensional
        plant, 'w' on the scaled one) is not the same quantity (alpha = w/u0):
        InputError naming :func:`state_conversion`, which converts.
        """
        k, factor = state_conversion(self.states, name, self.u0)
        if factor != 1.0:
            other = "scaled()" if name in STATE_ALIASES else "the dimensional plant"
            raise InputError(f"state: {name!r} is not a state of this plant {self.states} "
                             f"({name} = {factor:.6g} x {self.states[k]}); use {other} or "
                             "flightdyn.state_conversion")
        return k

    def input_index(self, name: str) -> int:
        """Index of an input by name ('delta_e', 'delta_T', 'delta_r', 'delta_a')."""
        if not isinstance(name, str) or name not in self.inputs:
            raise InputError(f"input: {name!r} is not one of {self.inputs}")
        return self.inputs.index(name)

    def with_entry(self, matrix: str, row: str, column: str, value: float) -> StateSpace:
        """A copy with one entry of A or B set: a what-if on the plant itself.

        Switch one coupling off to see what it does, e.g. the yaw due to roll rate of
        Eq. (5.85), ``lat.with_entry("A", "r", "p", 0.0)`` (N_p' = (N_p + i_z L_p) /
        (1 - i_x i_z) = 0), or the coupled yawing moment of the ailerons,
        ``lat.with_entry("B", "r", "delta_a", 0.0)``. Nothing else changes: unlike
        ``FlightCondition.replace`` and ``Derivatives.replace``, which change a
        coefficient or a derivative and every entry that contains it, this sets the
        one entry as given.

        Parameters
        ----------
        matrix : {'A', 'B'}
        row : str
            A state name of this plant (``states``), the equation whose entry it is.
        column : str
            A state name (matrix 'A') or an input name (``inputs``, matrix 'B').
        value : float
            The new entry, in its units ([1/s] and the state ratios for A, per unit
            input for B).

        Returns
        -------
        StateSpace
        """
        if matrix not in ("A", "B"):
            raise InputError(f"matrix: expected 'A' or 'B', got {matrix!r}")
        if not isinstance(row, str) or row not in self.states:
            raise InputError(f"row: {row!r} is not one of the states {self.states}")
        names = self.states if matrix == "A" else self.inputs
        if not isinstance(column, str) or column not in names:
            what = "states" if matrix == "A" else "inputs"
            raise InputError(f"column: {column!r} is not one of the {what} {names}")
        x = number(value, "value")
        M = np.array(getattr(self, matrix))
        M[self.states.index(row), names.index(column)] = x
        return replace(self, **{matrix: M})

    def to_scipy(self):
        """This plant as a ``scipy.signal.StateSpace`` with the same A and B, C = I, D = 0
        (every state an output, in the order of ``states``)."""
        import scipy.signal

        m = self.B.shape[1]
        return scipy.signal.StateSpace(np.array(self.A), np.array(self.B).reshape(self.n, m),
                                       np.eye(self.n), np.zeros((self.n, m)))

    def to_control(self):
        """This plant as a python-control ``StateSpace`` (C = I, D = 0) with the state,
        input and output names (outputs = states).

        Raises
        ------
        InputError
            If python-control is not installed (``pip install control``): it is an
            optional extra for interoperability, not a dependency of flightdyn.
        """
        try:
            import control
        except ImportError:
            raise InputError("to_control(): needs the optional package python-control "
                             "(pip install control); to_scipy() needs nothing extra") from None
        m = self.B.shape[1]
        return control.ss(np.array(self.A), np.array(self.B).reshape(self.n, m),
                          np.eye(self.n), np.zeros((self.n, m)), states=list(self.states),
                          inputs=list(self.inputs), outputs=list(self.states))


def state_conversion(states, name, u0: float | None = None) -> tuple[int, float]:
    """Where a named state is, and the factor to it: x_name = factor * x[index].

    The one place where state names and their aliases are resolved (Eqs. 5.59,
    5.100): on a dimensional plant ('u', 'w', 'q', 'theta') the angle 'alpha' is
    w/u0 (factor 1/u0) and 'u/u0' is u/u0; on a scaled plant ('u/u0', 'alpha', ...)
    'w' is u0 alpha [ft/s] (factor u0); the same for 'beta' / 'v'.

    Parameters
    ----------
    states : sequence of str
        The plant's state names (``system.states``).
    name : str
        A state name or its alias.
    u0 : float, optional
        Trim speed [ft/s]; needed to convert between the two forms.

    Returns
    -------
    index : int
    factor : float
        1.0 for the plant's own name.

    Raises
    ------
    InputError
        An unknown name, or an alias that needs ``u0`` when it is not known.
    """
    if isinstance(states, str) or not hasattr(states, "__iter__"):
        raise InputError(f"states: expected a sequence of state names, got {states!r}")
    states = tuple(states)
    if not isinstance(name, str):
        raise InputError(f"state: expected a state name, got {name!r}")
    if name in states:
        return states.index(name), 1.0
    inverse = {v: k for k, v in STATE_ALIASES.items()}
    if name in STATE_ALIASES and STATE_ALIASES[name] in states:
        k, factor = states.index(STATE_ALIASES[name]), "1/u0"
    elif name in inverse and inverse[name] in states:
        k, factor = states.index(inverse[name]), "u0"
    else:
        raise InputError(f"state: {name!r} is not one of {states}")
    if u0 is None or not u0 > 0:
        raise InputError(f"state: {name!r} is {factor} x {states[k]!r}, but this plant has "
                         "no trim speed u0")
    return k, (1.0 / u0 if factor == "1/u0" else float(u0))  # Eqs. (5.59), (5.100)


def as_state_space(system, name: str = "system") -> StateSpace:
    """A StateSpace from a StateSpace or a plain square matrix A (generic names x1..xn).

    The one coercion of a "system" argument in flightdyn.

    Raises
    ------
    InputError
        Naming ``name``: not a StateSpace, not a non-empty square matrix, or a
        non-finite entry.
    """
    if isinstance(system, StateSpace):
        return system
    A = _square_matrix(system, name, "a StateSpace or a square matrix A")
    n = A.shape[0]
    return StateSpace(A, None, tuple(f"x{i + 1}" for i in range(n)), ("",) * n)


def longitudinal_implicit(fc) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """I_n, A_n, B_n of I_n x' = A_n x + B_n eta, state (u, w, q, theta) (Eq. 5.41)."""
    d = as_derivatives(fc)
    g, th = d.g0, d.theta0
    In = np.array([  # Eq. (5.41)
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0 - d.Z_wdot, 0.0, 0.0],
        [0.0, -d.M_wdot, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
    An = np.array([  # Eq. (5.41)
        [d.X_u, d.X_w, 0.0, -g * np.cos(th)],
        [d.Z_u, d.Z_w, d.u0 + d.Z_q, -g * np.sin(th)],
        [d.M_u, d.M_w, d.M_q, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ])
    Bn = np.array([  # Eq. (5.41)
        [d.X_de, d.X_dT],
        [d.Z_de, d.Z_dT],
        [d.M_de, d.M_dT],
        [0.0, 0.0],
    ])
    return In, An, Bn


def lateral_implicit(fc) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """I_n, A_n, B_n of I_n x' = A_n x + B_n eta, state (v, p, phi, r) (Eq. 5.82).

    The phi row is the linearised Euler-angle rate phi' = p + r tan(Theta0). In level
    flight (Theta0 = 0: every condition of the notes) it is Eq. (5.82)'s phi' = p; in a
    steady climb or descent (``fc.replace(theta0=...)``) the yaw rate rolls the Euler
    angle too, as the g0 cos(Theta0) term of the v row already has Theta0 (Etkin and
    Reid's lateral equations; without it a climb and a descent had the same roots).
    """
    d = as_derivatives(fc)
    In = np.array([  # Eq. (5.82)
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, -d.i_x],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, -d.i_z, 0.0, 1.0],
    ])
    An = np.array([  # Eq. (5.82)
        [d.Y_v, d.Y_p, d.g0 * np.cos(d.theta0), d.Y_r - d.u0],
        [d.L_v, d.L_p, 0.0, d.L_r],
        [0.0, 1.0, 0.0, np.tan(d.theta0)],  # phi' = p + r tan(Theta0); Eq. (5.82): p
        [d.N_v, d.N_p, 0.0, d.N_r],
    ])
    Bn = np.array([  # Eq. (5.82)
        [d.Y_dr, 0.0],
        [d.L_dr, d.L_da],
        [0.0, 0.0],
        [d.N_dr, d.N_da],
    ])
    return In, An, Bn


def _solve_implicit(In, An, Bn, what: str, term: str):
    det = np.linalg.det(In)
    if not np.isfinite(det) or abs(det) < 1e-9:
        raise InputError(
            f"{what}: I_n is singular ({term} = 0), so the equations of motion cannot "
            "be put in the form x' = A x + B eta"
        )
    return np.linalg.solve(In, An), np.linalg.solve(In, Bn)


def longitudinal(fc, exact: bool = True) -> StateSpace:
    """Longitudinal plant, state (u, w, q, theta), inputs (delta_e, delta_T).

    Parameters
    ----------
    fc : FlightCondition or Derivatives
    exact : bool
        True: A = I_n^-1 A_n, B = I_n^-1 B_n (Eq. 5.44). False: the approximate form
        with Z_wdot << 1 and Z_q << u0 (Eq. 5.47).

    Returns
    -------
    StateSpace
        A [1/s] etc.; for condition 2 of the 747, Eq. (5.52). ``.scaled()`` gives (5.59).

    Raises
    ------
    InputError
        If I_n is singular (Z_wdot = 1), or naming ``exact`` (not True or False).
    """
    exact = check_exact(exact)
    d = as_derivatives(fc)
    if exact:
        In, An, Bn = longitudinal_implicit(d)
        A, B = _solve_implicit(In, An, Bn, "longitudinal", "1 - Z_wdot")  # Eq. (5.44)
    else:
        g, th, Mwd = d.g0, d.theta0, d.M_wdot
        A = np.array([  # Eq. (5.47)
            [d.X_u, d.X_w, 0.0, -g * np.cos(th)],
            [d.Z_u, d.Z_w, d.u0, -g * np.sin(th)],
            [d.M_u + Mwd * d.Z_u, d.M_w + Mwd * d.Z_w, d.M_q + d.u0 * Mwd, -Mwd * g * np.sin(th)],
            [0.0, 0.0, 1.0, 0.0],
        ])
        B = np.array([  # Eq. (5.47)
            [d.X_de, d.X_dT],
            [d.Z_de, d.Z_dT],
            [d.M_de + Mwd * d.Z_de, d.M_dT + Mwd * d.Z_dT],
            [0.0, 0.0],
        ])
    return StateSpace(A, B, _LON_STATES, _LON_UNITS, ("delta_e", "delta_T"),
                      ("rad", "-"), "longitudinal", d.u0, exact)


def lateral(fc, exact: bool = True) -> StateSpace:
    """Lateral/directional plant, state (v, p, phi, r), inputs (delta_r, delta_a).

    Parameters
    ----------
    fc : FlightCondition or Derivatives
    exact : bool
        True: A = I_n^-1 A_n (Eq. 5.85). False: i_x, i_z neglected (Eq. 5.86).

    Returns
    -------
    StateSpace
        For condition 2 of the 747, Eq. (5.91). ``.scaled()`` gives (5.100).

    Raises
    ------
    InputError
        If I_n is singular (i_x i_z = 1), or naming ``exact`` (not True or False).
    """
    exact = check_exact(exact)
    d = as_derivatives(fc)
    In, An, Bn = lateral_implicit(d)
    if exact:
        A, B = _solve_implicit(In, An, Bn, "lateral", "1 - i_x i_z")  # Eq. (5.85)
    else:
        A, B = An, Bn  # Eq. (5.86)
    return StateSpace(A, B, _LAT_STATES, _LAT_UNITS, ("delta_r", "delta_a"),
                      ("rad", "rad"), "lateral", d.u0, exact)


def spring_mass_damper(zeta: float, wn: float, m: float = 1.0) -> StateSpace:
    """First-order form of the spring-mass-damper, state (x, dx/dt) (Eq. 5.29).

    Parameters
    ----------
    zeta : float
        Damping ratio [-] (Eq. 5.6).
    wn : float
        Undamped natural frequency [1/s] (Eq. 5.7), > 0.
    m : float
        Mass (sets B = (0, 1/m)).
    """
    zeta, wn, m = number(zeta, "zeta"), positive(wn, "wn"), positive(m, "m")
    A = [[0.0, 1.0], [-wn**2, -2.0 * zeta * wn]]  # Eq. (5.29)
    B = [[0.0], [1.0 / m]]  # Eq. (5.29)
    return StateSpace(A, B, ("x", "xdot"), ("", "1/s"), ("F",), ("",), "generic")
