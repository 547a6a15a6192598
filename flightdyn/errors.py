"""Exceptions raised by flightdyn.

Every error a user can provoke (a malformed data file, a missing coefficient, a
non-physical value, a bad argument) is one of these, with a message that names
what was wrong and where.
"""

from __future__ import annotations

__all__ = ["FlightdynError", "DataError", "InputError"]


class FlightdynError(ValueError):
    """Base class of flightdyn's errors (a ``ValueError``)."""


class DataError(FlightdynError):
    """An aircraft data file or a flight condition is malformed or non-physical."""


class InputError(FlightdynError):
    """An argument passed to a flightdyn function is invalid."""
