"""1976 U.S. Standard Atmosphere in English units.

Troposphere (0-36,089 ft), the isothermal lower stratosphere (to 65,617 ft) and
the first inversion layer (to 104,987 ft), i.e. the first three layers of the
1976 model. Altitudes are geometric [ft] and converted to geopotential inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import InputError

__all__ = ["G0", "Atmosphere", "atmosphere", "MAX_ALTITUDE"]

#: Standard gravitational acceleration g0 [ft/s^2], as used throughout the notes.
G0 = 32.174
_R = 1716.49  # specific gas constant of air [ft lbf / (slug degR)]
_GAMMA = 1.4  # ratio of specific heats [-]
_R_EARTH = 20_855_531.0  # effective earth radius of the 1976 model [ft]
_T0 = 518.67  # sea-level temperature [degR]
_P0 = 2116.22  # sea-level pressure [lbf/ft^2]

# layer base geopotential altitude [ft], base temperature [degR], lapse rate [degR/ft]
_LAYERS = (
    (0.0, 518.67, -0.00356616),
    (36_089.24, 389.97, 0.0),
    (65_616.80, 389.97, 0.00054864),
)
_TOP = 104_986.88  # geopotential top of the model [ft]

#: Highest geometric altitude the model covers [ft].
MAX_ALTITUDE = _R_EARTH * _TOP / (_R_EARTH - _TOP)


@dataclass(frozen=True)
class Atmosphere:
    """Standard-atmosphere state at one altitude.

    Attributes
    ----------
    altitude : float
        Geometric altitude [ft].
    temperature : float
        Static temperature [degR].
    pressure : float
        Static pressure [lbf/ft^2].
    density : float
        Density [slug/ft^3].
    speed_of_sound : float
        Speed of sound [ft/s].
    """

    altitude: float
    temperature: float
    pressure: float
    density: float
    speed_of_sound: float


def _base_pressures() -> tuple[float, ...]:
    pressures = [_P0]
    for (h0, t0, lapse), (h1, _, _) in zip(_LAYERS, _LAYERS[1:]):
        pressures.append(_layer_pressure(pressures[-1], h0, t0, lapse, h1))
    return tuple(pressures)


def _layer_pressure(p_base: float, h_base: float, t_base: float, lapse: float, h: float) -> float:
    if lapse == 0.0:
        return p_base * math.exp(-G0 * (h - h_base) / (_R * t_base))
    t = t_base + lapse * (h - h_base)
    return p_base * (t / t_base) ** (-G0 / (lapse * _R))


_BASE_P = _base_pressures()


def atmosphere(altitude: float) -> Atmosphere:
    """Standard atmosphere at a geometric altitude.

    Parameters
    ----------
    altitude : float
        Geometric altitude above sea level [ft], 0 to ``MAX_ALTITUDE``
        (about 105,500 ft).

    Returns
    -------
    Atmosphere
        Temperature [degR], pressure [lbf/ft^2], density [slug/ft^3] and speed of
        sound [ft/s]. At sea level: 0.002377 slug/ft^3 and 1116.4 ft/s (Eq. 5.48).

    Raises
    ------
    InputError
        If the altitude is not a finite number inside the model.
    """
    try:
        h = float(altitude)
    except (TypeError, ValueError):
        raise InputError(f"altitude: expected a number of feet, got {altitude!r}") from None
    if not math.isfinite(h) or h < 0.0 or h > MAX_ALTITUDE:
        raise InputError(
            f"altitude: {altitude!r} ft is outside the standard atmosphere model "
            f"(0 to {MAX_ALTITUDE:,.0f} ft)"
        )
    hg = _R_EARTH * h / (_R_EARTH + h)  # geopotential altitude [ft]
    layer = max(i for i, (h0, _, _) in enumerate(_LAYERS) if hg >= h0)
    h0, t0, lapse = _LAYERS[layer]
    p0 = _BASE_P[layer]
    temperature = t0 + lapse * (hg - h0)
    pressure = _layer_pressure(p0, h0, t0, lapse, hg)
    density = pressure / (_R * temperature)  # ideal gas
    speed_of_sound = math.sqrt(_GAMMA * _R * temperature)
    return Atmosphere(h, temperature, pressure, density, speed_of_sound)
