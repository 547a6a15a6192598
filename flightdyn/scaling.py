"""Comparing airplanes: the scaling laws of the modes against the exact roots.

The notes' low-order results say what sets each mode's time scale:

* phugoid: omega_n = sqrt(2) g0 / u0, the speed alone (Lanchester, Eq. 5.76);
* short period: omega_n = sqrt(-M_alpha + Z_alpha M_q / u0), the pitch stiffness and
  damping (Eq. 5.67, from the constant-speed approximation 5.64);
* roll: tau = -1/L_p, the roll damping alone (Eq. 5.102 with i_x = 0), and the form
  with the product of inertia, -(1 - i_x i_z)/(L_p + i_x N_p) (Eq. 5.102);
* Dutch roll: omega_n = sqrt(N_beta) = sqrt(u0 N_v), the weathercock stiffness (the
  leading term of Eq. 5.120 when N_r/L_p and L_v N_p are small), and Eq. (5.120)
  itself (Bairstow's approximation, :func:`~flightdyn.dutch_roll_approximation`).

:func:`scaling_laws` evaluates each for one flight condition beside the exact value
from the fourth-order plants (Eqs. 5.44, 5.85); :func:`format_scaling_laws` and
:func:`format_aircraft_modes` print them for several airplanes as text tables (nbval
compares them). :func:`normalised_roots` divides each mode's exact roots by its law's
frequency: were the law exact, every root would lie on the unit circle, at the angle
of its damping ratio (Eq. 5.55). No matplotlib here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import items_of
from .aircraft import FlightCondition
from .approximations import dutch_roll_approximation, roll_approximation
from .atmosphere import G0
from .derivatives import dimensional_derivatives
from .errors import InputError
from .modal import Mode, modes
from .statespace import lateral, longitudinal

__all__ = ["ScalingLaw", "NormalisedRoots", "SCALED_MODES", "scaling_laws",
           "normalised_roots", "format_scaling_laws", "format_aircraft_modes",
           "format_airplanes", "format_normalised_roots"]

#: The modes with a scaling law, in table order.
SCALED_MODES = ("phugoid", "short period", "roll", "dutch roll")


@dataclass(frozen=True, eq=False)
class ScalingLaw:
    """One scaling law evaluated at one flight condition, beside the exact value.

    Attributes
    ----------
    mode : str
        'phugoid', 'short period', 'roll' or 'dutch roll'.
    quantity : str
        'wn' (natural frequency [rad/s]) or 'tau' (time constant [s]).
    law : str
        The formula, plain text, e.g. 'sqrt(2) g0/u0'.
    equation : str
        The notes' equation, e.g. '5.76'.
    approx : float or None
        The law's value [rad/s] or [s]; None where it is undefined (a negative
        stiffness under the root).
    exact : float or None
        The same quantity of the exact mode [rad/s] or [s]; None where the exact mode
        is not of that character (a phugoid split into two real roots, a roll root
        coupled with the spiral).
    note : str
        Why a value is None ('' otherwise).
    """

    mode: str
    quantity: str
    law: str
    equation: str
    approx: float | None
    exact: float | None
    note: str = ""

    @property
    def error(self) -> float | None:
        """(approx - exact) / exact [percent], or None."""
        if self.approx is None or self.exact is None or self.exact == 0:
            return None
        return 100.0 * (self.approx - self.exact) / self.exact

    @property
    def unit(self) -> str:
        return "s" if self.quantity == "tau" else "rad/s"


@dataclass(frozen=True, eq=False)
class NormalisedRoots:
    """The exact roots of one mode divided by its scaling law's frequency.

    Attributes
    ----------
    mode : str
    reference : float
        The law's frequency omega_ref [rad/s]: sqrt(2) g0/u0 (phugoid), the
        Eq. (5.67) omega_n (short period), -L_p = 1/tau (roll), sqrt(u0 N_v)
        (Dutch roll).
    law : str
        The formula of ``reference``.
    roots : ndarray of complex
        lambda / omega_ref [-], both members of a pair (read-only).
    """

    mode: str
    reference: float
    law: str
    roots: np.ndarray


def _check_fc(fc) -> None:
    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")


def _sqrt_or_none(x: float) -> float | None:
    return math.sqrt(x) if x > 0 else None


def _group(ms, name) -> list[Mode]:
    return [m for m in ms if m.name == name]


def _exact_wn(ms, name) -> tuple[float | None, str]:
    group = _group(ms, name)
    if group and all(m.oscillatory for m in group):
        return group[0].wn, ""
    if group:
        return None, f"the exact {name} is {len(group)} real roots, not an oscillatory pair"
    return None, f"the exact plant has no {name} mode"


def _exact_tau(ms) -> tuple[float | None, str]:
    group = _group(ms, "roll")
    if len(group) == 1 and not group[0].oscillatory and group[0].eigenvalue.real < 0:
        return -1.0 / group[0].eigenvalue.real, ""  # tau = -1/lambda (Eq. 5.18)
    return None, "the exact plant has no stable real roll root (roll-spiral coupling?)"


def _laws(fc):
    """(mode, quantity, law, equation, approx, reference frequency) of each law."""
    d = dimensional_derivatives(fc)
    wn_ph = math.sqrt(2.0) * G0 / fc.u0  # Eq. (5.76)
    wn_sp = _sqrt_or_none(d.Z_w * d.M_q - d.M_alpha)  # Eq. (5.67): -M_alpha + Z_alpha M_q/u0
    tau_r = -1.0 / d.L_p if d.L_p < 0 else None  # Eq. (5.102) with i_x = 0: lambda = L_p
    lam = roll_approximation(fc).eigenvalue.real  # Eq. (5.102)
    tau_rc = -1.0 / lam if lam < 0 else None
    wn_dr = _sqrt_or_none(d.u0 * d.N_v)  # leading term of Eq. (5.120): N_beta = u0 N_v
    bairstow = dutch_roll_approximation(fc)  # Eqs. (5.119)-(5.120)
    wn_b = _sqrt_or_none(bairstow.polynomial[2])  # omega_n^2 of Eq. (5.120)
    return (
        ("phugoid", "wn", "sqrt(2) g0/u0", "5.76", wn_ph),
        ("short period", "wn", "sqrt(-M_alpha + Z_alpha M_q/u0)", "5.67", wn_sp),
        ("roll", "tau", "-1/L_p", "5.102, i_x = 0", tau_r),
        ("roll", "tau", "-(1 - i_x i_z)/(L_p + i_x N_p)", "5.102", tau_rc),
        ("dutch roll", "wn", "sqrt(N_beta) = sqrt(u0 N_v)", "5.120, lead", wn_dr),
        ("dutch roll", "wn", "Bairstow", "5.120", wn_b),
    )


def scaling_laws(fc: FlightCondition) -> tuple[ScalingLaw, ...]:
    """Every scaling law of this module at ``fc``, beside the exact value.

    Parameters
    ----------
    fc : FlightCondition

    Returns
    -------
    tuple of ScalingLaw
        Phugoid omega_n (Eq. 5.76), short-period omega_n (Eq. 5.67), roll tau (Eq.
        5.102 without and with the product of inertia), Dutch-roll omega_n (the
        leading term of Eq. 5.120, and Eq. 5.120), in that order. Exact values from
        the modes of the exact plants ``fd.longitudinal(fc)``, ``fd.lateral(fc)``.

    Raises
    ------
    InputError
        If ``fc`` is not a FlightCondition.
    """
    _check_fc(fc)
    lon, lat = modes(longitudinal(fc)), modes(lateral(fc))
    out = []
    for mode, quantity, law, eq, approx in _laws(fc):
        if quantity == "tau":
            exact, note = _exact_tau(lat)
        else:
            exact, note = _exact_wn(lon if mode in ("phugoid", "short period") else lat, mode)
        if approx is None:
            note = (note + "; " if note else "") + "the law's radicand or L_p has the wrong sign"
        out.append(ScalingLaw(mode, quantity, law, eq, approx, exact, note))
    return tuple(out)


def normalised_roots(fc: FlightCondition) -> tuple[NormalisedRoots, ...]:
    """Each mode's exact roots divided by its law's frequency omega_ref.

    omega_ref is the first law of each mode in :func:`scaling_laws`: sqrt(2) g0/u0
    (Eq. 5.76), the short-period omega_n of Eq. (5.67), 1/tau = -L_p (Eq. 5.102 with
    i_x = 0), sqrt(u0 N_v) (leading term of Eq. 5.120). lambda/omega_ref is then
    dimensionless: on the unit circle where the law is exact, at the angle
    arccos(zeta) from the negative real axis (Eq. 5.55). A mode whose law is
    undefined at ``fc`` (see :class:`ScalingLaw`) or that the plant lacks is left out.

    Returns
    -------
    tuple of NormalisedRoots
        In :data:`SCALED_MODES` order.
    """
    _check_fc(fc)
    all_modes = modes(longitudinal(fc)) + modes(lateral(fc))
    refs = {}
    for mode, quantity, law, _, approx in _laws(fc):
        if mode not in refs and approx is not None:
            refs[mode] = (1.0 / approx if quantity == "tau" else approx, law)
    out = []
    for mode in SCALED_MODES:
        group = _group(all_modes, mode)
        if mode not in refs or not group:
            continue
        wref, law = refs[mode]
        roots = np.array([r for m in group for r in m.roots], dtype=complex) / wref
        roots.setflags(write=False)
        out.append(NormalisedRoots(mode, wref, law, roots))
    return tuple(out)


def _f(x, spec) -> str:
    return "-" if x is None else format(x, spec)


def _grid(header, rows, left) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.ljust(widths[i]) if i in left else c.rjust(widths[i])
                         for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def _conditions(conditions) -> tuple:
    return items_of(conditions, FlightCondition, "conditions", "FlightCondition values",
                    nonempty=True)


def format_scaling_laws(conditions, modes_shown=SCALED_MODES) -> str:
    """The scaling laws of several conditions (airplanes) as one text table.

    One row per law per condition: airplane, condition, mode, quantity, law, equation,
    the law's value, the exact value, the error [percent]; notes on values that do
    not apply follow the table.

    Parameters
    ----------
    conditions : iterable of FlightCondition
    modes_shown : sequence of str
        Which modes' laws (default all, :data:`SCALED_MODES`).
    """
    conditions = _conditions(conditions)
    shown = items_of(modes_shown, str, "modes_shown", "mode names", nonempty=True)
    for m in shown:
        if m not in SCALED_MODES:
            raise InputError(f"modes_shown: {m!r} has no scaling law; expected some of "
                             f"{', '.join(SCALED_MODES)}")
    header = ("airplane", "cond.", "mode", "law", "eq.", "law value", "exact", "unit",
              "error %")
    rows, notes = [], []
    for fc in conditions:
        for s in scaling_laws(fc):
            if s.mode not in shown:
                continue
            rows.append((fc.aircraft, fc.number, s.mode, s.law, s.equation,
                         _f(s.approx, ".4f"), _f(s.exact, ".4f"), s.unit,
                         _f(s.error, "+.1f")))
            if s.note:
                notes.append(f"note: {fc.aircraft} {fc.number}, {s.mode} ({s.law}): {s.note}")
    return "\n".join([_grid(header, rows, left={0, 1, 2, 3, 4, 7}), *dict.fromkeys(notes)])


def format_aircraft_modes(conditions) -> str:
    """The modes of both axes of several conditions (airplanes) as one text table.

    One row per mode: airplane, condition, MIL-F-8785C class, u0 [ft/s], mode,
    eigenvalue [1/s], omega_n [rad/s], zeta, period T [s], time to half or double
    amplitude [s] (as :func:`~flightdyn.format_mode_table`; '-' where it does not
    apply). Exact plants, Eqs. (5.44) and (5.85).
    """
    from .report import mode_rows

    conditions = _conditions(conditions)
    header = ("airplane", "cond.", "class", "u0 [ft/s]", "mode", "eigenvalue [1/s]",
              "wn [rad/s]", "zeta", "T [s]", "t_half [s]", "t_double [s]")
    rows = []
    for fc in conditions:
        for r in mode_rows(modes(longitudinal(fc)) + modes(lateral(fc))):
            rows.append((fc.aircraft, fc.number, fc.aircraft_class or "-", f"{fc.u0:.1f}",
                         *r[:7]))
    return _grid(header, rows, left={0, 1, 2, 4})


def format_airplanes(conditions) -> str:
    """Size, weight and speed of several conditions (airplanes), one row each.

    Columns: airplane, condition, MIL-F-8785C class and category, altitude h [ft],
    Mach M, u0 [ft/s], density rho [slug/ft^3], dynamic pressure Q [lbf/ft^2], weight
    W [lbf], span b [ft], mean chord cbar [ft], and the two
    aerodynamic time units of the notes' dimensionless rates, cbar/(2 u0) [s]
    (q cbar/(2 u0), alphadot cbar/(2 u0)) and b/(2 u0) [s] (p b/(2 u0), r b/(2 u0)).
    """
    conditions = _conditions(conditions)
    header = ("airplane", "cond.", "class", "cat.", "h [ft]", "M", "u0 [ft/s]",
              "rho [slug/ft^3]", "Q [lbf/ft^2]", "W [lbf]", "b [ft]", "cbar [ft]",
              "cbar/(2u0) [s]", "b/(2u0) [s]")
    rows = [(fc.aircraft, fc.number, fc.aircraft_class or "-", fc.category or "-",
             f"{fc.altitude:,.0f}", f"{fc.mach:.3f}", f"{fc.u0:.1f}", f"{fc.rho:.6f}",
             f"{fc.Q:.1f}", f"{fc.W:,.0f}",
             f"{fc.b:.1f}", f"{fc.cbar:.2f}", f"{fc.cbar / (2 * fc.u0):.4f}",
             f"{fc.b / (2 * fc.u0):.4f}") for fc in conditions]
    return _grid(header, rows, left={0, 1, 2, 3})


def format_normalised_roots(conditions) -> str:
    """The normalised roots of :func:`normalised_roots` of several conditions as text.

    One row per mode (per real root where a mode is two real roots): airplane,
    condition, mode, omega_ref [rad/s], lambda/omega_ref [-] (upper member of a pair),
    its modulus |lambda|/omega_ref [-] (1 where the law is exact) and the damping ratio
    zeta = -Re/|.| of a pair ('-' for a real root, Eq. 5.55).
    """
    conditions = _conditions(conditions)
    header = ("airplane", "cond.", "mode", "omega_ref [rad/s]", "lambda/omega_ref",
              "|lambda|/omega_ref", "zeta")
    rows = []
    for fc in conditions:
        for n in normalised_roots(fc):
            pair = [z for z in n.roots if z.imag > 0]
            for z in pair or sorted(n.roots, key=lambda z: z.real):
                text = (f"{z.real:.3f} +/- {z.imag:.3f}i" if z.imag > 0 else f"{z.real:.3f}")
                rows.append((fc.aircraft, fc.number, n.mode, f"{n.reference:.4f}", text,
                             f"{abs(z):.3f}", f"{-z.real / abs(z):.3f}" if pair else "-"))
    return _grid(header, rows, left={0, 1, 2})
