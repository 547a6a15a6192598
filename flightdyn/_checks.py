"""Argument checks shared by the modules (bottom layer: imports only errors)."""

from __future__ import annotations

import math

import numpy as np

from .errors import InputError

AXES = ("longitudinal", "lateral")


def short_repr(x) -> str:
    """repr of an argument for a message, cut to one short line."""
    r = " ".join(repr(x).split())
    return r if len(r) <= 60 else r[:57] + "..."


def check_axis(axis) -> str:
    """``axis`` if it is 'longitudinal' or 'lateral', else an InputError naming it."""
    if not isinstance(axis, str) or axis not in AXES:
        raise InputError(f"axis: expected 'longitudinal' or 'lateral', got {short_repr(axis)}")
    return axis


def check_exact(exact) -> bool:
    """``exact`` (a plant's exact or approximate form) as a bool, or InputError."""
    if not isinstance(exact, (bool, np.bool_)):
        raise InputError(f"exact: expected True or False, got {short_repr(exact)}")
    return bool(exact)


def number(value, name: str) -> float:
    """``value`` as a finite float, or InputError naming ``name`` (booleans and text
    rejected: ``'0.1'`` is not read as a number here, as the data files do not)."""
    if isinstance(value, (bool, str, bytes)):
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


def positive(value, name: str) -> float:
    """``value`` as a finite float > 0, or InputError naming ``name``."""
    x = number(value, name)
    if not x > 0:
        raise InputError(f"{name}: must be positive, got {value!r}")
    return x


def array(value, name: str, ndim: int | None = None, dtype=float) -> np.ndarray:
    """``value`` as a finite numpy array (of ``ndim`` dimensions), or InputError."""
    if isinstance(value, (str, bytes)) or value is None:
        raise InputError(f"{name}: expected an array of numbers, got {value!r}")
    try:
        a = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected an array of numbers, got "
                         f"{type(value).__name__}") from None
    if ndim is not None and a.ndim != ndim:
        raise InputError(f"{name}: expected a {ndim}-D array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name}: contains a non-finite value")
    return a


def items_of(value, cls, name: str, what: str, nonempty: bool = False) -> tuple:
    """``value`` as a tuple whose items are all ``cls``, or InputError naming ``name``."""
    if isinstance(value, (str, bytes, dict, cls)) or value is None:
        raise InputError(f"{name}: expected a sequence of {what}, got {type(value).__name__}")
    try:
        items = tuple(value)
    except TypeError:
        raise InputError(f"{name}: expected a sequence of {what}, got "
                         f"{type(value).__name__}") from None
    for i, item in enumerate(items):
        if not isinstance(item, cls):
            raise InputError(f"{name}[{i}]: expected {what}, got {type(item).__name__}")
    if nonempty and not items:
        raise InputError(f"{name}: is empty; expected at least one of {what}")
    return items
