"""Argument checks shared by the modules (bottom layer: imports only errors)."""

from __future__ import annotations

import math

import numpy as np

from .errors import InputError


def number(value, name: str) -> float:
    """``value`` as a finite float, or InputError naming ``name`` (booleans rejected)."""
    if isinstance(value, bool):
        raise InputError(f"{name}: expected a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(x):
        raise InputError(f"{name}: expected a finite number, got {value!r}")
    return x


def readonly(a, dtype=None, copy: bool = True) -> np.ndarray:
    """An array that cannot be written to (a copy unless ``copy=False``)."""
    a = np.array(a, dtype=dtype) if copy else np.asarray(a, dtype=dtype)
    a.setflags(write=False)
    return a
