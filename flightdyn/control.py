"""Control inputs: transfer functions, frequency responses, input responses and feedback.

The plants x' = A x + B eta of Eqs. (5.44) and (5.85) carry their control matrices B:
the elevator and throttle (delta_e, delta_T) for the longitudinal plant, the rudder and
ailerons (delta_r, delta_a) for the lateral one. This module turns them into

* transfer functions y(s)/eta(s) = c (sI - A)^-1 b of one input and one state
  (:func:`transfer_function`, through ``scipy.signal.ss2tf``), with their poles, zeros,
  gains and a factored text form;
* frequency responses, magnitude [dB] and unwrapped phase [deg]
  (:func:`frequency_response`, through ``scipy.signal.freqs``);
* responses to a step, a pulse or a doublet of one input (:func:`step_response`, ...),
  the exact zero-order-hold forced response of :func:`flightdyn.forced_response`;
* closed loops u = -K y, optionally through a washout filter s/(s + 1/tau)
  (:func:`feedback`), and the locus of their roots over the gain (:func:`gain_locus`,
  :func:`gain_critical_values`, :func:`gain_for_damping`, :func:`closed_loop_modes`).

Sign convention of the inputs is the notes': a positive rudder deflection gives a
negative yawing moment (N_delta_r < 0), so a yaw damper delta_r = -K r needs K < 0.

Everything here is compute only (arrays and small frozen dataclasses).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import array, items_of, number, readonly
from .approximations import short_period_approximation
from .derivatives import as_derivatives
from .errors import InputError
from .loci import (
    CriticalValue,
    Locus,
    critical_events,
    refine_root,
    sweep_samples,
    sweep_values,
    track_anchored,
)
from .modal import Mode, classify_roots, mode_from_eigenvalue, mode_roots, modes
from .response import Response, doublet_input, forced_response, pulse_input, step_input
from .statespace import StateSpace, state_conversion

__all__ = [
    "TransferFunction",
    "FrequencyResponse",
    "transfer_function",
    "frequency_response",
    "step_response",
    "pulse_response",
    "doublet_response",
    "feedback",
    "gain_locus",
    "gain_critical_values",
    "gain_for_damping",
    "closed_loop_modes",
    "closed_loop_levels",
    "gain_for_level",
    "short_period_plant",
    "WASHOUT",
]

#: Name of the washout filter's state in a closed loop built by :func:`feedback`.
WASHOUT = "washout"
#: a numerator coefficient below this fraction of the polynomials it is the difference of
#: is rounding (about 1000 eps)
_ROUND = 2e-13
#: a pole within this fraction of max(1, max |pole|) of s = 0 is at the origin
_ORIGIN_RTOL = 1e-12


# -- argument checks ------------------------------------------------------------------

def _plant(plant, name: str = "plant") -> StateSpace:
    if not isinstance(plant, StateSpace):
        raise InputError(f"{name}: expected a StateSpace (fd.longitudinal(fc), "
                         f"fd.lateral(fc), ...), got {type(plant).__name__}")
    if plant.B.shape[1] == 0:
        raise InputError(f"{name}: this plant has no inputs (B has no columns)")
    return plant


def _input(plant: StateSpace, name) -> int:
    if not isinstance(name, str) or name not in plant.inputs:
        raise InputError(f"input: {name!r} is not an input of this plant; valid inputs are "
                         f"{', '.join(plant.inputs)}")
    return plant.inputs.index(name)


#: units of the states reached through an alias (Eqs. 5.59, 5.100)
_ALIAS_UNITS = {"alpha": "rad", "beta": "rad", "u/u0": "-", "u": "ft/s", "w": "ft/s",
                "v": "ft/s"}


def _output(plant: StateSpace, name) -> tuple[int, np.ndarray, str]:
    """Index, output row c (y = c x) and unit of a named state or alias ('alpha' on a
    dimensional plant is w/u0)."""
    if not isinstance(name, str):
        raise InputError(f"output: expected a state name, got {name!r}; valid outputs are "
                         f"{', '.join(plant.states)}")
    try:
        k, factor = state_conversion(plant.states, name, plant.u0)
    except InputError:
        raise InputError(f"output: {name!r} is not a state of this plant; valid outputs are "
                         f"{', '.join(plant.states)}") from None
    c = np.zeros(plant.n)
    c[k] = factor
    unit = plant.state_units[k] if factor == 1.0 else _ALIAS_UNITS.get(name, "")
    return k, c, unit


# -- transfer functions -----------------------------------------------------------------

def _sig(x: float, digits: int) -> str:
    """x with ``digits`` significant digits in fixed-point notation (no exponent)."""
    if x == 0 or not math.isfinite(x):
        return f"{x:.{digits - 1}f}" if x == 0 else str(x)
    x = float(f"{x:.{digits - 1}e}")  # round first: 0.99999 has the exponent of 1.000
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(x))))
    return f"{x:.{decimals}f}"


def _factors(roots: np.ndarray, digits: int) -> list[str]:
    """Text factors (s + a), s, (s² + b s + c) of a set of roots, slowest first."""
    out = []
    done = np.zeros(len(roots), dtype=bool)
    order = np.argsort(np.abs(roots), kind="stable")
    for i in order:
        if done[i]:
            continue
        r = roots[i]
        done[i] = True
        if abs(r.imag) > 1e-9 * max(1.0, abs(r)):
            # its conjugate: the nearest remaining root to conj(r)
            rest = np.flatnonzero(~done)
            j = rest[np.argmin(np.abs(roots[rest] - np.conj(r)))]
            done[j] = True
            b, c = -2.0 * r.real, abs(r) ** 2  # s² + 2 zeta wn s + wn² (Eq. 5.8)
            sign = "+" if b >= 0 else "-"
            out.append(f"(s² {sign} {_sig(abs(b), digits)} s + {_sig(c, digits)})")
        elif r.real == 0 or abs(r.real) <= _ORIGIN_RTOL * max(1.0, float(np.max(np.abs(roots)))):
            out.append("s")
        else:
            a = -r.real
            sign = "+" if a >= 0 else "-"
            out.append(f"(s {sign} {_sig(abs(a), digits)})")
    return out


@dataclass(frozen=True, eq=False)
class TransferFunction:
    """y(s) / eta(s) = c (sI - A)^-1 b of one input and one state of a plant.

    Attributes
    ----------
    num : ndarray
        Numerator coefficients, highest power of s first, leading zeros removed
        [output unit per input unit, times s^k].
    den : ndarray
        Denominator, highest power first, monic (den[0] = 1): the characteristic
        polynomial of A (Eq. 5.53 / 5.92).
    poles : ndarray, complex
        Roots of ``den`` [1/s]: the eigenvalues of A.
    zeros : ndarray, complex
        Roots of ``num`` [1/s] (the transmission zeros of this input-output pair).
    gain : float
        High-frequency gain K = num[0]: the transfer function is
        K prod(s - z_i) / prod(s - p_i).
    dc_gain : float
        Steady-state gain G(0) = num[-1] / den[-1] [output unit per input unit];
        ``inf`` (signed) when the plant has a pole at the origin and the numerator
        does not vanish there, ``nan`` when both vanish (see ``note``).
    note : str
        Why ``dc_gain`` is not the steady state of a step response, or ''.
    input, output : str
        Input name (e.g. 'delta_e') and output state name (e.g. 'q').
    input_unit, output_unit : str
        Their units, e.g. 'rad' and 'rad/s'.
    """

    num: np.ndarray
    den: np.ndarray
    poles: np.ndarray
    zeros: np.ndarray
    gain: float
    dc_gain: float
    note: str
    input: str
    output: str
    input_unit: str = ""
    output_unit: str = ""

    def plot(self, ax=None, **kwargs):
        """The pole-zero map (:func:`flightdyn.plotting.plot_pole_zero`); returns the
        :class:`~flightdyn.plotting.PoleZeroPlot` (``.update(tf)``)."""
        from .plotting import plot_pole_zero

        return plot_pole_zero(self, ax=ax, **kwargs)

    def __call__(self, s) -> np.ndarray:
        """G(s) at complex frequencies s [1/s]."""
        s = np.asarray(s, dtype=complex)
        return np.polyval(self.num, s) / np.polyval(self.den, s)

    def short_form(self, digits: int = 4) -> str:
        """Factored text, e.g. ``q/delta_e = -0.5744 (s + 0.0112)(s + 0.4880) / (...)``.

        Real roots r give (s - r), a root at the origin s, a complex pair
        (s² + 2 zeta wn s + wn²) with the coefficients printed, all with ``digits``
        significant digits (fixed-point, so the text is stable for nbval).
        """
        k = _sig(self.gain, digits)
        num = "".join(_factors(self.zeros, digits))
        den = "".join(_factors(self.poles, digits))
        top = f"{k} {num}" if num else k
        return f"{self.output}/{self.input} = {top} / {den}"

    def __repr__(self) -> str:
        return f"TransferFunction({self.short_form()})"


def transfer_function(plant: StateSpace, input: str, output: str) -> TransferFunction:
    """Transfer function from one input to one state of a plant (Eq. 5.30 in s).

    G(s) = c (sI - A)^-1 b with b the column of B of ``input`` and c the unit row
    of the state ``output``, from ``scipy.signal.ss2tf``.

    Parameters
    ----------
    plant : StateSpace
        e.g. ``fd.longitudinal(fc)`` (inputs delta_e [rad], delta_T) or
        ``fd.lateral(fc).scaled()`` (outputs beta, p, phi, r); a closed loop from
        :func:`feedback`.
    input : str
        An input of the plant, e.g. 'delta_e', 'delta_T', 'delta_r', 'delta_a'.
    output : str
        A state of the plant, e.g. 'q', 'theta', 'u', 'alpha' (scaled plant), 'r'.

    Returns
    -------
    TransferFunction
        In the plant's units: q/delta_e [(rad/s)/rad], u/delta_e [(ft/s)/rad] on the
        dimensional plant, (u/u0)/delta_e [1/rad] on the scaled one.

    Raises
    ------
    InputError
        A plant without inputs, or an input or output name the plant does not have
        (the message lists the valid ones).
    """
    sys = _plant(plant)
    j = _input(sys, input)
    _, c, unit = _output(sys, output)
    C = c[None, :]
    import scipy.signal  # deferred: `import flightdyn` stays light

    num, den = scipy.signal.ss2tf(sys.A, sys.B, C, np.zeros((1, sys.B.shape[1])), input=j)
    num, den = np.asarray(num[0], dtype=float), np.asarray(den, dtype=float)
    den = den / den[0]  # monic: det(sI - A)
    # ss2tf forms num = det(sI - A + b c) - det(sI - A): a coefficient within rounding
    # of the two it is the difference of is zero (q/delta_e has an exact zero at s = 0)
    size = np.abs(np.poly(sys.A - np.outer(sys.B[:, j], C[0]))) + np.abs(den)
    num = np.where(np.abs(num) <= _ROUND * size, 0.0, num)
    nonzero = np.flatnonzero(num)
    num = num[nonzero[0]:] if nonzero.size else np.zeros(1)
    poles = np.roots(den).astype(complex)
    zeros = np.roots(num).astype(complex) if num.size > 1 else np.zeros(0, dtype=complex)
    dc, note = _dc_gain(num, den, poles)
    iunit = sys.input_units[j] if j < len(sys.input_units) else ""
    return TransferFunction(readonly(num), readonly(den), readonly(poles), readonly(zeros),
                            float(num[0]), dc, note, input, output, iunit, unit)


def _dc_gain(num, den, poles) -> tuple[float, str]:
    n0, d0 = float(num[-1]), float(den[-1])
    tiny = _ORIGIN_RTOL * max(1.0, float(np.max(np.abs(poles)))) if poles.size else 0.0
    at_origin = poles.size and float(np.min(np.abs(poles))) <= tiny
    if at_origin or d0 == 0.0:
        if n0 == 0.0:
            return math.nan, ("the plant has a pole at the origin that a zero there cancels: "
                              "the steady-state gain is the limit of G(s) as s -> 0")
        return math.copysign(math.inf, n0 * (d0 if d0 != 0 else 1.0)), (
            "the plant has a pole at the origin (a free integrator): a step input makes "
            "this output grow without bound")
    dc = n0 / d0  # G(0) = c (-A)^-1 b
    if np.any(poles.real > 0):
        return dc, ("the plant is unstable: G(0) is formal, a step response does not "
                    "settle there")
    return dc, ""


# -- frequency response -----------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """G(j omega) of a transfer function on a frequency grid.

    Attributes
    ----------
    w : ndarray (N,)
        Frequencies omega [rad/s].
    response : ndarray (N,), complex
        G(j omega) [output unit per input unit].
    magnitude_db : ndarray (N,)
        20 log10 |G(j omega)| [dB] (-inf where G = 0).
    phase_deg : ndarray (N,)
        arg G(j omega) [deg], unwrapped along w (no jumps of 360 deg), starting in
        (-180, 180] at w[0].
    input, output : str
    """

    w: np.ndarray
    response: np.ndarray
    magnitude_db: np.ndarray
    phase_deg: np.ndarray
    input: str = ""
    output: str = ""

    def plot(self, ax=None, **kwargs):
        """The Bode plot (:func:`flightdyn.plotting.plot_bode`; ``ax``: the pair of
        magnitude and phase axes); returns the :class:`~flightdyn.plotting.BodePlot`
        (``.update(response)``)."""
        from .plotting import plot_bode

        return plot_bode(self, axes=ax, **kwargs)


def frequency_response(tf: TransferFunction, w) -> FrequencyResponse:
    """Magnitude [dB] and unwrapped phase [deg] of G(j omega) (``scipy.signal.freqs``).

    Parameters
    ----------
    tf : TransferFunction
        From :func:`transfer_function`.
    w : array_like (N,)
        Strictly increasing frequencies [rad/s], > 0 (``np.logspace(-3, 1, 400)``).

    Returns
    -------
    FrequencyResponse
    """
    if not isinstance(tf, TransferFunction):
        raise InputError(f"tf: expected a TransferFunction (fd.transfer_function), got "
                         f"{type(tf).__name__}")
    w = array(w, "w", ndim=1)
    if w.size == 0 or np.any(w <= 0):
        raise InputError("w: expected a non-empty array of positive frequencies [rad/s]")
    if w.size > 1 and np.any(np.diff(w) <= 0):
        raise InputError("w: frequencies must be strictly increasing")
    import scipy.signal  # deferred: `import flightdyn` stays light

    _, h = scipy.signal.freqs(tf.num, tf.den, worN=w)
    with np.errstate(divide="ignore"):
        mag = 20.0 * np.log10(np.abs(h))  # [dB]
    phase = np.degrees(np.unwrap(np.angle(h)))
    return FrequencyResponse(readonly(w), readonly(h), readonly(mag), readonly(phase),
                             tf.input, tf.output)


# -- input responses ------------------------------------------------------------------------

def _input_response(plant, input, t, signal, x0) -> Response:
    """forced_response of ``plant`` to ``signal()`` on ``input`` (checked first)."""
    sys = _plant(plant)
    _input(sys, input)
    return forced_response(sys, t, {input: signal()}, x0=x0)


def step_response(plant: StateSpace, input: str, t, *, amplitude: float = 1.0,
                  t0: float = 0.0, x0=None) -> Response:
    """Response to a step of one input: ``amplitude`` from t0 on (``fd.step_input``).

    Parameters
    ----------
    plant : StateSpace
    input : str
        e.g. 'delta_e' (trailing edge down positive [rad]), 'delta_r', 'delta_a'.
    t : array_like (N,)
        Strictly increasing times [s].
    amplitude : float
        Deflection [rad] (or the input's unit, ``plant.input_units``). This and the
        following are keyword-only: ``fd.pulse_input(t, width, amplitude)`` takes the
        width first, so a positional call here could swap them silently.
    t0 : float
        Start of the step [s].
    x0 : array_like (n,), optional
        Initial state (trim, zeros, if omitted).

    Returns
    -------
    Response
        Exact at the grid points (zero-order hold, :func:`flightdyn.forced_response`).
    """
    return _input_response(plant, input, t, lambda: step_input(t, amplitude, t0), x0)


def pulse_response(plant: StateSpace, input: str, t, *, amplitude: float = 1.0,
                   width: float = 1.0, t0: float = 0.0, x0=None) -> Response:
    """Response to a rectangular pulse of one input: ``amplitude`` on [t0, t0 + width).

    Parameters as :func:`step_response`; ``width`` [s] > 0 (``fd.pulse_input``).
    """
    return _input_response(plant, input, t, lambda: pulse_input(t, width, amplitude, t0), x0)


def doublet_response(plant: StateSpace, input: str, t, *, amplitude: float = 1.0,
                     width: float = 1.0, t0: float = 0.0, x0=None) -> Response:
    """Response to a doublet: +amplitude on [t0, t0 + width), -amplitude for the next width.

    Parameters as :func:`step_response`; ``width`` [s] > 0 (``fd.doublet_input``).
    """
    return _input_response(plant, input, t, lambda: doublet_input(t, width, amplitude, t0), x0)


# -- feedback ----------------------------------------------------------------------------

def _washout(washout) -> float | None:
    if washout is None:
        return None
    tau = number(washout, "washout")
    if tau <= 0:
        raise InputError(f"washout: the filter time constant tau must be positive [s], "
                         f"got {washout!r}")
    return tau


def _loop_matrices(sys: StateSpace, j: int, c: np.ndarray, tau):
    """A(K) = A0 + K dA of the closed loop u_j = -K (c x - x_w) (affine in K)."""
    n = sys.n
    b = sys.B[:, j]
    if tau is None:
        return sys.A.copy(), -np.outer(b, c)  # A - K b c
    a = 1.0 / tau
    A0 = np.zeros((n + 1, n + 1))
    A0[:n, :n] = sys.A
    A0[n, :n] = a * c  # x_w' = (y - x_w) / tau: x_w = y / (tau s + 1)
    A0[n, n] = -a
    dA = np.zeros((n + 1, n + 1))
    dA[:n, :n] = -np.outer(b, c)  # u = -K (y - x_w) = -K [tau s / (tau s + 1)] y
    dA[:n, n] = b
    return A0, dA


def feedback(plant: StateSpace, output: str = "r", input: str = "delta_r",
             gain: float = 0.0, washout: float | None = None) -> StateSpace:
    """The closed loop u = -K y, optionally through a washout filter s/(s + 1/tau).

    Without washout: A_cl = A - K b c. With a washout of time constant tau [s] the
    filter adds one state x_w = y/(tau s + 1) (a low-passed copy of y, named
    ``'washout'``, in the unit of y) and u = -K (y - x_w) = -K [tau s/(tau s + 1)] y:

        x'   = (A - K b c) x + K b x_w
        x_w' = (c x - x_w) / tau

    A steady y (a steady turn's yaw rate) then gets no control: the washout keeps
    the yaw damper from fighting the pilot in a turn.

    Parameters
    ----------
    plant : StateSpace
        e.g. ``fd.lateral(fc)`` (gain units are the plant's: rad of rudder per rad/s
        of yaw rate, i.e. [s], for output 'r').
    output : str
        The state fed back, e.g. 'r' (yaw rate [rad/s]).
    input : str
        The input it drives, e.g. 'delta_r'.
    gain : float
        K [input unit per output unit]. With N_delta_r < 0 (the notes' sign
        convention) a yaw damper has K < 0.
    washout : float or None
        Washout time constant tau [s] > 0, or None for no filter.

    Returns
    -------
    StateSpace
        Same states (plus 'washout'), same inputs (an input now adds to the feedback
        signal: the pilot's command), same ``axis`` and ``u0`` without washout;
        with washout ``axis`` is 'generic' (the aircraft naming rules of
        :func:`flightdyn.modes` are for the 4-state plants: name the closed-loop
        modes with :func:`closed_loop_modes`). K = 0 without washout is the plant.
    """
    sys = _plant(plant)
    j = _input(sys, input)
    k, c, unit = _output(sys, output)
    K = number(gain, "gain")
    tau = _washout(washout)
    A0, dA = _loop_matrices(sys, j, c, tau)
    A = A0 + K * dA
    if tau is None:
        return StateSpace(A, sys.B, sys.states, sys.state_units, sys.inputs, sys.input_units,
                          sys.axis, sys.u0, sys.exact, sys.scale)
    B = np.vstack([sys.B, np.zeros((1, sys.B.shape[1]))])
    scale = np.append(sys.scale, sys.scale[k] * c[k])
    return StateSpace(A, B, sys.states + (WASHOUT,), sys.state_units + (unit,),
                      sys.inputs, sys.input_units, "generic", sys.u0, sys.exact, scale)


# -- the locus over the gain ---------------------------------------------------------------

def _named_open_loop(sys: StateSpace, A0: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Roots of the K = 0 loop, named by fd.modes of the plant (+ 'washout')."""
    roots, names = mode_roots(modes(sys))
    roots, names = list(roots), list(names)
    if A0.shape[0] > sys.n:
        roots.append(complex(A0[-1, -1]))  # -1/tau
        names.append(WASHOUT)
    return np.array(roots, dtype=complex), names


def _loop(plant, output, input, washout):
    sys = _plant(plant)
    j = _input(sys, input)
    _, c, _ = _output(sys, output)
    tau = _washout(washout)
    A0, dA = _loop_matrices(sys, j, c, tau)
    return sys, A0, dA


def _locus_arrays(sys, A0, dA, g):
    """Closed loops, tracked roots, pair flags, names, and the gain nearest K = 0."""
    A = A0 + g[:, None, None] * dA  # the closed loop is affine in K

    def roots(K):
        return np.linalg.eigvals(A0 + np.asarray(K)[:, None, None] * dA)

    first_roots, first_names = _named_open_loop(sys, A0)
    # named at the open loop, K = 0, in the order of its roots, and tracked outward
    # (through extra gains if 0 is not among them): the rule of flightdyn.loci
    lam, names, pivot = track_anchored(roots, g, 0.0, first_roots, first_names)
    osc, _ = classify_roots(lam)  # the package's one test of "complex"
    return A, lam, osc, names, pivot


def gain_locus(plant: StateSpace, gains, output: str = "r", input: str = "delta_r",
               washout: float | None = None) -> Locus:
    """Roots of the closed loop of :func:`feedback` over a sweep of the gain K.

    Each column follows one root continuously;
    the roots are named at K = 0 (the open loop, whether or not 0 is one of ``gains``)
    by :func:`flightdyn.modes` of the plant (the washout's root -1/tau is 'washout')
    and every name is carried outward along its branch by the naming rule of
    :mod:`flightdyn.loci` (:func:`flightdyn.loci.track_anchored`, the engine of the
    coefficient sweeps): a pair that forms from two real roots of different modes
    is 'roll-spiral' (roll and spiral), 'third oscillatory' (two longitudinal modes)
    or takes both names, e.g. 'roll-washout'; a pair that splits keeps its name.

    Parameters
    ----------
    plant : StateSpace
    gains : array_like (N,)
        Gains K in sweep order [input unit per output unit], e.g.
        ``np.linspace(0, -3, 301)`` for a yaw damper.
    output, input, washout
        As for :func:`feedback`.

    Returns
    -------
    Locus
        ``parameter`` 'gain', ``values`` the gains, ``eigenvalues`` (N, n) [1/s] (n = 5
        with a washout), ``mode_names``, ``oscillatory``; ``method`` 'affine' (A(K) =
        A0 + K dA).
    """
    sys, A0, dA = _loop(plant, output, input, washout)
    g = sweep_values(gains, "gains")
    _, lam, osc, names, _ = _locus_arrays(sys, A0, dA, g)
    return Locus(parameter="gain", values=readonly(g), eigenvalues=readonly(lam),
                 mode_names=readonly(names), branch_names=readonly(names[0]),
                 oscillatory=readonly(osc), axis=sys.axis, exact=sys.exact,
                 label=f"{output} -> {input}" + ("" if washout is None else
                                                  f", washout tau = {float(washout):g} s"),
                 method="affine")


def gain_critical_values(plant: StateSpace, bounds, output: str = "r",
                         input: str = "delta_r", washout: float | None = None,
                         n: int = 401) -> list[CriticalValue]:
    """Gains where a closed-loop mode is critically damped or neutrally stable.

    The counterpart of :func:`flightdyn.critical_values` for the gain K of
    :func:`feedback`: the gains between ``bounds`` are sampled at ``n`` points and the
    roots tracked (:func:`gain_locus`); the events are found and refined by
    :func:`flightdyn.loci.critical_events`, the engine of the coefficient sweeps:
    ``brentq`` to 1e-10 on the discriminant of the characteristic polynomial
    (critical damping), det A (a real root crossing zero) or the Hurwitz determinant
    (a pair crossing the imaginary axis); an interval with more than one event is
    subdivided, and an event that cannot be isolated is returned with
    ``resolved=False`` and its bracket.

    Parameters
    ----------
    plant : StateSpace
    bounds : (float, float)
        (start, stop) gains; start > stop sweeps downward (``(0, -3)``).
    output, input, washout
        As for :func:`feedback`.
    n : int
        Samples (>= 3).

    Returns
    -------
    list of CriticalValue
        In sweep order; ``value`` is the gain.
    """
    sys, A0, dA = _loop(plant, output, input, washout)
    g = sweep_samples(bounds, n)
    _, lam, _, names, pivot = _locus_arrays(sys, A0, dA, g)

    def roots(K):
        return np.linalg.eigvals(A0 + K[:, None, None] * dA)  # the loop is affine in K

    return critical_events(roots, g, lam, names, anchor=pivot)


def closed_loop_modes(plant: StateSpace, gain: float, output: str = "r",
                      input: str = "delta_r", washout: float | None = None,
                      n: int = 201) -> tuple[Mode, ...]:
    """Modes of the closed loop of :func:`feedback`, named along the gain locus.

    The roots are followed from K = 0 (named by :func:`flightdyn.modes` of the plant,
    the washout root 'washout') to ``gain`` over ``n`` gains, so a Dutch roll stays the
    Dutch roll however much the damper changes it.

    Returns
    -------
    tuple of Mode
        One per pair or real root, in the order of the open-loop modes (a pair formed
        from two modes at the place of the first of them, e.g. 'roll-washout' where
        'roll' was).
    """
    sys, A0, dA = _loop(plant, output, input, washout)
    K = number(gain, "gain")
    g = np.linspace(0.0, K, max(int(n), 2))
    A, lam, osc, names, _ = _locus_arrays(sys, A0, dA, g)
    evals, vecs = np.linalg.eig(A[-1])
    out = []
    done = set()
    for c in range(lam.shape[1]):
        if c in done:
            continue  # the conjugate of a pair already listed
        r = lam[-1, c]
        if osc[-1, c]:
            # a pair is listed at its first column, with its root of Im > 0 (which of the
            # two columns holds it is a tie where the pair formed from two real roots)
            rest = [d for d in range(c + 1, lam.shape[1]) if osc[-1, d] and d not in done]
            d = min(rest, key=lambda e: abs(lam[-1, e] - np.conj(r)))
            done.add(d)
            r = r if r.imag > 0 else lam[-1, d]
        i = int(np.argmin(np.abs(evals - r)))
        v = vecs[:, i] if osc[-1, c] else vecs[:, i].real
        lam_c = r if osc[-1, c] else complex(r.real, 0.0)
        out.append(mode_from_eigenvalue(lam_c, v, str(names[-1, c])))
    return tuple(out)


def gain_for_damping(plant: StateSpace, bounds, mode: str = "dutch roll",
                     zeta_min: float = 0.0, zeta_wn_min: float = 0.0, output: str = "r",
                     input: str = "delta_r", washout: float | None = None,
                     n: int = 401) -> float:
    """The first gain, from ``bounds[0]`` towards ``bounds[1]``, where a mode has
    zeta >= zeta_min and zeta wn >= zeta_wn_min (both at once).

    Parameters
    ----------
    plant : StateSpace
    bounds : (float, float)
        (start, stop) gains, e.g. (0, -3).
    mode : str
        A branch name of :func:`gain_locus`, e.g. 'dutch roll'.
    zeta_min : float
        Smallest damping ratio [-] (MIL-F-8785C Level 1 Dutch roll: 0.08).
    zeta_wn_min : float
        Smallest zeta wn = -Re(lambda) [1/s] (Level 1 Dutch roll: 0.15).
    output, input, washout, n
        As for :func:`gain_critical_values`.

    Returns
    -------
    float
        The gain [input unit per output unit], refined with ``brentq`` to 1e-10.

    Raises
    ------
    InputError
        If no gain in the range meets both, or the mode is not a branch.
    """
    sys, A0, dA = _loop(plant, output, input, washout)
    zmin, smin = number(zeta_min, "zeta_min"), number(zeta_wn_min, "zeta_wn_min")
    g = sweep_samples(bounds, max(int(n), 3))
    _, lam, osc, names, _ = _locus_arrays(sys, A0, dA, g)
    cols = [c for c in range(lam.shape[1]) if names[0, c] == mode and lam[0, c].imag >= 0]
    if not cols:
        raise InputError(f"mode: {mode!r} is not a branch of this loop; branches are "
                         f"{sorted(set(names[0]))}")
    c = cols[0]

    def margin(i_or_lam):
        lam_c = i_or_lam
        wn = abs(lam_c)
        zeta = -lam_c.real / wn if wn > 0 else 1.0
        return min(zeta - zmin, -lam_c.real - smin)

    m = np.array([margin(lam[i, c]) if osc[i, c] else 1.0 for i in range(len(g))])
    ok = np.flatnonzero(m >= 0)
    if not ok.size:
        best = float(np.max(m))
        raise InputError(f"bounds: no gain in {bounds!r} gives the {mode} zeta >= {zmin} and "
                         f"zeta wn >= {smin} (best margin {best:.4f})")
    i = int(ok[0])
    if i == 0:
        return float(g[0])
    prev = lam[i - 1, c]

    def f(K):
        r = np.linalg.eigvals(A0 + K * dA)
        near = r[np.argmin(np.abs(r - prev))]
        near = near.conjugate() if near.imag < 0 else near
        return margin(complex(near))

    K = refine_root(f, g[i - 1], g[i])
    return float(g[i]) if K is None else float(K)  # None: the sampled gain that meets both


def closed_loop_levels(plant: StateSpace, gain: float, category: str = "B",
                       output: str = "r", input: str = "delta_r",
                       washout: float | None = None, aircraft_class: str = "III", *,
                       modes=None) -> dict:
    """MIL-F-8785C Levels of the lateral modes of a closed loop (:func:`feedback`).

    The modes of :func:`closed_loop_modes` rated with :func:`flightdyn.rate_mode`:
    Dutch roll zeta, zeta wn = -Re(lambda) [1/s], wn [rad/s] and |phi/beta| (from its
    eigenvector, beta = v/u0, Eq. 5.100); roll tau_R = -1/lambda_R [s]; spiral time to
    double ln 2 / lambda [s] (inf for a stable spiral, Eq. 5.26).

    Parameters
    ----------
    plant : StateSpace
        A lateral plant, ``fd.lateral(fc)`` or ``fd.lateral(fc).scaled()``.
    gain, output, input, washout
        As for :func:`feedback`.
    category : {'A', 'B', 'C'}
        Flight-phase category (the 747's cruise conditions 5-10 are B).
    aircraft_class : str
    modes : sequence of Mode, optional
        This loop's :func:`closed_loop_modes` if already computed (an explorer has
        them): the roots are then not tracked along the gains again. Checked against
        the closed loop's eigenvalues (InputError if they are another loop's).

    Returns
    -------
    dict
        {mode name: {quantity: level, ..., 'mode': worst level}} for the modes named
        'dutch roll', 'roll' and 'spiral'. A coupled roll-spiral oscillation rates both
        roll and spiral by MIL-F-8785C 3.3.1.4 from the criteria file
        (``rate_mode('roll-spiral', ..., zeta_wn=-Re(lambda))``: {'zeta_wn': level,
        'mode': level}), as :func:`flightdyn.flying_qualities` does; a mode coupled with
        the washout root
        ('roll-washout', 'spiral-washout') has no criterion and is left out.
    """
    from .flying_qualities import rate_mode

    sys = _plant(plant)
    if "phi" not in sys.states:
        raise InputError("plant: closed_loop_levels needs a lateral plant (states with phi)")
    if modes is None:
        ms = closed_loop_modes(sys, gain, output, input, washout)
    else:
        ms = _modes_of_loop(modes, sys, gain, output, input, washout)
    kb, fb = state_conversion(sys.states, "beta", sys.u0)
    kp = sys.states.index("phi")
    out = {}
    for m in ms:
        lam = complex(m.eigenvalue)
        if m.name == "dutch roll" and m.oscillatory:
            v = np.asarray(m.vector)
            phi_beta = abs(v[kp]) / max(abs(fb * v[kb]), 1e-300)
            out[m.name] = rate_mode(m.name, category, aircraft_class, zeta=m.zeta,
                                    zeta_wn=-lam.real, wn=m.wn, phi_beta=phi_beta)
        elif m.name == "roll":
            tau = -1.0 / lam.real if lam.real < 0 else math.inf  # tau_R = -1/lambda_R
            out[m.name] = rate_mode(m.name, category, aircraft_class, tau=tau)
        elif m.name == "spiral":
            t2 = math.log(2.0) / lam.real if lam.real > 0 else math.inf  # Eq. (5.26)
            out[m.name] = rate_mode(m.name, category, aircraft_class, t_double=t2)
        elif m.name == "roll-spiral":
            # coupled roll-spiral oscillation: MIL-F-8785C 3.3.1.4 from the criteria file,
            # zeta_RS omega_RS = -Re(lambda) (Eq. 5.55), the rule of flying_qualities
            rated = rate_mode(m.name, category, aircraft_class, zeta_wn=-lam.real)
            for name in ("roll", "spiral"):
                out.setdefault(name, dict(rated))
    return out


def _modes_of_loop(modes, sys, gain, output, input, washout) -> tuple[Mode, ...]:
    """``modes`` if they are the closed loop's (their roots its eigenvalues), else an
    InputError naming the argument."""
    ms = items_of(modes, Mode, "modes", "Mode values (closed_loop_modes(...))")
    _, A0, dA = _loop(sys, output, input, washout)
    want = np.sort_complex(np.linalg.eigvals(A0 + number(gain, "gain") * dA))
    got = np.sort_complex(mode_roots(ms)[0])
    if got.shape != want.shape or not np.allclose(got, want, rtol=1e-8, atol=1e-12):
        raise InputError("modes: not the modes of this closed loop (give "
                         "closed_loop_modes(plant, gain, output, input, washout))")
    return ms


def gain_for_level(plant: StateSpace, bounds, mode: str = "dutch roll", level: int = 1,
                   category: str = "B", output: str = "r", input: str = "delta_r",
                   washout: float | None = None, aircraft_class: str = "III",
                   n: int = 121) -> float:
    """The first gain, from ``bounds[0]`` towards ``bounds[1]``, where a closed-loop mode
    is rated ``level`` or better by :func:`closed_loop_levels` (MIL-F-8785C).

    Unlike :func:`gain_for_damping` with fixed numbers, this applies every criterion
    of the mode as the flying-qualities data file states it (for the Dutch roll: zeta,
    zeta wn with its rise for large |phi/beta|, wn).

    Parameters
    ----------
    plant : StateSpace
        A lateral plant.
    bounds : (float, float)
        (start, stop) gains, e.g. (0, -3).
    mode : str
        'dutch roll', 'roll' or 'spiral'.
    level : int
        1, 2 or 3.
    category, output, input, washout, aircraft_class
        As for :func:`closed_loop_levels`.
    n : int
        Samples of the range before the bisection (to 1e-10) of the first step that
        reaches the level.

    Returns
    -------
    float
        The gain [input unit per output unit].

    Raises
    ------
    InputError
        If no sampled gain reaches the level.
    """
    g = sweep_samples(bounds, max(int(n), 3))

    def ok(K):
        rated = closed_loop_levels(plant, K, category, output, input, washout, aircraft_class)
        return mode in rated and rated[mode]["mode"] <= level

    passing = (i for i, K in enumerate(g) if ok(K))
    i = next(passing, None)
    if i is None:
        raise InputError(f"bounds: no gain in {bounds!r} makes the {mode} Level {level} "
                         f"(category {category})")
    if i == 0:
        return float(g[0])
    # bisection, not loci.refine_root: the answer must be on the passing side of the
    # jump (closed_loop_levels at the returned gain rates the mode ``level``)
    lo, hi = float(g[i - 1]), float(g[i])  # lo fails, hi passes
    while abs(hi - lo) > 1e-10:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


# -- the short-period approximation as a plant -----------------------------------------------

def short_period_plant(fc) -> StateSpace:
    """The short-period approximation (Eq. 5.64) with its elevator column, states (w, q).

    A is the matrix of Eq. (5.64) (from :func:`flightdyn.short_period_approximation`);
    B keeps the w and q rows of the elevator column of Eq. (5.47) with the same
    approximations (Z_wdot, Z_q neglected): (Z_de, M_de + M_wdot Z_de).

    Parameters
    ----------
    fc : FlightCondition or Derivatives

    Returns
    -------
    StateSpace
        States ('w', 'q') [ft/s, rad/s], input ('delta_e',) [rad], axis 'generic'.
    """
    d = as_derivatives(fc)
    A = short_period_approximation(d).matrix  # Eq. (5.64)
    B = np.array([[d.Z_de], [d.M_de + d.M_wdot * d.Z_de]])  # Eq. (5.47), rows w and q
    return StateSpace(A, B, ("w", "q"), ("ft/s", "rad/s"), ("delta_e",), ("rad",),
                      "generic", d.u0, False)
