import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flightdyn as fd


def by_name(modes, name):
    found = [m for m in modes if m.name == name]
    assert found, f"no {name!r} in {modes}"
    return found


# --- longitudinal, condition 2 --------------------------------------------------

def test_characteristic_polynomial_eq_5_53(fc2):
    p = fd.characteristic_polynomial(fd.longitudinal(fc2))
    # notes: 1.1066, 0.7994, 0.0225, 0.0139 from their rounded Z_q, M_q (Eq. 5.51);
    # the table data give 1.1063, 0.7991: relative tolerance 5e-4
    np.testing.assert_allclose(p, [1, 1.1066, 0.7994, 0.0225, 0.0139], rtol=5e-4, atol=5e-5)


def test_longitudinal_roots_eq_5_54(fc2):
    ms = fd.modes(fd.longitudinal(fc2))
    assert [m.name for m in ms] == ["short period", "phugoid"]
    sp, ph = ms
    # Eq. (5.54): -0.5515 +/- 0.6880i, -0.00178 +/- 0.1339i (4th figure: notes' rounding)
    assert sp.eigenvalue.real == pytest.approx(-0.5515, abs=2e-4)
    assert sp.eigenvalue.imag == pytest.approx(0.6880, abs=2e-4)
    assert ph.eigenvalue.real == pytest.approx(-0.00178, abs=1e-5)
    assert ph.eigenvalue.imag == pytest.approx(0.1339, abs=5e-5)


def test_damping_frequency_period_eq_5_55_to_5_58(fc2):
    sp, ph = fd.modes(fd.longitudinal(fc2))
    assert sp.zeta == pytest.approx(0.6255, abs=2e-4)  # Eq. (5.55)
    assert ph.zeta == pytest.approx(0.0133, abs=5e-5)
    assert sp.wn == pytest.approx(0.882, abs=5e-4)  # Eq. (5.56)
    assert ph.wn == pytest.approx(0.134, abs=5e-4)
    assert sp.period == pytest.approx(9.13, abs=5e-3)  # Eq. (5.57)
    assert ph.period == pytest.approx(46.9, abs=0.05)  # Eq. (5.58)


@pytest.mark.parametrize("change", [{}, {"Cn_beta": -0.42}, {"Cn_beta": -0.07}])
def test_scaled_plant_has_the_same_modes(fc2, change):
    # Cn_beta = -0.42: all four lateral roots real, named from eigenvector content
    fc = fc2.replace(**change)
    for plant in (fd.longitudinal(fc), fd.lateral(fc)):
        a = fd.modes(plant)
        b = fd.modes(plant.scaled())
        assert [m.name for m in a] == [m.name for m in b]
        for x, y in zip(a, b):
            assert x.eigenvalue == pytest.approx(y.eigenvalue, rel=1e-9)


# --- lateral, condition 2 ---------------------------------------------------------

def test_characteristic_polynomial_eq_5_92(fc2):
    p = fd.characteristic_polynomial(fd.lateral(fc2))
    np.testing.assert_allclose(p, [1, 1.4385, 0.8222, 0.7232, 0.0319], rtol=2e-4, atol=5e-5)


def test_lateral_roots_eq_5_93(fc2):
    ms = fd.modes(fd.lateral(fc2))
    assert [m.name for m in ms] == ["dutch roll", "roll", "spiral"]
    dr, roll, spiral = ms
    assert dr.eigenvalue.real == pytest.approx(-0.08066, abs=5e-5)  # Eq. (5.93)
    assert dr.eigenvalue.imag == pytest.approx(0.7433, abs=5e-5)
    assert roll.eigenvalue.real == pytest.approx(-1.2308, abs=5e-5)
    assert spiral.eigenvalue.real == pytest.approx(-0.04641, abs=5e-6)
    assert roll.eigenvalue.imag == 0 and spiral.eigenvalue.imag == 0


def test_dutch_roll_numbers_eq_5_94_to_5_97(fc2):
    dr = by_name(fd.modes(fd.lateral(fc2)), "dutch roll")[0]
    assert dr.zeta == pytest.approx(0.1079, abs=5e-5)  # Eq. (5.94)
    assert dr.wn == pytest.approx(0.7477, abs=5e-5)  # Eq. (5.95)
    assert dr.period == pytest.approx(8.45, abs=5e-3)  # Eq. (5.96)
    # Eq. (5.97) prints 1.016 from zeta rounded to 0.1079; unrounded zeta gives 1.0166
    assert dr.n_half == pytest.approx(1.016, abs=1e-3)


def test_times_to_half_amplitude_eq_5_98_5_99(fc2):
    ms = fd.modes(fd.lateral(fc2))
    assert by_name(ms, "roll")[0].t_half == pytest.approx(0.563, abs=5e-4)  # Eq. (5.98)
    assert by_name(ms, "spiral")[0].t_half == pytest.approx(14.93, abs=5e-3)  # Eq. (5.99)
    for m in ms:
        assert m.t_double is None


# --- every condition: named modes, including the awkward ones ----------------------

@pytest.mark.parametrize("number", ["2", "5", "7", "9", "10"])
def test_every_condition_gives_a_named_mode_table(b747, number):
    fc = b747.condition(number)
    lon = fd.modes(fd.longitudinal(fc))
    lat = fd.modes(fd.lateral(fc))
    assert {m.name for m in lon} == {"short period", "phugoid"}
    assert [m.name for m in lat] == ["dutch roll", "roll", "spiral"]
    assert sum(len(m.roots) for m in lon) == 4 and sum(len(m.roots) for m in lat) == 4
    sp = by_name(lon, "short period")
    assert len(sp) == 1 and sp[0].oscillatory and sp[0].stable
    text = fd.format_mode_table(lon + lat)
    assert "short period" in text and "spiral" in text
    # a name never covers both a pair and real roots in one table (issue 10 item 3)
    for ms in (lon, lat):
        for name in {m.name for m in ms}:
            assert len({m.oscillatory for m in ms if m.name == name}) == 1, (number, name)


def test_condition_7_phugoid_is_two_real_roots_one_unstable(b747):
    ph = by_name(fd.modes(fd.longitudinal(b747.condition(7))), "phugoid")
    assert len(ph) == 2 and not any(m.oscillatory for m in ph)
    stable, unstable = sorted(ph, key=lambda m: m.eigenvalue.real)
    assert stable.t_half is not None and stable.t_double is None
    assert unstable.eigenvalue.real > 0
    assert unstable.t_double == pytest.approx(math.log(2) / unstable.eigenvalue.real)
    assert unstable.t_half is None and unstable.zeta is None


def test_condition_10_spiral_is_unstable(b747):
    spiral = by_name(fd.modes(fd.lateral(b747.condition(10))), "spiral")[0]
    assert spiral.eigenvalue.real > 0 and spiral.t_double > 100


@pytest.mark.parametrize(
    "sm, names",
    [
        (0.22, ["short period", "phugoid"]),
        (0.01, ["short period", "short period", "phugoid"]),  # SP split (below 0.0158)
        (0.001, ["short period", "short period", "phugoid", "phugoid"]),  # both split
        (-0.05, ["short period", "phugoid", "third oscillatory"]),  # Fig. 5.7
    ],
)
def test_naming_follows_the_static_margin_locus_fig_5_7(fc2, sm, names):
    ms = fd.modes(fd.longitudinal(fc2.with_static_margin(sm)))
    assert [m.name for m in ms] == names
    if sm < 0:
        third = by_name(ms, "third oscillatory")[0]
        assert third.oscillatory
        assert by_name(ms, "phugoid")[0].eigenvalue.real > 0  # the unstable phugoid root


def test_eigenvector_is_normalised_to_its_largest_component(b747):
    for fc in b747:
        for plant in (fd.longitudinal(fc).scaled(), fd.lateral(fc).scaled()):
            for m in fd.modes(plant):
                v = m.vector
                k = int(np.argmax(np.abs(v)))
                assert v[k] == 1.0
                assert np.max(np.abs(v)) == pytest.approx(1.0)
                lam = m.eigenvalue
                np.testing.assert_allclose(plant.A @ v, lam * v, atol=1e-9)


def test_generic_matrix_modes():
    ms = fd.modes([[0.0, 1.0], [-4.0, -0.4]])
    assert [m.name for m in ms] == ["oscillatory"]
    assert ms[0].zeta == pytest.approx(0.1) and ms[0].wn == pytest.approx(2.0)


# --- spring-mass-damper helpers (Section 5.1) ---------------------------------

def test_zeta_wn_from_m_c_k_eq_5_6_5_7():
    zeta, wn = fd.damping_ratio_and_frequency(m=2.0, c=4.0, k=8.0)
    assert zeta == pytest.approx(0.5) and wn == pytest.approx(2.0)
    with pytest.raises(fd.InputError, match="k"):
        fd.damping_ratio_and_frequency(m=1.0, c=1.0, k=-1.0)


def test_roots_for_three_damping_cases_eq_5_10():
    l1, l2 = fd.second_order_roots(2.0, 3.0)  # overdamped, Eq. (5.12)
    assert l1 == pytest.approx(-3 * (2 + math.sqrt(3)))
    assert l2 == pytest.approx(-3 * (2 - math.sqrt(3)))
    assert fd.second_order_roots(1.0, 3.0) == (-3.0, -3.0)  # Eq. (5.17)
    l1, l2 = fd.second_order_roots(0.6, 5.0)  # Eq. (5.21)
    assert l1 == pytest.approx(complex(-3.0, 4.0)) and l2 == pytest.approx(complex(-3.0, -4.0))
    assert [fd.damping_case(z) for z in (2, 1, 0.5, 0, -0.1)] == [
        "overdamped", "critically damped", "underdamped", "undamped", "unstable"]


def test_period_time_and_cycles_to_damp_eq_5_25_to_5_27():
    assert fd.period(0.6, 5.0) == pytest.approx(2 * math.pi / 4.0)  # Eq. (5.25)
    assert fd.time_to_damp(0.6, 5.0, n=2) == pytest.approx(math.log(2) / 3.0)  # Eq. (5.26)
    assert fd.time_to_damp(0.6, 5.0, n=10) == pytest.approx(math.log(10) / 3.0)
    n = fd.cycles_to_damp(0.6)  # Eq. (5.27), independent of wn
    assert n == pytest.approx(fd.time_to_damp(0.6, 7.0) / fd.period(0.6, 7.0))
    with pytest.raises(fd.InputError, match="zeta"):
        fd.period(1.2, 1.0)


@settings(max_examples=200, deadline=None)
@given(zeta=st.floats(0.01, 0.99), wn=st.floats(0.01, 100.0))
def test_property_modes_recover_zeta_and_wn(zeta, wn):
    m = fd.modes(fd.spring_mass_damper(zeta, wn))
    assert len(m) == 1 and m[0].oscillatory
    assert m[0].zeta == pytest.approx(zeta, rel=1e-6)
    assert m[0].wn == pytest.approx(wn, rel=1e-6)
    assert m[0].n_half == pytest.approx(fd.cycles_to_damp(zeta), rel=1e-6)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-3, 3), min_size=16, max_size=16))
def test_property_conjugate_pairs_are_never_split(entries):
    A = np.array(entries).reshape(4, 4)
    ms = fd.modes(A)
    roots = [r for m in ms for r in m.roots]
    assert len(roots) == 4
    # the same multiset as eigvals (matched by distance: a sort order would change when a
    # round-off real part is snapped to zero, Hypothesis found A = [[1e-17, ...]])
    left = list(np.linalg.eigvals(A))
    for r in roots:
        k = int(np.argmin([abs(r - e) for e in left]))
        assert abs(r - left.pop(k)) < 1e-5
    for m in ms:
        assert m.eigenvalue.imag >= 0


PERTURBED = tuple(c for c in fd.COEFFICIENTS if c != "CL")  # C_L is the trim value
LON_NAMES = {"short period", "phugoid", "third oscillatory"}
LAT_NAMES = {"dutch roll", "roll", "spiral", "roll-spiral"}


def _expected_cover(lam, axis):
    """The naming rule of fd.modes, restated from the eigenvalues alone: name -> number
    of roots (a pair counts 2)."""
    pair = np.abs(lam.imag) > 1e-7 * np.max(np.abs(lam))
    n_pairs = int(pair.sum()) // 2
    if axis == "longitudinal":
        order = np.argsort(np.abs(lam))
        slow, fast = set(order[:2]), set(order[2:])
        straddle = [k for k in slow if pair[k] and any(pair[j] and abs(lam[j] - np.conj(
            lam[k])) < 1e-9 * abs(lam[k]) for j in fast)]
        if straddle:
            return {"third oscillatory": 2, "phugoid": 1, "short period": 1}
        return {"phugoid": 2, "short period": 2}
    if n_pairs == 2:
        return {"dutch roll": 2, "roll-spiral": 2}
    if n_pairs == 1:
        return {"dutch roll": 2, "roll": 1, "spiral": 1}
    return {"spiral": 1, "roll": 1, "dutch roll": 2}


@settings(max_examples=60, deadline=None)
@given(number=st.sampled_from(["2", "5", "7", "9", "10"]),
       factors=st.lists(st.floats(0.7, 1.3), min_size=len(PERTURBED), max_size=len(PERTURBED)))
def test_property_perturbed_747_modes_follow_the_naming_rule(b747, number, factors):
    # issue 10: any coefficient within +-30 % of any condition's table value
    fc = b747.condition(number)
    fc = fc.replace(**{c: f * fc[c] for c, f in zip(PERTURBED, factors)})
    for build, axis, allowed in ((fd.longitudinal, "longitudinal", LON_NAMES),
                                 (fd.lateral, "lateral", LAT_NAMES)):
        plant = build(fc)
        ms = fd.modes(plant)
        lam = np.linalg.eigvals(plant.A)
        roots = [r for m in ms for r in m.roots]
        assert len(roots) == 4  # every root named once, pairs never split
        for m in ms:
            assert m.name in allowed
            assert m.eigenvalue.imag >= 0
            if m.oscillatory:  # both members of the pair are eigenvalues
                assert np.min(np.abs(lam - m.eigenvalue)) < 1e-8 * np.max(np.abs(lam))
                assert np.min(np.abs(lam - np.conj(m.eigenvalue))) < 1e-8 * np.max(np.abs(lam))
        cover = {}
        for m in ms:
            cover[m.name] = cover.get(m.name, 0) + len(m.roots)
        assert cover == _expected_cover(lam, axis)
        mags = np.sort(np.abs(lam))
        if cover.get("phugoid") == 2:  # time-scale separation: the two slowest roots
            ph = [abs(r) for m in ms if m.name == "phugoid" for r in m.roots]
            np.testing.assert_allclose(sorted(ph), mags[:2], rtol=1e-8)
        if "spiral" in cover:  # the slowest real root
            real = np.sort(np.abs(lam[np.abs(lam.imag) <= 1e-7 * mags[-1]].real))
            (sp,) = [m for m in ms if m.name == "spiral"]
            assert abs(sp.eigenvalue) == pytest.approx(real[0], rel=1e-8)
        # within a name the larger root comes first (the documented order)
        for name in cover:
            mags = [abs(m.eigenvalue) for m in ms if m.name == name]
            assert mags == sorted(mags, reverse=True)


def test_neutral_root_at_zero_static_margin_is_exactly_neutral(fc2):
    # at SM = 0 a phugoid root sits at 0 up to round-off (Fig. 5.7): neither a time to
    # half nor to double amplitude (not 1e17 s), and the table prints no noise
    ms = fd.modes(fd.longitudinal(fc2.with_static_margin(0.0)))
    neutral = [m for m in ms if m.eigenvalue == 0]
    assert len(neutral) == 1 and neutral[0].name == "phugoid"
    assert neutral[0].t_half is None and neutral[0].t_double is None
    assert "e+" not in fd.format_mode_table(ms)


# --- bad arguments: one InputError naming the argument (issue 10 item 5) ----------------------

@pytest.mark.parametrize("call, arg", [
    (lambda: fd.period(0.5, 0), "wn"),
    (lambda: fd.time_to_damp(0.5, 0), "wn"),
    (lambda: fd.time_to_damp("a", 1.0), "zeta"),
    (lambda: fd.damping_case("x"), "zeta"),
    (lambda: fd.damping_case(None), "zeta"),
    (lambda: fd.cycles_to_damp([0.5]), "zeta"),
    (lambda: fd.cycles_to_damp(0.5, "two"), "n"),
    (lambda: fd.period("x", 1.0), "zeta"),
    (lambda: fd.second_order_roots(0.5, "fast"), "wn"),
    (lambda: fd.damping_ratio_and_frequency("m", 1.0, 1.0), "m"),
    (lambda: fd.damping_ratio_and_frequency(1.0, None, 1.0), "c"),
    (lambda: fd.mode_from_eigenvalue("x"), "eigenvalue"),
    (lambda: fd.mode_from_eigenvalue(float("nan")), "eigenvalue"),
    (lambda: fd.mode_roots([1.0]), "modes"),
    (lambda: fd.unstable_modes(3), "modes"),
    (lambda: fd.modes("A"), "system"),
    (lambda: fd.modes([[1.0, 2.0]]), "system"),
    (lambda: fd.characteristic_polynomial(None), "system"),
    (lambda: fd.find_mode(np.eye(2), 3), "mode"),
    (lambda: fd.classify_roots(["a"]), "eigenvalues"),
])
def test_bad_arguments_name_the_argument(call, arg):
    with pytest.raises(fd.InputError, match=f"^{arg}"):
        call()


# --- one classifier, scale-free (issue 10 items 6, 7) -----------------------------------------

@pytest.mark.parametrize("number", ["2", "5", "7", "9", "10"])
@pytest.mark.parametrize("change", [{}, {"static_margin": -0.0145}, {"static_margin": 0.0158},
                                    {"Cn_beta": -0.2679}])
def test_dimensional_and_scaled_plants_classify_alike(b747, number, change):
    # the old tolerance 1e-7 max|A| depended on the plant's units (u0 + Z_q ~ 279 in the
    # dimensional plant, ~1 in the scaled one); near a coalescence the two disagreed
    fc = b747.condition(number)
    if "static_margin" in change:
        fc = fc.with_static_margin(change["static_margin"])
    elif change:
        fc = fc.replace(**change)
    for build in (fd.longitudinal, fd.lateral):
        dim, sc = fd.modes(build(fc)), fd.modes(build(fc).scaled())
        assert [m.name for m in dim] == [m.name for m in sc]
        assert [m.oscillatory for m in dim] == [m.oscillatory for m in sc]
        assert [m.eigenvalue.real > 0 for m in dim] == [m.eigenvalue.real > 0 for m in sc]


def test_near_coalescence_both_plants_see_the_pair(fc2):
    # 1e-10 above the short-period critical damping (Fig. 5.7, SM ~ 0.0158) the pair has
    # |Im| ~ 1.7e-5 1/s: the old tolerance 1e-7 max|A| (2.8e-5 for the dimensional plant,
    # ~1e-7 for the scaled one) called it real in one plant and a pair in the other
    (sp,) = [c for c in fd.critical_values(fc2, "static_margin", (0.22, -0.05))
             if c.mode == "short period"]
    fc = fc2.with_static_margin(sp.value + 1e-10)
    lam = np.linalg.eigvals(fd.longitudinal(fc).scaled().A)
    assert 1e-6 < np.sort(np.abs(lam.imag))[0] < 2.8e-5  # the independent premise
    dim, sc = fd.modes(fd.longitudinal(fc)), fd.modes(fd.longitudinal(fc).scaled())
    assert [m.oscillatory for m in dim] == [m.oscillatory for m in sc] == [True, True]


def test_classifier_is_relative_to_the_spectral_radius():
    lam = np.array([1e-3 + 2e-11j, 1e-3 - 2e-11j, -1.0, 5e-10])
    pair, sign = fd.classify_roots(lam)
    # |Im| = 2e-11 <= 1e-7 * rho (rho = 1): real; Re = 5e-10 <= 1e-9 rho: neutral
    assert not pair.any() and list(sign) == [1, 1, -1, 0]
    pair, sign = fd.classify_roots(lam * 1e-6)  # the same plant in other time units
    assert not pair.any() and list(sign) == [1, 1, -1, 0]
    pair, _ = fd.classify_roots(np.array([1j, -1j, -2.0]))
    assert list(pair) == [True, True, False]
    # a (2, n) stack, one spectral radius per row
    pair, sign = fd.classify_roots(np.array([[1e-8j, -1e-8j], [1.0 + 1e-8j, 1.0 - 1e-8j]]))
    assert pair.tolist() == [[True, True], [False, False]]


def test_mode_roots_unstable_and_neutral_helpers(b747):
    fc7 = b747.condition(7)
    ms = fd.modes(fd.longitudinal(fc7))
    roots, names = fd.mode_roots(ms)
    np.testing.assert_allclose(np.sort_complex(roots),
                               np.sort_complex(np.linalg.eigvals(fd.longitudinal(fc7).A)),
                               rtol=1e-10)
    assert len(names) == 4 and set(names) == {m.name for m in ms}
    # condition 7: one real phugoid root is unstable (Re > 0)
    assert [m.name for m in fd.unstable_modes(ms)] == ["phugoid"]
    assert fd.neutral_modes(ms) == ()
    neutral = fd.modes(fd.longitudinal(b747.condition(2).with_static_margin(0.0)))
    assert [m.name for m in fd.neutral_modes(neutral)] == ["phugoid"]
    assert all(m.neutral and not m.stable and not m.unstable for m in fd.neutral_modes(neutral))


def test_modal_is_a_module_and_modes_the_function():
    # issue 10 item 8: `import flightdyn.modes as m` gave the function, not the module
    import importlib
    import types

    import flightdyn.modal as modal

    assert isinstance(modal, types.ModuleType) and modal.modes is fd.modes
    assert callable(fd.modes) and not isinstance(fd.modes, types.ModuleType)
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("flightdyn.modes")
