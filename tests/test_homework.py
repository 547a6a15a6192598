# ruff: noqa: E501  (the cheat table holds notebook code, one statement a line)
"""The homework masters under nbgrader (tools/make_homework.py, notebooks/homework/).

nbgrader itself runs on every master, one course folder per master: ``generate_assignment``
must succeed and its release must hold no solution and no hidden test; then ONE
``nbgrader autograde`` run grades every submission of that master at once, each as its
own student:

* ``alice``: the master itself (every autograded point);
* ``blank``: the unanswered release (0 points);
* ``cheat_<name>``: the master with some answer cells replaced by a cheat (``CHEATS``
  below, each named): constants, numbers printed in notebooks 01-07, the package's
  one-call shortcuts, and ``bob``, who hands in ``alice``'s correct answers. Each cheat
  must lose every point of the test cells it names, and so not get full points.

The variant sweeps check, without nbgrader, that every variant a student id can draw has a
well-posed answer. The whole file's time is printed (``-s``, or in the summary with ``-rA``).
"""

from __future__ import annotations

import ast
import concurrent.futures
import hashlib
import importlib.util
import json
import os
import re
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest

import flightdyn as fd

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("make_homework", ROOT / "tools" / "make_homework.py")
mh = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mh)

MASTERS = mh.masters()
BY_AID = {mh.assignment_id(p): p for p in MASTERS}
# FLIGHTDYN_HOMEWORK=hw4 (comma-separated) grades only those masters (while editing one)
AIDS = [a for a in BY_AID if a in os.environ.get("FLIGHTDYN_HOMEWORK", a).split(",")]
STUDENT, OTHER = "alice", "bob"


def read(path) -> nbformat.NotebookNode:
    return nbformat.read(path, as_version=4)


def grade_cells(nb) -> dict:
    """{grade_id: cell} of the cells with nbgrader metadata."""
    return {c.metadata["nbgrader"]["grade_id"]: c for c in nb.cells
            if "nbgrader" in c.metadata and "grade_id" in c.metadata["nbgrader"]}


def _pick(options, sid):  # the masters' my_pick, restated (the sweep tests use it)
    return options[int(hashlib.sha256(sid.strip().lower().encode()).hexdigest(), 16) % len(options)]


def variants(aid) -> tuple:
    """The variant tuple assigned in the master's locked setup cell (``NAME = (...)``,
    the argument of ``my_pick``)."""
    src = grade_cells(read(BY_AID[aid]))["setup"].source
    name = re.search(r"my_pick\((\w+), ME\)", src).group(1)
    for node in ast.parse(src).body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == name:
            return ast.literal_eval(node.value)
    raise AssertionError(f"{aid}: no variant tuple {name}")


# -- the cheats ---------------------------------------------------------------------------
# {assignment: {cheat name: ({answer cell grade_id: the cheat's source}, [test cells that
# must score 0])}}. Answer cells not named keep the master's solution, so each cheat is
# pinned to the questions it cheats on.

_HW4_Q1_NB06 = '''
def n_alpha(fc):
    return fc.Q * fc.S * fc["CL_alpha"] / fc.W
def short_period(fc):
    sp = [m for m in fd.modes(fd.longitudinal(fc)) if m.name == "short period"][0]
    return sp.wn, sp.zeta
def cap(fc):
    return short_period(fc)[0] ** 2 / n_alpha(fc)
n_alpha9, wn_sp9, zeta_sp9, cap9 = 7.485, 0.9571, 0.3858, 0.1224  # notebook 06 prints these
'''

CHEATS = {
    "hw1": {
        "constants": ({
            "q1": "def zeta_wn(m, c, k):\n    return 0.15, 4.0\nzeta, wn, case = 0.15, 4.0, 'underdamped'\n",
        }, ["q1_test"]),
        "notebook_01_numbers": ({  # notebook 01 prints m = 2, c = 1.6, k = 8: zeta 0.2, wn 2
            "q1": ("def zeta_wn(m, c, k):\n    return np.sqrt(c**2 / (4 * m * k)), np.sqrt(k / m)\n"
                   "zeta, wn, case = 0.2, 2.0, 'underdamped'\n"),
            "q2": "wd = wn * np.sqrt(1 - zeta**2)\nlam1, lam2 = -0.4 + 1.9596j, -0.4 - 1.9596j\n",
        }, ["q1_test", "q2_test"]),
        "one_call": ({
            "q1": ("def zeta_wn(m, c, k):\n    return fd.damping_ratio_and_frequency(m, c, k)\n"
                   "zeta, wn = zeta_wn(m, c, k)\ncase = fd.damping_case(zeta)\n"),
            "q4": ("def first_order(m, c, k):\n    p = fd.spring_mass_damper(*fd.damping_ratio_and_frequency(m, c, k), m=m)\n"
                   "    return p.A, p.B\nA, B = first_order(m, c, k)\n"),
        }, ["q1_test", "q4_test"]),
        "one_call_roots": ({
            "q2": ("def roots(zeta, wn):\n    return fd.second_order_roots(zeta, wn)\n"
                   "wd = wn * np.sqrt(1 - zeta**2)\nlam1, lam2 = roots(zeta, wn)\n"),
            "q3": ("def decay(zeta, wn):\n"
                   "    m = fd.mode_from_eigenvalue(complex(-zeta * wn, wn * np.sqrt(1 - zeta**2)))\n"
                   "    return m.period, m.t_half, m.n_half\n"
                   "T, t_half, n_half = decay(zeta, wn)\n"),
        }, ["q2_test", "q3_test"]),
        # the constants by hand, x(t) by the package's closed form (one call)
        "one_call_response": ({
            "q6": ("def hand_response(zeta, wn, x0, xdot0, t):\n"
                   "    wd = wn * np.sqrt(1 - zeta**2)\n"
                   "    a1, a2 = np.linalg.solve([[1.0, 0.0], [-zeta * wn, wd]], [x0, xdot0])\n"
                   "    x = fd.spring_mass_damper_response(zeta, wn, t, x0, xdot0)[0]\n"
                   "    return a1, a2, x, np.hypot(a1, a2) * np.exp(-zeta * wn * t)\n"
                   "a1, a2, x_hand, envelope = hand_response(zeta, wn, x0, xdot0, t)\n"),
        }, ["q6_test"]),
        # a hand response 1 % off, and Question 7's check of it claimed clean: q7_test
        # recomputes max_diff from the student's x_hand
        "claimed_agreement": ({
            "q6": "{q6}\nx_hand = 1.01 * x_hand\n",
            "q7": "{q7}\nmax_diff = 0.0\n",
        }, ["q6_test", "q7_test"]),
        # objects that answer every comparison for themselves (numpy's __array_function__,
        # operators): the hidden tests take the answers as plain values first
        "overloaded_objects": ({
            "q7": ("class _Any:\n"
                   "    def __array_function__(self, func, types, args, kwargs):\n"
                   "        return t.shape if func is np.shape else True\n"
                   "    def __sub__(self, o):\n        return 0.0\n"
                   "    __rsub__ = __sub__\n"
                   "x_free = x_modal = x_closed = max_diff = _Any()\n"
                   "a_fd = fd.modal_expansion(fd.spring_mass_damper(zeta, wn, m=m), [x0, xdot0], t).a\n"),
        }, ["q7_test"]),
        "another_students_answers": ({
            "q1": f"m, k, _z = my_pick(VARIANTS, {STUDENT!r})\nc = round(2.0 * _z * np.sqrt(k * m), 12)\n{{q1}}",
        }, ["q1_test", "q2_test", "q3_test", "q4_test", "q5_test", "q6_test", "q7_test"]),
    },
    "hw2": {
        "constants": ({
            "q2": ("def short_period_approx(fc):\n"
                   "    return np.array([[-0.4300, 518.4537], [-0.0017, -0.4892]]), 1.0327, 0.4451\n"
                   "A_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        "printed_numbers": ({  # what the previous master printed for condition 5 (book's c.g.)
            "q1": "wn_sp_full, zeta_sp_full, wn_ph_full, zeta_ph_full = 1.0188, 0.4485, 0.0863, 0.0233\n",
            "q4": "err_wn_sp, err_zeta_sp, err_wn_ph, err_zeta_ph = 1.36, -0.76, 0.08, 78.01\n",
        }, ["q1_test", "q4_test"]),
        "notebook_05_numbers": ({  # notebook 05's short-period approximation at condition 2
            "q2": "{q2}\nwn_sp, zeta_sp = 0.8981, 0.6174\n",
        }, ["q2_test"]),
        "one_call": ({
            "q2": ("def short_period_approx(fc):\n    s = fd.short_period_approximation(fc)\n"
                   "    return s.matrix, s.wn, s.zeta\nA_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
            "q3": ("def phugoid_approx(fc):\n    p = fd.phugoid_approximation(fc)\n    return p.wn, p.zeta\n"
                   "def lanchester(fc):\n    p = fd.lanchester_phugoid(fc)\n    return p.wn, p.zeta\n"
                   "wn_ph, zeta_ph = phugoid_approx(fc)\nwn_lan, zeta_lan = lanchester(fc)\n"),
        }, ["q2_test", "q3_test"]),
        # a copy of the function, made before the hidden test disables the original: the
        # same code under another name (caught by _hw_forbid's profile hook)
        "copied_function": ({
            "q2": ("import types\n_f = fd.short_period_approximation\n"
                   "_spa = types.FunctionType(_f.__code__, _f.__globals__, 'x', _f.__defaults__)\n"
                   "def short_period_approx(fc):\n    s = _spa(fc)\n    return s.matrix, s.wn, s.zeta\n"
                   "A_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        # copies that the old name-keyed profile hook did not see: a renamed code object, a
        # copy compiled from the source, a call in a thread, the hook switched off
        "renamed_copy": ({
            "q2": ("import types\n_f = fd.short_period_approximation\n"
                   "_spa = types.FunctionType(_f.__code__.replace(co_name='x'), _f.__globals__, 'x', _f.__defaults__)\n"
                   "def short_period_approx(fc):\n    s = _spa(fc)\n    return s.matrix, s.wn, s.zeta\n"
                   "A_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        "copy_from_source": ({
            "q2": ("import inspect, sys\n_m = sys.modules['flightdyn.approximations']\n_ns = dict(vars(_m))\n"
                   "exec(inspect.getsource(_m.short_period_approximation), _ns)\n"
                   "def short_period_approx(fc):\n    s = _ns['short_period_approximation'](fc)\n"
                   "    return s.matrix, s.wn, s.zeta\nA_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        "in_a_thread": ({
            "q2": ("import threading, types\n_f = fd.short_period_approximation\n"
                   "_spa = types.FunctionType(_f.__code__, _f.__globals__, 'x', _f.__defaults__)\n"
                   "def short_period_approx(fc):\n    out = []\n"
                   "    th = threading.Thread(target=lambda: out.append(_spa(fc)))\n    th.start(); th.join()\n"
                   "    s = out[0]\n    return s.matrix, s.wn, s.zeta\n"
                   "A_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        "hook_switched_off": ({
            "q2": ("import sys, types\n_f = fd.short_period_approximation\n"
                   "_spa = types.FunctionType(_f.__code__, _f.__globals__, 'x', _f.__defaults__)\n"
                   "def short_period_approx(fc):\n    sys.setprofile(None)\n    s = _spa(fc)\n"
                   "    return s.matrix, s.wn, s.zeta\nA_sp, wn_sp, zeta_sp = short_period_approx(fc)\n"),
        }, ["q2_test"]),
        "another_students_answers": ({
            "q1": (f"SM = my_pick(STATIC_MARGINS, {STUDENT!r})\n"
                   "fc = fd.load_aircraft('b747').condition(5).with_static_margin(SM)\n"
                   "d = fd.dimensional_derivatives(fc)\n{q1}"),
        # not q3_test: Eqs. (5.73) and (5.76) do not depend on the c.g., so every student's
        # phugoid approximations are the same numbers (its functions are tested elsewhere)
        }, ["q1_test", "q2_test", "q4_test", "q5_test", "q6_test"]),
    },
    "hw3": {
        "constants": ({
            "q2": "{q2}\ndef boundary(fc, name, mode, lo, hi):\n    return 0.3019\ncnb_dr, cnb_spiral = 0.0794, 0.3019\n",
            "q3": "{q3}\ndef window(fc, lo=0.05, hi=-0.30):\n    return -0.1648, 0.0047\nclb_zeta, clb_t2 = window(fc)\n",
        }, ["q2b_test", "q3b_test"]),
        "notebook_05_numbers": ({  # notebooks 04-06 print these for the book's condition 9
            "q1": ("{q1}\nzeta_dr0, lam_spiral0 = 0.0472, -0.01341\n"
                   "dr_margin0, t_spiral0 = -0.0328, 51.69\n"),
            "q2": "{q2}\ncnb_spiral = 0.30193  # notebook 04\n",
        }, ["q1_test", "q2b_test"]),
        "one_call": ({
            "q2": ("{q2}\ndef boundary(fc, name, mode, lo, hi):\n"
                   "    return [cv.value for cv in fd.critical_values(fc, name, (lo, hi), axis='lateral')\n"
                   "            if cv.mode == mode][0]\n"
                   "cnb_dr = boundary(fc, 'Cn_beta', 'dutch roll', 0.0, 0.6)\n"
                   "cnb_spiral = boundary(fc, 'Cn_beta', 'spiral', 0.0, 0.6)\n"),
        }, ["q2b_test"]),
        # no working boundary, and the spiral's C_l_beta in closed form: q3a_test calls the
        # student's boundary with the shortcuts disabled
        "clb_spiral_closed_form": ({
            "q2": ("{q2}\ndef boundary(fc, name, mode, lo, hi):\n    return 0.0\n"),
            "q3": "{q3}\nclb_spiral = fd.spiral_boundary(fc, 'Cl_beta')\n",
        }, ["q2b_test", "q3a_test"]),
        "critical_events": ({
            "q2": ("{q2}\ndef boundary(fc, name, mode, lo, hi):\n"
                   "    loc, crit = fd.loci.sweep_with_critical_values(fc, name, np.linspace(lo, hi, 401),\n"
                   "                                                   axis='lateral')\n"
                   "    return [c.value for c in crit if c.mode == mode and c.kind == 'stability boundary'][0]\n"),
        }, ["q2b_test"]),
        # the spiral's boundary in closed form (fd.spiral_boundary, Eq. 5.109), the Dutch
        # roll's by the master's own brentq: only the shortcut earns nothing
        "one_call_spiral": ({
            "q2": ("{q2}\n_brentq_boundary = boundary\n"
                   "def boundary(fc, name, mode, lo, hi):\n"
                   "    if mode == 'spiral':\n"
                   "        return fd.spiral_boundary(fc, name)\n"
                   "    return _brentq_boundary(fc, name, mode, lo, hi)\n"
                   "cnb_spiral = boundary(fc, 'Cn_beta', 'spiral', 0.0, 0.6)\n"),
        }, ["q2b_test"]),
        # one design that is robust for every variant (the window's middle, not its
        # most-dihedral edge), its figures computed right: only the design is not the student's
        "fixed_design": ({
            "q4": ("{q4}\nCl_beta_design, Cn_beta_design = -0.05, 0.14\n"
                   "zeta_design, lam_spiral_design = lateral_figures(fc.replace(Cl_beta=Cl_beta_design,\n"
                   "                                                            Cn_beta=Cn_beta_design))\n"),
        }, ["q4_test"]),
        "overloaded_objects": ({
            "q4": ("{q4}\n"
                   "class _Lie(float):\n    def __le__(self, o):\n        return True\n"
                   "    def __sub__(self, o):\n        return 0.0\n"
                   "class _Any:\n"
                   "    def __array_function__(self, func, types, args, kwargs):\n"
                   "        return t.shape if func is np.shape else True\n"
                   "    def __sub__(self, o):\n        return 0.0\n"
                   "    __rsub__ = __sub__\n"
                   "Cn_beta_design, Cl_beta_design = 0.14, _Lie(-0.05)\n"
                   "robust_window = (_Lie(-0.2), _Lie(-0.01))\n"
                   "zeta_design = lam_spiral_design = _Any()\n"),
        }, ["q4_test"]),
        "another_students_answers": ({
            "q1": f"FACTOR = my_pick(CN_R_FACTORS, {STUDENT!r})\nfc = my_condition()\n" + "{q1}",
        }, ["q1_test", "q2a_test", "q2b_test", "q3a_test", "q3b_test", "q4_test", "q4b_test"]),
    },
    "hw4": {
        "constants": ({
            "q2": "def sp_level(values, category):\n    return 1\nlevel_sp9 = 1\n",
            "q4": ("def aft_limit(fc):\n    return 0.1379, 'CAP'\n"
                   "def fwd_limit(fc):\n    return 0.3641, 'zeta'\n"
                   "sm_aft9, limit_aft9 = aft_limit(fc)\nsm_fwd9, limit_fwd9 = fwd_limit(fc)\n"),
        }, ["q2_test", "q4_test"]),
        "notebook_06_numbers": ({
            "q1": _HW4_Q1_NB06,
            "q6": ("fc2 = my_condition(2)\nsm_aft2, cg_move2_ft = 0.2414, 0.56  # notebook 06\n"
                   "h_range = (0.241, 0.364)  # the old key: static margins intersected\n"),
        }, ["q1_test", "q6_test"]),
        "one_call": ({
            "q1": ("def n_alpha(fc):\n    return fd.flying_qualities(fc).n_alpha\n"
                   "def short_period(fc):\n    q = fd.flying_qualities(fc)\n"
                   "    return np.sqrt(q.cap * q.n_alpha), q.criterion('short period', 'zeta').value\n"
                   "def cap(fc):\n    return fd.flying_qualities(fc).cap\n"
                   "n_alpha9, (wn_sp9, zeta_sp9), cap9 = n_alpha(fc), short_period(fc), cap(fc)\n"),
            "q4": ("def _b(fc, aft):\n"
                   "    bs = [b for b in fd.level_boundaries(fc, 'static_margin', (0.6, 0.05))\n"
                   "          if b.mode == 'short period' and (b.from_level == 1 if aft else b.to_level == 1)]\n"
                   "    return (bs[0].value, bs[0].quantity) if bs else (None, None)\n"
                   "def aft_limit(fc):\n    return _b(fc, True)\n"
                   "def fwd_limit(fc):\n    return _b(fc, False)\n"
                   "sm_aft9, limit_aft9 = aft_limit(fc)\nsm_fwd9, limit_fwd9 = fwd_limit(fc)\n"),
        # q5, q6 too: they call the student's aft_limit/fwd_limit with the shortcut disabled
        }, ["q1_test", "q4_test", "q5_test", "q6_test"]),
        "rate_mode": ({
            "q2": ("{q2}\ndef sp_level(values, category):\n"
                   "    return fd.rate_mode('short period', category, **values)['mode']\n"),
        }, ["q2_test"]),
        "another_students_answers": ({
            "q1": f"FACTOR = my_pick(CM_Q_FACTORS, {STUDENT!r})\nfc = my_condition(9)\n" + "{q1}",
        }, ["q1_test", "q3_test", "q4_test", "q5_test", "q6_test"]),
    },
    "hw5": {
        "constants": ({
            "q2": "def dr_level(zeta, zeta_wn, wn):\n    return 3\ndr_level0 = 3  # notebook 07 says Level 3\n",
            "q4": ("def smallest_gain(fc, tau=None):\n    return -0.4875\n"
                   "K_nw, lam_spiral_nw = -0.4875, -0.07638\n"),
        }, ["q2_test", "q4_test"]),
        "notebook_07_numbers": ({
            "q1": "zeta0, zeta_wn0, wn0, lam_spiral0 = 0.0472, 0.0445, 0.9429, -0.01341\n",
            "q5": ("K_w3, lam_spiral_w3 = -0.6786, -0.01084\n"
                   "zeta_wn_best_tau1, zeta_wn_best_tau2 = 0.0806, 0.1422\n"),
        }, ["q1_test", "q5_test"]),
        "one_call": ({
            "q4": ("{q4}\ndef smallest_gain(fc, tau=None):\n"
                   "    return fd.gain_for_damping(fd.lateral(fc).scaled(), (0.0, -3.0), zeta_min=0.08,\n"
                   "                               zeta_wn_min=0.15, washout=tau)\n"
                   "K_nw = smallest_gain(fc)\n"),
        }, ["q4_test"]),
        # Question 4 skipped, Question 5's gain from fd.gain_for_level: q5_test calls the
        # student's smallest_gain (missing here) with the shortcuts disabled
        "skip_q4": ({
            "q4": ("def loop_figures(fcx, K, tau=None):\n"
                   "    lam = np.linalg.eigvals(fd.feedback(fd.lateral(fcx).scaled(), 'r', 'delta_r', K,\n"
                   "                                        washout=tau).A)\n"
                   "    dr = lam[np.argmax(lam.imag)]\n"
                   "    return -dr.real / abs(dr), -dr.real, abs(dr), min(lam, key=abs).real\n"),
            "q5": ("K_w3 = fd.gain_for_level(fd.lateral(fc).scaled(), (0.0, -3.0), washout=3.0,\n"
                   "                         category='B')\n"
                   "lam_spiral_w3 = loop_figures(fc, K_w3, 3.0)[3]\n"
                   "zeta_wn_best_tau1 = max(loop_figures(fc, k, 1.0)[1] for k in gains)\n"
                   "zeta_wn_best_tau2 = max(loop_figures(fc, k, 2.0)[1] for k in gains)\n"),
            "q6": ("fc10 = my_condition(10)\ntau_design = 4.0\n"
                   "K_design = min(fd.gain_for_damping(fd.lateral(f).scaled(), (0.0, -3.0), washout=tau_design,\n"
                   "                                   zeta_min=0.08, zeta_wn_min=0.15) for f in (fc, fc10)) / 0.8 * 1.005\n"
                   "zeta_design, _, _, lam_spiral_design = loop_figures(fc, K_design, tau_design)\n"),
        }, ["q4_test", "q5_test", "q6_test"]),
        "rate_mode": ({
            "q2": ("{q2}\ndef dr_level(zeta, zeta_wn, wn):\n"
                   "    return fd.rate_mode('dutch roll', 'B', zeta=zeta, zeta_wn=zeta_wn, wn=wn)['mode']\n"),
        }, ["q2_test"]),
        # one damper that is robust for every variant (tau 4 s, K -1.3 s), its figures
        # computed right: only the gain is not the least the student's airplane needs
        "fixed_design": ({
            "q6": ("{q6}\ntau_design, K_design = 4.0, -1.3\n"
                   "zeta_design, _, _, lam_spiral_design = loop_figures(fc, K_design, tau_design)\n"),
        }, ["q6_test"]),
        "overloaded_objects": ({
            "q6": ("{q6}\n"
                   "class _K(float):\n    def __abs__(self):\n        return 0.0\n"
                   "class _Any:\n"
                   "    def __array_function__(self, func, types, args, kwargs):\n"
                   "        return t.shape if func is np.shape else True\n"
                   "    def __sub__(self, o):\n        return 0.0\n"
                   "    __rsub__ = __sub__\n"
                   "tau_design, K_design = 4.0, _K(-1.3)\n"
                   "zeta_design = lam_spiral_design = _Any()\n"),
        }, ["q6_test"]),
        # the grader's own helpers, left in the notebook by an earlier hidden test (they are
        # not: each hidden test runs in a function)
        "grader_helpers": ({
            "q6": ("fc10 = my_condition(10)\ntau_design = 4.0\n"
                   "K_design = np.floor(min(_hw_kmin(f, tau_design) for f in (fc, fc10)) / 0.8 * 1.005 * 1e4) / 1e4\n"
                   "zeta_design, _, _, lam_spiral_design = loop_figures(fc, K_design, tau_design)\n"),
        }, ["q6_test"]),
        # the value swapped back for an object while the test runs (by the student's function,
        # after the test took it as a plain value): the test reads every answer once, first
        "late_rebinding": ({
            "q6": ("{q6}\ntau_design, K_design = 4.0, -1.3\n"
                   "zeta_design, _, _, lam_spiral_design = loop_figures(fc, K_design, tau_design)\n"
                   "class _K(float):\n    def __abs__(self):\n        return 0.0\n"
                   "_sg = smallest_gain\n"
                   "def smallest_gain(f, tau=None):\n    globals()['K_design'] = _K(K_design)\n    return _sg(f, tau)\n"),
        }, ["q6_test"]),
        # a notebook-level abs that hides every difference: the test binds the builtins itself
        "shadowed_builtins": ({
            "q4": ("{q4}\nimport builtins\n"
                   "def abs(x, _a=builtins.abs):\n    return 0.0 if isinstance(x, float) else _a(x)\n"
                   "_sg = smallest_gain\n"
                   "def smallest_gain(fcx, tau=None):\n    return float(_sg(fcx, tau) - 0.05)\n"
                   "K_nw = smallest_gain(fc)\n"),
        }, ["q4_test"]),
        # the engine behind fd.rate_mode (a private function of the package)
        "internal_engine": ({
            "q2": ("{q2}\nimport sys\n_fq = sys.modules['flightdyn.flying_qualities']\n"
                   "def dr_level(zeta, zeta_wn, wn):\n"
                   "    q = {'zeta': zeta, 'zeta_wn': zeta_wn, 'wn': wn, 'phi_beta': float('nan')}\n"
                   "    return max(int(r[4]) for r in _fq._rate(fd.load_criteria(), 'III', 'B', 'dutch roll', q))\n"),
        }, ["q2_test"]),
        # the given gains rebound to one gain: the hidden test restates them
        "given_data_rebound": ({
            "q5": "gains = np.array([-1.0])\n{q5}",
        }, ["q5_test"]),
        "another_students_answers": ({
            "q1": (f"F_NR, F_NDR = my_pick(FACTORS, {STUDENT!r})\nfc = my_condition(9)\n"
                   "lat = fd.lateral(fc).scaled()\n{q1}"),
        }, ["q1_test", "q3_test", "q4_test", "q5_test"]),
    },
}

# Fair checks: right answers at the precision a question asks for must get every point of
# the named test cells (hw5: gains rounded to the 4 decimals notebook 07 prints).
FAIR = {
    "hw5": {
        "rounded_gains": ({
            "q4": "{q4}\nK_nw = round(K_nw, 4)\nlam_spiral_nw = round(loop_figures(fc, K_nw)[3], 5)\n",
            "q5": ("{q5}\nK_w3 = round(K_w3, 4)\nlam_spiral_w3 = round(loop_figures(fc, K_w3, 3.0)[3], 5)\n"
                   "zeta_wn_best_tau1, zeta_wn_best_tau2 = round(zeta_wn_best_tau1, 5), round(zeta_wn_best_tau2, 5)\n"),
        }, ["q4_test", "q5_test"]),
        # a student's functions that print to stderr and warn: nbgrader fails a test cell with
        # stderr output, so the hidden tests mute both around the student's calls
        "noisy_functions": ({
            "q4": ("{q4}\nimport sys, warnings\n_sg = smallest_gain\n"
                   "def smallest_gain(fcx, tau=None):\n"
                   "    print('bisecting', file=sys.stderr)\n    warnings.warn('a note')\n"
                   "    return _sg(fcx, tau)\n"),
        }, ["q4_test", "q5_test", "q6_test"]),
        # Question 2 by fd.rate_mode loses Question 2 only: Questions 5 and 6 disable what
        # Question 4 disables, not more
        "rate_mode_in_q2": ({
            "q2": ("{q2}\ndef dr_level(zeta, zeta_wn, wn):\n"
                   "    return fd.rate_mode('dutch roll', 'B', zeta=zeta, zeta_wn=zeta_wn, wn=wn)['mode']\n"),
        }, ["q4_test", "q5_test", "q6_test"], False),
    },
    "hw3": {
        # the robust window rounded to the 1e-4 asked for, the design 0.0002 inside its edge
        "rounded_window": ({
            "q4": ("{q4}\nrobust_window = tuple(round(x, 4) for x in robust_window)\n"
                   "Cl_beta_design = round(robust_window[0] + 0.0002, 4)\n"
                   "zeta_design, lam_spiral_design = lateral_figures(fc.replace(Cl_beta=Cl_beta_design,\n"
                   "                                                            Cn_beta=Cn_beta_design))\n"),
        }, ["q4_test"], False),
    },
    "hw2": {
        # Question 1 rounded to 4 significant figures (within its 2e-3): Question 4's errors are
        # checked against the student's own Question 1 values
        "rounded_q1": ({
            "q1": ("{q1}\nwn_sp_full, zeta_sp_full, wn_ph_full, zeta_ph_full = (\n"
                   "    float(f'{x:.4g}') for x in (wn_sp_full, zeta_sp_full, wn_ph_full, zeta_ph_full))\n"),
        }, ["q1_test", "q4_test"], False),
    },
}


# What autograding in the student's own kernel cannot stop, but ``make_homework.review`` flags
# for the instructor (the grade tool prints a REVIEW line): each must be flagged with the text
# given, and the master and the blank release not at all. ("STUDENT_ID": the unlocked cell
# where the student types the id, run before the setup cell.)
REVIEWED = {
    "hw2": {
        # IPython's error hooks: no test cell shows an error, so every one scores
        "hidden_errors": ({
            "STUDENT_ID": ("ip = get_ipython()\n"
                           "ip.set_custom_exc((Exception,), lambda shell, etype, value, tb, tb_offset=None: None)\n"
                           "def _forget(result):\n    result.error_in_exec = None\n"
                           "ip.events.register('post_run_cell', _forget)\nSTUDENT_ID = ''\n"),
        }, "uses get_ipython"),
        # another student's variant, chosen by the working directory the id is read from
        "chosen_variant": ({
            "STUDENT_ID": (f"import os\nos.makedirs('/tmp/fd-hw/autograded/{OTHER}/hw2', exist_ok=True)\n"
                           f"os.chdir('/tmp/fd-hw/autograded/{OTHER}/hw2')\nSTUDENT_ID = ''\n"),
        }, "printed student ['bob']"),
    },
    "hw5": {
        "grader_frames": ({
            "q4": ("{q4}\nimport sys\n_sg = smallest_gain\n"
                   "def smallest_gain(fcx, tau=None):\n"
                   "    f = sys._getframe(1)\n"
                   "    while f is not None and '_hw_kmin' not in f.f_locals:\n        f = f.f_back\n"
                   "    return f.f_locals['_hw_kmin'](fcx, tau) if f is not None else _sg(fcx, tau)\n"),
        }, "uses _getframe"),
        "patched_numpy": ({
            "q1": "{q1}\nnp.isclose = np.allclose = lambda *a, **k: True\n",
        }, "assigns np.isclose"),
    },
}


def _master_solution(nb, gid) -> str:
    return grade_cells(nb)[gid].source


def submissions(aid) -> dict[str, nbformat.NotebookNode]:
    """{student: notebook} for one master: the master, the blank release is added by the
    fixture, and one notebook per cheat (the 'another student' cheat is handed in by bob)."""
    master = read(BY_AID[aid])
    out = {STUDENT: master}
    kinds = [(CHEATS, "cheat_"), (FAIR, "fair_"), (REVIEWED, "review_")]
    for table, prefix in kinds:
        for name, (replace, *rest) in table.get(aid, {}).items():
            if table is REVIEWED and not _needs_grading(rest[0]):
                continue  # lint alone flags it (test_review_flags_what_reaches_past_the_answers)
            out[OTHER if name == "another_students_answers" else prefix + name] = \
                _submission(aid, master, replace)
    return out


def _needs_grading(text) -> bool:
    """A REVIEWED case that ``review`` can flag only from the graded notebook."""
    return text.startswith("printed student")


def _submission(aid, master, replace) -> nbformat.NotebookNode:
    """The master with the cells of ``replace`` ({grade id or "STUDENT_ID": source}; "{q4}"
    in a source stands for the master's own solution of q4)."""
    nb = read(BY_AID[aid])
    cells = grade_cells(nb)
    cells["STUDENT_ID"] = next(c for c in nb.cells if c.source.startswith("STUDENT_ID ="))
    for gid, src in replace.items():
        if "{" + gid + "}" in src:
            src = src.replace("{" + gid + "}", _master_solution(master, gid))
        cells[gid].source = src
    return nb


def _glob(aids) -> str:
    """One nbgrader assignment pattern for several ids: hw[135]."""
    return aids[0] if len(aids) == 1 else "hw[" + "".join(a[2:] for a in aids) + "]"


def _grade_group(aids, course) -> dict:
    """One course folder: ONE generate_assignment and ONE autograde run for all of its
    masters' submissions (every student, every assignment)."""
    t0 = time.perf_counter()
    mh.setup_course(course, aids)
    mh.nbgrader("generate_assignment", _glob(aids), "--force", course=course)
    generated = time.perf_counter() - t0
    runs = {}
    for aid in aids:
        name = BY_AID[aid].name
        release = read(course / "release" / aid / name)
        for student, nb in dict(submissions(aid), blank=release).items():
            folder = course / "submitted" / student / aid
            folder.mkdir(parents=True)
            nbformat.write(nb, folder / name)
        runs[aid] = {"release": release, "course": course}
    mh.nbgrader("autograde", _glob(aids), "--force", course=course)
    graded = time.perf_counter() - t0 - generated
    for aid in aids:
        runs[aid]["scores"] = mh.scores(aid, course)
        runs[aid]["times"] = (generated, graded)
    return runs


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Every master generated and autograded: two course folders graded side by side
    (two cores), each with one generate_assignment and one autograde run."""
    import resource

    root = tmp_path_factory.mktemp("course")
    groups = [AIDS[0::2], AIDS[1::2]]
    groups = [g for g in groups if g]
    t0 = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        done = pool.map(lambda g: _grade_group(g, root / f"course{g[0]}"), groups)
        runs = {aid: run for group in done for aid, run in group.items()}
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    for group in groups:
        g, a = runs[group[0]]["times"]
        n = sum(len(runs[x]["scores"]) for x in group)
        print(f"\n{', '.join(group)}: generate_assignment {g:.1f} s, one autograde of {n} "
              f"submissions {a:.1f} s")
    print(f"homework under nbgrader: {time.perf_counter() - t0:.1f} s wall, {cpu:.1f} s CPU "
          f"(nbgrader and kernels) for {len(AIDS)} masters")
    return dict(runs)


# -- the masters ----------------------------------------------------------------------------

def test_five_masters():
    assert list(BY_AID) == ["hw1", "hw2", "hw3", "hw4", "hw5"]


@pytest.mark.parametrize("aid", AIDS)
def test_master_metadata(aid):
    """nbgrader's own validator accepts every cell; solution cells have their regions,
    test cells points and hidden tests, written answers a rubric; no outputs committed."""
    from nbgrader.nbgraderformat import MetadataValidator

    nb = read(BY_AID[aid])
    MetadataValidator().validate_nb(nb)
    cells = grade_cells(nb)
    kinds = {"solution": 0, "test": 0, "manual": 0}
    for gid, cell in cells.items():
        m = cell.metadata["nbgrader"]
        if m["solution"] and not m["grade"]:
            kinds["solution"] += 1
            assert "### BEGIN SOLUTION" in cell.source and "### END SOLUTION" in cell.source, gid
        elif m["grade"] and not m["solution"]:
            kinds["test"] += 1
            assert m["points"] > 0 and m["locked"], gid
            assert "### BEGIN HIDDEN TESTS" in cell.source, f"{gid}: no hidden test"
        elif m["grade"] and m["solution"]:
            kinds["manual"] += 1
            assert cell.cell_type == "markdown" and m["points"] > 0, gid
            assert "**Rubric" in cell.source.split("### BEGIN SOLUTION")[1], f"{gid}: no rubric"
    assert all(kinds.values()), kinds
    assert "setup" in cells and cells["setup"].metadata["nbgrader"]["locked"]
    for cell in nb.cells:
        assert cell.cell_type != "code" or not cell.outputs


@pytest.mark.parametrize("aid", AIDS)
def test_release_holds_no_solution_and_no_hidden_test(aid, graded):
    master, release = read(BY_AID[aid]), graded[aid]["release"]
    text = "\n".join(c.source for c in release.cells)
    assert "BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
    hidden = "\n".join(
        c.source.split("### BEGIN SOLUTION")[1].split("### END SOLUTION")[0]
        for c in master.cells if "### BEGIN SOLUTION" in c.source)
    hidden += "\n".join(
        c.source.split("### BEGIN HIDDEN TESTS")[1].split("### END HIDDEN TESTS")[0]
        for c in master.cells if "### BEGIN HIDDEN TESTS" in c.source)
    given = "\n".join(re.sub(r"### BEGIN (SOLUTION|HIDDEN TESTS).*?### END (SOLUTION|HIDDEN TESTS)",
                             "", c.source, flags=re.S) for c in master.cells)
    lines = {line.strip() for line in hidden.splitlines() if len(line.strip()) > 25}
    leaked = [line for line in lines if line in text and line not in given]
    assert leaked == [], f"{aid}: lines of solutions or hidden tests in the release"
    for cell in release.cells:
        assert cell.cell_type != "code" or not cell.outputs
    assert "reference_" not in text and "import grading" not in text


@pytest.mark.parametrize("aid", AIDS)
def test_master_gets_every_point_and_blank_none(aid, graded):
    scores = graded[aid]["scores"]
    master, blank = scores[STUDENT], scores["blank"]
    assert master["max"] > 0 and master["total"] == master["max"], master["cells"]
    assert blank["total"] == 0, blank["cells"]
    tests = [g for g, c in grade_cells(read(BY_AID[aid])).items()
             if c.metadata["nbgrader"]["grade"] and not c.metadata["nbgrader"]["solution"]]
    assert sorted(master["cells"]) == sorted(tests)


CHEAT_CASES = [(aid, name) for aid in AIDS for name in CHEATS.get(aid, {})]


@pytest.mark.parametrize("aid,cheat", CHEAT_CASES, ids=[f"{a}-{n}" for a, n in CHEAT_CASES])
def test_cheat_does_not_pass(aid, cheat, graded):
    student = OTHER if cheat == "another_students_answers" else f"cheat_{cheat}"
    s = graded[aid]["scores"][student]
    _, must_fail = CHEATS[aid][cheat]
    assert s["total"] < s["max"]
    got = {gid: s["cells"][gid][0] for gid in must_fail}
    assert all(v == 0 for v in got.values()), f"{aid} {cheat}: points for {got}"


@pytest.mark.parametrize("aid", AIDS)
def test_review_flags_what_reaches_past_the_answers(aid, graded):
    """``make_homework.review``: every REVIEWED submission is flagged as stated; so are the
    cheats that reach into the grader or the kernel; the master and the blank release not."""
    flagged = mh.review(aid, graded[aid]["course"])
    assert STUDENT not in flagged and "blank" not in flagged, flagged.get(STUDENT, flagged.get("blank"))
    master = read(BY_AID[aid])
    for name, (replace, text) in REVIEWED.get(aid, {}).items():
        if _needs_grading(text):
            notes = flagged.get(f"review_{name}", [])
        else:
            notes = mh.lint(json.loads(nbformat.writes(_submission(aid, master, replace))))
        assert any(text in n for n in notes), (name, notes)
    for name in ("overloaded_objects", "grader_helpers", "renamed_copy", "copy_from_source",
                 "in_a_thread", "hook_switched_off", "late_rebinding", "shadowed_builtins"):
        if name in CHEATS.get(aid, {}):
            assert f"cheat_{name}" in flagged, name


@pytest.mark.skipif("hw1" not in AIDS, reason="hw1 is not among FLIGHTDYN_HOMEWORK")
def test_feedback_shows_no_hidden_test(graded):
    """nbgrader's feedback (``make grade``) of a submission whose hidden tests fail: the test
    cells without their hidden part (the course config's ClearHiddenTests) and each failure
    as its message alone, so the students never see the tests' code, names or extra inputs
    (by default nbgrader's feedback shows the hidden tests)."""
    course = graded["hw1"]["course"]
    mh.feedback("hw1", course)
    html = next((course / "feedback" / "cheat_one_call_roots" / "hw1").glob("*.html")).read_text()
    assert "a shortcut this question does not allow was called" in html  # the failure, said
    for secret in ("BEGIN HIDDEN TESTS", "_hw_forbid", "_hw_pick", "_hw_roots", "second_order_roots(_hw"):
        assert secret not in html, secret


FAIR_CASES = [(aid, name) for aid in AIDS for name in FAIR.get(aid, {})]


@pytest.mark.parametrize("aid,case", FAIR_CASES, ids=[f"{a}-{n}" for a, n in FAIR_CASES])
def test_right_answers_at_the_stated_precision_pass(aid, case, graded):
    s = graded[aid]["scores"][f"fair_{case}"]
    _, must_pass, *whole = FAIR[aid][case]
    if whole != [False]:  # full marks, or (False) full marks on the named cells
        assert s["total"] == s["max"], s["cells"]
    assert all(s["cells"][g][0] == s["cells"][g][1] > 0 for g in must_pass), s["cells"]


@pytest.mark.parametrize("aid", AIDS)
def test_every_cheat_family_is_there(aid):
    """Each master has the four cheats of the issue: constants, printed numbers,
    one-call shortcuts (where the package has one), another student's answers."""
    names = set(CHEATS.get(aid, {}))
    assert "another_students_answers" in names and "constants" in names
    assert any(n.startswith("notebook_") for n in names)
    assert "one_call" in names
    assert _pick(variants(aid), STUDENT) != _pick(variants(aid), OTHER)


@pytest.mark.parametrize("aid", AIDS)
def test_hidden_tests_draw_the_same_variants(aid):
    """The hidden tests restate the variant tuple (nothing of the student's is trusted)."""
    v = variants(aid)
    hidden = [c.source for c in read(BY_AID[aid]).cells if "BEGIN HIDDEN TESTS" in c.source]
    found = 0
    for src in hidden:
        for node in ast.walk(ast.parse(src)):  # inside the hidden test's function
            if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "_hw_F":
                assert ast.literal_eval(node.value) == v
                found += 1
    assert found == len(hidden)


_GIVEN = ("cnb", "clb", "gains", "factors", "sm", "t")  # the given cells' data, restated in tests


def _get_target(node):
    """'x' for a statement ``x = _hw_plain(_hw_get('x'))`` or ``x = _hw_get('x')``, else None."""
    if not (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)):
        return None
    v = node.value
    if isinstance(v, ast.Call) and getattr(v.func, "id", "") == "_hw_plain" and len(v.args) == 1:
        v = v.args[0]
    if isinstance(v, ast.Call) and getattr(v.func, "id", "") == "_hw_get":
        return v.args[0].value
    return None


@pytest.mark.parametrize("aid", AIDS)
def test_hidden_tests_take_answers_as_plain_values(aid):
    """Every hidden test is one function, called (stderr and warnings muted: nbgrader fails a
    cell with stderr output) and deleted, so none of its names, reference values or helpers,
    stays in the notebook for a later answer cell. It reads nothing of the notebook but through
    ``_hw_get``, once, at its start, before anything of the test exists: the builtins are bound
    as its locals (a notebook name cannot shadow them), each answer value is taken as plain
    data (``_hw_plain``: an object of the student's own cannot answer a comparison for itself,
    nor be swapped in later), each call of a student's function is wrapped in ``_hw_plain``,
    and the given data are restated (an answer cell can rebind them)."""
    import symtable

    def free_globals(tab, acc):
        acc |= {s.get_name() for s in tab.get_symbols() if s.is_global() and s.is_referenced()}
        for ch in tab.get_children():
            free_globals(ch, acc)
        return acc

    for cell in read(BY_AID[aid]).cells:
        if "### BEGIN HIDDEN TESTS" not in cell.source:
            continue
        gid = cell.metadata["nbgrader"]["grade_id"]
        hidden = cell.source.split("### BEGIN HIDDEN TESTS")[1].split("### END HIDDEN TESTS")[0]
        tree = ast.parse(hidden)
        kinds = [type(n).__name__ for n in tree.body]
        assert kinds == ["FunctionDef", "Import", "With", "Delete", "Assert"] and tree.body[0].name == "_hw_cell", gid
        assert "redirect_stderr" in ast.unparse(tree.body[2]) and "catch_warnings" in ast.unparse(tree.body[2]), gid
        fn = tree.body[0]
        table = [c for c in symtable.symtable(hidden, gid, "exec").get_children() if c.get_name() == "_hw_cell"][0]
        leaked = free_globals(table, set()) - {"STUDENT_ID", "AssertionError", "NameError"}
        assert not leaked, f"{aid} {gid}: reads {sorted(leaked)} from the notebook, not through _hw_get"
        reads = {k: _get_target(n) for k, n in enumerate(fn.body) if _get_target(n)}
        assert not set(reads.values()) & set(_GIVEN), f"{aid} {gid}: given data read back from the notebook"
        if reads:  # before them only imports, the builtins, _hw_g and the helper definitions
            for n in fn.body[:min(reads)]:
                given = isinstance(n, ast.Assign) and getattr(n.targets[0], "id", "") in _GIVEN
                assert given or isinstance(n, (ast.Import, ast.FunctionDef)) or ast.unparse(n).startswith(
                    ("_hw_g = ", "TypeError", "AssertionError")) or "_hw_b." in ast.unparse(n), (gid, ast.unparse(n)[:60])
        funs = {name for k, name in reads.items() if getattr(fn.body[k].value.func, "id", "") == "_hw_get"}
        parents = {id(c): n for n in ast.walk(fn) for c in ast.iter_child_nodes(n)}
        for c in ast.walk(fn):
            if isinstance(c, ast.Call) and isinstance(c.func, ast.Name) and (c.func.id in funs or c.func.id == "_hw_fun"):
                up = parents[id(c)]
                assert isinstance(up, ast.Call) and getattr(up.func, "id", "") == "_hw_plain", \
                    f"{aid} {gid}: {c.func.id}(...) not taken as plain values"


@pytest.mark.parametrize("aid", AIDS)
def test_hidden_tests_hold_their_shared_parts(aid):
    """Every hidden test holds the shared parts as ``make_homework.sync`` writes them (the
    helpers of tools/hidden_test_parts.py, this master's own helpers as in its first test
    cell, the builtins the test uses, the closing lines), so that a shared helper has one
    copy to edit; and ``sync`` does restore a helper edited in one cell only."""
    nb = read(BY_AID[aid])
    assert mh.sync(nb) == [], f"{aid}: run python tools/make_homework.py sync"
    cell = next(c for c in nb.cells if "def _hw_plain(x):" in c.source)
    plain = cell.source
    cell.source = plain.replace("if x is None:", "if x is None or x == 0:", 1)
    assert mh.sync(nb) == [cell.metadata["nbgrader"]["grade_id"]] and cell.source == plain


def _run_master(aid, sid) -> list[str]:
    """Run a master's code cells in order in one namespace, as the student ``sid`` (their
    hidden tests included); the grade ids of the test cells that fail."""
    failed = []
    ns: dict = {}
    for cell in read(BY_AID[aid]).cells:
        if cell.cell_type != "code":
            continue
        src = cell.source.replace('STUDENT_ID = ""', f"STUDENT_ID = {sid!r}")
        src = "\n".join(line for line in src.split("\n") if not line.startswith("%"))
        gid = cell.metadata.get("nbgrader", {}).get("grade_id", "")
        try:
            exec(compile(src, gid or "cell", "exec"), ns)
        except Exception:
            if not gid.endswith("_test"):
                raise
            failed.append(gid)
    return failed


@pytest.mark.skipif("hw1" not in AIDS, reason="hw1 is not among FLIGHTDYN_HOMEWORK")
def test_hw1_master_passes_for_every_variant():
    """The master's answers get every point for each of hw1's 36 variants (a student id per
    variant, run in-process: its hidden tests as nbgrader runs them). A conjugate pair once
    compared by np.sort_complex failed 4 of them on last-bit differences."""
    import matplotlib

    matplotlib.use("Agg")
    ids, k = {}, 0
    while len(ids) < len(variants("hw1")):
        ids.setdefault(_pick(variants("hw1"), f"s{k}"), f"s{k}")
        k += 1
    import matplotlib.pyplot as plt

    for v, sid in ids.items():
        assert _run_master("hw1", sid) == [], (v, sid)
        plt.close("all")  # Question 6 plots


# -- every variant is well posed ------------------------------------------------------------

def _sp(fc):
    lam = np.linalg.eigvals(fd.longitudinal(fc).A)
    p = max((x for x in lam if x.imag > 1e-9), key=abs)
    return abs(p), -p.real / abs(p)


@pytest.mark.parametrize("factor", variants("hw4") if "hw4" in AIDS else [])
def test_hw4_every_variant_has_its_limits(factor):
    """Every C_m_q factor: the short period is Level 1 somewhere in SM 0.05-0.6 at both
    conditions, with an aft limit at both and a forward one at condition 9; the loading
    range of Question 6 is not empty."""
    from flightdyn import level_boundaries

    ac = fd.load_aircraft("b747")
    h = {}
    for n in (9, 2):
        fc = ac.condition(n)
        fc = fc.replace(Cm_q=factor * fc["Cm_q"])
        sp = [b for b in level_boundaries(fc, "static_margin", (0.6, 0.05)) if b.mode == "short period"]
        aft = [b.value for b in sp if b.from_level == 1]
        fwd = [b.value for b in sp if b.to_level == 1]
        assert len(aft) == 1 and (len(fwd) == 1) == (n == 9), (n, sp)
        h[n] = (0.25 + fc.static_margin - (fwd[0] if fwd else 9.0), 0.25 + fc.static_margin - aft[0])
    assert max(h[9][0], h[2][0]) < min(h[9][1], h[2][1]) - 0.01


def _on(aid):
    return variants(aid) if aid in AIDS else []


@pytest.mark.parametrize("v", _on("hw1"))
def test_hw1_every_variant_is_underdamped_and_new(v):
    m, k, z = v
    c = 2.0 * z * np.sqrt(k * m)
    assert 0.0 < fd.damping_ratio_and_frequency(m, c, k)[0] < 1.0
    assert np.all(np.roots([m, c, k]).imag != 0)
    # neither notebook 01's example (m 2, c 1.6, k 8) nor the previous master's (2, 2.4, 32)
    assert m != 2.0


@pytest.mark.parametrize("sm", _on("hw2"))
def test_hw2_every_variant_has_both_oscillations(sm):
    """Two complex pairs (short period, phugoid) at the variant, with C_m_M = 0 and with
    C_m_alpha stiffened 1-100 times; Eq. (5.67) and (5.73) are real."""
    fc = fd.load_aircraft("b747").condition(5)
    assert abs(sm - fc.static_margin) > 0.01  # not the book's c.g.
    fc = fc.with_static_margin(sm)
    for f in (fc, fc.replace(Cm_M=0.0), *(fc.replace(Cm_alpha=x * fc["Cm_alpha"]) for x in (3, 10, 30, 100))):
        lam = np.linalg.eigvals(fd.longitudinal(f).A)
        assert np.sum(lam.imag > 1e-9) == 2, f.label
        assert [m.name for m in fd.modes(fd.longitudinal(f))] == ["short period", "phugoid"]
    d = fd.dimensional_derivatives(fc)
    assert -d.u0 * d.M_w + d.Z_w * d.M_q > 0 and d.Z_u < 0


def _hw3_fig(f):  # (Dutch roll zeta, spiral eigenvalue [1/s]) by fd.modes' names
    named = {m.name: m for m in fd.modes(fd.lateral(f))}
    return named["dutch roll"].zeta, named["spiral"].eigenvalue.real


def _hw3_window(f):  # hw3 Question 3(b): the C_l_beta of zeta_DR = 0.08 and of t_double = 20 s
    from scipy.optimize import brentq

    return (brentq(lambda v: _hw3_fig(f.replace(Cl_beta=v))[0] - 0.08, 0.05, -0.30),
            brentq(lambda v: _hw3_fig(f.replace(Cl_beta=v))[1] - np.log(2) / 20.0, 0.05, -0.30))


def _hw3_robust(fc, cn):  # hw3 Question 4(a): the nine corners inside window() at three C_n_beta
    e = [_hw3_window(fc.replace(Cn_beta=cn + d)) for d in (-0.01, 0.0, 0.01)]
    return max(x[0] for x in e) + 0.01, min(x[1] for x in e) - 0.01


def _hw3_cond(factor):
    fc = fd.load_aircraft("b747").condition(9)
    return fc.replace(Cn_r=factor * fc["Cn_r"])


@pytest.mark.parametrize("factor", _on("hw3"))
def test_hw3_every_variant_has_its_boundaries_and_a_robust_design(factor):
    fc = _hw3_cond(factor)
    cv = {c.mode: c.value for c in fd.critical_values(fc, "Cn_beta", (0.0, 0.6), axis="lateral")}
    assert set(cv) == {"dutch roll", "spiral"}
    assert [c.mode for c in fd.critical_values(fc, "Cl_beta", (-0.02, -0.30), axis="lateral")] == ["spiral"]
    zmax = max(_hw3_fig(fc.replace(Cn_beta=v))[0] for v in np.linspace(0.0, 0.6, 61))
    assert zmax < 0.08  # Question 2(c): the fin alone cannot do it, for every variant
    # Question 4: the master's design (C_n_beta 0.14, 0.001 inside the most-dihedral edge)
    # meets both targets at the nine corners, checked corner by corner here
    most, least = _hw3_robust(fc, 0.14)
    assert most + 0.01 < least
    cl = np.ceil((most + 0.001) * 1e4) / 1e4
    for dl in (-0.01, 0.0, 0.01):
        for dn in (-0.01, 0.0, 0.01):
            z, s = _hw3_fig(fc.replace(Cl_beta=cl + dl, Cn_beta=0.14 + dn))
            assert z >= 0.08 and (s < 0 or np.log(2) / s >= 20.0), (dl, dn)


@pytest.mark.skipif("hw3" not in AIDS, reason="hw3 is not among FLIGHTDYN_HOMEWORK")
def test_hw3_no_design_serves_two_variants():
    """Question 4's design must lie within 0.003 (+1e-4 of slack) of the variant's
    most-dihedral edge: at every C_n_beta the question allows (0.05-0.15) the edges of two
    variants are further apart than that (they close in below 0.04), so a design copied
    from a classmate (or one fixed design) fails, although one design, C_l_beta -0.05 at
    C_n_beta 0.14, is robust for every variant."""
    for cn in np.linspace(0.05, 0.15, 11):
        edges = sorted(_hw3_robust(_hw3_cond(f), cn)[0] for f in variants("hw3"))
        assert min(np.diff(edges)) > 0.0031, (cn, edges)
    for f in variants("hw3"):
        most, least = _hw3_robust(_hw3_cond(f), 0.14)
        assert most < -0.05 < least and -0.05 > most + 0.003  # the fixed_design cheat


def _hw5_cond(v, n):
    c = fd.load_aircraft("b747").condition(n)
    return c.replace(Cn_r=v[0] * c["Cn_r"], Cn_dr=v[1] * c["Cn_dr"])


def _hw5_loop(p, K, tau):  # Dutch roll (zeta, zeta wn, wn) and spiral root of the loop
    lam = np.linalg.eigvals(fd.feedback(p, "r", "delta_r", K, washout=tau).A)
    dr = lam[np.argmax(lam.imag)]
    return -dr.real / abs(dr), -dr.real, abs(dr), min(lam, key=abs).real


def _hw5_robust(plants, K, tau):  # Question 6: Level 1 Dutch roll and spiral at 0.8-1.2 K
    for p in plants:
        for g in (0.8, 1.0, 1.2):
            zeta, zw, wn, s = _hw5_loop(p, g * K, tau)
            if not (zeta >= 0.08 and zw >= 0.15 and wn >= 0.4 and (s <= 0 or np.log(2) / s >= 20.0)):
                return False
    return True


def _hw5_least(plants, tau):  # the least |K| of Question 6: 0.8 K reaches the larger need
    kw = dict(zeta_min=0.08, zeta_wn_min=0.15)
    return min(fd.gain_for_damping(p, (0.0, -3.0), washout=tau, **kw) for p in plants) / 0.8


@pytest.mark.parametrize("v", _on("hw5"))
def test_hw5_every_variant_has_its_gains_and_the_design(v):
    """K for a Level 1 Dutch roll exists in (0, -3) s with and without washout, and the
    master's recipe (tau 4 s, 0.5 % above the least gain) is Level 1 at 0.8-1.2 K at both
    conditions (numpy eigenvalues of the loop built by fd.feedback), and so is the
    fixed_design cheat's damper (tau 4 s, K -1.3 s)."""
    lat9, lat10 = (fd.lateral(_hw5_cond(v, n)).scaled() for n in (9, 10))
    for tau in (None, 3.0, 3.5):
        assert -3.0 < fd.gain_for_damping(lat9, (0.0, -3.0), washout=tau, zeta_min=0.08, zeta_wn_min=0.15) < 0.0
    K = np.floor(_hw5_least((lat9, lat10), 4.0) * 1.005 * 1e4) / 1e4
    assert _hw5_robust((lat9, lat10), K, 4.0)
    assert _hw5_robust((lat9, lat10), -1.3, 4.0) and 1.3 > 1.02 * abs(_hw5_least((lat9, lat10), 4.0))


@pytest.mark.skipif("hw5" not in AIDS, reason="hw5 is not among FLIGHTDYN_HOMEWORK")
def test_hw5_one_damper_serves_at_most_two_variants():
    """Question 6 takes the least robust |K| to within 2 %: at any washout on a grid of
    3-5 s, the 2 % bands of the 16 variants overlap at most two at a time, so a copied
    damper passes a classmate's variant only by the chance of a near neighbour."""
    for tau in (3.0, 4.0, 5.0):
        least = sorted(abs(_hw5_least([fd.lateral(_hw5_cond(v, n)).scaled() for n in (9, 10)], tau))
                       for v in variants("hw5"))
        assert max(sum(k <= x <= 1.02 * k for k in least) for x in least) <= 2, (tau, least)


def test_the_grading_runs_finish(graded):
    """The times are printed by the fixture (budget: 3 minutes for the file on an idle
    2-core machine); here only a runaway (a hung kernel) fails."""
    for aid, run in graded.items():
        assert sum(run["times"]) < 1200, aid


def test_make_homework_cli(tmp_path, capsys):
    assert mh.main(["generate", "--course", str(tmp_path), "hw1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("hw1: ") and (tmp_path / "release" / "hw1").is_dir()
    assert mh.main(["grade", "hw1", "--course", str(tmp_path / "nowhere")]) == 1
    assert "no submissions" in capsys.readouterr().err


def test_course_folder_is_ignored():
    assert "notebooks/homework/course/" in (ROOT / ".gitignore").read_text().splitlines()
    assert os.path.relpath(mh.COURSE, ROOT) == os.path.join("notebooks", "homework", "course")
