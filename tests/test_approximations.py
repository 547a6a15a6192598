import dataclasses
import math

import numpy as np
import pytest

import flightdyn as fd


def test_short_period_eq_5_68(fc2):
    a = fd.short_period_approximation(fc2)
    # Eq. (5.68): wn = 0.897 (the notes' -M_alpha = 0.54 is rounded; we get 0.898)
    assert a.wn == pytest.approx(0.897, abs=1.5e-3)
    # Eq. (5.67) written out from the derivatives: wn^2 = Z_w M_q - u0 M_w,
    # 2 zeta wn = -(Z_w + M_q + u0 M_wdot) (an independent evaluation of the formula)
    d = fd.dimensional_derivatives(fc2)
    wn = math.sqrt(d.Z_w * d.M_q - d.u0 * d.M_w)
    assert a.wn == pytest.approx(wn, rel=1e-12)
    assert a.zeta == pytest.approx(-(d.Z_w + d.M_q + d.u0 * d.M_wdot) / (2 * wn), rel=1e-12)
    # the notes get zeta = 0.612 with M_wdot rounded to -0.0002 as printed in (5.51) and
    # wn rounded to 0.897 (we get 0.898: 0.1 %, so 7e-4 in zeta) on top of the printed
    # rounding 5e-4: the code with that rounded derivative gives the notes' value
    rounded = fd.short_period_approximation(dataclasses.replace(d, M_wdot=-0.0002))
    assert rounded.zeta == pytest.approx(0.612, abs=1.2e-3)
    assert a.zeta > rounded.zeta  # unrounded M_wdot = -0.000244 damps more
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
    # with L_v, N_v as printed in (5.89) the code gives the notes' -0.178
    d = dataclasses.replace(fd.dimensional_derivatives(fc2), L_v=-0.0055, N_v=0.0012)
    assert fd.spiral_approximation(d).eigenvalue.real == pytest.approx(-0.178, abs=5e-4)
    c = fd.compare(a, fd.modes(fd.lateral(fc2)))
    assert c.ratio.real == pytest.approx(4, abs=0.3)  # "almost four times"


def test_dutch_roll_bairstow_eq_5_123_5_124(fc2):
    a = fd.dutch_roll_approximation(fc2)
    # Eq. (5.123) prints 0.620 from N_v rounded to 0.0012; unrounded 0.00118 gives 0.617
    d = fd.dimensional_derivatives(fc2)
    # Eq. (5.120) written out: wn^2 = u0 (L_v N_p - L_p N_v) / (-(L_p + N_r))
    wn2 = d.u0 * (d.L_v * d.N_p - d.L_p * d.N_v) / (-(d.L_p + d.N_r))
    assert a.wn == pytest.approx(math.sqrt(wn2), rel=1e-12)
    assert a.wn == pytest.approx(0.617, abs=5e-4)
    # with N_v = 0.0012 as printed in (5.89) the code gives the notes' 0.620
    rounded = fd.dutch_roll_approximation(dataclasses.replace(d, N_v=0.0012))
    assert rounded.wn == pytest.approx(0.620, abs=5e-4)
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


def _companion(a2, a1, a0):
    """A 3x3 matrix whose characteristic polynomial is lambda^3 + a2 lambda^2 + a1 lambda + a0."""
    return np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-a0, -a1, -a2]])


def test_bairstow_factors_on_a_known_cubic():
    # (lambda + 2)(lambda^2 + 0.4 lambda + 1): r = 2, b = 0.4, c = 1, so by hand
    # a2 = 2.4, a1 = 1 + 2 x 0.4 = 1.8, a0 = 2 (Eq. 5.114); Bairstow (Eq. 5.118):
    # wn_B^2 = a0/a2 = 0.83333, 2 zeta_B wn_B = (a1 - a0/a2)/a2 = (1.8 - 0.83333)/2.4 = 0.402778
    f = fd.bairstow_factors(_companion(2.4, 1.8, 2.0))
    assert (f.r, f.wn, f.zeta) == pytest.approx((2.0, 1.0, 0.2), rel=1e-12)
    assert (f.b, f.c, f.b_over_r, f.c_over_r2) == pytest.approx((0.4, 1.0, 0.2, 0.25), rel=1e-12)
    assert f.frequency_factor == pytest.approx(math.sqrt(2.0 / 2.4), rel=1e-12)
    assert f.bairstow_wn == pytest.approx(math.sqrt(0.833333333333), rel=1e-9)
    assert f.damping_term == pytest.approx(0.4027777777778, rel=1e-9)
    # the same quadratic as fd.bairstow's coefficients
    c2, c1, c0 = fd.bairstow(2.4, 1.8, 2.0)
    assert f.bairstow_zeta == pytest.approx(c1 / c2 / (2 * math.sqrt(c0 / c2)), rel=1e-12)


@pytest.mark.parametrize("number", ["2", "5", "7", "9", "10"])
def test_bairstow_factors_give_the_dutch_roll_approximation(b747, number):
    """Eqs. (5.120)-(5.121) through the cubic's own roots equal the approximation's
    Bairstow quadratic at every condition (two routes to the same numbers)."""
    fc = b747.condition(number)
    approx = fd.dutch_roll_approximation(fc)
    f = fd.bairstow_factors(approx)
    assert f.bairstow_wn == pytest.approx(approx.wn, rel=1e-10)
    assert f.bairstow_zeta == pytest.approx(approx.zeta, rel=1e-10)
    # the cubic (5.114) is the matrix's characteristic polynomial: its real root is -r
    assert np.min(np.abs(np.linalg.eigvals(approx.matrix) + f.r)) < 1e-9


def test_bairstow_factors_reject_what_is_not_a_root_and_a_pair():
    with pytest.raises(fd.InputError, match="3x3"):
        fd.bairstow_factors(np.eye(4))
    with pytest.raises(fd.InputError, match="one real root and one complex pair"):
        fd.bairstow_factors(np.diag([-1.0, -2.0, -3.0]))
    with pytest.raises(fd.InputError, match="3x3 matrix"):
        fd.bairstow_factors("abc")


def test_spiral_boundary_closed_form(fc2):
    # Table 5.4, condition 2: Cl_beta = -0.221, Cn_r = -0.300, Cl_r = 0.101, Cn_beta = 0.150;
    # by hand: Cn_beta = (-0.221)(-0.300)/0.101 = 0.0663/0.101 = 0.656436,
    # Cl_beta = (0.101)(0.150)/(-0.300) = -0.0505 (Figs. 5.11, 5.12: about 0.6567, -0.051)
    assert fd.spiral_boundary(fc2, "Cn_beta") == pytest.approx(0.0663 / 0.101, rel=1e-12)
    assert fd.spiral_boundary(fc2, "Cl_beta") == pytest.approx(-0.0505, rel=1e-12)
    # the exact plant's boundary (brentq on its event function): the same to 1e-9
    for name, bounds in (("Cn_beta", (-0.07, 0.69)), ("Cl_beta", (-0.041, -0.561))):
        cv = [c for c in fd.critical_values(fc2, name, bounds, axis="lateral")
              if c.mode == "spiral"]
        assert len(cv) == 1
        assert cv[0].value == pytest.approx(fd.spiral_boundary(fc2, name), abs=1e-9)


@pytest.mark.parametrize("number", ["5", "9", "10"])
@pytest.mark.parametrize("name", ["Cl_beta", "Cn_beta", "Cl_r", "Cn_r"])
def test_spiral_boundary_makes_the_exact_spiral_neutral(b747, number, name):
    """Off the nominal path: at the boundary value the exact plant (Eq. 5.85) has a
    zero root, and the spiral's sign differs on the two sides."""
    fc = b747.condition(number)
    v = fd.spiral_boundary(fc, name)
    roots = np.linalg.eigvals(fd.lateral(fc.replace(**{name: v})).A)
    assert np.min(np.abs(roots)) < 1e-9
    step = 0.01 * max(abs(v), 0.01)
    signs = {np.sign(min(np.linalg.eigvals(fd.lateral(fc.replace(**{name: x})).A),
                         key=abs).real) for x in (v - step, v + step)}
    assert signs == {-1.0, 1.0}


def test_spiral_boundary_bad_input(fc2):
    with pytest.raises(fd.InputError, match="parameter"):
        fd.spiral_boundary(fc2, "Cy_beta")
    with pytest.raises(fd.InputError, match="Cl_r is 0"):
        fd.spiral_boundary(fc2.replace(Cl_r=0.0), "Cn_beta")
    with pytest.raises(fd.InputError, match="FlightCondition"):
        fd.spiral_boundary("b747", "Cn_beta")


@pytest.mark.parametrize("number", ["2", "5", "7", "9", "10"])
def test_approximation_table_compares_only_like_modes(b747, number):
    # issue 10 item 3: no row sets a pair against a real root (condition 7: 539 %)
    fc = b747.condition(number)
    rows = fd.approximation_table(fc)
    names = {r.name for r in rows}
    assert {"short period", "roll", "spiral", "dutch roll"} <= names
    full = {m.name: m for m in (*fd.modes(fd.longitudinal(fc)), *fd.modes(fd.lateral(fc)))}
    for r in rows:
        assert r.approx.oscillatory == r.full.oscillatory, r
        assert r.full.name == r.name and full[r.name].oscillatory == r.full.oscillatory
        if r.full.oscillatory:  # errors of like with like are bounded
            assert r.eigenvalue_error < 100
    text = fd.format_comparisons(rows)
    assert "dutch roll" in text
    assert len(rows) + len(rows.notes) == 6  # every approximation is a row or a note
    for note in rows.notes:
        assert f"note: {note}" in text


def test_condition_7_phugoid_is_left_out_with_a_note(b747):
    fc7 = b747.condition(7)
    full = fd.modes(fd.longitudinal(fc7))
    assert [m.oscillatory for m in full if m.name == "phugoid"] == [False, False]
    for approx in (fd.phugoid_approximation(fc7), fd.lanchester_phugoid(fc7)):
        assert approx.oscillatory
        with pytest.raises(fd.InputError, match="oscillatory pair but the full phugoid is 2 "
                                                "real roots"):
            fd.compare(approx, full)
    rows = fd.approximation_table(fc7)
    assert "phugoid" not in {r.name for r in rows}
    assert len(rows.notes) == 2 and all("phugoid" in n for n in rows.notes)
    assert "539" not in fd.format_comparisons(rows)


def test_approximation_and_mode_agree_on_wn_for_real_roots(fc2):
    # issue 10 item 9: an overdamped quadratic has real roots, so wn and zeta are None
    # as for a real Mode; an oscillatory one has Mode's wn and zeta
    d = fd.dimensional_derivatives(fc2)
    stiff = fd.short_period_approximation(dataclasses.replace(d, M_q=-20.0))  # zeta > 1
    assert not stiff.oscillatory and stiff.wn is None and stiff.zeta is None
    assert all(m.wn is None and m.eigenvalue.imag == 0 for m in stiff.modes)
    # the two real roots are those of the quadratic (5.65)
    b1 = -(d.Z_w - 20.0 + d.u0 * d.M_wdot)
    b0 = d.Z_w * -20.0 - d.u0 * d.M_w
    roots = np.sort(np.roots([1.0, b1, b0]).real)
    np.testing.assert_allclose(np.sort([m.eigenvalue.real for m in stiff.modes]), roots)
    sp = fd.short_period_approximation(fc2)
    assert sp.oscillatory and sp.wn == sp.modes[0].wn and sp.zeta == pytest.approx(
        sp.modes[0].zeta, rel=1e-12)


def test_lanchester_needs_a_flight_condition(fc2):
    d = fd.dimensional_derivatives(fc2)
    for f in (fd.short_period_approximation, fd.phugoid_approximation, fd.roll_approximation,
              fd.spiral_approximation, fd.dutch_roll_approximation):
        assert f(d).eigenvalue == f(fc2).eigenvalue  # the family takes both
    with pytest.raises(fd.InputError, match="^fc: lanchester_phugoid needs a FlightCondition"):
        fd.lanchester_phugoid(d)
    for f in (fd.short_period_approximation, fd.lanchester_phugoid, fd.approximation_table):
        with pytest.raises(fd.InputError, match="^fc"):
            f("fc2")


def test_compare_without_the_mode_is_a_clear_error(fc2):
    with pytest.raises(fd.InputError, match="no 'dutch roll'"):
        fd.compare(fd.dutch_roll_approximation(fc2), fd.modes(fd.longitudinal(fc2)))
