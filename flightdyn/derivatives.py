"""Dimensional stability derivatives from dimensionless coefficients.

Longitudinal derivatives follow Table 5.1 with the Mach terms of Eqs. (5.74)-(5.75)
(constant thrust); lateral/directional derivatives follow Table 5.2. Control
derivatives are per radian of deflection. The thrust derivatives X_dT, Z_dT, M_dT
are not in the tables and are zero.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from dataclasses import replace as _replace

from .aircraft import FlightCondition
from .errors import InputError

__all__ = ["Derivatives", "dimensional_derivatives", "DERIVATIVE_UNITS", "as_derivatives"]

#: Units of each dimensional derivative, as in the notes (ft, s, rad).
DERIVATIVE_UNITS = {
    "X_u": "1/s", "X_w": "1/s", "Z_u": "1/s", "Z_w": "1/s", "Z_wdot": "-", "Z_q": "ft/s",
    "M_u": "1/(ft s)", "M_w": "1/(ft s)", "M_wdot": "1/ft", "M_q": "1/s",
    "X_de": "ft/s^2/rad", "Z_de": "ft/s^2/rad", "M_de": "1/s^2/rad",
    "X_dT": "ft/s^2", "Z_dT": "ft/s^2", "M_dT": "1/s^2",
    "Y_v": "1/s", "Y_p": "ft/s", "Y_r": "ft/s",
    "L_v": "1/(ft s)", "L_p": "1/s", "L_r": "1/s",
    "N_v": "1/(ft s)", "N_p": "1/s", "N_r": "1/s",
    "Y_dr": "ft/s^2/rad", "L_dr": "1/s^2/rad", "L_da": "1/s^2/rad",
    "N_dr": "1/s^2/rad", "N_da": "1/s^2/rad",
    "i_x": "-", "i_z": "-",
}


@dataclass(frozen=True)
class Derivatives:
    """Dimensional stability derivatives of one flight condition (Tables 5.1, 5.2).

    Units are in :data:`DERIVATIVE_UNITS`: X_u, X_w, Z_u, Z_w, M_q, Y_v, L_p, L_r,
    N_p, N_r [1/s]; Z_q, Y_p, Y_r [ft/s]; M_u, M_w, L_v, N_v [1/(ft s)];
    M_wdot [1/ft]; Z_wdot, i_x, i_z [-]; force controls [ft/s^2/rad], moment
    controls [1/s^2/rad]. ``u0`` [ft/s] and ``g0`` [ft/s^2] are carried along.
    """

    u0: float
    g0: float
    theta0: float
    X_u: float
    X_w: float
    Z_u: float
    Z_w: float
    Z_wdot: float
    Z_q: float
    M_u: float
    M_w: float
    M_wdot: float
    M_q: float
    X_de: float
    Z_de: float
    M_de: float
    X_dT: float
    Z_dT: float
    M_dT: float
    Y_v: float
    Y_p: float
    Y_r: float
    L_v: float
    L_p: float
    L_r: float
    N_v: float
    N_p: float
    N_r: float
    Y_dr: float
    L_dr: float
    L_da: float
    N_dr: float
    N_da: float
    i_x: float
    i_z: float

    @property
    def M_alpha(self) -> float:
        """M_alpha = u0 M_w [1/s^2]: the pitch stiffness of the short period (Eq. 5.67)."""
        return self.u0 * self.M_w  # Eq. (5.67)

    def as_dict(self) -> dict[str, float]:
        """All derivatives by name."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def replace(self, **changes: float) -> Derivatives:
        """A copy with some derivatives changed: a what-if on the dimensional derivatives.

        Use it to see what one derivative does (``derivs.replace(M_q=-0.4381)``: the
        notes' printed value) or to put a rounded value back. Nothing else is recomputed:
        the derivatives are independent numbers here, unlike ``FlightCondition.replace``,
        which changes a coefficient and recomputes everything that follows from it.

        Parameters
        ----------
        **changes : float
            Derivative name (a field of this class, units in :data:`DERIVATIVE_UNITS`)
            and its new value.

        Returns
        -------
        Derivatives
        """
        from ._checks import number

        known = {f.name for f in fields(self)}
        for name in changes:
            if name not in known:
                raise InputError(f"replace: unknown derivative {name!r}; known: "
                                 + ", ".join(sorted(known)))
        return _replace(self, **{k: number(v, k) for k, v in changes.items()})


def dimensional_derivatives(fc: FlightCondition) -> Derivatives:
    """Dimensional stability derivatives of a flight condition.

    Parameters
    ----------
    fc : FlightCondition

    Returns
    -------
    Derivatives
        For condition 2 of the 747 these are Eqs. (5.51), (5.89) and (5.90).
    """
    from .atmosphere import G0

    if not isinstance(fc, FlightCondition):
        raise InputError(f"fc: expected a FlightCondition, got {type(fc).__name__}")
    c = fc.coefficients
    u0, M, Q, S, cbar, b, m = fc.u0, fc.mach, fc.Q, fc.S, fc.cbar, fc.b, fc.mass
    Iy, Ix, Iz = fc.Iy, fc.Ix, fc.Iz
    qs_mu = Q * S / (m * u0)  # QS/(m u0) [1/s]
    qsc_iu = Q * S * cbar / (Iy * u0)  # QS cbar/(Iy u0) [1/(ft s)]

    CX_alpha = c["CL"] - c["CD_alpha"]  # Table 5.1 with C_X = -C_D + C_L alpha
    CZ_alpha = -(c["CL_alpha"] + c["CD"])  # Table 5.1
    CZ_alphadot = -c["CL_alphadot"]  # Eq. (5.45)
    CZ_q = -c["CL_q"]  # Eq. (5.46)
    return Derivatives(
        u0=u0,
        g0=G0,
        theta0=fc.theta0,
        X_u=-qs_mu * (2.0 * c["CD"] + M * c["CD_M"]),  # Eq. (5.75), constant thrust
        X_w=qs_mu * CX_alpha,  # Table 5.1
        Z_u=-qs_mu * (2.0 * c["CL"] + M * c["CL_M"]),  # Eq. (5.74)
        Z_w=qs_mu * CZ_alpha,  # Table 5.1
        Z_wdot=qs_mu * cbar / (2.0 * u0) * CZ_alphadot,  # Eq. (5.45)
        Z_q=qs_mu * cbar / 2.0 * CZ_q,  # Eq. (5.46)
        M_u=qsc_iu * M * c["Cm_M"],  # Table 5.1, C_mu = M C_mM
        M_w=qsc_iu * c["Cm_alpha"],  # Table 5.1
        M_wdot=qsc_iu * cbar / (2.0 * u0) * c["Cm_alphadot"],  # Table 5.1
        M_q=qsc_iu * cbar / 2.0 * c["Cm_q"],  # Table 5.1
        X_de=0.0,  # C_D_de is not tabulated
        Z_de=-Q * S / m * c["CL_de"],
        M_de=Q * S * cbar / Iy * c["Cm_de"],
        X_dT=0.0,  # thrust derivatives are not tabulated: zero
        Z_dT=0.0,
        M_dT=0.0,
        Y_v=qs_mu * c["Cy_beta"],  # Table 5.2
        Y_p=qs_mu * b / 2.0 * c["Cy_p"],
        Y_r=qs_mu * b / 2.0 * c["Cy_r"],
        L_v=Q * S * b / (Ix * u0) * c["Cl_beta"],
        L_p=Q * S * b**2 / (2.0 * Ix * u0) * c["Cl_p"],
        L_r=Q * S * b**2 / (2.0 * Ix * u0) * c["Cl_r"],
        N_v=Q * S * b / (Iz * u0) * c["Cn_beta"],
        N_p=Q * S * b**2 / (2.0 * Iz * u0) * c["Cn_p"],
        N_r=Q * S * b**2 / (2.0 * Iz * u0) * c["Cn_r"],
        Y_dr=Q * S / m * c["Cy_dr"],
        L_dr=Q * S * b / Ix * c["Cl_dr"],
        L_da=Q * S * b / Ix * c["Cl_da"],
        N_dr=Q * S * b / Iz * c["Cn_dr"],
        N_da=Q * S * b / Iz * c["Cn_da"],
        i_x=fc.Ixz / fc.Ix,  # Eq. (5.83)
        i_z=fc.Ixz / fc.Iz,  # Eq. (5.83)
    )


def as_derivatives(fc_or_d, name: str = "fc") -> Derivatives:
    """Derivatives from a FlightCondition (Tables 5.1, 5.2) or Derivatives as given.

    The one "FlightCondition or Derivatives" coercion of flightdyn.

    Raises
    ------
    InputError
        Naming ``name`` if it is neither.
    """
    if isinstance(fc_or_d, Derivatives):
        return fc_or_d
    if isinstance(fc_or_d, FlightCondition):
        return dimensional_derivatives(fc_or_d)
    raise InputError(f"{name}: expected a FlightCondition or Derivatives, got "
                     f"{type(fc_or_d).__name__}")
