import numpy as np
import pytest

import flightdyn as fd
from flightdyn import loci, ranges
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
    # caption -0.051, 3 decimals; the exact -0.0505 lies on the rounding boundary, so the
    # half-unit tolerance gets a margin of round-off (1e-9)
    assert spiral.value == pytest.approx(-0.051, abs=5e-4 + 1e-9)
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


def nominal(fc, parameter):
    """The condition's own value of the parameter (the anchor of the names)."""
    return fc.static_margin if parameter == "static_margin" else fc[parameter]


def direct_pairs(lam):
    """Pair character of each root from the eigenvalues alone (|Im| > 1e-6 rho)."""
    return np.abs(lam.imag) > 1e-6 * np.abs(lam).max(axis=-1, keepdims=True)


def combined(a, b):
    """The name the rule gives a pair formed from real roots of modes a and b."""
    longitudinal = {"short period", "phugoid", "third oscillatory"}
    if {a, b} <= longitudinal:
        return "third oscillatory"
    return "roll-spiral" if {a, b} == {"roll", "spiral"} else "-".join(sorted((a, b)))


def assert_outward_rule(loc, direct, anchor_index):
    """Names change only at a real-axis event met moving away from the anchor sample:
    two real roots (character from the direct eigenvalues) that form a pair, both
    taking the combined name of their two modes; a conjugate pair shares one name."""
    lam, names = loc.eigenvalues, loc.mode_names
    for i in range(len(loc) - 1):
        # moving away from the anchor: from row `near` to row `far`
        near, far = (i, i + 1) if i >= anchor_index else (i + 1, i)
        for k in range(lam.shape[1]):
            a, b = names[near, k], names[far, k]
            assert b in NAMES
            if a != b:
                assert not direct[near, k] and direct[far, k], (k, loc.values[far], a, b)
                partner = int(np.argmin(np.abs(lam[far] - np.conj(lam[far, k]))
                                        + (np.arange(lam.shape[1]) == k)))
                assert b == combined(a, names[near, partner]), (k, loc.values[far])
    for i in range(len(loc)):
        for k in np.flatnonzero(direct[i]):
            partner = int(np.argmin(np.abs(lam[i] - np.conj(lam[i, k]))
                                    + (np.arange(lam.shape[1]) == k)))
            assert names[i, k] == names[i, partner]


@pytest.mark.parametrize("condition", ["2", "5", "7", "9", "10"])
@pytest.mark.parametrize("parameter, start, stop, axis", SWEEPS)
def test_tracked_name_changes_only_where_its_column_changes_character(
        b747, condition, parameter, start, stop, axis):
    fc = b747.condition(condition)
    values = np.linspace(start, stop, 351)
    loc = sweep(fc, parameter, values, axis=axis)
    # the roots are named at the condition's own value, by the physics rule of fd.modes
    assert loc.anchor == nominal(fc, parameter)
    ms = fd.modes(plant(fc, parameter, nominal(fc, parameter), axis))
    assert same_set(loc.anchor_eigenvalues, [r for m in ms for r in m.roots])
    for m in ms:
        for root in m.roots:
            assert loc.anchor_names[int(np.argmin(np.abs(loc.anchor_eigenvalues - root)))] \
                == m.name
    # every row is the direct plant's spectrum; pair character from it, not from the locus
    direct_lam = np.array([np.linalg.eigvals(plant(fc, parameter, v, axis).A) for v in values])
    for i in range(0, len(values), 50):
        assert same_set(loc.eigenvalues[i], direct_lam[i], rtol=1e-7)
    inside = min(start, stop) <= loc.anchor <= max(start, stop)
    anchor_index = (int(np.argmin(np.abs(values - loc.anchor))) if inside
                    else (0 if abs(values[0] - loc.anchor) < abs(values[-1] - loc.anchor)
                          else len(values) - 1))
    assert_outward_rule(loc, direct_pairs(loc.eigenvalues), anchor_index)
    # critical values use the same tracked names
    for c in critical_values(fc, parameter, (start, stop), axis=axis):
        assert c.resolved and c.mode in set(loc.mode_names.ravel()), c


# --- names anchored where they hold (issue 19) --------------------------------------------

#: The default sweeps, where the explorers take them (flightdyn.ranges): the notes' Fig.
#: 5.7 (static margin 0.22 -> -0.05), Fig. 5.11 (C_l_beta -0.041 -> -0.561) and Fig. 5.12
#: (C_n_beta -0.07 -> 0.69), each swept at every condition, and extended to the
#: condition's own value where that lies outside (ranges.sweep_range).
FIGURE_SWEEPS = [(p, *ranges.FIGURE_RANGES[p], ranges.PARAMETER_AXES[p])
                 for p in ("static_margin", "Cl_beta", "Cn_beta")]


def extended(fc, parameter, start, stop):
    """The figure's range widened to hold the nominal value, in the figure's direction
    (the explorers' range; checked here against the nominal value)."""
    lo, hi = ranges.sweep_range(fc, parameter)
    assert min(lo, hi) <= nominal(fc, parameter) <= max(lo, hi)
    assert (lo > hi) == (start > stop)
    return lo, hi


def names_by_root(ms):
    return [(r, m.name) for m in ms for r in m.roots]


@pytest.mark.parametrize("condition", ["2", "5", "7", "9", "10"])
@pytest.mark.parametrize("parameter, start, stop, axis", FIGURE_SWEEPS)
def test_names_at_the_nominal_value_are_the_mode_table(
        b747, condition, parameter, start, stop, axis):
    fc = b747.condition(condition)
    v0 = nominal(fc, parameter)
    build = fd.longitudinal if axis == "longitudinal" else fd.lateral
    table = fd.modes(build(fc))  # the condition's own plant: the mode table's names
    for lo, hi in {(start, stop), extended(fc, parameter, start, stop)}:
        # a sweep holding the nominal value as one of its samples
        values = np.linspace(lo, hi, 201)
        if not np.any(values == v0) and min(lo, hi) <= v0 <= max(lo, hi):
            values = np.sort(np.append(values, v0))
            values = values if lo < hi else values[::-1]
        loc = sweep(fc, parameter, values, axis=axis)
        assert loc.anchor == v0
        # the anchor's roots are the eigenvalues of the condition's own plant (numpy)
        assert same_set(loc.anchor_eigenvalues, np.linalg.eigvals(build(fc).A), rtol=1e-9)
        for root, name in names_by_root(table):
            assert loc.anchor_names[int(np.argmin(np.abs(loc.anchor_eigenvalues - root)))] \
                == name
        if np.any(values == v0):  # the sample at the nominal value carries the same names
            i = int(np.flatnonzero(values == v0)[0])
            for root, name in names_by_root(table):
                assert loc.mode_names[i, int(np.argmin(np.abs(loc.eigenvalues[i] - root)))] \
                    == name, (lo, hi, root)
        # the mode table of the nominal plant, renamed by the sweep, keeps its names
        renamed = loci.tracked_modes(loc, table, v0)
        assert [m.name for m in renamed] == [m.name for m in table]
        # and the figure's own coarse sampling (no sample at the nominal) agrees
        coarse = sweep(fc, parameter, np.linspace(lo, hi, 21), axis=axis)
        assert [m.name for m in loci.tracked_modes(coarse, table, v0)] == [
            m.name for m in table]


@pytest.mark.parametrize("condition", ["2", "5", "7", "9", "10"])
@pytest.mark.parametrize("parameter, start, stop, axis", FIGURE_SWEEPS)
def test_table_and_locus_agree_at_every_sample(b747, condition, parameter, start, stop, axis):
    # an explorer's slider at a sample of its locus: the mode table (tracked_modes of the
    # direct plant's fd.modes) names each root as the locus does in that root's column
    fc = b747.condition(condition)
    lo, hi = extended(fc, parameter, start, stop)
    values = np.linspace(lo, hi, 101)
    loc = sweep(fc, parameter, values, axis=axis)
    for i in range(0, 101, 4):
        table = loci.tracked_modes(loc, fd.modes(plant(fc, parameter, values[i], axis)),
                                   values[i])
        for root, name in names_by_root(table):
            k = int(np.argmin(np.abs(loc.eigenvalues[i] - root)))
            assert loc.mode_names[i, k] == name, (values[i], root)


@pytest.mark.parametrize("condition", ["7", "10"])
def test_weathercock_sweep_names_the_nominal_spiral_spiral(b747, condition):
    # issue 19: over Fig. 5.12's range, named at -0.07 (where the Dutch roll has split
    # into two real roots), the locus called the nominal spiral 'dutch roll-spiral'
    fc = b747.condition(condition)
    values = np.linspace(-0.07, 0.69, 201)
    loc = sweep(fc, "Cn_beta", values, axis="lateral")
    assert not any("-" in str(n) for n in loc.mode_names.ravel())  # no joined name anywhere
    # the nominal spiral: the slowest real root of the condition's own plant (numpy)
    lam = np.linalg.eigvals(fd.lateral(fc).A)
    real = lam[np.abs(lam.imag) < 1e-9]
    spiral = real[np.argmin(np.abs(real))]
    i = int(np.argmin(np.abs(values - fc["Cn_beta"])))
    k = int(np.argmin(np.abs(loc.eigenvalues[i] - spiral)))
    assert loc.mode_names[i, k] == "spiral" and set(loc.mode_names[:, k]) == {"spiral"}
    # at -0.07 the Dutch roll is the two real roots its pair split into going down (the
    # direct plant: a pair at the nominal, none left at -0.07, one event in between)
    cvs = critical_values(fc, "Cn_beta", (-0.07, 0.69), axis="lateral")
    (split,) = [c for c in cvs if c.kind == "critical damping"]
    assert split.mode == "dutch roll" and split.direction == "pair forms"
    assert_transition(fc, "Cn_beta", "lateral", split, -0.07, 0.69)
    start = np.linalg.eigvals(plant(fc, "Cn_beta", -0.07, "lateral").A)
    assert np.all(np.abs(start.imag) < 1e-9)
    dr = loc.eigenvalues[0][loc.mode_names[0] == "dutch roll"]
    assert dr.size == 2 and np.all(dr.real > 0)  # both diverge: directional divergence
    # fd.modes alone calls one of those 'dutch roll' and the fast stable root 'dutch roll'
    # too; the table of the explorer at -0.07 takes the locus' names
    table = loci.tracked_modes(loc, fd.modes(plant(fc, "Cn_beta", -0.07, "lateral")), -0.07)
    assert sorted(m.name for m in table) == sorted(str(n) for n in loc.mode_names[0])


def complex_count(lam):
    return int(np.sum(direct_pairs(lam)))


def dense_spectra(fc, v0, v1, n=1500):
    """Static margins from v0 to v1 and numpy's eigenvalues of the direct plant at each."""
    values = np.linspace(v0, v1, n)
    return values, np.array([np.linalg.eigvals(plant(fc, "static_margin", v).A)
                             for v in values])


@pytest.mark.parametrize("condition", ["5", "9"])
def test_aft_cg_phugoid_pair_that_never_split_stays_phugoid(b747, condition):
    # issue 19: at SM = -0.05, conditions 5 and 9, the table (fd.modes of the plant alone)
    # and the locus disagreed on which roots form the 'third oscillatory' pair.
    # fd.modes sees magnitudes only: a short-period root has become slower than the slow
    # pair, so the pair straddles the two groups and it calls it 'third oscillatory'.
    fc = b747.condition(condition)
    at_end = fd.modes(plant(fc, "static_margin", -0.05))
    assert {m.name for m in at_end} == {"short period", "phugoid", "third oscillatory"}
    pair_end = next(m for m in at_end if m.oscillatory)
    assert pair_end.name == "third oscillatory"
    # Independent history, from numpy's eigenvalues on a dense grid: 4 complex roots at the
    # nominal, one pair meets the real axis (the short period: fd.modes names it so just
    # before), and 2 stay complex all the way to -0.05: the nominal phugoid pair never met
    # the real axis, so by the rule it is still the phugoid, not a new mode.
    values, lam = dense_spectra(fc, fc.static_margin, -0.05)
    counts = np.array([complex_count(row) for row in lam])
    assert counts[0] == 4 and counts[-1] == 2 and np.all(counts >= 2)
    (drop,) = np.flatnonzero(np.diff(counts) != 0)
    before = fd.modes(plant(fc, "static_margin", values[drop]))
    pairs = {m.name: m.eigenvalue for m in before if m.oscillatory}
    survivor = lam[drop + 1][direct_pairs(lam[drop + 1])]
    survivor = survivor[survivor.imag > 0][0]
    assert abs(survivor - pairs["phugoid"]) < abs(survivor - pairs["short period"])
    # the locus (anchored at the nominal) and the renamed table say 'phugoid' for it
    loc = sweep(fc, "static_margin", np.linspace(0.22, -0.05, 271))
    k = int(np.argmin(np.abs(loc.eigenvalues[-1] - pair_end.eigenvalue)))
    assert loc.mode_names[-1, k] == "phugoid"
    assert "third oscillatory" not in set(loc.mode_names.ravel())
    table = loci.tracked_modes(loc, at_end, -0.05)
    assert next(m for m in table if m.oscillatory).name == "phugoid"
    assert sorted(m.name for m in table if not m.oscillatory) == ["short period"] * 2


def test_aft_cg_third_oscillatory_pair_at_condition_10_is_the_one_that_formed(b747):
    # issue 19, condition 10 at SM = -0.05: fd.modes alone calls the pair 'phugoid' (it is
    # the slowest root) and both real roots 'short period'. The history (numpy's
    # eigenvalues on a dense grid, independent of the tracking): the phugoid pair splits
    # first, then the short-period pair, then two of the four real roots meet and form a
    # new pair. Real roots keep their order on the real axis between events, so the
    # order tells which two met: one short-period and one phugoid root, the third
    # oscillatory mode of Fig. 5.7.
    fc = b747.condition(10)
    at_end = fd.modes(plant(fc, "static_margin", -0.05))
    assert [m.name for m in at_end] == ["short period", "short period", "phugoid"]
    values, lam = dense_spectra(fc, fc.static_margin, -0.05)
    counts = np.array([complex_count(row) for row in lam])
    steps = np.flatnonzero(np.diff(counts) != 0)
    assert [(counts[i], counts[i + 1]) for i in steps] == [(4, 2), (2, 0), (0, 2)]
    split_ph, split_sp, forms = steps
    # the first pair to split is the phugoid (fd.modes just before it)
    before = fd.modes(plant(fc, "static_margin", values[split_ph]))
    double = np.mean(lam[split_ph + 1][~direct_pairs(lam[split_ph + 1])].real)
    ph = next(m for m in before if m.name == "phugoid").eigenvalue
    sp = next(m for m in before if m.name == "short period").eigenvalue
    assert abs(double - ph.real) < abs(double - sp.real)
    # just after the short period splits: label the four real roots by order
    row = np.sort(lam[split_sp + 1].real)
    sp_double = np.mean(lam[split_sp][direct_pairs(lam[split_sp])].real)
    sp_idx = set(np.argsort(np.abs(row - sp_double))[:2])
    labels = ["short period" if j in sp_idx else "phugoid" for j in range(4)]
    # just before the pair forms (same order): which two adjacent roots meet
    row = np.sort(lam[forms].real)
    new = lam[forms + 1][direct_pairs(lam[forms + 1])][0].real
    mids = (row[:-1] + row[1:]) / 2
    j = int(np.argmin(np.abs(mids - new)))
    assert {labels[j], labels[j + 1]} == {"short period", "phugoid"}
    # so the locus, the table and the critical values call it 'third oscillatory'
    loc = sweep(fc, "static_margin", np.linspace(0.22, -0.05, 271))
    pair_end = next(m for m in at_end if m.oscillatory)
    k = int(np.argmin(np.abs(loc.eigenvalues[-1] - pair_end.eigenvalue)))
    assert loc.mode_names[-1, k] == "third oscillatory"
    table = loci.tracked_modes(loc, at_end, -0.05)
    assert next(m for m in table if m.oscillatory).name == "third oscillatory"
    assert sorted(m.name for m in table if not m.oscillatory) == ["phugoid", "short period"]
    cvs = critical_values(fc, "static_margin", (0.22, -0.05))
    assert ("third oscillatory", "pair forms") in {(c.mode, c.direction) for c in cvs}


def test_anchor_outside_the_sweep_is_reached_through_its_own_samples(b747):
    # condition 10's nominal static margin (0.2896) lies far above a sweep of -0.01 to
    # -0.05; three events lie in between (the phugoid and short period split, the third
    # oscillatory mode forms). A second method: one dense sweep from the nominal.
    fc = b747.condition(10)
    values = np.linspace(-0.01, -0.05, 41)
    loc = sweep(fc, "static_margin", values)
    dense = sweep(fc, "static_margin", np.concatenate([np.linspace(fc.static_margin, -0.01,
                                                                   3001)[:-1], values]))
    ref = dense.mode_names[-41:]
    for i in range(41):
        for k in range(4):
            j = int(np.argmin(np.abs(dense.eigenvalues[-41 + i] - loc.eigenvalues[i, k])))
            assert loc.mode_names[i, k] == ref[i, j]
    assert "third oscillatory" in set(loc.mode_names[0])
    # naming at the first value instead (the old rule) gives fd.modes' names there
    first = sweep(fc, "static_margin", values, anchor=-0.01)
    assert first.anchor == -0.01
    assert sorted(first.anchor_names) == sorted(
        m.name for m in fd.modes(plant(fc, "static_margin", -0.01)) for _ in m.roots)


def test_tracked_names_anchored_in_the_middle_carry_outward():
    # s^2 + 2 s + c with c = 1.5 - |x|: a pair in the middle (c > 1), two real roots at
    # both ends (c < 1); x from -1 to 1, 21 rows, row 10 is x = 0
    x = np.linspace(-1, 1, 21)
    lam = _coalescing(1.5 - np.abs(x))
    pair_rows = np.abs(x) < 0.5 - 1e-12
    assert np.all(direct_pairs(lam)[:, :2].all(axis=1) == pair_rows)
    # named at the middle: the pair splits going outward, both ends keep its name
    names = fd.tracked_names(lam, ["dutch roll", "dutch roll", "other"], anchor=10)
    assert set(names[:, :2].ravel()) == {"dutch roll"} and set(names[:, 2]) == {"other"}
    # named at the first row (two modes' real roots): the pair they form is 'roll-spiral',
    # and it keeps that name when it splits again at the far end
    names = fd.tracked_names(lam, ["roll", "spiral", "other"])
    assert names[0, :2].tolist() == ["roll", "spiral"]
    assert set(names[pair_rows, :2].ravel()) == {"roll-spiral"}
    assert names[-1, :2].tolist() == ["roll-spiral"] * 2
    # named at the last row (negative index): the same, read backward
    names = fd.tracked_names(lam, ["roll", "spiral", "other"], anchor=-1)
    assert names[-1, :2].tolist() == ["roll", "spiral"]
    assert names[0, :2].tolist() == ["roll-spiral"] * 2
    with pytest.raises(fd.InputError, match="^anchor"):
        fd.tracked_names(lam, ["a", "b", "c"], anchor=21)
    with pytest.raises(fd.InputError, match="^anchor"):
        fd.tracked_names(lam, ["a", "b", "c"], anchor=1.5)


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


def test_hurwitz_determinant_equals_routh_hurwitz_of_the_coefficients():
    # Delta_3 = a3 a2 a1 - a1^2 - a3^2 a0 of the monic quartic with these roots
    lam = np.array([-0.5 + 0.7j, -0.5 - 0.7j, 0.2, -1.3])
    _, a3, a2, a1, a0 = np.real(np.poly(lam))
    assert loci._hurwitz(lam) == pytest.approx(a3 * a2 * a1 - a1**2 - a3**2 * a0, rel=1e-12)
    assert loci._hurwitz(np.array([0.3j, -0.3j, -1.0, -2.0])) == pytest.approx(0, abs=1e-12)


def test_single_value_and_result_types(fc2):
    # one value named at itself: a family of one plant
    loc = sweep(fc2, "Cn_beta", 0.1, axis="lateral", anchor=0.1)
    assert isinstance(loc, Locus) and len(loc) == 1 and loc.method == "loop"
    assert loc.anchor == 0.1
    # named at the nominal 0.15 (the default), tracked to 0.1: a family of two ends
    loc = sweep(fc2, "Cn_beta", 0.1, axis="lateral")
    assert len(loc) == 1 and loc.method == "affine" and loc.anchor == fc2["Cn_beta"]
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


@pytest.mark.parametrize("kwargs, match", [
    # issue 20: a parameter given as an array reached `in`/`==` ("truth value of an array")
    ({"parameter": np.array(["Cn_beta", "Cl_beta"])}, r"^parameter: expected a coefficient name"),
    ({"parameter": np.array([0.1, 0.2])}, r"^parameter: expected a coefficient name"),
    ({"parameter": 3}, r"^parameter: expected a coefficient name .*int"),
    ({"axis": np.array(["lateral", "lateral"])}, r"^axis: expected 'longitudinal' or 'lateral'"),
    ({"exact": np.array([True, False])}, r"^exact: expected True or False"),
    ({"exact": "yes"}, r"^exact: expected True or False"),
    ({"anchor": np.nan}, r"^anchor: expected a finite number"),
    ({"anchor": "nominal"}, r"^anchor: expected a number"),
    # issue 20: a value that makes the plant non-finite gave LinAlgError
    ({"values": 1e308}, r"^values: at Cn_beta = 1e\+308 the plant matrix is not finite"),
    ({"values": [0.1, -1e308]}, r"^values: at Cn_beta = -1e\+308 the plant matrix is not finite"),
])
def test_sweep_bad_input_names_the_argument(fc2, kwargs, match):
    args = {"parameter": "Cn_beta", "values": [0.1, 0.2], "axis": "lateral"}
    args.update(kwargs)
    with pytest.raises(fd.InputError, match=match):
        sweep(fc2, **args)


def test_issue_20_calls_as_written(fc2):
    # the two loci calls of issue 20's list, exactly as the fuzz made them
    with pytest.raises(fd.InputError, match="^parameter"):
        loci.sweep(fc2, np.linspace(0, 1, 3), [0.1])
    with pytest.raises(fd.InputError, match="^parameter: 'Cn_beta' does not enter the "
                                            "longitudinal plant"):
        loci.sweep(fc2, "Cn_beta", 1e308)  # no axis: refused for the axis first
    with pytest.raises(fd.InputError, match=r"^values: at Cn_beta = 1e\+308"):
        loci.sweep(fc2, "Cn_beta", 1e308, axis="lateral")


@pytest.mark.parametrize("call, match", [
    (lambda fc: critical_values(fc, np.array(["Cn_beta"] * 2), (0, 1), axis="lateral"),
     r"^parameter: expected a coefficient name"),
    (lambda fc: critical_values(fc, "Cn_beta", (0.1, 1e308), axis="lateral"),
     r"^values: at Cn_beta = 1e\+308 the plant matrix is not finite"),
    (lambda fc: critical_values(fc, "Cn_beta", (0.1, 0.2), axis=np.array([1, 2])), r"^axis"),
    (lambda fc: critical_values(fc, "Cn_beta", (0.1, 0.2), axis="lateral", exact=[1]),
     r"^exact"),
    (lambda fc: critical_values(fc, "Cn_beta", (0.1, 0.2), axis="lateral", anchor=[1, 2]),
     r"^anchor"),
    (lambda fc: fd.condition_at(fc, np.array(["Cn_beta", "Cl_beta"]), 0.1),
     r"^parameter: expected a coefficient name"),
    (lambda fc: fd.condition_at(fc, "Cn_beta", np.inf), r"^value: expected a finite number"),
    (lambda fc: fd.condition_at(fc, "Cn_beta", np.array([0.1, 0.2])), r"^value: expected a"),
    (lambda fc: loci.nominal_value(fc, np.array(["a", "b"])), r"^parameter"),
    (lambda fc: loci.nominal_value("b747", "Cn_beta"), r"^fc: expected a FlightCondition"),
    (lambda fc: fd.event_function(np.array(["real", "pair"])), r"^kind: expected one of"),
    (lambda fc: fd.tracked_names(np.ones((3, 2)), 5), r"^first: expected 2 names"),
    (lambda fc: fd.track_roots(np.ones((3, 2)), first="ab"), r"^first: expected an array"),
    (lambda fc: loci.critical_events("roots", [0.0, 1.0], np.ones((2, 2)), [["a"] * 2] * 2),
     r"^roots: expected a function"),
    (lambda fc: loci.critical_events(np.linalg.eigvals, [0.0, 1.0], np.ones((2, 2)),
                                     [["a"] * 2] * 2, anchor=2), r"^anchor"),
    (lambda fc: fd.refine_root("f", 0.0, 1.0), r"^f: expected a function"),
    (lambda fc: fd.refine_root(lambda x: x, np.array([0.0, 1.0]), 1.0), r"^a: expected a"),
    (lambda fc: fd.refine_root(lambda x: np.array([x, x]), 0.0, 1.0), r"^fa: expected one"),
])
def test_other_entry_points_bad_input_name_the_argument(fc2, call, match):
    with pytest.raises(fd.InputError, match=match):
        call(fc2)


def test_huge_finite_value_is_either_computed_or_refused_by_name(fc2):
    # 1e200 gives a finite plant: LAPACK returns finite roots, or the value is named
    try:
        loc = sweep(fc2, "Cn_beta", 1e200, axis="lateral")
    except fd.InputError as exc:
        assert str(exc).startswith("values: at Cn_beta = 1e+200")
    else:
        assert np.all(np.isfinite(loc.eigenvalues))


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
    # Hurwitz Delta_3 of (s^2 + 2 s + 5)(s + 3)(s + 0.5) = s^4 + 5.5 s^3 + 13.5 s^2
    # + 20.5 s + 7.5, by hand: a3 a2 a1 - a1^2 - a3^2 a0 = 1522.125 - 420.25 - 226.875
    lam = np.array([-1 + 2j, -1 - 2j, -3.0, -0.5])
    assert fd.event_function("pair")(lam) == pytest.approx(875.0, rel=1e-12)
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


def test_track_anchored_on_a_closed_form_family():
    # s^2 + 2 s + c(p), c = 1.5 - |p| (a pair for |p| < 0.5) and a fixed root -5, named at
    # p = 0 (the pair) and swept from 0.2 to 1.0: the anchor lies outside the sweep
    def roots(v):
        return _coalescing(1.5 - np.abs(np.asarray(v, dtype=float)))[:, [2, 1, 0]]  # any order

    values = np.linspace(0.2, 1.0, 17)
    at0 = _coalescing(np.array([1.5]))[0]
    lam, names, pivot = loci.track_anchored(roots, values, 0.0, at0, ["dutch roll"] * 2 + ["x"])
    assert pivot == 0
    np.testing.assert_allclose(lam, _coalescing(1.5 - values), atol=1e-12)  # columns of at0
    # the pair splits at p = 0.5 going away from the anchor: both real roots keep its name
    assert set(names[:, :2].ravel()) == {"dutch roll"} and set(names[:, 2]) == {"x"}
    # named instead at p = 1.0 (two real roots of two modes), the pair they form going
    # toward p = 0.2 is a new mode
    at1 = _coalescing(np.array([0.5]))[0]
    _, names, pivot = loci.track_anchored(roots, values, 1.0, at1, ["roll", "spiral", "x"])
    assert pivot == 16 and names[-1, :2].tolist() == ["roll", "spiral"]
    assert names[0, :2].tolist() == ["roll-spiral"] * 2
    with pytest.raises(fd.InputError, match="^anchor_names"):
        loci.track_anchored(roots, values, 0.0, at0, ["a", "b"])
    with pytest.raises(fd.InputError, match="^roots: expected shape"):
        loci.track_anchored(lambda v: np.ones((len(v), 2)), values, 0.0, at0, ["a"] * 3)
    with pytest.raises(fd.InputError, match="^anchor: expected a finite"):
        loci.track_anchored(roots, values, np.inf, at0, ["a"] * 3)


def test_gain_locus_away_from_zero_is_named_at_the_open_loop(b747):
    # a yaw damper with washout (condition 9): the roll root and the washout root form a
    # pair near K = -0.25 ('roll-washout'). A gain sweep that starts at K = -1.5 is named
    # at the open loop K = 0 too (through extra gains), not by matching K = -1.5's roots
    # to the open loop's; a second method, the sweep from K = 0, gives the same names.
    lat9 = fd.lateral(b747.condition(9))
    full = fd.gain_locus(lat9, np.linspace(0.0, -3.0, 301), washout=3.0)
    part = fd.gain_locus(lat9, np.linspace(-1.5, -3.0, 151), washout=3.0)
    np.testing.assert_allclose(part.values, full.values[150:])
    for i in range(151):
        for k in range(5):
            j = int(np.argmin(np.abs(full.eigenvalues[150 + i] - part.eigenvalues[i, k])))
            assert part.mode_names[i, k] == full.mode_names[150 + i, j]
    assert "roll-washout" in set(part.mode_names[0]) and "roll" not in set(part.mode_names[0])
    modes = {c.mode for c in fd.gain_critical_values(lat9, (-1.5, -3.0), washout=3.0)}
    assert modes == {"roll-washout"}


@pytest.mark.parametrize("cn_beta", [0.147, 0.3, 0.69, -0.05])
def test_sweep_with_critical_values_is_sweep_and_critical_values(cn_beta):
    """The one-tracking pair equals the two separate calls: the same locus, and the same
    critical values as critical_values() sampled at 401 points (refined to 1e-10)."""
    fc = fd.load_aircraft("b747").condition(2).replace(Cn_beta=cn_beta)
    values = np.linspace(-0.041, -0.561, 91)
    locus, crit = loci.sweep_with_critical_values(fc, "Cl_beta", values, axis="lateral")
    alone = loci.sweep(fc, "Cl_beta", values, axis="lateral")
    assert np.array_equal(locus.eigenvalues, alone.eigenvalues)
    assert np.array_equal(locus.mode_names, alone.mode_names)
    ref = loci.critical_values(fc, "Cl_beta", (-0.041, -0.561), axis="lateral", n=401)
    assert [(c.mode, c.kind) for c in crit] == [(c.mode, c.kind) for c in ref]
    for c, r in zip(crit, ref):
        assert c.value == pytest.approx(r.value, abs=1e-9)
    with pytest.raises(fd.InputError, match="parameter"):
        loci.sweep_with_critical_values(fc, "Cm_alpha", values, axis="lateral")
