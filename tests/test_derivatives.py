import math

import pytest

import flightdyn as fd


@pytest.fixture(scope="module")
def d2(fc2):
    return fd.dimensional_derivatives(fc2)


# Eq. (5.51), printed to 4 significant figures / 4 decimals. Z_q and M_q come out
# -7.671 and -0.4378 from the tables (the notes print -7.674 and -0.4381, from
# slightly different rounding of u0 and Q): relative tolerance 1e-3 covers both.
# Z_u = -0.23055 rounds to -0.2305/-0.2306 at the boundary (the notes used
# C_L = 1.108 rounded up from 1.1076): tolerance 1e-4 there.
@pytest.mark.parametrize(
    "name, value, abs_tol",
    [
        ("X_u", -0.0212, 5e-5), ("X_w", 0.0466, 5e-5),
        ("Z_u", -0.2306, 1e-4), ("Z_w", -0.6038, 5e-5), ("Z_wdot", -0.0341, 5e-5),
        ("M_u", 0.0, 0.0), ("M_w", -0.0019, 5e-5), ("M_wdot", -0.0002, 5e-5),
    ],
)
def test_longitudinal_derivatives_eq_5_51(d2, name, value, abs_tol):
    assert getattr(d2, name) == pytest.approx(value, abs=abs_tol)


def test_pitch_rate_derivatives_eq_5_51(d2):
    assert d2.Z_q == pytest.approx(-7.674, rel=1e-3)  # Eq. (5.51)
    assert d2.M_q == pytest.approx(-0.4381, rel=1e-3)  # Eq. (5.51)


@pytest.mark.parametrize(
    "name, value",
    [
        ("Y_v", -0.0999), ("Y_p", 0.0), ("Y_r", 0.0),
        ("L_v", -0.0055), ("L_p", -1.0994), ("L_r", 0.2468),
        ("N_v", 0.0012), ("N_p", -0.0933), ("N_r", -0.2314),
    ],
)
def test_lateral_derivatives_eq_5_89(d2, name, value):
    assert getattr(d2, name) == pytest.approx(value, abs=5e-5)  # Eq. (5.89)


def test_inertia_ratios_eq_5_90(d2):
    assert d2.i_x == pytest.approx(-0.1559, abs=5e-5)  # Eq. (5.90)
    assert d2.i_z == pytest.approx(-0.0492, abs=5e-5)


def test_zwdot_and_zq_through_mu_eq_5_45_5_46(b747):
    # an independent route: Z_wdot = -C_L_alphadot / (2 mu), Z_q = -u0 C_L_q / (2 mu)
    for fc in b747:
        d = fd.dimensional_derivatives(fc)
        assert d.Z_wdot == pytest.approx(-fc["CL_alphadot"] / (2 * fc.mu))  # Eq. (5.45)
        assert d.Z_q == pytest.approx(-fc.u0 * fc["CL_q"] / (2 * fc.mu))  # Eq. (5.46)


def test_mach_terms_eq_5_74_5_75(b747):
    # condition 10 has every Mach derivative non-zero
    fc = b747.condition(10)
    d = fd.dimensional_derivatives(fc)
    base = fd.dimensional_derivatives(fc.replace(CD_M=0.0, CL_M=0.0, Cm_M=0.0))
    k = fc.Q * fc.S / (fc.mass * fc.u0)
    assert d.X_u - base.X_u == pytest.approx(-k * fc.mach * fc["CD_M"])  # Eq. (5.75)
    assert d.Z_u - base.Z_u == pytest.approx(-k * fc.mach * fc["CL_M"])  # Eq. (5.74)
    assert base.M_u == 0.0
    assert d.M_u == pytest.approx(fc.Q * fc.S * fc.cbar / (fc.Iy * fc.u0) * fc.mach * fc["Cm_M"])


def test_control_derivatives_signs(b747):
    for fc in b747:
        d = fd.dimensional_derivatives(fc)
        assert d.M_de < 0 and d.Z_de < 0  # trailing-edge-down elevator: nose down, lift up
        assert d.N_dr < 0 and d.Y_dr > 0
        assert (d.X_dT, d.Z_dT, d.M_dT) == (0.0, 0.0, 0.0)  # not tabulated


def test_units_are_documented_for_every_derivative(d2):
    names = set(d2.as_dict()) - {"u0", "g0", "theta0"}
    assert names == set(fd.DERIVATIVE_UNITS)


@pytest.mark.parametrize("change", [{"mach": 0.3}, {"altitude": 20000.0}, {"W": 450000.0}])
def test_what_if_derivatives_follow_the_new_trim(fc2, change):
    # issue 10 item 1: Table 5.1 / Eq. (5.74) by hand from the condition-2 coefficients
    # (C_D = 0.102, C_D_alpha = 0.66, C_L_M = C_D_M = 0), with the new Q, u0, m and
    # C_L = W/(QS) (no Mach terms at condition 2)
    fc = fc2.replace(**change)
    Q, S, u0, m = fc.Q, 5500.0, fc.u0, change.get("W", 564032.0) / 32.174
    CL = m * 32.174 / (Q * S)
    d = fd.dimensional_derivatives(fc)
    k = Q * S / (m * u0)
    assert d.Z_u == pytest.approx(-k * 2.0 * CL, rel=1e-12)  # Eq. (5.74) = -2 g0/u0
    assert d.Z_u == pytest.approx(-2.0 * 32.174 / u0, rel=1e-12)
    assert d.X_w == pytest.approx(k * (CL - 0.66), rel=1e-12)  # Table 5.1
    assert d.X_u == pytest.approx(-k * 2.0 * 0.102, rel=1e-12)  # Eq. (5.75)
    # Lanchester (5.76): zeta = C_D / (sqrt 2 C_L) with the new C_L
    lan = fd.lanchester_phugoid(fc)
    assert lan.zeta == pytest.approx(0.102 / (math.sqrt(2.0) * CL), rel=1e-12)
    assert lan.wn == pytest.approx(math.sqrt(2.0) * 32.174 / u0, rel=1e-12)


def test_as_derivatives_coerces_or_names_the_argument(fc2):
    d = fd.dimensional_derivatives(fc2)
    assert fd.as_derivatives(d) is d
    assert fd.as_derivatives(fc2) == d
    with pytest.raises(fd.InputError, match="^fc: expected a FlightCondition or Derivatives"):
        fd.as_derivatives(3)
    with pytest.raises(fd.InputError, match="^fc: expected a FlightCondition"):
        fd.dimensional_derivatives(d)


def test_replace_changes_only_the_named_derivatives(d2):
    # the notes' printed M_q of Eq. (5.51); every other derivative stays as computed
    d = d2.replace(M_q=-0.4381)
    assert d.M_q == -0.4381 and d2.M_q != -0.4381
    changed = {k for k, v in d.as_dict().items() if v != d2.as_dict()[k]}
    assert changed == {"M_q"}
    # the plant built from it uses the new M_q: A[2, 2] = M_q + M_wdot u0 (Eq. 5.47), and
    # M_q + M_wdot (u0 + Z_q) / (1 - Z_wdot) when the q-row of Eq. (5.44) is solved exactly
    assert fd.longitudinal(d, exact=False).A[2, 2] == pytest.approx(
        -0.4381 + d.M_wdot * d.u0, rel=1e-12)
    assert fd.longitudinal(d).A[2, 2] == pytest.approx(
        -0.4381 + d.M_wdot * (d.u0 + d.Z_q) / (1 - d.Z_wdot), rel=1e-12)


@pytest.mark.parametrize("bad, where", [({"M_qq": 1.0}, "M_qq"), ({"M_q": "x"}, "M_q"),
                                        ({"N_v": float("nan")}, "N_v")])
def test_replace_names_a_bad_argument(d2, bad, where):
    with pytest.raises(fd.InputError, match=where):
        d2.replace(**bad)


def test_m_alpha_is_the_pitch_stiffness_of_eq_5_67(fc2):
    d = fd.dimensional_derivatives(fc2)
    # M_alpha = u0 M_w = Q S cbar C_m_alpha / I_y (Table 5.1's M_w times u0), by hand
    assert d.M_alpha == pytest.approx(fc2.Q * fc2.S * fc2.cbar * fc2["Cm_alpha"] / fc2.Iy,
                                      rel=1e-12)
    assert d.M_alpha == pytest.approx(-0.54, abs=0.005)  # the notes' -M_alpha = 0.54
    assert d.replace(M_w=2 * d.M_w).M_alpha == pytest.approx(2 * d.M_alpha, rel=1e-15)
