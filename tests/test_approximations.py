import math

import numpy as np
import pytest

import flightdyn as fd


def test_short_period_eq_5_68(fc2):
    a = fd.short_period_approximation(fc2)
    # Eq. (5.68): wn = 0.897 (the notes' -M_alpha = 0.54 is rounded; we get 0.898)
    assert a.wn == pytest.approx(0.897, abs=1.5e-3)
    # The notes get zeta = 0.612 with M_wdot rounded to -0.0002 (M_alphadot = -0.056).
    # Unrounded M_wdot = -0.000244 gives M_alphadot = -0.068 and zeta = 0.617: we pin
    # the unrounded value and check the notes' arithmetic separately below.
    assert a.zeta == pytest.approx(0.6174, abs=5e-4)
    notes_zeta = -(-0.4381 - 0.056 + (-168.5) / 279.1) / (2 * 0.897)
    assert notes_zeta == pytest.approx(0.612, abs=5e-4)
    # the quadratic and the 2x2 matrix of Eq. (5.64) agree
    lam = a.modes[0].eigenvalue
    assert np.min(np.abs(np.linalg.eigvals(a.matrix) - lam)) < 1e-12


def test_short_period_error_vs_full_order(fc2):
    c = fd.compare(fd.short_period_approximation(fc2), fd.modes(fd.longitudinal(fc2)))
    assert 0 < c.wn_error < 2.5  # "over predicts ... by only about 1 per cent"
    assert -2 < c.zeta_error < 0  # "under predicts the damping ratio by less than 2 per cent"


def test_phugoid_eq_5_77(fc2):
    for a in (fd.phugoid_approximation(fc2), fd.lanchester_phugoid(fc2)):
        assert a.wn == pytest.approx(0.163, abs=5e-4)  # Eq. (5.77)
        assert a.zeta == pytest.approx(0.0651, abs=5e-5)
    c = fd.compare(fd.lanchester_phugoid(fc2), fd.modes(fd.longitudinal(fc2)))
    assert c.wn_error == pytest.approx(20, abs=3)  # "about 20 per cent"
    assert c.approx.zeta / c.full.zeta == pytest.approx(5, abs=0.2)  # "a factor of almost 5"


def test_phugoid_mach_terms_differ_from_lanchester(b747):
    fc = b747.condition(10)  # C_L_M and C_D_M non-zero: (5.73) and (5.76) differ
    a, b = fd.phugoid_approximation(fc), fd.lanchester_phugoid(fc)
    assert abs(a.wn - b.wn) / b.wn > 0.01
    d = fd.dimensional_derivatives(fc)
    assert a.wn == pytest.approx(math.sqrt(-d.g0 * d.Z_u / d.u0))  # Eq. (5.73)
    assert a.zeta == pytest.approx(-d.X_u / (2 * a.wn))


def test_roll_eq_5_103(fc2):
    a = fd.roll_approximation(fc2)
    assert a.eigenvalue.real == pytest.approx(-1.093, abs=5e-4)  # Eq. (5.103)
    c = fd.compare(a, fd.modes(fd.lateral(fc2)))
    assert 10 < c.eigenvalue_error < 12  # "a bit more than 10 per cent less"


def test_spiral_eq_5_110(fc2):
    a = fd.spiral_approximation(fc2)
    # Eq. (5.110) prints -0.178 from L_v, N_v rounded to -0.0055, 0.0012; unrounded
    # (-0.00552, 0.00118) give -0.1785
    assert a.eigenvalue.real == pytest.approx(-0.178, abs=1e-3)
    notes = -0.2314 - 0.2468 / -0.0055 * 0.0012
    assert notes == pytest.approx(-0.178, abs=5e-4)
    c = fd.compare(a, fd.modes(fd.lateral(fc2)))
    assert c.ratio.real == pytest.approx(4, abs=0.3)  # "almost four times"


def test_dutch_roll_bairstow_eq_5_123_5_124(fc2):
    a = fd.dutch_roll_approximation(fc2)
    # Eq. (5.123) prints 0.620 from N_v rounded to 0.0012; unrounded 0.00118 gives 0.617
    assert a.wn == pytest.approx(0.6169, abs=5e-4)
    notes_wn = math.sqrt(279.1 * ((-1.0994) * 0.0012 - (-0.0055) * (-0.0933)) / (-1.0994 - 0.2314))
    assert notes_wn == pytest.approx(0.620, abs=5e-4)
    assert a.zeta == pytest.approx(0.138, abs=5e-4)  # Eq. (5.124)
    c = fd.compare(a, fd.modes(fd.lateral(fc2)))
    assert c.wn_error == pytest.approx(-15, abs=3)  # "about 15 per cent less"
    assert c.zeta_error == pytest.approx(30, abs=3)  # "over predicted by almost 30 per cent"


def test_bairstow_on_a_known_cubic():
    # (lambda + 2)(lambda^2 + 0.2 lambda + 1): a lightly damped pair and a real root
    w = math.sqrt(0.99)
    a2, a1, a0 = np.poly([-2.0, complex(-0.1, w), complex(-0.1, -w)]).real[1:]
    c2, c1, c0 = fd.bairstow(a2, a1, a0)  # Eq. (5.118)
    wn = math.sqrt(c0 / c2)
    zeta = c1 / c2 / (2 * wn)
    assert wn == pytest.approx(1.0, rel=0.1)
    assert zeta == pytest.approx(0.1, rel=0.3)
    with pytest.raises(fd.InputError, match="a2"):
        fd.bairstow(0.0, 1.0, 1.0)


def test_approximation_table_every_condition(b747):
    for fc in b747:
        rows = fd.approximation_table(fc)
        names = {r.name for r in rows}
        assert {"short period", "roll", "spiral", "dutch roll"} <= names
        text = fd.format_comparisons(rows)
        assert "dutch roll" in text


def test_compare_without_the_mode_is_a_clear_error(fc2):
    with pytest.raises(fd.InputError, match="no 'dutch roll'"):
        fd.compare(fd.dutch_roll_approximation(fc2), fd.modes(fd.longitudinal(fc2)))
