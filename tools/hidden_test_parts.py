"""The parts every hidden test of the homework masters shares, written once.

Each hidden test is one function, ``_hw_cell()`` (``notebooks/homework/README.md``). The
helpers below are defined inside it, in every test cell that uses them; this module is
their one copy. ``python tools/make_homework.py sync`` writes them into every test cell of
the masters (each helper at its place in the cell), together with the builtins binding
(the builtins each test uses, from its own code) and the closing :data:`FOOTER`;
``tests/test_homework.py`` fails while a master differs from what ``sync`` writes. To
change a shared helper: edit it here, run ``sync``, review the masters' diff.

The module-level names are what the helpers find in the enclosing ``_hw_cell`` (its
imports, ``_hw_g``, the notebook's ``STUDENT_ID``): they are here only so that this file
is plain Python that ruff checks. A helper that only one master uses is not here: it is
written in that master's first test cell that defines it, and ``sync`` copies it into the
master's later test cells that define it too.
"""

import contextlib as _hw_cl
import hashlib as _hw_hl
import os as _hw_os
import sys as _hw_sys
import threading as _hw_thr
from pathlib import Path as _hw_Path

import numpy as _hw_np

_hw_g: dict = {}
STUDENT_ID = ""


def _hw_plain(x):
    # a value of the student's as plain data (str, numbers, numpy arrays; tuples, lists and
    # dicts of them): an object of their own cannot answer the comparisons for itself
    if x is None:
        return None
    if isinstance(x, str):
        return str.__str__(x)
    if isinstance(x, (tuple, list)):
        return (tuple if isinstance(x, tuple) else list)(_hw_plain(v) for v in x)
    if isinstance(x, dict):
        return {_hw_plain(k): _hw_plain(v) for k, v in x.items()}
    _hw_a = _hw_np.array(x)
    if _hw_a.dtype == object:
        try:
            _hw_a = _hw_np.array(x, dtype=float)
        except (TypeError, ValueError):
            _hw_a = _hw_np.array(x, dtype=complex)
    return _hw_a.item() if _hw_a.ndim == 0 else _hw_a


def _hw_get(name):  # a name of the notebook, read once
    if name not in _hw_g:
        raise NameError(f"name {name!r} is not defined: run the answer cell above first")
    return _hw_g[name]


def _hw_me():
    _hw_p = _hw_Path.cwd().parts
    if len(_hw_p) >= 3 and _hw_p[-3] in ("autograded", "submitted"):
        return _hw_p[-2]
    if len(_hw_p) >= 3 and _hw_p[-3] == "source":
        return "instructor"
    return str(STUDENT_ID).strip() or _hw_os.environ.get("JUPYTERHUB_USER", "")


def _hw_pick(seq, sid):
    return seq[int(_hw_hl.sha256(sid.strip().lower().encode()).hexdigest(), 16) % len(seq)]


@_hw_cl.contextmanager
def _hw_forbid(*funcs):
    # these functions may not run while the student's code runs: a call raises, and a
    # copy made beforehand (the same code under another name) is seen by a profile hook
    def _hw_no(*args, **kwargs):
        raise AssertionError("a shortcut this question does not allow was called")
    # by what the code uses (its global and local names, its arguments): a copy under another
    # name or file, or compiled again from the source, is seen too
    def _hw_id(c):
        return (c.co_names, c.co_varnames, c.co_argcount, c.co_kwonlyargcount)
    _hw_keys = {_hw_id(f.__code__) for f in funcs}
    _hw_seen = []

    def _hw_hook(frame, event, arg):
        if event == "call" and _hw_id(frame.f_code) in _hw_keys:
            _hw_seen.append(frame.f_code.co_name)
    saved = [f.__code__ for f in funcs]
    _hw_old = _hw_sys.getprofile()
    try:
        for f in funcs:
            f.__code__ = _hw_no.__code__
        _hw_sys.setprofile(_hw_hook)
        _hw_thr.setprofile(_hw_hook)  # threads started meanwhile too
        yield
        assert _hw_sys.getprofile() is _hw_hook, "the test's profile hook was removed"
    finally:
        _hw_sys.setprofile(_hw_old)
        _hw_thr.setprofile(None)
        for f, code in zip(funcs, saved):
            f.__code__ = code
    assert not _hw_seen, ("a shortcut this question does not allow was called: "
                          + ", ".join(sorted(set(_hw_seen))))


#: The end of every hidden test: ``_hw_cell()`` called with the student code's stderr and
#: warnings muted (nbgrader fails a cell with stderr output), then deleted, and a failure
#: reported by its message alone (the feedback shows none of the test's lines).
FOOTER = '''\
import contextlib as _hw_ctx, io as _hw_io, warnings as _hw_warn
with _hw_ctx.redirect_stderr(_hw_io.StringIO()), _hw_warn.catch_warnings():
    _hw_warn.simplefilter("ignore")  # the student code's warnings and stderr are no failure
    try:
        _hw_cell()
        _hw_msg = None
    except Exception as _hw_e:  # the message only: the feedback shows none of the test's lines
        _hw_msg = f"{type(_hw_e).__name__}: {_hw_e}"
del _hw_cell
assert _hw_msg is None, _hw_msg
'''

#: The builtins a hidden test may leave unbound: ``_hw_no``'s code runs as the forbidden
#: function's (with that function's globals), and ``_hw_get`` raises NameError.
UNBOUND = ("AssertionError", "NameError")
