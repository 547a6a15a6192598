"""MIL-F-8785C Level regions (flightdyn.regions): the polygons against the criteria.

The regions are checked point by point against :func:`flightdyn.rate_mode` (the
criteria), and their straight edges against the limits written here (Tables IV, VI-VIII,
Figs. 1-3 of MIL-F-8785C).
"""

import math

import numpy as np
import pytest
from matplotlib.path import Path

import flightdyn as fd
from flightdyn import cap_region_vertices, level_region_vertices


@pytest.fixture(scope="module")
def ac():
    return fd.load_aircraft("b747")


def second_order_level(mode, category, x, y, fc=None, phi_beta=0.0):
    """Level of a root x + iy by the criteria (Eqs. 5.55-5.56: wn = |lambda|, zeta = -x/wn)."""
    wn = math.hypot(x, y)
    q = {"zeta": -x / wn, "wn": wn}
    if mode == "dutch roll":
        q.update(zeta_wn=-x, phi_beta=phi_beta)
    if mode == "short period":
        if fc is None:
            q.pop("wn")  # without n/alpha the regions carry the zeta limits only
        else:
            q["CAP"] = wn**2 / fd.flying_qualities(fc).n_alpha
    return fd.rate_mode(mode, category, **q)["mode"]


def robust_points(rng, n, inside, level_of):
    """Random points whose level is the same under a 0.01 shift in x or y."""
    pts = []
    while len(pts) < n:
        x, y = rng.uniform(-2.0, 0.3), rng.uniform(0.02, 2.0)
        ref = level_of(x, y)
        if all(level_of(x + dx, y + dy) == ref for dx, dy in
               ((0.01, 0), (-0.01, 0), (0, 0.01), (0, -0.01))):
            pts.append((x, y, ref))
    return pts


@pytest.mark.parametrize("category", "ABC")
@pytest.mark.parametrize("level", [1, 2])
def test_dutch_roll_region_matches_the_criteria(category, level):
    upper, lower = level_region_vertices("dutch roll", category, level)
    path, mirror = Path(upper), Path(lower)
    rng = np.random.default_rng(level * 10 + ord(category))
    for x, y, ref in robust_points(rng, 150, None,
                                   lambda x, y: second_order_level("dutch roll", category, x, y)):
        assert path.contains_point((x, y)) == (ref <= level), (x, y, ref)
        assert mirror.contains_point((x, -y)) == (ref <= level)


@pytest.mark.parametrize("category", "ABC")
def test_short_period_region_with_cap(ac, category):
    fc = ac.condition(5)
    upper, _ = level_region_vertices("short period", category, 1, fc=fc)
    path = Path(upper)
    rng = np.random.default_rng(ord(category))
    for x, y, ref in robust_points(rng, 150, None, lambda x, y: second_order_level(
            "short period", category, x, y, fc)):
        assert path.contains_point((x, y)) == (ref <= 1), (x, y, ref)


def test_short_period_cap_edges(ac):
    # Category B, Level 1: CAP 0.085-3.6, so wn between sqrt(0.085 n/a) and sqrt(3.6 n/a)
    fc = ac.condition(5)
    na = fc.Q * fc.S * fc["CL_alpha"] / fc.W  # n/alpha [g/rad]
    upper, _ = level_region_vertices("short period", "B", 1, fc=fc)
    r = np.hypot(upper[:, 0], upper[:, 1])
    assert r.min() == pytest.approx(math.sqrt(0.085 * na), rel=1e-9)
    assert r.max() == pytest.approx(math.sqrt(3.6 * na), rel=1e-9)
    zeta = -upper[:, 0] / r
    assert zeta.min() == pytest.approx(0.30, abs=1e-12)  # Table IV, Category B


@pytest.mark.parametrize("mode, category, level, edge", [
    ("roll", "B", 1, -1 / 1.4), ("roll", "B", 2, -1 / 3.0),  # Table VII: Re = -1/tau_R
    ("spiral", "B", 1, math.log(2) / 20), ("spiral", "A", 1, math.log(2) / 12),  # Table VIII
    ("spiral", "C", 2, math.log(2) / 8),
])
def test_first_order_bands(mode, category, level, edge):
    (poly,) = level_region_vertices(mode, category, level)
    assert poly[:, 0].max() == pytest.approx(edge, rel=1e-12)


@pytest.mark.parametrize("category", "ABC")
def test_cap_thumbprint_regions(category):
    rng = np.random.default_rng(7)
    for level in (1, 2):
        path = Path(cap_region_vertices(category, level))
        for _ in range(200):
            na, wn = 10 ** rng.uniform(0, 2), 10 ** rng.uniform(-1, 1)
            got = fd.rate_mode("short period", category, CAP=wn**2 / na, wn=wn)
            levels = [v for k, v in got.items() if k in ("CAP", "wn")]
            near = [fd.rate_mode("short period", category, CAP=(wn * f)**2 / na, wn=wn * f)
                    for f in (0.99, 1.01)]
            if any(max(v for k, v in n.items() if k in ("CAP", "wn")) != max(levels)
                   for n in near):
                continue  # on an edge
            assert path.contains_point((na, wn)) == (max(levels) <= level), (na, wn)




def test_level_regions_take_class_and_category_from_the_condition():
    # the Navion is Class I (its data file) and its condition Category B
    fc = fd.load_aircraft("navion").condition(1)
    r = fd.level_regions("dutch roll", fc)
    assert (r.aircraft_class, r.category) == (fc.aircraft_class, fc.category) == ("I", "B")
    for level in (1, 2):
        for got, want in zip(r.polygons[level],
                             level_region_vertices("dutch roll", "B", level, "I", fc)):
            assert np.array_equal(got, want)
    b747 = fd.level_regions("dutch roll", fd.load_aircraft("b747").condition(2))
    assert (b747.aircraft_class, b747.category) == ("III", "C")
    # the class matters: at the 747's condition 5 (|phi/beta| large) Table VI's footnote
    # caps the required zeta at 0.7 for Class III only (the edge moves, a little)
    fc5 = fd.load_aircraft("b747").condition(5)
    own = fd.level_regions("dutch roll", fc5).polygons[1][0]
    as_class_i = fd.level_regions("dutch roll", fc5, aircraft_class="I").polygons[1][0]
    assert np.array_equal(own, level_region_vertices("dutch roll", "B", 1, "III", fc5)[0])
    assert not np.array_equal(own, as_class_i)  # the class is passed through
    assert fd.level_regions("roll").category == "B"  # no condition: Category B, Class III
    assert fd.level_regions("roll").aircraft_class == "III"


def test_level_regions_bad_input(ac):
    with pytest.raises(fd.InputError, match="mode"):
        fd.level_regions("tuck")
    with pytest.raises(fd.InputError, match="category"):
        fd.level_regions("roll", category="D")
    with pytest.raises(fd.InputError, match="fc: expected a FlightCondition"):
        fd.level_regions("roll", "b747")
    with pytest.raises(fd.InputError, match="level"):
        fd.level_regions("roll", ac.condition(2), levels=(4,))


@pytest.mark.parametrize("level", [0, 4, True, 1.5, "1", None])
def test_region_vertices_name_a_bad_level(level):
    # level 0 once gave the Level 3 region (index -1) and level 4 an IndexError
    with pytest.raises(fd.InputError, match="level: expected 1, 2 or 3"):
        cap_region_vertices("B", level)
    with pytest.raises(fd.InputError, match="level: expected 1, 2 or 3"):
        level_region_vertices("dutch roll", "B", level)


@pytest.mark.parametrize("bad", [(10.0, 1.0), (0.0, 10.0), (1.0,), "wide", (1.0, np.inf)])
def test_cap_region_names_a_bad_n_alpha_range(bad):
    with pytest.raises(fd.InputError, match="n_alpha_range"):
        cap_region_vertices("B", 1, n_alpha_range=bad)
