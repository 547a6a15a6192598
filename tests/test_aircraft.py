import math
import re
import warnings

import pytest

import flightdyn as fd
from flightdyn.aircraft import DATA_DIR


def test_all_five_conditions_load(b747):
    assert list(b747.conditions) == ["2", "5", "7", "9", "10"]
    assert b747.name == "Boeing 747"
    for fc in b747:
        assert set(fd.COEFFICIENTS) <= set(fc.coefficients)
        assert (fc.S, fc.cbar, fc.b) == (5500.0, 27.3, 195.7)


def test_signs_restored_from_tables_5_3_and_5_4(b747):
    # cells whose leading "-." was lost in the notes' text
    assert b747.condition(7)["Cm_alpha"] == -0.629
    assert b747.condition(5)["CL_M"] == -0.0875
    assert b747.condition(10)["Cn_da"] == -0.0027
    assert b747.condition(10).Ixz == -0.35e6
    assert b747.condition(2)["Cy_beta"] == -0.96
    assert b747.condition(9)["Cn_r"] == -0.327
    assert b747.condition(2)["Cy_p"] == 0.0 and b747.condition(2)["Cy_r"] == 0.0  # Eq. (5.88)
    for fc in b747:  # physical sense: pitch stiffness, roll damping, yaw damping
        assert fc["Cm_alpha"] < 0 and fc["Cl_p"] < 0 and fc["Cn_r"] < 0 and fc["Cm_q"] < 0


def test_condition_2_flight_state_eq_5_48(fc2):
    assert fc2.u0 == pytest.approx(279.1, abs=0.05)  # Eq. (5.48)
    assert fc2.rho == pytest.approx(0.002377, abs=5e-7)
    assert fc2.mass == pytest.approx(564032.0 / 32.174)


def test_trim_lift_coefficient_eq_5_49(b747):
    # the worked example uses C_L = 1.108 (Eq. 5.49); Table 5.3 rounds it to 1.11
    assert b747.condition(2)["CL"] == pytest.approx(1.108, abs=5e-4)
    assert b747.condition(2).CL_table == 1.11
    for fc in b747:  # every tabulated C_L agrees with W/(QS) within its rounding
        assert fc["CL"] == pytest.approx(fc.W / (fc.Q * fc.S))
        assert abs(fc["CL"] - fc.CL_table) <= 0.005


def test_static_margin(fc2):
    assert fc2.static_margin == pytest.approx(1.26 / 5.70)  # Fig. 5.7 starts at 0.22
    fc = fc2.with_static_margin(0.05)
    assert fc.static_margin == pytest.approx(0.05)
    assert fc["Cm_alpha"] == pytest.approx(-5.70 * 0.05)
    assert fc2["Cm_alpha"] == -1.26  # the original is unchanged


def test_replace_changes_only_the_named_coefficient(fc2):
    fc = fc2.replace(Cl_beta=-0.30)
    assert fc["Cl_beta"] == -0.30
    assert {k: v for k, v in fc.coefficients.items() if k != "Cl_beta"} == {
        k: v for k, v in fc2.coefficients.items() if k != "Cl_beta"
    }


def test_replace_rejects_typos_and_nonphysical_values(fc2):
    with pytest.raises(fd.InputError, match="Cl_beta"):
        fc2.replace(Cl_bta=-0.3)
    with pytest.raises(fd.InputError, match="mach"):
        fc2.replace(mach=-0.2)
    with pytest.raises(fd.InputError, match="Cn_beta"):
        fc2.replace(Cn_beta="big")


def test_unknown_aircraft_and_condition(b747):
    with pytest.raises(fd.DataError, match="b74.*available.*b747"):
        fd.load_aircraft("b74")
    with pytest.raises(fd.InputError, match="condition 3.*2, 5, 7, 9, 10"):
        b747.condition(3)


# --- malformed data files: one clear error naming file, condition and field ------

BASE = (DATA_DIR / "b747.toml").read_text()


def _write(tmp_path, text):
    p = tmp_path / "plane.toml"
    p.write_text(text)
    return p


def _cond5_block(text):
    start = text.index("[conditions.5]")
    end = text.index("[conditions.7]")
    return start, end


def _edit(text, old, new, in_condition5=True):
    if in_condition5:
        s, e = _cond5_block(text)
        block = text[s:e]
        assert re.search(old, block, flags=re.M), old
        return text[:s] + re.sub(old, new, block, count=1, flags=re.M) + text[e:]
    return re.sub(old, new, text, count=1, flags=re.M)


@pytest.mark.parametrize(
    "old, new, field",
    [
        (r"^Cm_alpha = .*$", "", "Cm_alpha"),  # missing coefficient
        (r"^Iy = .*$", "", "Iy"),  # missing field
        (r"^CD = .*$", 'CD = "0.0393"', "CD"),  # not a number
        (r"^W = .*$", "W = 0.0", "W"),  # W <= 0
        (r"^Ix = .*$", "Ix = -18.4e6", "Ix"),  # non-positive inertia
        (r"^Iz = .*$", "Iz = 0.0", "Iz"),
        (r"^mach = .*$", "mach = 0.0", "mach"),  # Mach <= 0
        (r"^altitude = .*$", "altitude = 250000.0", "altitude"),  # outside the atmosphere
        (r"^altitude = .*$", "altitude = -100.0", "altitude"),
        (r"^Cn_beta = .*$", "Cn_beta = 0.147\nCn_betta = 0.1", "Cn_betta"),  # typo key
        (r"^alpha = .*$", "alpha = 6.80\nweight = 1.0", "weight"),  # unknown field
        (r"^Cl_p = .*$", "Cl_p = nan", "Cl_p"),  # non-finite
    ],
)
def test_bad_data_file_names_file_condition_and_field(tmp_path, old, new, field):
    path = _write(tmp_path, _edit(BASE, old, new))
    with pytest.raises(fd.DataError) as info:
        fd.load_aircraft(path)
    msg = str(info.value)
    assert str(path) in msg
    assert "condition 5" in msg
    assert field in msg
    assert "\n" not in msg  # one line


def test_typo_suggests_the_right_name(tmp_path):
    path = _write(tmp_path, _edit(BASE, r"^Cn_beta = .*$", "Cn_betta = 0.147"))
    with pytest.raises(fd.DataError, match="did you mean 'Cn_beta'"):
        fd.load_aircraft(path)


@pytest.mark.parametrize(
    "old, new, where",
    [
        (r"^S = .*$", "", "'S'"),
        (r"^b = .*$", "b = -195.7", "'b'"),
        (r"^\[geometry\]", "[geometry]\nspan = 1.0", "span"),
        (r"^name = .*$", "name = 3", "name"),
    ],
)
def test_bad_geometry_or_header(tmp_path, old, new, where):
    path = _write(tmp_path, _edit(BASE, old, new, in_condition5=False))
    with pytest.raises(fd.DataError, match=re.escape(where)):
        fd.load_aircraft(path)


def test_invalid_toml_names_the_file(tmp_path):
    path = _write(tmp_path, BASE + "\n[conditions.11\n")
    with pytest.raises(fd.DataError, match=re.escape(str(path)) + ".*TOML"):
        fd.load_aircraft(path)


def test_missing_file(tmp_path):
    with pytest.raises(fd.DataError, match="no such aircraft data file"):
        fd.load_aircraft(tmp_path / "nothing.toml")


def test_tabulated_cl_far_from_trim_warns(tmp_path):
    path = _write(tmp_path, _edit(BASE, r"^CL = .*$", "CL = 0.80"))
    with pytest.warns(UserWarning, match="condition 5.*CL = 0.8.*trim"):
        ac = fd.load_aircraft(path)
    assert ac.condition(5)["CL"] == pytest.approx(0.6796, abs=1e-3)  # trim value is used


def test_shipped_data_loads_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fd.load_aircraft("b747")


def test_condition_is_immutable(fc2):
    with pytest.raises(AttributeError):
        fc2.mach = 0.5
    with pytest.raises(TypeError):
        fc2.coefficients["CL"] = 1.0
    assert math.isclose(fc2["CL"], 1.1076, abs_tol=1e-4)


# --- what-ifs: every derived quantity follows the condition (issue 10 items 1, 10) ------------

R0 = 20_855_531.0  # earth radius of the 1976 standard atmosphere [ft]


def isa(z):
    """1976 standard atmosphere below 36,089 ft, written out here: (rho, a) at geometric
    altitude z [ft] (T0 = 518.67 R, lapse 0.00356616 R/ft, p0 = 2116.22 lbf/ft^2,
    R = 1716.49 ft lbf/(slug R), gamma = 1.4, g0 = 32.174 ft/s^2)."""
    h = R0 * z / (R0 + z)  # geopotential altitude
    T = 518.67 - 0.00356616 * h
    p = 2116.22 * (T / 518.67) ** (32.174 / (1716.49 * 0.00356616))
    return p / (1716.49 * T), math.sqrt(1.4 * 1716.49 * T)


@pytest.mark.parametrize("change", [{"mach": 0.3}, {"altitude": 20000.0}, {"W": 450000.0},
                                    {"mach": 0.4, "altitude": 10000.0, "W": 600000.0}])
def test_replace_recomputes_trim_cl_and_the_flight_state(fc2, change):
    # condition 2 of Table 5.3: W = 564,032 lbf, S = 5500 ft^2, M = 0.25, h = 0
    W = change.get("W", 564032.0)
    M = change.get("mach", 0.25)
    rho, a = isa(change.get("altitude", 0.0))
    u0 = M * a
    Q = 0.5 * rho * u0**2
    fc = fc2.replace(**change)
    assert fc.u0 == pytest.approx(u0, rel=2e-5)
    assert fc.Q == pytest.approx(Q, rel=5e-5)
    assert fc.mass == pytest.approx(W / 32.174, rel=1e-12)
    assert fc["CL"] == pytest.approx(W / (Q * 5500.0), rel=5e-5)  # trim C_L = W/(QS)
    assert fc.coefficients["CL"] == fc.CL_trim == fc["CL"]
    assert fc.static_margin == pytest.approx(1.26 / 5.70)
    assert fc.CL_table == 1.11  # the table value is only for the load-time check


def test_mach_0_3_is_the_issue_example(fc2):
    # issue 10: fc.replace(mach=0.3)["CL"] stayed 1.1076 while W/(QS) is 0.769
    assert fc2["CL"] == pytest.approx(1.1076, abs=1e-4)
    assert fc2.replace(mach=0.3)["CL"] == pytest.approx(0.769, abs=5e-4)
    assert fc2.replace(mach=0.3).replace(mach=0.25)["CL"] == pytest.approx(fc2["CL"])


def test_replace_cl_is_refused_with_an_explanation(fc2):
    with pytest.raises(fd.InputError, match="CL.*trim value W cos\\(theta0\\)/\\(Q S\\)"):
        fc2.replace(CL=1.2)


def test_climb_angle_sets_trim_cl_w_cos_gamma(fc2):
    gamma = math.radians(3.0)
    fc = fc2.replace(theta0=gamma)
    assert fc.theta0 == fc.gamma == gamma
    assert fc["CL"] == pytest.approx(564032.0 * math.cos(gamma) / (fc2.Q * 5500.0), rel=1e-12)
    for bad in (2.0, -1.6, "x"):
        with pytest.raises(fd.InputError, match="theta0"):
            fc2.replace(theta0=bad)


# --- what-ifs that leave the physical range are refused when they are made -----------

@pytest.mark.parametrize("changes, named, why", [
    ({"mach": 1e308}, "mach", "u0 = inf"),  # finite, positive, but u0 = M a overflows
    ({"mach": 1e200}, "mach", "Q = inf"),  # u0 finite, Q = rho u0^2 / 2 overflows (once raised)
    ({"Cl_p": 1e308}, "Cl_p", "L_p = inf"),  # the derivative overflows
    ({"S": 1e-320}, "S", "mu = inf"),  # a subnormal wing area: mu and trim C_L overflow
    # finite derivatives whose product M_wdot Z_w in the plant (5.52) overflows
    ({"Cm_alphadot": -1e300, "CL_alpha": 1e300}, "Cm_alphadot, CL_alpha", "plant is not finite"),
])
def test_replace_refuses_a_non_finite_plant(fc2, changes, named, why):
    with pytest.raises(fd.InputError) as info:
        fc2.replace(**changes)
    msg = str(info.value)
    assert f": {named}: " in msg and why in msg and "non-finite" in msg
    assert "\n" not in msg


@pytest.mark.parametrize("changes, named", [
    ({"mach": 0.0}, "mach"), ({"mach": -0.3}, "mach"), ({"mach": math.inf}, "mach"),
    ({"W": math.nan}, "W"), ({"Ix": -1.0}, "Ix"), ({"Cm_q": math.inf}, "Cm_q"),
    # no lift-curve slope: the static margin -Cm_alpha/CL_alpha once divided by zero
    ({"CL_alpha": 0.0}, "CL_alpha"), ({"CL_alpha": -4.0}, "CL_alpha"),
    # text is not a number (the data files do not take it either)
    ({"Cm_q": "-40"}, "Cm_q"), ({"mach": "0.5"}, "mach"),
])
def test_replace_refuses_a_non_physical_state(fc2, changes, named):
    with pytest.raises(fd.InputError, match=named):
        fc2.replace(**changes)


def test_large_but_finite_what_ifs_are_kept_and_give_finite_plants(fc2):
    # the plants are built when a derivative exceeds 1e100: these stay finite and pass
    new = fc2.replace(Cm_alpha=-1e200, Cm_alphadot=-1e200)
    assert new["Cm_alpha"] == -1e200
    import numpy as np
    assert np.all(np.isfinite(fd.longitudinal(new).A))
    assert fc2.replace(mach=0.9).u0 == pytest.approx(0.9 * fc2.speed_of_sound)
