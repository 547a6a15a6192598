import numpy as np
import pytest

import flightdyn as fd
from flightdyn import loci
from flightdyn.loci import CriticalValue, Locus, critical_values, sweep


def plant(fc, parameter, value, axis="longitudinal", exact=True):
    """The plant built directly, one point, by the core API."""
    f = fc.with_static_margin(value) if parameter == "static_margin" else fc.replace(
        **{parameter: value})
    return (fd.longitudinal if axis == "longitudinal" else fd.lateral)(f, exact)


def structure(fc, parameter, value, axis):
    """(number of complex roots, number of roots with Re > 0) of the direct plant."""
    lam = np.linalg.eigvals(plant(fc, parameter, value, axis).A)
    return int(np.sum(lam.imag != 0)), int(np.sum(lam.real > 0))


def assert_transition(fc, parameter, axis, cv: CriticalValue, start, stop, delta=1e-7):
    """The direct plant changes character across cv.value as cv says (in sweep order)."""
    step = np.sign(stop - start) * delta
    (ca, ua), (cb, ub) = (structure(fc, parameter, cv.value + s, axis) for s in (-step, step))
    if cv.kind == "critical damping":
        assert ua == ub and cb - ca == (-2 if cv.direction == "pair becomes real" else 2), cv
    else:
        roots = 1 if cv.eigenvalue.imag == 0 else 2  # a real root or a pair crosses
        sign = 1 if cv.direction == "becomes unstable" else -1
        assert ca == cb and ub - ua == sign * roots, cv


def same_set(a, b, rtol=1e-9):
    """Two root sets agree (any order)."""
    a, b = np.sort_complex(np.asarray(a)), np.sort_complex(np.asarray(b))
    return np.allclose(a, b, rtol=rtol, atol=rtol * np.max(np.abs(b)))


# --- the captions: Fig. 5.7 (static margin), Fig. 5.11 (C_l_beta), Fig. 5.12 (C_n_beta) -----

def test_fig_5_7_static_margin_critical_values(fc2):
    cvs = critical_values(fc2, "static_margin", (0.22, -0.05))
    assert [(c.kind, c.mode, c.direction) for c in cvs] == [
        ("critical damping", "short period", "pair becomes real"),
        ("critical damping", "phugoid", "pair becomes real"),
        ("stability boundary", "phugoid", "becomes unstable"),
        ("critical damping", "third oscillatory", "pair forms"),
    ]
    sp, ph, neutral, third = (c.value for c in cvs)
    # Fig. 5.7 text: short period critically damped at "approximately 0.0158" (4th decimal)
    assert sp == pytest.approx(0.0158, abs=5e-5)
    # phugoid at "approximately 0.0021"; the exact plant gives 0.00205 (to 5 decimals)
    assert ph == pytest.approx(0.0021, abs=1e-4)
    assert ph == pytest.approx(0.00205, abs=5e-6)
    # neutrally stable at 0.0: C_m_alpha = 0 makes M_w = 0 and det A = 0 exactly
    assert neutral == pytest.approx(0.0, abs=1e-9)
    # third oscillatory mode forms below: -0.014533 on the exact plant (-0.014583 on the
    # approximate plant (5.47)); the caption gives no number
    assert third == pytest.approx(-0.01453, abs=1e-5)
    for c in cvs:
        assert_transition(fc2, "static_margin", "longitudinal", c, 0.22, -0.05)
    # the double root of a coalescence is real and, at neutral stability, the root is 0
    assert cvs[0].eigenvalue.imag == 0 and cvs[0].eigenvalue.real < 0
    assert cvs[2].eigenvalue == 0


def test_fig_5_7_caption_branches(fc2):
    """One phugoid root goes unstable, the other joins a short-period root (Fig. 5.7)."""
    loc = sweep(fc2, "static_margin", np.linspace(0.22, -0.05, 271))
    assert list(loc.branch_names) == ["short period"] * 2 + ["phugoid"] * 2
    end = loc.mode_names[-1]
    assert sorted(end[:2]) == ["short period", "third oscillatory"]
    assert sorted(end[2:]) == ["phugoid", "third oscillatory"]
    k_unstable = 2 + list(end[2:]).index("phugoid")
    assert loc.eigenvalues[-1, k_unstable].real > 0 and loc.eigenvalues[-1, k_unstable].imag == 0
    third = np.flatnonzero(end == "third oscillatory")
    assert np.isclose(loc.eigenvalues[-1, third[0]], np.conj(loc.eigenvalues[-1, third[1]]))
    assert loc.eigenvalues[-1, third[0]].imag != 0
    assert loc.stable[0] and not loc.stable[-1]


def test_fig_5_11_dihedral_critical_values(fc2):
    cvs = critical_values(fc2, "Cl_beta", (-0.041, -0.561), axis="lateral")
    assert [(c.kind, c.mode, c.direction) for c in cvs] == [
        ("stability boundary", "spiral", "becomes stable"),
        ("stability boundary", "dutch roll", "becomes unstable"),
    ]
    spiral, dutch = cvs
    assert spiral.value == pytest.approx(-0.051, abs=5e-4)  # caption, 3 decimals
    # the spiral root is zero where L_v N_r = L_r N_v, the zero of Eq. (5.109), i.e.
    # C_l_beta C_n_r = C_l_r C_n_beta: -0.0505 for condition 2
    assert spiral.value == pytest.approx(fc2["Cl_r"] * fc2["Cn_beta"] / fc2["Cn_r"], abs=1e-9)
    assert spiral.value == pytest.approx(-0.0505, abs=1e-6)
    assert dutch.value == pytest.approx(-0.532, abs=5e-4)
    assert dutch.eigenvalue.real == 0 and dutch.eigenvalue.imag > 0
    for c in cvs:
        assert_transition(fc2, "Cl_beta", "lateral", c, -0.041, -0.561)


def test_fig_5_12_weathercock_critical_values(fc2):
    cvs = critical_values(fc2, "Cn_beta", (-0.07, 0.69), axis="lateral")
    assert [(c.kind, c.mode, c.direction) for c in cvs] == [
        ("stability boundary", "dutch roll", "becomes stable"),
        ("stability boundary", "spiral", "becomes unstable"),
    ]
    dutch, spiral = cvs
    assert dutch.value == pytest.approx(-0.032, abs=5e-4)  # "unstable below about -.032"
    # The caption's 0.6567 is rounded from a coarser computation; the exact plant gives
    # C_n_beta = C_n_r C_l_beta / C_l_r = 0.65644 (zero of Eq. 5.109), pinned here.
    assert spiral.value == pytest.approx(0.65644, abs=1e-5)
    assert spiral.value == pytest.approx(fc2["Cn_r"] * fc2["Cl_beta"] / fc2["Cl_r"], abs=1e-9)
    for c in cvs:
        assert_transition(fc2, "Cn_beta", "lateral", c, -0.07, 0.69)


def test_figure_sweeps_keep_each_mode_in_its_column(fc2):
    # the figures' own coarse steps (0.04): names stay with their columns (no swaps)
    for parameter, values in (("Cl_beta", np.arange(-0.041, -0.5611, -0.04)),
                              ("Cn_beta", np.arange(-0.07, 0.6901, 0.04))):
        loc = sweep(fc2, parameter, values, axis="lateral")
        assert sorted(loc.branch_names) == ["dutch roll", "dutch roll", "roll", "spiral"]
        assert np.all(loc.mode_names == loc.branch_names[None, :]), parameter


# --- tracking -----------------------------------------------------------------------------

@pytest.mark.parametrize("parameter, lo, hi, axis", [
    ("static_margin", 0.22, -0.05, "longitudinal"),
    ("Cn_p", -1.0, 1.0, "lateral"),  # a roll-spiral pair forms and splits again
])
def test_columns_are_continuous_and_are_the_eigenvalues(fc2, parameter, lo, hi, axis):
    values = np.linspace(lo, hi, 301)
    loc = sweep(fc2, parameter, values, axis=axis)
    lam = loc.eigenvalues
    assert lam.shape == (301, 4) and lam.dtype == complex
    spread = np.abs(lam).max()
    steps = np.abs(np.diff(lam, axis=0)).max(axis=0)
    assert np.all(steps < 0.08 * spread), steps / spread
    # each row is a permutation of the direct plant's eigenvalues
    for i in range(0, 301, 20):
        direct = np.linalg.eigvals(plant(fc2, parameter, values[i], axis).A)
        assert same_set(lam[i], direct, rtol=1e-7), values[i]
    # a coalescence happened: some column is complex at one point and real at another
    assert np.any(loc.oscillatory.any(axis=0) & (~loc.oscillatory).any(axis=0))


def test_tracking_across_a_coalescence_without_a_swap():
    # two roots a +- sqrt(p): a pair for p < 0, two reals for p > 0; LAPACK may return
    # them in either order, the tracked columns keep the real roots on their side
    p = np.linspace(-1, 1, 41)
    raw = np.stack([-1 + np.emath.sqrt(p), -1 - np.emath.sqrt(p), -3 + 0 * p, -5 + 0 * p], 1)
    shuffled = raw.copy()
    shuffled[::3] = shuffled[::3][:, [3, 1, 0, 2]]
    order = loci._track(shuffled)
    lam = np.take_along_axis(shuffled, order, axis=1)
    assert np.all(np.abs(np.diff(lam, axis=0)) < 0.5)
    fixed = np.isin(lam[0], [-3, -5])
    assert fixed.sum() == 2 and np.all(lam[:, fixed] == lam[:1, fixed])  # never move
    split = lam[p > 0][:, ~fixed].real + 1  # after the split: one root each side of -1
    assert np.all(np.sign(split) == np.sign(split[:1])) and np.all(split[0] != 0)
    assert np.all(np.sort(np.sign(split[0])) == [-1, 1])


# --- names, direct plants, fast path ---------------------------------------------------------

SWEEPS = [  # issue 10: the sweeps a student reaches from the explorers
    ("static_margin", 0.30, -0.05, "longitudinal"),
    ("Cl_beta", -0.041, -0.9, "lateral"),
    ("Cn_beta", 0.69, -0.6, "lateral"),
    ("Cl_p", -0.5, 0.2, "lateral"),  # roll and spiral couple into a pair (roll-spiral)
]
NAMES = {"short period", "phugoid", "third oscillatory", "dutch roll", "roll", "spiral",
         "roll-spiral", "oscillatory"}


@pytest.mark.parametrize("condition", ["2", "5", "7", "9", "10"])
@pytest.mark.parametrize("parameter, start, stop, axis", SWEEPS)
def test_tracked_name_changes_only_where_its_column_changes_character(
        b747, condition, parameter, start, stop, axis):
    fc = b747.condition(condition)
    values = np.linspace(start, stop, 351)
    loc = sweep(fc, parameter, values, axis=axis)
    lam = loc.eigenvalues
    # the first value is named by the physics rule of fd.modes
    ms = fd.modes(plant(fc, parameter, values[0], axis))
    for m in ms:
        for root in m.roots:
            assert loc.mode_names[0, int(np.argmin(np.abs(lam[0] - root)))] == m.name
    # pair character from the direct plant's eigenvalues, not from the locus' flags
    direct = np.abs(lam.imag) > 1e-6 * np.abs(lam).max(axis=1, keepdims=True)
    for k in range(4):
        for i in range(1, len(values)):
            a, b = loc.mode_names[i - 1, k], loc.mode_names[i, k]
            assert b in NAMES
            if a != b:  # only where two real roots form a pair
                assert not direct[i - 1, k] and direct[i, k], (k, values[i], a, b)
    # a conjugate pair always shares one name
    for i in range(len(values)):
        for k in np.flatnonzero(direct[i]):
            partner = int(np.argmin(np.abs(lam[i] - np.conj(lam[i, k])) + (np.arange(4) == k)))
            assert loc.mode_names[i, k] == loc.mode_names[i, partner]
    # critical values use the same tracked names
    for c in critical_values(fc, parameter, (start, stop), axis=axis):
        assert c.resolved and c.mode in set(loc.mode_names.ravel()), c


def test_condition_5_static_margin_short_period_divergence_keeps_its_name(b747):
    # issue 10 item 2: at SM ~ -0.037 the point-by-point rule relabelled the continuous
    # phugoid pair 'third oscillatory' and a short-period real root 'phugoid'
    fc5 = b747.condition(5)
    cvs = critical_values(fc5, "static_margin", (0.30, -0.05))
    assert "third oscillatory" not in {c.mode for c in cvs}
    ph = [c for c in cvs if c.mode == "phugoid" and c.kind == "stability boundary"]
    sp = [c for c in cvs if c.mode == "short period" and c.kind == "stability boundary"]
    assert [c.direction for c in ph] == ["becomes unstable", "becomes stable"]
    assert ph[-1].value == pytest.approx(-0.0389, abs=1e-4) and ph[-1].eigenvalue.imag > 0
    # the short-period real root through the origin: static divergence, det A = 0
    (div,) = sp
    assert div.direction == "becomes unstable" and div.eigenvalue == 0
    assert div.value == pytest.approx(-0.0464, abs=1e-4)
    for c in cvs:
        assert_transition(fc5, "static_margin", "longitudinal", c, 0.30, -0.05)
    det = [np.linalg.det(plant(fc5, "static_margin", div.value + d).A) for d in (1e-6, -1e-6)]
    assert det[0] * det[1] < 0
    loc = sweep(fc5, "static_margin", np.linspace(0.30, -0.05, 351))
    assert set(loc.mode_names[-1]) == {"short period", "phugoid"}
    col = int(np.argmax(loc.eigenvalues[-1].real))  # the diverging root
    assert loc.mode_names[-1, col] == "short period" and set(loc.mode_names[:, col]) == {
        "short period"}


def test_condition_2_weathercock_roll_stays_in_its_column_and_dutch_roll_diverges(fc2):
    # issue 10 item 2: 'roll' moved between columns at Cn_beta ~ -0.426
    loc = sweep(fc2, "Cn_beta", np.linspace(0.69, -0.6, 400), axis="lateral")
    for k, name in enumerate(loc.branch_names):
        assert set(loc.mode_names[:, k]) == {str(name)}
    cvs = critical_values(fc2, "Cn_beta", (0.69, -0.6), axis="lateral")
    (split,) = [c for c in cvs if c.kind == "critical damping"]
    # the Dutch roll meets the real axis near -0.268 and both real roots stay 'dutch roll'
    assert split.mode == "dutch roll" and split.direction == "pair becomes real"
    assert split.value == pytest.approx(-0.268, abs=1e-3)
    assert_transition(fc2, "Cn_beta", "lateral", split, 0.69, -0.6)
    # the pair went unstable first (near -0.032), so below the split both real roots
    # diverge: the directional divergence, still reported as the dutch roll
    (boundary,) = [c for c in cvs if c.mode == "dutch roll" and c.kind == "stability boundary"]
    assert boundary.value > split.value and boundary.eigenvalue.imag > 0
    last = loc.eigenvalues[-1][loc.mode_names[-1] == "dutch roll"]
    direct = np.linalg.eigvals(plant(fc2, "Cn_beta", -0.6, "lateral").A)
    assert np.sum((direct.imag == 0) & (direct.real > 0)) == 2
    assert np.all(last.imag == 0) and np.all(last.real > 0)


def test_pair_of_two_modes_is_named_once_and_keeps_the_name(fc2):
    # Fig. 5.7: the third oscillatory mode forms from a short-period and a phugoid root
    loc = sweep(fc2, "static_margin", np.linspace(0.22, -0.05, 271))
    third = np.flatnonzero(loc.mode_names[-1] == "third oscillatory")
    assert sorted(str(loc.branch_names[k]) for k in third) == ["phugoid", "short period"]
    # lateral: roll and spiral coupling into one pair (C_l_p > 0)
    loc = sweep(fc2, "Cl_p", np.linspace(-0.5, 0.2, 141), axis="lateral")
    rs = np.flatnonzero(loc.mode_names[-1] == "roll-spiral")
    assert sorted(str(loc.branch_names[k]) for k in rs) == ["roll", "spiral"]
    assert np.all(loc.oscillatory[-1, rs])


def test_unresolved_event_is_reported_with_its_bracket():
    cv = CriticalValue(float("nan"), "critical damping", "phugoid", "pair forms",
                       resolved=False, bracket=(0.1, 0.2))
    assert "unresolved between 0.1 and 0.2" in str(cv)


def test_first_columns_follow_modes_order(fc2):
    loc = sweep(fc2, "Cl_beta", [-0.1, -0.2], axis="lateral")
    ms = fd.modes(fd.lateral(fc2.replace(Cl_beta=-0.1)))
    expected = [r for m in ms for r in m.roots]
    np.testing.assert_allclose(loc.eigenvalues[0], expected, rtol=1e-9)
    assert loc.eigenvalues[0, 0].imag > 0


@pytest.mark.parametrize("exact", [True, False])
def test_locus_equals_direct_plant(fc2, exact):
    values = np.array([0.3, 0.1, -0.02, -0.2])
    loc = sweep(fc2, "Cm_alpha", values, exact=exact)
    assert loc.exact is exact and loc.method == "affine"
    for v, lam in zip(values, loc.eigenvalues):
        assert same_set(lam, np.linalg.eigvals(plant(fc2, "Cm_alpha", v, exact=exact).A))


@pytest.mark.parametrize("parameter, lo, hi, axis, method", [
    ("static_margin", 0.22, -0.05, "longitudinal", "affine"),
    ("Cn_beta", -0.07, 0.69, "lateral", "affine"),
    ("Cm_alphadot", -10.0, 0.0, "longitudinal", "affine"),  # enters I_n, A stays affine
    ("CL_alphadot", -20.0, 20.0, "longitudinal", "implicit"),  # 1/(1 - Z_wdot): not affine
])
def test_fast_path_equals_loop(fc2, parameter, lo, hi, axis, method):
    values = np.linspace(lo, hi, 41)
    fast = loci._Family(fc2, parameter, axis, True, min(lo, hi), max(lo, hi))
    slow = loci._Family(fc2, parameter, axis, True, min(lo, hi), max(lo, hi), method="loop")
    assert fast.method == method and slow.method == "loop"
    A_fast, A_slow = fast.matrices(values), slow.matrices(values)
    np.testing.assert_allclose(A_fast, A_slow, rtol=1e-10, atol=1e-12 * np.abs(A_slow).max())
    a, b = loci._make_locus(fast, values), loci._make_locus(slow, values)
    np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=1e-7, atol=1e-9)
    assert np.array_equal(a.mode_names, b.mode_names)


def test_forced_affine_is_wrong_for_CL_alphadot(fc2):
    # the affinity check is what keeps CL_alphadot off the affine path
    values = np.linspace(-20.0, 20.0, 5)
    forced = loci._Family(fc2, "CL_alphadot", "longitudinal", True, -20.0, 20.0,
                          method="affine")
    direct = np.array([plant(fc2, "CL_alphadot", v).A for v in values])
    assert not np.allclose(forced.matrices(values), direct, rtol=1e-9, atol=0)


def test_hurwitz_determinant_is_orlando_product():
    lam = np.array([-0.5 + 0.7j, -0.5 - 0.7j, 0.2, -1.3])
    i, j = np.triu_indices(4, 1)
    assert loci._hurwitz(lam) == pytest.approx(np.real(np.prod(lam[i] + lam[j])), rel=1e-12)
    assert loci._hurwitz(np.array([0.3j, -0.3j, -1.0, -2.0])) == pytest.approx(0, abs=1e-12)


def test_single_value_and_result_types(fc2):
    loc = sweep(fc2, "Cn_beta", 0.1, axis="lateral")
    assert isinstance(loc, Locus) and len(loc) == 1 and loc.method == "loop"
    assert same_set(loc.eigenvalues[0], np.linalg.eigvals(plant(fc2, "Cn_beta", 0.1,
                                                                 "lateral").A))
    assert not loc.eigenvalues.flags.writeable and not loc.values.flags.writeable
    with pytest.raises(AttributeError):
        loc.parameter = "Cl_beta"


# --- bad input ------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, match", [
    ({"parameter": "Cl_bta", "axis": "lateral"}, r"parameter: unknown.*'Cl_bta'.*'Cl_beta'"),
    ({"parameter": "cn_beta", "axis": "lateral"}, r"did you mean 'Cn_beta'"),
    ({"parameter": "Cl_beta"}, r"parameter: 'Cl_beta' does not enter the longitudinal.*'lateral'"),
    ({"parameter": "static_margin", "axis": "lateral"}, r"parameter: .*axis='longitudinal'"),
    ({"axis": "lat"}, r"axis: expected 'longitudinal' or 'lateral', got 'lat'"),
    ({"values": []}, r"values: the sweep is empty"),
    ({"values": [0.1, np.nan]}, r"values: non-finite value nan at index 1"),
    ({"values": [0.1, np.inf]}, r"values: non-finite"),
    ({"values": ["a"]}, r"values: expected a sequence of numbers"),
    ({"values": [[0.1, 0.2]]}, r"values: expected a 1-D"),
])
def test_sweep_bad_input(fc2, kwargs, match):
    args = {"parameter": "static_margin", "values": [0.1, 0.2], "axis": "longitudinal"}
    args.update(kwargs)
    with pytest.raises(fd.InputError, match=match):
        sweep(fc2, **args)


@pytest.mark.parametrize("bounds, n, match", [
    ((0.1, 0.1), 401, r"bounds: start == stop"),
    ((0.1,), 401, r"bounds: expected \(start, stop\)"),
    ((0.1, np.nan), 401, r"bounds: expected finite"),
    ((0.2, 0.1), 2, r"n: expected an integer"),
    ((0.2, 0.1), 10.5, r"n: expected an integer"),
])
def test_critical_values_bad_input(fc2, bounds, n, match):
    with pytest.raises(fd.InputError, match=match):
        critical_values(fc2, "static_margin", bounds, n=n)


def test_singular_plant_names_the_value(fc2):
    # 1 - Z_wdot = 0 at C_L_alphadot = 2 u0 / (cbar QS/(m u0)): no explicit plant there
    d = fd.dimensional_derivatives(fc2)
    singular = fc2["CL_alphadot"] * (1.0 / d.Z_wdot)
    with pytest.raises(fd.InputError, match=r"values: at CL_alphadot = .*singular"):
        sweep(fc2, "CL_alphadot", [0.0, singular])
    with pytest.raises(fd.InputError, match="fc: expected a FlightCondition"):
        sweep("b747", "Cl_beta", [0.1], axis="lateral")


def test_tracked_modes_give_a_swept_plant_the_sweep_names(b747):
    # the mode table of the explorer's plant at SM = -0.045 (condition 5): fd.modes alone
    # calls the continuous phugoid pair 'third oscillatory' and a short-period root
    # 'phugoid'; with the sweep's names they are what their branches are
    fc5 = b747.condition(5)
    loc = sweep(fc5, "static_margin", np.linspace(0.30, -0.05, 351))
    ms = fd.modes(plant(fc5, "static_margin", -0.045))
    assert {m.name for m in ms} == {"short period", "phugoid", "third oscillatory"}
    named = loci.tracked_modes(loc, ms, -0.045)
    assert [m.name for m in named] == ["short period", "short period", "phugoid"]
    assert named[-1].oscillatory and all(not m.oscillatory for m in named[:2])
    # the same roots, only renamed
    np.testing.assert_allclose(sorted(abs(m.eigenvalue) for m in named),
                               sorted(abs(m.eigenvalue) for m in ms), rtol=1e-15)
    with pytest.raises(fd.InputError, match="^locus"):
        loci.tracked_modes("loc", ms, 0.0)
    with pytest.raises(fd.InputError, match="^plant_modes"):
        loci.tracked_modes(loc, ms[:1], 0.0)


def test_unresolvable_bracket_is_reported_unresolved_not_at_its_midpoint(fc2, monkeypatch):
    # issue 10 item 6: with no subdivision allowed, an interval holding several events
    # cannot be resolved: it is reported so, with its bracket, never as a midpoint value
    monkeypatch.setattr(loci, "_MAX_DEPTH", 0)
    cvs = critical_values(fc2, "static_margin", (0.22, -0.05), n=3)
    unresolved = [c for c in cvs if not c.resolved]
    assert unresolved
    for c in unresolved:
        assert np.isnan(c.value) and c.bracket[0] != c.bracket[1]
        assert "unresolved between" in str(c)
    mids = {0.5 * (0.22 + 0.085), 0.5 * (0.085 - 0.05)}
    assert not any(c.value in mids for c in cvs)


def test_locus_stability_uses_the_one_classifier(fc2):
    # at SM = 0 a phugoid root is 0 up to round-off: neutral, so not unstable
    loc = sweep(fc2, "static_margin", [0.1, 0.0, -0.02])
    assert loc.neutral[1].sum() == 1 and not loc.neutral[0].any()
    assert loc.stable.tolist() == [True, True, False]
    ms = fd.modes(plant(fc2, "static_margin", 0.0))
    assert [m.name for m in fd.neutral_modes(ms)] == ["phugoid"]



# --- the public building blocks shared with control and flying_qualities -----------------

def _family(p):
    """Closed-form roots (N, 5) of a synthetic family: a pair whose |lambda| falls from 2.0
    to 0.5 past a real root rising from 1.0 to 1.5, and a second pair; no two collide."""
    a = -0.1 + 1j * (2.0 - 1.5 * p)       # pair A: -0.1 +/- i (2 - 1.5 p)
    b = -1.0 - 0.5 * p + 0j               # real root B
    c = -0.3 + 1j * 0.2 * (1.0 + p)       # pair C
    return np.stack([a, np.conj(a), b, c, np.conj(c)], axis=1)


def _block_matrix(roots):
    """A real matrix with the given roots (pairs as [[s, w], [-w, s]] blocks)."""
    n = len(roots)
    A = np.zeros((n, n))
    k = 0
    while k < n:
        r = roots[k]
        if r.imag != 0:
            A[k:k + 2, k:k + 2] = [[r.real, r.imag], [-r.imag, r.real]]
            k += 2
        else:
            A[k, k] = r.real
            k += 1
    return A


def test_track_roots_recovers_shuffled_closed_form_branches():
    p = np.linspace(0.0, 1.0, 81)
    true = _family(p)
    rng = np.random.default_rng(5)
    shuffled = np.array([row[rng.permutation(5)] for row in true])
    assert np.array_equal(loci.track_roots(shuffled, first=true[0]), true)
    # without ``first`` the columns follow row 0 as given
    perm0 = [int(np.flatnonzero(true[0] == z)[0]) for z in shuffled[0]]
    assert np.array_equal(loci.track_roots(shuffled), true[:, perm0])


def test_track_roots_follows_eigvals_of_a_matrix_family():
    # eigvals of a 5x5 stack (any n), against the closed-form roots the matrices were built from
    p = np.linspace(0.0, 1.0, 41)
    true = _family(p)
    mats = np.array([_block_matrix(r) for r in true])
    tracked = fd.track_roots(np.linalg.eigvals(mats), first=true[0])
    assert np.allclose(tracked, true, atol=1e-12)


def test_track_roots_beyond_enumeration_uses_the_same_rule():
    # 8 roots (n! > 720): the assignment solver gives the closed-form branches too
    p = np.linspace(0.0, 1.0, 31)
    extra = np.stack([-2.0 + 1j * (0.5 + p), -2.0 - 1j * (0.5 + p), -4.0 + 2 * p], axis=1)
    true = np.concatenate([_family(p), extra], axis=1)
    rng = np.random.default_rng(1)
    shuffled = np.array([row[rng.permutation(8)] for row in true])
    assert np.array_equal(fd.track_roots(shuffled, first=true[0]), true)


def _coalescing(c, first_real=True):
    """Columns of s^2 + 2 s + c (roots -1 -/+ sqrt(1 - c), a pair for c > 1) and -5."""
    lam = np.empty((len(c), 3), dtype=complex)
    d = np.sqrt(np.abs(1.0 - c))
    real = c < 1.0
    lam[:, 0] = np.where(real, -1.0 - d, -1.0 + 1j * d)
    lam[:, 1] = np.where(real, -1.0 + d, -1.0 - 1j * d)
    lam[:, 2] = -5.0
    return lam


@pytest.mark.parametrize("parents, joined", [
    (("roll", "spiral"), "roll-spiral"),           # lateral roll + spiral
    (("short period", "phugoid"), "third oscillatory"),  # Fig. 5.7
    (("spiral", "washout"), "spiral-washout"),      # any other couple: both names
    (("washout", "roll"), "roll-washout"),          # alphabetical
])
def test_tracked_names_two_modes_forming_a_pair(parents, joined):
    c = np.linspace(0.5, 1.5, 11)  # pair forms between c = 0.9 and 1.0 (discriminant 4 - 4c)
    names = fd.tracked_names(_coalescing(c), [*parents, "other"])
    assert names[:5, :2].tolist() == [list(parents)] * 5     # c <= 0.9: real, own names
    assert names[6:, :2].tolist() == [[joined, joined]] * 5  # c >= 1.1: the new pair
    assert set(names[:, 2]) == {"other"}


def test_tracked_names_a_split_pair_and_a_closing_mode_keep_their_name():
    c = np.linspace(1.5, 0.5, 11)  # a pair that splits into two real roots
    names = fd.tracked_names(_coalescing(c), ["dutch roll", "dutch roll", "washout"])
    assert set(names[:, :2].ravel()) == {"dutch roll"}
    c = np.linspace(0.5, 1.5, 11)  # two real roots of the same mode closing into a pair
    names = fd.tracked_names(_coalescing(c), ["phugoid", "phugoid", "short period"])
    assert set(names[:, :2].ravel()) == {"phugoid"}


def test_refine_root_against_closed_forms():
    root = fd.refine_root(lambda x: x * x - 2.0, 0.0, 2.0)
    assert abs(root - np.sqrt(2.0)) <= loci.XTOL
    assert fd.refine_root(lambda x: x - 1.0, 1.0, 2.0) == 1.0  # f(a) = 0
    assert fd.refine_root(lambda x: x + 1.0, 0.0, 1.0) is None  # no sign change
    # a step (a level that changes): bisected to the jump at 1/3
    step = fd.refine_root(lambda x: -0.5 if x < 1.0 / 3.0 else 0.5, 0.0, 1.0)
    assert abs(step - 1.0 / 3.0) <= 2 * loci.XTOL


def test_event_functions_against_hand_values():
    lam = np.array([-1.0, -2.0, -3.0, -4.0], dtype=complex)
    # discriminant prod_{i<j} (l_i - l_j)^2 = (1 2 3 1 2 1)^2 = 144 (distinct real roots)
    assert fd.event_function("coalescence")(lam) == pytest.approx(144.0)
    assert fd.event_function("real")(lam) == pytest.approx(24.0)  # prod lambda = a0
    # Hurwitz Delta_3 of a quartic = Orlando's prod_{i<j} (l_i + l_j) (sign +1 for n = 4)
    lam = np.array([-1 + 2j, -1 - 2j, -3.0, -0.5])
    i, j = np.triu_indices(4, 1)
    orlando = float(np.real(np.prod(lam[i] + lam[j])))
    assert fd.event_function("pair")(lam) == pytest.approx(orlando, rel=1e-12)
    on_axis = np.array([1j, -1j, -3.0, -0.5])  # a pair on the imaginary axis
    assert fd.event_function("pair")(on_axis) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(fd.InputError, match="kind"):
        fd.event_function("jump")


def test_condition_at_static_margin_and_coefficient(fc2):
    at = fd.condition_at(fc2, "static_margin", 0.1)
    # Fig. 5.7: C_m_alpha = -C_L_alpha SM
    assert at["Cm_alpha"] == pytest.approx(-fc2["CL_alpha"] * 0.1, rel=1e-12)
    assert fd.condition_at(fc2, "Cn_beta", 0.2)["Cn_beta"] == 0.2
    with pytest.raises(fd.InputError, match="parameter"):
        fd.condition_at(fc2, "Cn_bta", 0.2)


@pytest.mark.parametrize("values, match", [
    ([], r"gains: the sweep is empty"),
    ([[1.0, 2.0]], r"gains: expected a 1-D"),
    ([0.0, np.inf], r"gains: non-finite value inf at index 1"),
    ("abc", r"gains: expected a sequence"),
])
def test_sweep_values_bad_input(values, match):
    with pytest.raises(fd.InputError, match=match):
        loci.sweep_values(values, "gains")


def test_sweep_samples():
    assert loci.sweep_samples((1.0, -1.0), 5).tolist() == [1.0, 0.5, 0.0, -0.5, -1.0]
    with pytest.raises(fd.InputError, match="n: expected an integer"):
        loci.sweep_samples((1.0, -1.0), 2)


def test_critical_events_on_a_closed_form_family():
    # s^2 - 2 p s + 1 (roots p +/- sqrt(p^2 - 1)) and s - (p - 0.5), p from -0.8 to 1.5:
    # the pair crosses the imaginary axis at p = 0 (Re = p), the real root crosses zero at
    # p = 0.5, and the pair meets the real axis at p = 1 (double root s = 1)
    def roots(v):
        v = np.asarray(v, dtype=float)
        A = np.zeros((v.size, 3, 3))
        A[:, 0, 1], A[:, 1, 0], A[:, 1, 1] = 1.0, -1.0, 2.0 * v  # companion form
        A[:, 2, 2] = v - 0.5
        return np.linalg.eigvals(A)

    p = np.linspace(-0.8, 1.5, 46)  # no sample on an event
    lam = fd.track_roots(roots(p), first=[-0.8 + 0.6j, -0.8 - 0.6j, -1.3])
    names = fd.tracked_names(lam, ["pair", "pair", "real"])
    found = loci.critical_events(roots, p, lam, names)
    got = [(c.kind, c.mode, c.direction) for c in found]
    assert got == [("stability boundary", "pair", "becomes unstable"),
                   ("stability boundary", "real", "becomes unstable"),
                   ("critical damping", "pair", "pair becomes real")]
    assert [c.value for c in found] == pytest.approx([0.0, 0.5, 1.0], abs=1e-9)
    assert found[0].eigenvalue == pytest.approx(1j, abs=1e-9)  # i omega, omega = 1
    assert found[2].eigenvalue.real == pytest.approx(1.0, abs=1e-4)  # double root (sqrt-sensitive)
    assert all(c.bracket[0] <= c.value <= c.bracket[1] for c in found)
