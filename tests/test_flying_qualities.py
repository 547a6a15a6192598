"""MIL-F-8785C flying qualities (issues 14, 20, 21).

Reference limits are written out here, not read from the data file: the Class III values
of issue 14, and the Class I, II (rated as II-L) and IV values read from a scan of the
standard (MIL-F-8785C, 5 Nov 1980: Table IV short-period damping, 3.2.1.2 phugoid,
Figs. 1-3 CAP and omega_sp floors, Table VI Dutch roll, Table VII roll-mode time constant,
Table VIII spiral, 3.3.1.4 coupled roll-spiral oscillation).
"""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.flying_qualities import (
    CATEGORIES,
    CLASSES,
    ROLL_SPIRAL_QUANTITY,
    _default_criteria,
    control_anticipation_parameter,
    format_level_table,
    level_name,
    load_criteria,
)

INF = math.inf
E = 1e-4  # "just inside / just outside" a limit

# (mode, quantity, category, value, expected level); extra quantities in EXTRA
CASES = []


def ladder(mode, quantity, categories, points):
    for cat in categories:
        for value, level in points:
            CASES.append((mode, quantity, cat, value, level))


# short-period damping, Table IV: A and C: L1 0.35-1.30, L2 0.25-2.00, L3 >= 0.15
ladder("short period", "zeta", "AC", [
    (0.35 + E, 1), (0.35 - E, 2), (1.30 - E, 1), (1.30 + E, 2), (0.25 + E, 2), (0.25 - E, 3),
    (2.00 - E, 2), (2.00 + E, 3), (0.15 + E, 3), (0.15 - E, 4), (5.0, 3)])
# Category B: 0.30-2.00, 0.20-2.00, >= 0.15
ladder("short period", "zeta", "B", [
    (0.30 + E, 1), (0.30 - E, 2), (2.00 - E, 1), (2.00 + E, 3), (0.20 + E, 2), (0.20 - E, 3),
    (0.15 + E, 3), (0.15 - E, 4)])
# CAP, Figs. 1-3: A 0.28-3.6 / 0.16-10; B 0.085-3.6 / 0.038-10; C 0.16-3.6 / 0.096-10
for cat, (l1, l2) in {"A": (0.28, 0.16), "B": (0.085, 0.038), "C": (0.16, 0.096)}.items():
    ladder("short period", "CAP", cat, [
        (l1 + E, 1), (l1 - E, 2), (3.6 - E, 1), (3.6 + E, 2), (l2 + E, 2), (l2 - E, 3),
        (10.0 - E, 2), (10.0 + E, 3)])
# omega_sp floors, Category A: Level 1 >= 1.0, Level 2 >= 0.6 rad/s
ladder("short period", "wn", "A", [(1.0 + E, 1), (1.0 - E, 2), (0.6 + E, 2), (0.6 - E, 3)])
# phugoid, 3.2.1.2: L1 zeta >= 0.04, L2 zeta >= 0, L3 time to double >= 55 s
ladder("phugoid", "zeta", "ABC", [(0.04 + E, 1), (0.04 - E, 2), (0.0 + E, 2), (-E, 3)])
ladder("phugoid", "t_double", "ABC", [(INF, 1), (55.0 + E, 1), (55.0 - E, 4)])
# Dutch roll, Table VI minimum zeta / zeta*wn / wn; L2 (all) 0.02 / 0.05 / 0.4; L3 0 / - / 0.4
for cat, (z1, zw1) in {"A": (0.19, 0.35), "B": (0.08, 0.15), "C": (0.08, 0.10)}.items():
    ladder("dutch roll", "zeta", cat, [(z1 + E, 1), (z1 - E, 2), (0.02 + E, 2), (0.02 - E, 3),
                                        (E, 3), (-E, 4)])
    ladder("dutch roll", "zeta_wn", cat, [(zw1 + E, 1), (zw1 - E, 2), (0.05 + E, 2),
                                           (0.05 - E, 3), (-E, 4)])
    ladder("dutch roll", "wn", cat, [(0.4 + E, 1), (0.4 - E, 4)])
# roll-mode time constant, Table VII: maximum 1.4 / 3.0 / 10 s
ladder("roll", "tau", "ABC", [(1.4 - E, 1), (1.4 + E, 2), (3.0 - E, 2), (3.0 + E, 3),
                              (10.0 - E, 3), (10.0 + E, 4), (INF, 4)])
# spiral, Table VIII: minimum time to double A and C 12 / 8 / 4 s, B 20 / 8 / 4 s; stable: L1
ladder("spiral", "t_double", "AC", [(INF, 1), (12 + E, 1), (12 - E, 2), (8 + E, 2), (8 - E, 3),
                                    (4 + E, 3), (4 - E, 4)])
ladder("spiral", "t_double", "B", [(INF, 1), (20 + E, 1), (20 - E, 2), (8 + E, 2), (8 - E, 3),
                                   (4 + E, 3), (4 - E, 4)])


@pytest.mark.parametrize("mode, quantity, category, value, level", CASES)
def test_each_limit_just_inside_and_outside(mode, quantity, category, value, level):
    # wn = 1 rad/s and |phi/beta| = 0 keep the Dutch-roll zeta*wn minimum at its table value
    extra = {"wn": 1.0, "phi_beta": 0.0} if (mode, quantity) == ("dutch roll", "zeta_wn") else {}
    got = fd.rate_mode(mode, category, "III", **{quantity: value}, **extra)
    assert got[quantity] == level


def test_short_period_wn_floor_not_applied_in_category_b():
    # Fig. 2 (Category B) has no omega_sp floor
    assert "wn" not in fd.rate_mode("short period", "B", wn=0.1)


def test_dutch_roll_phi_beta_raises_the_zeta_wn_minimum():
    # Table VI note: when wn^2 |phi/beta| > 20 (rad/s)^2 the minimum rises by
    # 0.014 / 0.009 / 0.005 (wn^2 |phi/beta| - 20) for Levels 1 / 2 / 3.
    wn, phi_beta = 2.0, 10.0  # wn^2 |phi/beta| = 40, excess 20
    l1 = 0.15 + 0.014 * 20  # Category B: 0.43 rad/s
    l2 = 0.05 + 0.009 * 20  # 0.23
    l3 = 0.0 + 0.005 * 20  # 0.10
    for value, level in [(l1 + E, 1), (l1 - E, 2), (l2 + E, 2), (l2 - E, 3), (l3 + E, 3),
                         (l3 - E, 4)]:
        got = fd.rate_mode("dutch roll", "B", zeta_wn=value, wn=wn, phi_beta=phi_beta)
        assert got["zeta_wn"] == level, value
    # below the threshold nothing changes: wn^2 |phi/beta| = 4 * 4.9 = 19.6
    assert fd.rate_mode("dutch roll", "B", zeta_wn=0.15 + E, wn=2.0, phi_beta=4.9)["zeta_wn"] == 1


def test_class_iii_dutch_roll_zeta_need_not_exceed_0_7():
    # Class III: zeta_d = 0.7 meets the zeta*wn minimum. At wn = 0.45 rad/s, Category A:
    # 0.7 * 0.45 = 0.315 < 0.35, so zeta*wn = 0.316 is Level 1, 0.314 Level 2.
    assert fd.rate_mode("dutch roll", "A", zeta_wn=0.316, wn=0.45)["zeta_wn"] == 1
    assert fd.rate_mode("dutch roll", "A", zeta_wn=0.314, wn=0.45)["zeta_wn"] == 2


def test_rate_mode_bad_input():
    with pytest.raises(fd.InputError, match="category"):
        fd.rate_mode("roll", "D", tau=1.0)
    with pytest.raises(fd.InputError, match="mode"):
        fd.rate_mode("tuck", "B", tau=1.0)
    with pytest.raises(fd.InputError, match="quantities"):
        fd.rate_mode("roll", "B", zeta=1.0)
    # nan rates nothing (it once got Level 3 as a CAP and beyond Level 3 as a tau)
    for mode, q in (("short period", "CAP"), ("roll", "tau"), ("phugoid", "t_double")):
        with pytest.raises(fd.InputError, match=f"^{q}: expected a number or"):
            fd.rate_mode(mode, "B", **{q: math.nan})
    assert fd.rate_mode("phugoid", "B", t_double=math.inf)["t_double"] == 1


# -- the 747 ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def ac():
    return fd.load_aircraft("b747")


def test_data_file_classes_and_categories(ac):
    # issue 14: Class III; condition 2 powered approach Category C, 5-10 cruise Category B
    assert ac.aircraft_class == "III"
    assert {fc.number: fc.category for fc in ac} == {"2": "C", "5": "B", "7": "B", "9": "B",
                                                     "10": "B"}
    assert all(fc.category_reason for fc in ac)


def test_hand_check_condition_5(ac):
    """Condition 5 (20,000 ft, M = 0.5, Category B), the modes of the exact plants:
    short period  lambda = -0.45692 +/- 0.9106i: wn = 1.0188 rad/s, zeta = 0.4485
    phugoid       lambda = -0.00201 +/- 0.0863i: zeta = 0.0233
    dutch roll    lambda = -0.07299 +/- 0.8565i: wn = 0.8596, zeta = 0.0849, zeta*wn = 0.0730
    roll          lambda = -0.74191: tau_R = 1/0.74191 = 1.348 s
    spiral        lambda = -0.01788: stable (no time to double)
    n/alpha = Q S C_L_alpha / W: rho = 0.0012673 slug/ft^3, a = 1036.9 ft/s (1976 atmosphere
    at 20,000 ft), u0 = 518.5 ft/s, Q = 170.3 lbf/ft^2, so 170.3 * 5500 * 4.67 / 636636 =
    6.87 g/rad and CAP = 1.0188^2 / 6.87 = 0.151.
    Category B: zeta_sp 0.4485 in [0.30, 2.00] -> 1; CAP 0.151 in [0.085, 3.6] -> 1;
    phugoid 0.0233 < 0.04 but >= 0 -> 2; Dutch roll zeta 0.0849 >= 0.08 -> 1 but
    zeta*wn 0.0730 < 0.15 (>= 0.05) -> 2; omega_n 0.86 >= 0.4; tau_R 1.348 <= 1.4 -> 1;
    spiral stable -> 1.
    """
    fq = fd.flying_qualities(ac.condition(5))
    assert fq.category == "B" and fq.aircraft_class == "III"
    assert fq.levels == {"short period": 1, "phugoid": 2, "dutch roll": 2, "roll": 1, "spiral": 1}
    assert fq.level == 2
    assert fq.n_alpha == pytest.approx(170.3 * 5500 * 4.67 / 636636, rel=2e-3)
    assert fq.cap == pytest.approx(1.0188**2 / 6.871, rel=2e-3)
    assert fq.criterion("dutch roll", "zeta_wn").value == pytest.approx(0.07299, abs=2e-5)
    assert fq.criterion("roll", "tau").value == pytest.approx(1 / 0.74191, rel=1e-4)
    assert fq.criterion("spiral", "t_double").value == math.inf
    assert fq.limiting("dutch roll").quantity == "zeta_wn"


def test_every_condition_is_rated(ac):
    for fc in ac:
        fq = fd.flying_qualities(fc)
        assert set(fq.levels) == {"short period", "phugoid", "dutch roll", "roll", "spiral"}
        assert fq.level == max(fq.levels.values())
        assert fq.category == fc.category
        assert all(isinstance(c, fd.Criterion) for c in fq.criteria)


def test_one_axis_rates_that_axis_alone_with_the_same_criteria(ac):
    """axis='longitudinal'/'lateral' (what a slider of one axis needs): the criteria of
    that axis' modes equal the full rating's, at every condition and at what-ifs that
    split or destabilise the modes; the other axis' modes are neither solved nor rated."""
    what_ifs = [fc for c in ac for fc in (c, c.replace(Cn_beta=-0.05), c.replace(Cl_beta=-0.5))]
    what_ifs += [c.with_static_margin(-0.05) for c in ac]
    for fc in what_ifs:
        full = fd.flying_qualities(fc)
        for axis, names in (("longitudinal", {"short period", "phugoid", "third oscillatory"}),
                            ("lateral", {"dutch roll", "roll", "spiral"})):
            one = fd.flying_qualities(fc, axis=axis)
            assert set(one.levels) <= names and set(one.levels) == set(full.levels) & names
            # repr: a criterion of a split mode holds nan, and nan != nan
            assert repr(one.criteria) == repr(tuple(c for c in full.criteria
                                                    if c.mode in names)), fc.label
            plant = fd.longitudinal(fc) if axis == "longitudinal" else fd.lateral(fc).scaled()
            assert [m.name for m in one.modes] == [m.name for m in fd.modes(plant)]
            np.testing.assert_allclose([m.eigenvalue for m in one.modes],
                                       [m.eigenvalue for m in fd.modes(plant)], rtol=1e-12)
        lon = fd.flying_qualities(fc, axis="longitudinal")
        assert lon.cap == full.cap and math.isnan(fd.flying_qualities(fc, axis="lateral").cap)
    with pytest.raises(fd.InputError, match=r"^axis: expected 'longitudinal' or 'lateral'"):
        fd.flying_qualities(ac.condition(2), axis="vertical")


def test_category_argument_overrides_the_data_file(ac):
    fc = ac.condition(2)  # Category C: zeta_sp 0.625, CAP = 0.8816^2 / 5.146 = 0.151
    assert fd.flying_qualities(fc).criterion("short period", "CAP").level == 2  # < 0.16
    assert fd.flying_qualities(fc, "B").criterion("short period", "CAP").level == 1  # >= 0.085
    # Category A: omega_sp = 0.8816 < 1.0 rad/s -> Level 2; CAP 0.151 < 0.16 -> Level 3
    fa = fd.flying_qualities(fc, "A")
    assert fa.criterion("short period", "wn").level == 2
    assert fa.criterion("short period", "CAP").level == 3
    assert fa.levels["short period"] == 3 and fa.limiting("short period").quantity == "CAP"


def test_tuck_mode_uses_time_to_double(ac):
    # condition 7: the phugoid is two real roots, -0.01104 and +0.00511 1/s: time to double
    # ln 2 / 0.00511 = 135.7 s >= 55 s -> Level 3 (the unstable real phugoid rule)
    fq = fd.flying_qualities(ac.condition(7))
    assert fq.criterion("phugoid", "t_double").value == pytest.approx(math.log(2) / 0.0051058,
                                                                      rel=1e-4)
    assert fq.levels["phugoid"] == 3
    # a stronger tuck (C_m_M = -0.4): root +0.0774 1/s, time to double 9.0 s < 55 s
    fq = fd.flying_qualities(ac.condition(7).replace(Cm_M=-0.4))
    assert fq.levels["phugoid"] == fd.BEYOND_LEVEL_3


def test_stable_real_phugoid_is_level_1(ac):
    # condition 5 with C_D_M = 4: the phugoid splits into two stable real roots
    fc = ac.condition(5).replace(CD_M=4.0)
    fq = fd.flying_qualities(fc)
    ph = [m for m in fq.modes if m.name == "phugoid"]
    assert len(ph) == 2 and all(not m.oscillatory and m.stable for m in ph)
    l1, l2 = (m.eigenvalue.real for m in ph)
    assert fq.criterion("phugoid", "zeta").value == pytest.approx(
        -(l1 + l2) / (2 * math.sqrt(l1 * l2)))  # Eq. (5.10) equivalent, >= 1
    assert fq.levels["phugoid"] == 1


def test_split_unstable_dutch_roll_is_beyond_level_3(ac):
    # C_n_beta = -0.3: directionally unstable, the Dutch roll is two real roots of opposite
    # sign (no natural frequency)
    fq = fd.flying_qualities(ac.condition(5).replace(Cn_beta=-0.3))
    dr = [m for m in fq.modes if m.name == "dutch roll"]
    assert len(dr) == 2 and not dr[0].oscillatory
    assert fq.levels["dutch roll"] == fd.BEYOND_LEVEL_3


def test_unstable_spiral_condition_10(ac):
    # condition 10: spiral lambda = +0.00458 1/s, time to double 151.4 s >= 20 s -> Level 1
    fq = fd.flying_qualities(ac.condition(10))
    assert fq.criterion("spiral", "t_double").value == pytest.approx(151.386, rel=1e-4)
    assert fq.levels["spiral"] == 1


def test_table_is_fixed_decimal_and_names_the_limiting_criterion(ac):
    text = fd.flying_qualities(ac.condition(5)).table()
    line = next(ln for ln in text.splitlines() if ln.startswith("dutch roll    zeta_wn"))
    assert "0.073" in line and line.rstrip().endswith("<")
    assert "worst: Level 2" in text
    html = fd.flying_qualities(ac.condition(5))._repr_html_()
    assert html.count("<tr") == len(fd.flying_qualities(ac.condition(5)).criteria) + 1


def test_missing_category_is_a_clear_error(ac, tmp_path):
    src = open(ac.source, encoding="utf-8").read().replace('category = "C"', "")
    f = tmp_path / "b747.toml"
    f.write_text(src, encoding="utf-8")
    fc = fd.load_aircraft(f).condition(2)
    assert fc.category == ""
    with pytest.raises(fd.InputError, match="category"):
        fd.flying_qualities(fc)
    assert fd.flying_qualities(fc, "C").levels == fd.flying_qualities(ac.condition(2)).levels


def test_bad_category_in_data_file(ac, tmp_path):
    src = open(ac.source, encoding="utf-8").read().replace('category = "C"', 'category = "D"')
    f = tmp_path / "b747.toml"
    f.write_text(src, encoding="utf-8")
    with pytest.raises(fd.DataError, match="category"):
        fd.load_aircraft(f)


def test_criteria_file_is_complete_for_every_class():
    spec = _default_criteria()
    for c in spec.criteria:
        assert c.source.startswith("MIL-F-8785C"), c.key
    keys = {(c.mode, c.quantity) for c in spec.criteria}
    assert keys == {("short period", "zeta"), ("short period", "CAP"), ("short period", "wn"),
                    ("phugoid", "zeta"), ("phugoid", "t_double"), ("dutch roll", "zeta"),
                    ("dutch roll", "zeta_wn"), ("dutch roll", "wn"), ("roll", "tau"),
                    ("spiral", "t_double"), ("roll-spiral", "zeta_wn")}
    # every criterion that applies to Class III in a category applies to every class there
    # (Fig. 2 has no omega_sp floor in Category B, for any class)
    for c in spec.criteria:
        for cat in "ABC":
            have = {cls for cls in CLASSES if (cls, cat) in c.limits}
            assert have in (set(), {"I", "II", "III", "IV"}), (c.key, cat, have)
    wn = next(c for c in spec.criteria if (c.mode, c.quantity) == ("short period", "wn"))
    assert ("III", "B") not in wn.limits
    # Fig. 3: the Class I, II-C, IV Level 1 floor lies between grid lines (read 0.86-0.87
    # rad/s): flagged; the Class II-L / III floors 0.7 / 0.4 lie on grid lines
    assert wn.limits[("I", "C")].confirmed is False and wn.limits[("IV", "C")].confirmed is False
    assert wn.limits[("III", "C")].confirmed and wn.limits[("II", "C")].confirmed


def test_malformed_criteria_file(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('[criteria.x]\nmode = "roll"\nquantity = "tau"\nunit = "s"\nsource = "s"\n'
                 '[criteria.x.III.B]\nlevels = [[0, 1], [0, 2]]\n', encoding="utf-8")
    with pytest.raises(fd.DataError, match=r"criteria\.x\.III\.B"):
        load_criteria(f)


# -- the map and the boundaries ----------------------------------------------------------

def worst(levels, modes):
    return max(levels[m] for m in modes)


def test_map_agrees_with_flying_qualities_at_random_points(ac):
    fc = ac.condition(5)
    v1, v2 = np.linspace(-0.5, 0.05, 60), np.linspace(-0.05, 0.4, 50)
    lmap = fd.flying_qualities_map(fc, "Cl_beta", v1, "Cn_beta", v2)
    assert lmap.levels.shape == (50, 60)
    rng = np.random.default_rng(14)
    for i, j in zip(rng.integers(50, size=60), rng.integers(60, size=60)):
        fq = fd.flying_qualities(fc.replace(Cl_beta=v1[j], Cn_beta=v2[i]))
        assert lmap.levels[i, j] == worst(fq.levels, ("dutch roll", "roll", "spiral"))
        assert lmap.mode_levels["dutch roll"][i, j] == fq.levels["dutch roll"]
    assert len(np.unique(lmap.levels)) >= 3  # the map is not trivially constant


def test_longitudinal_map_agrees(ac):
    fc = ac.condition(9)
    v1, v2 = np.linspace(0.3, -0.02, 25), np.linspace(-40, -5, 20)
    lmap = fd.flying_qualities_map(fc, "static_margin", v1, "Cm_q", v2)
    rng = np.random.default_rng(3)
    for i, j in zip(rng.integers(20, size=30), rng.integers(25, size=30)):
        fq = fd.flying_qualities(fc.with_static_margin(v1[j]).replace(Cm_q=v2[i]))
        assert lmap.levels[i, j] == worst(fq.levels, ("short period", "phugoid"))


def test_map_bad_input(ac):
    fc = ac.condition(5)
    with pytest.raises(fd.InputError, match="parameter2"):
        fd.flying_qualities_map(fc, "Cl_beta", [0.1], "Cm_q", [1.0])
    with pytest.raises(fd.InputError, match="parameter1"):
        fd.flying_qualities_map(fc, "Clbeta", [0.1], "Cn_beta", [1.0])


def test_level_boundaries_agree_with_a_dense_sweep(ac):
    fc = ac.condition(5)
    bounds = fd.level_boundaries(fc, "Cl_beta", (-0.5, 0.05), n=101)
    assert bounds and all(isinstance(b, fd.LevelBoundary) for b in bounds)
    values = np.linspace(-0.5, 0.05, 1101)
    dense = [fd.flying_qualities(fc.replace(Cl_beta=v)).levels for v in values]
    for mode in ("dutch roll", "roll", "spiral"):
        lv = np.array([d[mode] for d in dense])
        changes = values[1:][lv[1:] != lv[:-1]]
        found = [b for b in bounds if b.mode == mode]
        assert len(found) == len(changes), mode
        for b, c in zip(found, changes):
            assert abs(b.value - c) <= values[1] - values[0]
            # the level on either side, just off the refined value
            before = fd.flying_qualities(fc.replace(Cl_beta=b.value - 1e-7)).levels[mode]
            after = fd.flying_qualities(fc.replace(Cl_beta=b.value + 1e-7)).levels[mode]
            assert (before, after) == (b.from_level, b.to_level)


def test_level_boundary_on_a_closed_form(ac):
    # the roll time constant crosses 1.4 s exactly where the roll root is -1/1.4 1/s
    fc = ac.condition(5)
    (b,) = [b for b in fd.level_boundaries(fc, "Cl_p", (-0.5, -0.1)) if b.mode == "roll"
            and b.quantity == "tau" and {b.from_level, b.to_level} == {1, 2}]
    roll = [m for m in fd.modes(fd.lateral(fc.replace(Cl_p=b.value))) if m.name == "roll"][0]
    assert roll.eigenvalue.real == pytest.approx(-1 / 1.4, abs=1e-8)


def test_mode_table_level_column(ac):
    # the mode tables get a Level column from fq.levels (condition 7: tuck mode Level 3)
    fc = ac.condition(7)
    fq = fd.flying_qualities(fc)
    text = fd.format_mode_table(fd.modes(fd.longitudinal(fc)), levels=fq.levels)
    lines = text.splitlines()
    assert lines[0].split()[-1] == "Level"
    assert [ln.split()[-1] for ln in lines[2:]] == ["1", "3", "3"]  # short period, 2 x phugoid
    plain = fd.format_mode_table(fd.modes(fd.longitudinal(fc)))
    assert "Level" not in plain
    html = fd.ModeTable(fd.modes(fd.lateral(fc)), levels={"dutch roll": 4})._repr_html_()
    assert "<th>Level</th>" in html and "<td>beyond 3</td>" in html and "<td>-</td>" in html


def test_level_summary_of_the_five_conditions(ac):
    text = fd.format_level_summary([fd.flying_qualities(fc) for fc in ac])
    rows = {ln.split()[0]: ln for ln in text.splitlines()[2:]}
    assert list(rows) == ["2", "5", "7", "9", "10"]
    # condition 9: Dutch roll zeta*wn = 0.0445 rad/s < 0.05 (Level 2 minimum) -> Level 3
    assert "3 (zeta_wn)" in rows["9"] and rows["9"].split()[-1] == "3"
    with pytest.raises(fd.InputError, match="ratings"):
        fd.format_level_summary([])


def test_phi_beta_from_the_dutch_roll_eigenvector(ac):
    # |phi/beta| of the Dutch-roll eigenvector of the scaled plant (beta, p, phi, r),
    # computed here with numpy's eigenvectors
    fc = ac.condition(2)
    plant = fd.lateral(fc).scaled()
    lam, vec = np.linalg.eig(plant.A)
    k = int(np.argmax(lam.imag))  # the Dutch-roll root with Im > 0 (the only pair)
    phi_beta = abs(vec[2, k]) / abs(vec[0, k])
    fq = fd.flying_qualities(fc)
    assert fq.phi_beta == pytest.approx(phi_beta, rel=1e-9)
    # wn^2 |phi/beta| = 0.7477^2 * |phi/beta| is below 20 (rad/s)^2: Table VI's minimum holds
    assert fq.criterion("dutch roll", "zeta_wn").bounds[0][0] == pytest.approx(0.10)


# -- the coupled roll-spiral oscillation, MIL-F-8785C 3.3.1.4 ------------------------------
# "For Flight Phases which involve more than gentle maneuvering, such as CO and GA, the
# airplane characteristics shall not exhibit a coupled roll-spiral mode ... A coupled
# roll-spiral mode will be permitted for Category B and C Flight Phases provided the product
# of frequency and damping ratio exceeds the following requirements: Level 1 0.5, Level 2
# 0.3, Level 3 0.15 rad/s." (the scan of the standard, p. 23). No class is named.

def _roll_spiral(fq, eigenvalue):
    """The roll-spiral pair of fq, checked against the eigenvalue written in the test;
    returns zeta_RS omega_RS = -Re(lambda) computed here (Eq. 5.55)."""
    (rs,) = [m for m in fq.modes if m.name == "roll-spiral"]
    assert rs.eigenvalue == pytest.approx(eigenvalue, abs=2e-5)
    zwn = -eigenvalue.real  # zeta omega_n of lambda = -zeta wn + i wn sqrt(1 - zeta^2)
    for mode in ("roll", "spiral"):
        c = fq.criterion(mode, ROLL_SPIRAL_QUANTITY)
        assert c.value == pytest.approx(zwn, abs=2e-5)
        assert c.source.startswith("MIL-F-8785C 3.3.1.4")
    return zwn


@pytest.mark.parametrize("cls", ["I", "II", "III", "IV"])
def test_roll_spiral_thresholds_are_strict_and_by_category(cls):
    # Categories B and C: must EXCEED 0.5 / 0.3 / 0.15 rad/s; exactly on a limit is the next
    # Level down
    for cat in "BC":
        for value, level in [(0.5 + 1e-9, 1), (0.5, 2), (0.3 + 1e-9, 2), (0.3, 3),
                             (0.15 + 1e-9, 3), (0.15, 4), (0.0, 4), (-0.1, 4), (2.0, 1)]:
            got = fd.rate_mode("roll-spiral", cat, cls, zeta_wn=value)
            assert got["zeta_wn"] == level == got["mode"], (cat, value)
    # Category A: not permitted at any Level, however well damped
    for value in (0.1, 0.6, 5.0):
        assert fd.rate_mode("roll-spiral", "A", cls, zeta_wn=value)["mode"] == fd.BEYOND_LEVEL_3


def test_roll_spiral_rule_is_data_with_its_wording():
    (c,) = [c for c in _default_criteria().criteria if c.mode == "roll-spiral"]
    assert c.strict and c.quantity == "zeta_wn" and c.unit == "rad/s"
    assert "exceeds" in c.wording and "Category B and C" in c.wording
    assert "CO and GA" in c.wording
    for cls in CLASSES:
        assert not c.limits[(cls, "A")].permitted
        assert c.limits[(cls, "B")].levels == c.limits[(cls, "C")].levels == (
            (0.5, INF), (0.3, INF), (0.15, INF))
    text = fd.format_criteria_table("III")
    rows = [ln for ln in text.splitlines() if ln.startswith("roll-spiral")]
    assert len(rows) == 3 and "not permitted" in rows[0] and "> 0.500" in rows[1]


def test_coupled_roll_spiral_condition_9_category_b(ac):
    """Condition 9 (Category B) with C_n_r = -1.5 (the notebooks' -1.47 ... -1.6 band):
    numpy's roots of the scaled lateral plant are -0.31075 +/- 0.05491i (roll-spiral) and
    -0.30516 +/- 0.81019i (Dutch roll). zeta_RS omega_RS = 0.31075 rad/s exceeds 0.3 but
    not 0.5: Level 2 for roll and spiral (the old 'Level 3 at best' rule gave 3)."""
    fc = ac.condition(9).replace(Cn_r=-1.5)
    lam = np.linalg.eigvals(fd.lateral(fc).scaled().A)
    assert min(abs(lam - complex(-0.31075, 0.05491))) < 2e-5  # numpy, not fd.modes
    fq = fd.flying_qualities(fc)
    assert fq.category == "B"
    zwn = _roll_spiral(fq, complex(-0.31075, 0.05491))
    assert 0.3 < zwn <= 0.5
    assert fq.levels["roll"] == fq.levels["spiral"] == 2
    assert fq.limiting("spiral").quantity == ROLL_SPIRAL_QUANTITY
    # the whole band the notebooks name: Level 2 from -1.47 to -1.6 (zeta_RS wn ~ 0.31)
    for cnr in (-1.47, -1.55, -1.6):
        band = fd.flying_qualities(ac.condition(9).replace(Cn_r=cnr))
        assert band.criterion("roll", ROLL_SPIRAL_QUANTITY).value == pytest.approx(0.31,
                                                                                  abs=0.005)
        assert band.levels["roll"] == band.levels["spiral"] == 2


def test_coupled_roll_spiral_condition_5_category_b(ac):
    """Condition 5 (Category B). C_n_r = -1.5: roll-spiral -0.46976 +/- 0.25633i, 0.470
    exceeds 0.3, not 0.5: Level 2. C_n_r = -2.0: -0.17838 +/- 0.37437i, 0.178 exceeds 0.15:
    Level 3. C_n_r = -2.5: -0.11596 +/- 0.37632i, stable but 0.116 < 0.15: beyond Level 3
    (the old rule called every stable roll-spiral Level 3)."""
    for cnr, lam, level in [(-1.5, complex(-0.46976, 0.25633), 2),
                            (-2.0, complex(-0.17838, 0.37437), 3),
                            (-2.5, complex(-0.11596, 0.37632), fd.BEYOND_LEVEL_3)]:
        fq = fd.flying_qualities(ac.condition(5).replace(Cn_r=cnr))
        _roll_spiral(fq, lam)
        assert fq.levels["roll"] == fq.levels["spiral"] == level, cnr
    assert any("3.3.1.4" in n for n in fq.notes)


def test_coupled_roll_spiral_condition_2_category_c(ac):
    """Condition 2 (Category C, the powered approach) with C_l_p = -0.2, C_n_r = -1.5: roll
    and spiral couple into -0.81911 +/- 0.12849i. The clause permits the mode in Category C
    with the Category B minimums: 0.819 exceeds 0.5, Level 1 (a 'not permitted in C'
    reading would give beyond Level 3, the old rule Level 3). C_l_p = -0.05, C_n_r = -0.8:
    -0.46561 +/- 0.13243i, Level 2."""
    fc = ac.condition(2).replace(Cl_p=-0.2, Cn_r=-1.5)
    fq = fd.flying_qualities(fc)
    assert fq.category == "C"
    assert _roll_spiral(fq, complex(-0.81911, 0.12849)) > 0.5
    assert fq.levels["roll"] == fq.levels["spiral"] == 1
    fq = fd.flying_qualities(ac.condition(2).replace(Cl_p=-0.05, Cn_r=-0.8))
    _roll_spiral(fq, complex(-0.46561, 0.13243))
    assert fq.levels["roll"] == fq.levels["spiral"] == 2


def test_coupled_roll_spiral_category_a_is_not_permitted(ac):
    # the same well-damped pairs, rated for a Category A flight phase: beyond Level 3
    for fc, lam in [(ac.condition(2).replace(Cl_p=-0.2, Cn_r=-1.5), complex(-0.81911, 0.12849)),
                    (ac.condition(9).replace(Cn_r=-1.5), complex(-0.31075, 0.05491))]:
        for cls in CLASSES:
            fq = fd.flying_qualities(fc, "A", cls)
            assert _roll_spiral(fq, lam) > 0.15
            assert fq.levels["roll"] == fq.levels["spiral"] == fd.BEYOND_LEVEL_3
            assert fq.criterion("roll", ROLL_SPIRAL_QUANTITY).bounds == ((INF, INF),) * 3
            assert "not permitted" in fq.table()


def test_level_boundaries_through_a_change_of_mode_character(ac):
    # C_n_r from -0.278 to -3 at condition 5 couples roll and spiral (a roll-spiral pair):
    # the criteria change, the boundaries are still found (step refinement) in sweep order
    fc = ac.condition(5)
    bounds = fd.level_boundaries(fc, "Cn_r", (fc["Cn_r"], -3.0))
    values = [b.value for b in bounds]
    assert values == sorted(values, reverse=True)
    for b in bounds:  # the level on either side, just off the refined value (sweep order)
        before = fd.flying_qualities(fc.replace(Cn_r=b.value + 1e-7)).levels[b.mode]
        after = fd.flying_qualities(fc.replace(Cn_r=b.value - 1e-7)).levels[b.mode]
        assert (before, after) == (b.from_level, b.to_level), b
    # the yaw damping that makes the Dutch roll Level 1 (notebook 06: -0.5387)
    (dr,) = [b for b in bounds if b.mode == "dutch roll" and b.to_level == 1]
    fq = fd.flying_qualities(fc.replace(Cn_r=dr.value))
    assert fq.criterion("dutch roll", "zeta_wn").value == pytest.approx(0.15, abs=1e-8)


def test_static_margin_boundaries_on_the_directly_built_condition(ac):
    # level_boundaries sets the static margin through flightdyn.loci.condition_at; the
    # reference builds C_m_alpha = -C_L_alpha SM (Fig. 5.7) with fc.with_static_margin
    fc = ac.condition(2)
    bounds = [b for b in fd.level_boundaries(fc, "static_margin", (0.3, -0.05))
              if b.mode == "short period"]
    assert bounds
    for b in bounds:
        # sweep downward: from_level just above the value, to_level just below
        above = fd.flying_qualities(fc.with_static_margin(b.value + 1e-7)).levels[b.mode]
        below = fd.flying_qualities(fc.with_static_margin(b.value - 1e-7)).levels[b.mode]
        assert (above, below) == (b.from_level, b.to_level)


def test_map_sets_the_static_margin_after_the_lift_slope(ac):
    # two parameters at once: SM is applied last, so C_m_alpha = -C_L_alpha(new) SM
    fc = ac.condition(2)
    cla, sm = np.array([4.0, 5.5, 7.0]), np.array([0.25, 0.1, -0.02])
    fm = fd.flying_qualities_map(fc, "CL_alpha", cla, "static_margin", sm)
    for i, s in enumerate(sm):
        for j, a in enumerate(cla):
            ref = fd.flying_qualities(fc.replace(CL_alpha=a).with_static_margin(s)).levels
            assert fm.mode_levels["short period"][i, j] == ref["short period"], (a, s)


# -- Classes I, II, IV (issue 20) ----------------------------------------------------------
# Written out from the scan of MIL-F-8785C (Class II rated as II-L, land-based):
#   Table VII, max tau_R: A and C: I, IV 1.0 / 1.4 / 10 s; II, III 1.4 / 3.0 / 10;
#     B all 1.4 / 3.0 / 10
#   Table VI, Level 1 min omega_nd: A and C: I, IV 1.0; II, III 0.4; B all 0.4 (L2, L3 0.4)
#   Table VI, Level 1 min zeta_d omega_nd: A 0.35 all; B 0.15 all; C: I, IV 0.15; II, III 0.10
#   Fig. 1 (A) omega_sp floors 1.0 / 0.6 rad/s, every class; Fig. 3 (C): I, IV 0.87 / 0.6
#   (Level 3: > 0.6 by the figure's note); II, III 0.7 / 0.4
CLASS_CASES = []
for _cls, (t1, t2) in {"I": (1.0, 1.4), "IV": (1.0, 1.4), "II": (1.4, 3.0),
                       "III": (1.4, 3.0)}.items():
    for _cat in "AC":
        CLASS_CASES += [("roll", "tau", _cls, _cat, v, lv) for v, lv in
                        [(t1 - E, 1), (t1 + E, 2), (t2 - E, 2), (t2 + E, 3), (10 - E, 3),
                         (10 + E, 4)]]
    CLASS_CASES += [("roll", "tau", _cls, "B", v, lv) for v, lv in
                    [(1.4 - E, 1), (1.4 + E, 2), (3.0 + E, 3)]]
for _cls, w1 in {"I": 1.0, "IV": 1.0, "II": 0.4, "III": 0.4}.items():
    for _cat in "AC":
        CLASS_CASES += [("dutch roll", "wn", _cls, _cat, v, lv) for v, lv in
                        [(w1 + E, 1), (w1 - E, 2 if w1 > 0.4 else 4), (0.4 + E, 1 if w1 == 0.4
                                                                       else 2), (0.4 - E, 4)]]
    CLASS_CASES += [("dutch roll", "wn", _cls, "B", 0.4 + E, 1),
                    ("dutch roll", "wn", _cls, "B", 0.4 - E, 4)]
for _cls, zw1 in {"I": 0.15, "IV": 0.15, "II": 0.10, "III": 0.10}.items():
    CLASS_CASES += [("dutch roll", "zeta_wn", _cls, "C", zw1 + E, 1),
                    ("dutch roll", "zeta_wn", _cls, "C", zw1 - E, 2),
                    ("dutch roll", "zeta_wn", _cls, "A", 0.35 + E, 1),
                    ("dutch roll", "zeta_wn", _cls, "A", 0.35 - E, 2),
                    ("dutch roll", "zeta_wn", _cls, "B", 0.15 - E, 2)]
for _cls, (w1, w2, w3) in {"I": (0.87, 0.6, 0.6), "IV": (0.87, 0.6, 0.6),
                           "II": (0.7, 0.4, None), "III": (0.7, 0.4, None)}.items():
    CLASS_CASES += [("short period", "wn", _cls, "C", w1 + E, 1),
                    ("short period", "wn", _cls, "C", w1 - E, 2),
                    ("short period", "wn", _cls, "C", w2 - E, 3 if w3 is None else 4),
                    ("short period", "wn", _cls, "A", 1.0 - E, 2),
                    ("short period", "wn", _cls, "A", 0.6 - E, 3)]
    # class-independent tables (Table IV, Figs. 1-3 CAP, 3.2.1.2, Table VIII)
    CLASS_CASES += [("short period", "zeta", _cls, "B", 0.30 - E, 2),
                    ("short period", "CAP", _cls, "C", 0.16 - E, 2),
                    ("phugoid", "zeta", _cls, "A", 0.04 - E, 2),
                    ("spiral", "t_double", _cls, "B", 20 - E, 2),
                    ("spiral", "t_double", _cls, "C", 12 - E, 2),
                    ("dutch roll", "zeta", _cls, "A", 0.19 - E, 2)]


@pytest.mark.parametrize("mode, quantity, cls, category, value, level", CLASS_CASES)
def test_class_limits_just_inside_and_outside(mode, quantity, cls, category, value, level):
    extra = {"wn": 1.0, "phi_beta": 0.0} if (mode, quantity) == ("dutch roll", "zeta_wn") else {}
    got = fd.rate_mode(mode, category, cls, **{quantity: value}, **extra)
    assert got[quantity] == level


def test_zeta_cap_is_class_iii_only():
    # Table VI footnote *: zeta_d = 0.7 is the most required of Class III only. At wn = 0.45,
    # Category A: zeta*wn = 0.316 >= 0.7 * 0.45 = 0.315 is Level 1 for III, Level 2 for I, II, IV
    assert fd.rate_mode("dutch roll", "A", "III", zeta_wn=0.316, wn=0.45)["zeta_wn"] == 1
    for cls in ("I", "II", "IV"):
        assert fd.rate_mode("dutch roll", "A", cls, zeta_wn=0.316, wn=0.45)["zeta_wn"] == 2


def test_table_vi_footnotes_are_recorded_with_their_words():
    spec = _default_criteria()
    wn = next(c for c in spec.criteria if c.key == "dutch_roll_wn")
    assert wn.exception.classes == ("III",) and wn.exception.applied is False
    assert "may be excepted from the minimum" in wn.exception.wording
    zwn = next(c for c in spec.criteria if c.key == "dutch_roll_zeta_wn")
    assert "0.7 is the maximum required for Class III" in zwn.zeta_need_not_exceed_wording["III"]
    text = fd.format_criteria_table("III")
    assert "may be excepted" in text and "(not applied here)" in text
    assert "may be excepted" not in fd.format_criteria_table("I")


def test_an_applied_exception_drops_the_criterion(tmp_path):
    # an instructor's copy with the Class III omega_n exception granted
    src = _default_criteria().source
    text = open(src, encoding="utf-8").read().replace("applied = false", "applied = true")
    f = tmp_path / "granted.toml"
    f.write_text(text, encoding="utf-8")
    spec = load_criteria(f)
    fc = fd.load_aircraft("b747").condition(5)
    assert "wn" not in fd.rate_mode("dutch roll", "B", "III", spec, wn=0.3)
    assert fd.rate_mode("dutch roll", "B", "I", spec, wn=0.3)["wn"] == 4
    quantities = {c.quantity for c in fd.flying_qualities(fc, criteria=spec).criteria
                  if c.mode == "dutch roll"}
    assert quantities == {"zeta", "zeta_wn"}


def _aircraft_of_class(folder, cls, name):
    """The 747's data file with another [aircraft] class, written to ``folder``."""
    src = open(fd.load_aircraft("b747").source, encoding="utf-8").read()
    assert src.count('class = "III"') == 1
    (folder / f"{name}.toml").write_text(src.replace('class = "III"', f'class = "{cls}"'),
                                         encoding="utf-8")


def test_synthetic_condition_of_each_class(tmp_path, monkeypatch):
    """The 747's condition 2 (Category C) and 5 (Category B, and as Category A) relabelled
    Class I, II, IV in a data file found through FLIGHTDYN_DATA_DIR; the class comes from
    the file. Hand check against the tables (values at the top of this section):
    condition 2: omega_sp 0.882 >= 0.87 (I, IV) and >= 0.7 (II): Level 1, but CAP 0.151 <
      0.16: short period 2; Dutch roll omega_n 0.748 < 1.0 (I, IV: Level 2, wn) or >= 0.4
      (II: Level 1), zeta_d omega_nd 0.081 < 0.10 and 0.15: 2; tau_R 0.812 <= 1.0: 1.
    condition 5 as Category A: tau_R 1.348 > 1.0 (I, IV: Level 2) but <= 1.4 (II: Level 1);
      omega_sp 1.019 >= 1.0: 1; Dutch roll zeta_d 0.0849 < 0.19: 2.
    condition 5 (B): every class as Class III (Category B rows are 'All')."""
    for cls in ("I", "II", "IV"):
        _aircraft_of_class(tmp_path, cls, f"synthetic_{cls.lower()}")
    monkeypatch.setenv("FLIGHTDYN_DATA_DIR", str(tmp_path))
    ref5 = fd.flying_qualities(fd.load_aircraft("b747").condition(5)).levels
    for cls in ("I", "II", "IV"):
        ac = fd.load_aircraft(f"synthetic_{cls.lower()}")
        assert ac.aircraft_class == cls
        c2 = fd.flying_qualities(ac.condition(2))
        assert (c2.aircraft_class, c2.category) == (cls, "C")
        assert c2.criterion("short period", "wn").level == 1
        assert c2.criterion("short period", "wn").bounds[0][0] == (0.7 if cls == "II" else 0.87)
        assert c2.criterion("dutch roll", "wn").level == (1 if cls == "II" else 2)
        assert c2.criterion("dutch roll", "zeta_wn").bounds[0][0] == pytest.approx(
            0.10 if cls == "II" else 0.15)
        assert c2.levels == {"short period": 2, "phugoid": 2, "dutch roll": 2, "roll": 1,
                             "spiral": 1}
        c5a = fd.flying_qualities(ac.condition(5), "A")
        assert c5a.criterion("roll", "tau").level == (1 if cls == "II" else 2)
        assert c5a.criterion("short period", "wn").level == 1
        assert c5a.criterion("dutch roll", "zeta").level == 2
        assert fd.flying_qualities(ac.condition(5)).levels == ref5


def test_every_condition_of_every_available_aircraft_gets_levels():
    # the aircraft files give class and category; each condition is rated by its own
    names = fd.available_aircraft()
    assert "b747" in names
    rated = []
    for name in names:
        ac = fd.load_aircraft(name)
        assert ac.aircraft_class in CLASSES, name
        for fc in ac:
            assert fc.category in CATEGORIES, fc.label
            fq = fd.flying_qualities(fc)
            assert (fq.aircraft_class, fq.category) == (ac.aircraft_class, fc.category)
            assert set(fq.levels) == {"short period", "phugoid", "dutch roll", "roll", "spiral"}
            assert all(1 <= lv <= fd.BEYOND_LEVEL_3 for lv in fq.levels.values())
            rated.append(fq)
    text = fd.format_level_summary(rated)
    assert len(text.splitlines()) == 2 + len(rated)
    if len(names) > 1:
        assert text.splitlines()[0].startswith("aircraft")


def test_class_iii_levels_of_the_747_are_unchanged(ac):
    # the levels of issue 14's table (the roll-spiral rule changes none of the nominal
    # conditions: none has a coupled roll-spiral oscillation)
    expected = {"2": (2, 2, 2, 1, 1), "5": (1, 2, 2, 1, 1), "7": (1, 3, 1, 1, 1),
                "9": (1, 1, 3, 2, 1), "10": (1, 1, 2, 2, 1)}
    for fc in ac:
        fq = fd.flying_qualities(fc)
        assert tuple(fq.levels.values()) == expected[fc.number], fc.number
        assert not [m for m in fq.modes if m.name == "roll-spiral"]


# -- CAP: one function ---------------------------------------------------------------------

def test_control_anticipation_parameter(ac):
    # condition 5: short period -0.45692 +/- 0.9106i, n/alpha 6.871 g/rad (hand check above):
    # CAP = |lambda|^2 / (n/alpha) = (0.45692^2 + 0.9106^2) / 6.871 = 0.1511
    lam = complex(-0.45692, 0.9106)
    assert control_anticipation_parameter(lam, lam.conjugate(), 6.871) == pytest.approx(
        (0.45692**2 + 0.9106**2) / 6.871, rel=1e-12)
    fq = fd.flying_qualities(ac.condition(5))
    assert fq.cap == pytest.approx(0.1511, abs=2e-4)
    assert fq.cap == pytest.approx(fq.omega_sp**2 / fq.n_alpha, rel=1e-12)
    assert fq.omega_sp == pytest.approx(abs(lam), abs=2e-4)
    assert fq.criterion("short period", "CAP").value == fq.cap
    # arrays (the vectorised maps): two real roots of opposite sign give a negative CAP
    out = control_anticipation_parameter(np.array([lam, -0.5]), np.array([lam.conjugate(), 0.2]),
                                         np.array([6.871, 2.0]))
    assert out == pytest.approx([(0.45692**2 + 0.9106**2) / 6.871, -0.05])


# -- bad input -----------------------------------------------------------------------------

def test_bad_input_names_the_argument(ac, tmp_path):
    fc = ac.condition(5)
    arr = np.array(["B", "C"])
    for kwargs, name in [({"category": arr}, "category"), ({"category": 3}, "category"),
                         ({"aircraft_class": arr}, "aircraft_class"),
                         ({"aircraft_class": "V"}, "aircraft_class"),
                         ({"criteria": "mil_f_8785c.toml"}, "criteria")]:
        with pytest.raises(fd.InputError, match=name):
            fd.flying_qualities(fc, **kwargs)
        with pytest.raises(fd.InputError, match=name):
            fd.flying_qualities_map(fc, "Cl_beta", [-0.2, -0.1], "Cn_beta", [0.1, 0.2], **kwargs)
        with pytest.raises(fd.InputError, match=name):
            fd.level_boundaries(fc, "Cl_beta", (-0.3, -0.1), **kwargs)
    with pytest.raises(fd.InputError, match="fc"):
        fd.flying_qualities("b747")
    with pytest.raises(fd.InputError, match="mode"):
        fd.rate_mode(np.array(["roll"]), "B", tau=1.0)
    with pytest.raises(fd.InputError, match="category"):
        fd.rate_mode("roll", arr, tau=1.0)
    with pytest.raises(fd.InputError, match="aircraft_class"):
        fd.rate_mode("roll", "B", ["III"], tau=1.0)
    with pytest.raises(fd.InputError, match="aircraft_class"):
        fd.rate_mode("roll", "B", "V", tau=1.0)
    with pytest.raises(fd.InputError, match="tau"):
        fd.rate_mode("roll", "B", tau=np.array([1.0, 2.0]))
    with pytest.raises(fd.InputError, match="aircraft_class"):
        fd.format_criteria_table(np.array(["III"]))
    with pytest.raises(fd.InputError, match="aircraft_class"):
        fd.format_criteria_table("V")
    with pytest.raises(fd.InputError, match="path"):
        load_criteria(123)
    with pytest.raises(fd.InputError, match="path"):
        load_criteria(tmp_path / "missing.toml")
    with pytest.raises(fd.InputError, match="ratings"):
        fd.format_level_summary(5)
    fq = fd.flying_qualities(fc)
    with pytest.raises(fd.InputError, match="mode"):
        fq.limiting(arr)
    with pytest.raises(fd.InputError, match="quantity"):
        fq.criterion("roll", arr)
    with pytest.raises(fd.InputError, match="level"):
        level_name(arr)
    with pytest.raises(fd.InputError, match="fq"):
        format_level_table(5)
    with pytest.raises(fd.InputError, match="lambda_1"):
        control_anticipation_parameter("a", 1.0, 6.0)


@pytest.mark.parametrize("body, match", [
    ('[criteria.x."III, III".B]\nlevels = [[0, 1], [0, 2], [0, 3]]\n', "given twice"),
    ('[criteria.x.V.B]\nlevels = [[0, 1], [0, 2], [0, 3]]\n', "unknown class 'V'"),
    ('[criteria.x.III.D]\nlevels = [[0, 1], [0, 2], [0, 3]]\n', "unknown category 'D'"),
    ('[criteria.x.III.B]\npermitted = false\nlevels = [[0, 1], [0, 2], [0, 3]]\n',
     "permitted = false"),
    ('[criteria.x.exception]\nclasses = ["V"]\nwording = "w"\n', "unknown class"),
])
def test_criteria_file_schema_errors(tmp_path, body, match):
    f = tmp_path / "c.toml"
    f.write_text('[classes.III]\ndescription = "d"\n[criteria.x]\nmode = "roll"\n'
                 'quantity = "tau"\nunit = "s"\nsource = "s"\n' + body, encoding="utf-8")
    with pytest.raises(fd.DataError, match=match):
        load_criteria(f)


def _doubling_times(A) -> np.ndarray:
    """ln 2 / Re(lambda) [s] of the growing roots of A (numpy's eigenvalues)."""
    lam = np.linalg.eigvals(np.asarray(A))
    return math.log(2.0) / lam.real[lam.real > 0]


@pytest.mark.parametrize("number", [2, 5, 7, 9, 10])
def test_a_longitudinal_root_doubling_within_55_s_is_beyond_level_3(ac, number):
    """Every longitudinal criterion's Level 3 limit rules out a root that doubles within
    55 s (the phugoid's Level 3 floor, MIL-F-8785C 3.2.1.2; a growing short-period root
    has zeta < 0): at each static margin from 0.3 down to -0.1 where numpy's eigenvalues
    of the plant (Eq. 5.44) have one, the longitudinal level is 4, whatever the modes are
    called (a third oscillatory pair doubling in 10.5 s at condition 9, SM = -0.04, was
    once left unrated and the airplane rated Level 1)."""
    base = ac.condition(number)
    seen = 0
    for sm in np.linspace(0.3, -0.1, 81):
        fc = base.with_static_margin(float(sm))
        t2 = _doubling_times(fd.longitudinal(fc).A)
        fq = fd.flying_qualities(fc, axis="longitudinal")
        if t2.size and t2.min() < 55.0:
            seen += 1
            assert fq.level == fd.BEYOND_LEVEL_3, (number, sm, t2, fq.levels)
    assert seen  # the sweep reaches such margins at every condition


def test_the_third_oscillatory_pair_is_rated_by_the_phugoid_criteria(ac):
    """Condition 9 at SM = -0.04 (Fig. 5.7's regime): the pair of numpy's eigenvalues with
    Im > 0 has zeta = -Re/|lambda| and t_double = ln 2 / Re; rated against the phugoid's
    rows of the criteria file (zeta >= 0.04 / 0 for Levels 1 / 2, t_double >= 55 s for
    Level 3). Condition 5 at SM = -0.04: a lightly damped stable pair, Level 2."""
    spec = fd.load_criteria()
    for number, sm, want in ((9, -0.04, 4), (5, -0.04, 2)):
        fc = ac.condition(number).with_static_margin(sm)
        lam = np.linalg.eigvals(fd.longitudinal(fc).A)
        pair = lam[lam.imag > 1e-9][0]
        zeta = -pair.real / abs(pair)
        fq = fd.flying_qualities(fc)
        assert [m.name for m in fq.modes if m.oscillatory].count("third oscillatory") == 1
        got = fq.criterion("third oscillatory", "zeta")
        assert got.value == pytest.approx(zeta, rel=1e-9)
        rows = {c.quantity: lim for c, lim in spec.applicable("phugoid", "III", fc.category)}
        assert got.bounds == tuple(tuple(b) for b in rows["zeta"].levels)
        t2 = fq.criterion("third oscillatory", "t_double").value
        assert t2 == (pytest.approx(math.log(2) / pair.real) if pair.real > 0 else math.inf)
        assert fq.levels["third oscillatory"] == want and fq.level >= want
        assert "third oscillatory" in fq.table()


def test_level_map_and_boundaries_see_the_third_oscillatory_pair(ac):
    """The design map and the level boundaries rate the third oscillatory pair too: the
    map's longitudinal level equals flying_qualities' at each point, and along condition
    9's static-margin sweep the worst level never improves once the airplane diverges."""
    fc9 = ac.condition(9)
    sms = [0.05, -0.02, -0.04, -0.045]
    m = fd.flying_qualities_map(fc9, "static_margin", sms, "Cm_q", [-20.7, -25.0])
    for i, cmq in enumerate([-20.7, -25.0]):
        for j, sm in enumerate(sms):
            fc = fc9.replace(Cm_q=cmq).with_static_margin(sm)
            assert m.levels[i, j] == fd.flying_qualities(fc, axis="longitudinal").level
    found = fd.level_boundaries(fc9, "static_margin", (0.1, -0.06), n=81)
    third = [b for b in found if b.mode == "third oscillatory"]
    assert third and third[0].to_level == fd.BEYOND_LEVEL_3


def test_levels_named_keys_the_levels_by_another_naming_of_the_same_roots(ac):
    """levels_named: under fd.modes' own names it is .levels (every condition); under a
    sweep's tracked names (condition 9, SM = -0.04: the sweep's phugoid is the rating's
    third oscillatory pair, doubling in ln 2 / Re = 10.5 s) each name gets the worst level
    of its roots, and the roll-spiral pair that of its roll and spiral entries."""
    for fc in ac:
        fq = fd.flying_qualities(fc)
        assert fq.levels_named(fq.modes) == fq.levels, fc.label
    fc9 = ac.condition(9)
    fc = fc9.with_static_margin(-0.04)
    locus = fd.sweep(fc9, "static_margin", np.linspace(0.3, -0.05, 141))
    plant = fd.longitudinal(fc)
    tracked = fd.loci.tracked_modes(locus, fd.modes(plant), -0.04)
    lam = np.linalg.eigvals(plant.A)
    growing = lam[lam.real > 0][0]
    name = next(m.name for m in tracked if np.isclose(m.roots, growing).any()
                or np.isclose(m.roots, np.conj(growing)).any())
    fq = fd.flying_qualities(fc, axis="longitudinal")
    named = fq.levels_named(tracked)
    assert name == "phugoid" and named[name] == fd.BEYOND_LEVEL_3
    assert list(named) == list(dict.fromkeys(m.name for m in tracked))
    # a coupled roll-spiral (condition 9 with C_n_r = -1.5, as below)
    fq = fd.flying_qualities(ac.condition(9).replace(Cn_r=-1.5), axis="lateral")
    assert "roll-spiral" in [m.name for m in fq.modes]
    assert fq.levels_named([m for m in fq.modes if m.name == "roll-spiral"]) == {
        "roll-spiral": fq.levels["roll"]}


def test_level_name_is_the_one_level_text():
    # prose and legends, the explorers' level lines, a table's level column: one function
    assert [level_name(k) for k in (1, 3, 4, 5)] == ["Level 1", "Level 3", "beyond Level 3",
                                                     "beyond Level 3"]
    assert [level_name(k, "short") for k in (2, 4)] == ["L2", "beyond L3"]
    assert [level_name(k, "cell") for k in (1, 4)] == ["1", "beyond 3"]
    with pytest.raises(fd.InputError, match="style"):
        level_name(1, "tiny")
    fq = fd.flying_qualities(fd.load_aircraft("b747").condition(9).with_static_margin(-0.04))
    table = fd.format_mode_table(fq.modes, levels=fq.levels)
    assert "beyond 3" in table.splitlines()[4]  # the third oscillatory row
